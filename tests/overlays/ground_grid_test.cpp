// Where the ground grid lies (render/ground_grid.h), GL-free: under the framing box along the model's
// up axis, centred under it, with a round spacing from the model's size.
#include "render/ground_grid.h"

#include <gtest/gtest.h>

namespace quatview {
namespace {

Framing box(glm::vec3 min, glm::vec3 max, float radius) {
  Framing f;
  f.bounds.extend(min);
  f.bounds.extend(max);
  f.sphere = {(min + max) * 0.5f, radius};
  return f;
}

void expectNear(const glm::vec3& a, const glm::vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-6f);
  EXPECT_NEAR(a.y, b.y, 1e-6f);
  EXPECT_NEAR(a.z, b.z, 1e-6f);
}

TEST(GroundGrid, SpacingIsTheLargestOneTwoOrFiveTimesAPowerOfTenNotAboveTheSize) {
  EXPECT_FLOAT_EQ(roundGridSpacing(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(roundGridSpacing(1.9f), 1.0f);
  EXPECT_FLOAT_EQ(roundGridSpacing(2.0f), 2.0f);
  EXPECT_FLOAT_EQ(roundGridSpacing(4.99f), 2.0f);
  EXPECT_FLOAT_EQ(roundGridSpacing(7.0f), 5.0f);
  EXPECT_FLOAT_EQ(roundGridSpacing(0.03f), 0.02f);
  EXPECT_FLOAT_EQ(roundGridSpacing(1234.0f), 1000.0f);
}

TEST(GroundGrid, YUpLiesUnderTheBoxAlongTheSceneAxes) {
  const Framing f = box({-1, 2, -3}, {3, 6, 1}, 3.5f);
  const GroundGridPlane p = groundGridPlane(f, {0, 1, 0});
  expectNear(p.center, {1, 2, -1});  // the box's centre, dropped to its bottom
  expectNear(p.axisU, {1, 0, 0});
  expectNear(p.axisV, {0, 0, 1});
  EXPECT_FLOAT_EQ(p.spacing, 0.5f);  // 2 x 3.5 / 8 = 0.875 -> 0.5
  EXPECT_FLOAT_EQ(p.extent, 3 * 3.5f);
}

TEST(GroundGrid, ZUpAndDownwardAxesPutItUnderTheModelAsTheyNameIt) {
  const Framing f = box({-1, -1, 0}, {1, 1, 4}, 2.5f);
  const GroundGridPlane z = groundGridPlane(f, {0, 0, 1});  // --up +Z: the model stands on z = 0
  expectNear(z.center, {0, 0, 0});
  EXPECT_NEAR(glm::dot(z.axisU, glm::vec3(0, 0, 1)), 0, 1e-6f);
  EXPECT_NEAR(glm::dot(z.axisV, glm::vec3(0, 0, 1)), 0, 1e-6f);
  EXPECT_NEAR(glm::dot(z.axisU, z.axisV), 0, 1e-6f);
  const GroundGridPlane down = groundGridPlane(f, {0, -1, 0});  // --up -Y: "under" is +Y
  expectNear(down.center, {0, 1, 2});
}

}  // namespace
}  // namespace quatview

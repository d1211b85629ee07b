// Animation tests on hand-built Scenes (no loader, no GL): the sampling rules of glTF Appendix C
// (scene/animation.h), their agreement with the keyframe track's slerp (core/keyframes.h), poses (world
// matrices, joint matrices, morph weights; scene/pose.h) and the framing over a whole animation. The comparison with an
// independent implementation of Appendix C on generated files is tests/animation/ (Python, through `quatview animate
// --json`).
#include "scene/animation.h"
#include "scene/animation_pointer.h"
#include "scene/pose.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/keyframes.h"
#include "core/rotation.h"

namespace quatview {
namespace {

const double kPi = 3.14159265358979323846;

AnimationChannel nodeChannel(int node, AnimationPath path, int sampler) {
  AnimationChannel channel;
  channel.node = node;
  channel.path = path;
  channel.sampler = sampler;
  return channel;
}

glm::quat rot(const glm::vec3& axis, double degrees) {
  return rotationFromAxisAngle(axis, static_cast<float>(degrees * kPi / 180.0));
}

// A sampler of the given mode with keys at `times`, values flattened (x, y, z, w for rotations).
AnimationSampler sampler(SamplerInterpolation mode, std::vector<float> times, std::vector<float> values,
                         int components) {
  AnimationSampler s;
  s.interpolation = mode;
  s.times = std::move(times);
  s.values = std::move(values);
  s.components = components;
  return s;
}

std::vector<float> xyzw(const glm::quat& q) { return {q.x, q.y, q.z, q.w}; }
glm::quat fromXyzw(const std::vector<float>& v) { return glm::quat(v[3], v[0], v[1], v[2]); }

void expectBits(const std::vector<float>& actual, const float* expected) {
  for (std::size_t c = 0; c < actual.size(); ++c) EXPECT_EQ(actual[c], expected[c]) << "component " << c;
}

// ---- Sampling ------------------------------------------------------------------------------------

TEST(Sampling, StepHoldsThePreviousKeyAndClamps) {
  const AnimationSampler s = sampler(SamplerInterpolation::Step, {1, 2, 4}, {1, 0, 0, 2, 0, 0, 3, 0, 0}, 3);
  const AnimationPath path = AnimationPath::Translation;
  EXPECT_EQ(sampleAt(s, -5, path)[0], 1.0f);  // before the first key
  EXPECT_EQ(sampleAt(s, 1, path)[0], 1.0f);   // on it
  EXPECT_EQ(sampleAt(s, 1.999, path)[0], 1.0f);
  EXPECT_EQ(sampleAt(s, 2, path)[0], 2.0f);  // on a key: that key
  EXPECT_EQ(sampleAt(s, 3.9, path)[0], 2.0f);
  EXPECT_EQ(sampleAt(s, 4, path)[0], 3.0f);
  EXPECT_EQ(sampleAt(s, 100, path)[0], 3.0f);  // after the last
}

TEST(Sampling, LinearLerpsTranslationScaleAndWeights) {
  const AnimationSampler t = sampler(SamplerInterpolation::Linear, {0, 2}, {0, 10, -4, 2, 20, 4}, 3);
  const std::vector<float> mid = sampleAt(t, 0.5, AnimationPath::Translation);  // u = 0.25
  EXPECT_FLOAT_EQ(mid[0], 0.5f);
  EXPECT_FLOAT_EQ(mid[1], 12.5f);
  EXPECT_FLOAT_EQ(mid[2], -2.0f);
  const AnimationSampler w = sampler(SamplerInterpolation::Linear, {1, 3}, {0, 1, 1, 0}, 2);  // two targets
  const std::vector<float> weights = sampleAt(w, 1.5, AnimationPath::Weights);
  ASSERT_EQ(weights.size(), 2u);
  EXPECT_FLOAT_EQ(weights[0], 0.25f);
  EXPECT_FLOAT_EQ(weights[1], 0.75f);
  EXPECT_EQ(sampleAt(w, 0, AnimationPath::Weights), (std::vector<float>{0, 1}));
  EXPECT_EQ(sampleAt(w, 9, AnimationPath::Weights), (std::vector<float>{1, 0}));
}

TEST(Sampling, OnAKeyTheStoredValueBitForBit) {
  // Values that arithmetic would round: the stored floats must come back untouched, for every mode.
  const glm::quat q0 = rot({1, 2, 3}, 10), q1 = rot({-1, 0.5f, 2}, 170), q2 = rot({0, 1, 0}, -40);
  std::vector<float> linear;
  for (const glm::quat& q : {q0, q1, q2}) {
    const std::vector<float> v = xyzw(q);
    linear.insert(linear.end(), v.begin(), v.end());
  }
  std::vector<float> cubic;
  for (const glm::quat& q : {q0, q1, q2}) {
    const std::vector<float> v = xyzw(q), tangent{0.3f, -0.2f, 0.1f, 0.7f};
    cubic.insert(cubic.end(), tangent.begin(), tangent.end());
    cubic.insert(cubic.end(), v.begin(), v.end());
    cubic.insert(cubic.end(), tangent.begin(), tangent.end());
  }
  const std::vector<float> times{0.1f, 0.7f, 1.3f};
  for (const SamplerInterpolation mode : {SamplerInterpolation::Step, SamplerInterpolation::Linear}) {
    const AnimationSampler s = sampler(mode, times, linear, 4);
    for (std::size_t k = 0; k < 3; ++k) expectBits(sampleAt(s, times[k], AnimationPath::Rotation), &linear[k * 4]);
  }
  const AnimationSampler s = sampler(SamplerInterpolation::CubicSpline, times, cubic, 4);
  for (std::size_t k = 0; k < 3; ++k) expectBits(sampleAt(s, times[k], AnimationPath::Rotation), &cubic[k * 12 + 4]);
  // As is: a key a little off unit comes back as stored on its time, normalised only between keys.
  std::vector<float> offUnit = cubic;
  for (std::size_t c = 4; c < 8; ++c) offUnit[12 + c] *= 1.001f;
  const AnimationSampler o = sampler(SamplerInterpolation::CubicSpline, times, offUnit, 4);
  expectBits(sampleAt(o, times[1], AnimationPath::Rotation), &offUnit[16]);
  EXPECT_NEAR(glm::length(fromXyzw(sampleAt(o, 0.69999, AnimationPath::Rotation))), 1.0f, 1e-6f);
}

TEST(Sampling, LinearRotationIsTheKeyframeTracksSlerp) {
  // The same keys through core/keyframes.h's track agree at every time: the same stored key on a key,
  // the same rotation between keys (within float rounding: the track takes u in double, slerpShortest
  // as a float), including pairs with a negative dot product (the shorter arc), 180 degrees apart
  // (dot 0: no negation in both) and q, -q (a constant segment).
  std::mt19937 random(7);
  std::uniform_real_distribution<float> component(-1.0f, 1.0f);
  std::vector<glm::quat> keys{rot({0, 1, 0}, 0),   rot({0, 1, 0}, 120),   -rot({1, 0, 0}, 30),
                              rot({0, 0, 1}, 180), glm::quat(0, 1, 0, 0), -glm::quat(0, 1, 0, 0)};
  for (int i = 0; i < 10; ++i)
    keys.push_back(
        glm::normalize(glm::quat(component(random), component(random), component(random), component(random))));
  std::vector<float> times, values;
  std::vector<Keyframe> track;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    times.push_back(0.25f * static_cast<float>(k) + 0.5f);
    const std::vector<float> v = xyzw(keys[k]);
    values.insert(values.end(), v.begin(), v.end());
    track.push_back({times.back(), keys[k]});
  }
  const AnimationSampler s = sampler(SamplerInterpolation::Linear, times, values, 4);
  const KeyframeTrack reference(track, Interpolation::Slerp);
  std::uniform_real_distribution<double> when(0.0, times.back() + 0.5);
  float largest = 0.0f, largestNlerp = 0.0f;
  for (int i = 0; i < 4000; ++i) {
    const double t = i < 100 ? static_cast<double>(times[i % times.size()]) : when(random);
    const glm::quat sampled = fromXyzw(sampleAt(s, t, AnimationPath::Rotation));
    const glm::quat expected = reference.sample(t);
    if (i < 100) {  // on a key: the stored key, bit for bit, in both
      EXPECT_EQ(sampled, expected);
      continue;
    }
    largest = std::max(largest, angleBetween(sampled, expected));
    // What a normalised lerp would have given: the tolerance below must catch it.
    const auto next = std::upper_bound(times.begin(), times.end(), static_cast<float>(t));
    if (next == times.begin() || next == times.end()) continue;
    const auto k = static_cast<std::size_t>(next - times.begin()) - 1;
    const float u = static_cast<float>((t - times[k]) / (times[k + 1] - times[k]));
    glm::quat b = keys[k + 1];
    if (glm::dot(keys[k], b) < 0) b = -b;
    const glm::quat nlerp = glm::normalize(keys[k] * (1 - u) + b * u);
    largestNlerp = std::max(largestNlerp, angleBetween(nlerp, expected));
  }
  EXPECT_LT(largest, 2e-6f);
  EXPECT_GT(largestNlerp, 1e-3f);  // the check can fail: nlerp is off by far more
}

TEST(Sampling, LinearRotationTakesTheShorterArc) {
  // 0 and 160 degrees about Y, the second key stored negated: the midpoint is 80 degrees, not the
  // 100 degrees the long way round, and its rotation is unit.
  const glm::quat a = rot({0, 1, 0}, 0), b = -rot({0, 1, 0}, 160);
  std::vector<float> values = xyzw(a);
  const std::vector<float> bv = xyzw(b);
  values.insert(values.end(), bv.begin(), bv.end());
  const glm::quat mid =
      fromXyzw(sampleAt(sampler(SamplerInterpolation::Linear, {0, 1}, values, 4), 0.5, AnimationPath::Rotation));
  EXPECT_NEAR(angleBetween(mid, rot({0, 1, 0}, 80)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(mid), 1.0f, 1e-6f);
  // Constant angular velocity (slerp, not nlerp): a quarter of the way is 40 degrees.
  const glm::quat quarter =
      fromXyzw(sampleAt(sampler(SamplerInterpolation::Linear, {0, 1}, values, 4), 0.25, AnimationPath::Rotation));
  EXPECT_NEAR(angleBetween(quarter, rot({0, 1, 0}, 40)), 0.0f, 1e-6f);
}

TEST(Sampling, CubicSplineIsHermiteWithTangentsScaledByTheInterval) {
  // One component (a weight): keys at t = 1 and 3 (td = 2), v = 1 and 5, out-tangent b0 = 3, in-tangent
  // a1 = -1. At u = 0.5: h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125, so
  // v = 0.5*1 + 2*0.125*3 + 0.5*5 + 2*(-0.125)*(-1) = 4.0 (with unscaled tangents it would be 3.5).
  const AnimationSampler s = sampler(SamplerInterpolation::CubicSpline, {1, 3}, {9, 1, 3, -1, 5, 9}, 1);
  EXPECT_DOUBLE_EQ(sampleAt(s, 2.0, AnimationPath::Weights)[0], 4.0);
  // At u = 0.25: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = -0.046875.
  const double expected = 0.84375 * 1 + 2 * 0.140625 * 3 + 0.15625 * 5 + 2 * -0.046875 * -1;
  EXPECT_NEAR(sampleAt(s, 1.5, AnimationPath::Weights)[0], expected, 1e-6);
  // The first in-tangent and last out-tangent (9) are never used; clamping gives the values.
  EXPECT_EQ(sampleAt(s, 0.0, AnimationPath::Weights)[0], 1.0f);
  EXPECT_EQ(sampleAt(s, 7.0, AnimationPath::Weights)[0], 5.0f);
}

TEST(Sampling, CubicSplineRotationIsNormalised) {
  const glm::quat a = rot({0, 0, 1}, 0), b = rot({0, 0, 1}, 90);
  const std::vector<float> zero{0, 0, 0, 0}, av = xyzw(a), bv = xyzw(b);
  std::vector<float> values;
  for (const auto* part : {&zero, &av, &zero, &zero, &bv, &zero})
    values.insert(values.end(), part->begin(), part->end());
  const AnimationSampler s = sampler(SamplerInterpolation::CubicSpline, {0, 1}, values, 4);
  const glm::quat mid = fromXyzw(sampleAt(s, 0.5, AnimationPath::Rotation));
  EXPECT_NEAR(glm::length(mid), 1.0f, 1e-6f);
  // Zero tangents and symmetric keys: the normalised midpoint of a and b is the 45 degree turn.
  EXPECT_NEAR(angleBetween(mid, rot({0, 0, 1}, 45)), 0.0f, 1e-6f);
}

TEST(Sampling, OneKeyIsConstantAndNoKeysLeaveTheValue) {
  const AnimationSampler one = sampler(SamplerInterpolation::Linear, {2}, {4, 5, 6}, 3);
  for (double t : {-1.0, 2.0, 50.0}) EXPECT_EQ(sampleAt(one, t, AnimationPath::Scale), (std::vector<float>{4, 5, 6}));
  const AnimationSampler none = sampler(SamplerInterpolation::Linear, {}, {}, 3);
  float out[3] = {7, 8, 9};
  sampleInto(none, 1.0, AnimationPath::Scale, out);
  EXPECT_EQ(out[0], 7.0f);
}

TEST(Sampling, FrameTimesSpanTheAnimationBothEndsIncluded) {
  Animation a;
  a.start = 0.5f;
  a.end = 2.1f;
  EXPECT_EQ(animationFrameTime(a, 0, 5), 0.5);
  EXPECT_EQ(animationFrameTime(a, 4, 5), static_cast<double>(2.1f));
  EXPECT_DOUBLE_EQ(animationFrameTime(a, 2, 5), (0.5 + static_cast<double>(2.1f)) / 2);
  EXPECT_EQ(animationFrameTime(a, 0, 1), 0.5);
}

// ---- Scenes and poses ----------------------------------------------------------------------------

// A unit cube's eight corners as one primitive (positions only: enough for framing).
Primitive cubeCorners(float half = 1.0f) {
  Primitive p;
  p.mode = PrimitiveMode::Points;
  VertexStream positions;
  for (int i = 0; i < 8; ++i)
    for (int axis = 0; axis < 3; ++axis) positions.values.push_back((i >> axis) & 1 ? half : -half);
  p.streams.push_back(positions);
  return p;
}

// Nodes in a chain 0 -> 1 -> ... (node i's parent is i - 1), all drawn.
Scene chain(int count) {
  Scene scene;
  scene.nodes.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    scene.nodes[i].name = "n" + std::to_string(i);
    scene.nodes[i].parent = i - 1;
    if (i + 1 < count) scene.nodes[i].children = {i + 1};
    scene.traversal.push_back(i);
  }
  scene.roots = {0};
  return scene;
}

void expectMatrixNear(const glm::mat4& actual, const glm::mat4& expected, float tolerance = 1e-5f) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(actual[c][r], expected[c][r], tolerance) << "column " << c << " row " << r;
}

glm::mat4 trs(const glm::vec3& t, const glm::quat& r, const glm::vec3& s) {
  return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r) * glm::scale(glm::mat4(1.0f), s);
}

TEST(Pose, WorldIsParentTimesLocalWithAnimatedChannels) {
  Scene scene = chain(3);
  std::get<TRS>(scene.nodes[0].rest).translation = {1, 0, 0};
  std::get<TRS>(scene.nodes[1].rest).rotation = rot({0, 0, 1}, 90);
  std::get<TRS>(scene.nodes[1].rest).scale = {2, 2, 2};
  std::get<TRS>(scene.nodes[2].rest).translation = {0, 1, 0};
  const Pose rest = restPose(scene);
  expectMatrixNear(rest.world[2], trs({1, 0, 0}, glm::quat(1, 0, 0, 0), {1, 1, 1}) *
                                      trs({0, 0, 0}, rot({0, 0, 1}, 90), {2, 2, 2}) *
                                      trs({0, 1, 0}, {1, 0, 0, 0}, {1, 1, 1}));
  // (0, 1, 0) scaled by 2, turned 90 degrees about Z, moved by (1, 0, 0): (-1, 0, 0).
  const glm::vec4 origin = rest.world[2] * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(origin.x, -1.0f, 1e-6f);
  EXPECT_NEAR(origin.y, 0.0f, 1e-6f);

  // Animate node 1's translation (0 -> (0, 0, 4) over 2 s): the child follows, the root does not.
  Animation a;
  a.samplers.push_back(sampler(SamplerInterpolation::Linear, {0, 2}, {0, 0, 0, 0, 0, 4}, 3));
  a.channels.push_back(nodeChannel(1, AnimationPath::Translation, 0));
  a.end = 2;
  scene.animations.push_back(a);
  const Pose moved = poseAt(scene, 0, 1.0);
  EXPECT_EQ(std::get<TRS>(moved.local[1]).translation, glm::vec3(0, 0, 2));
  EXPECT_EQ(std::get<TRS>(moved.local[1]).rotation, std::get<TRS>(scene.nodes[1].rest).rotation);  // not animated: kept
  EXPECT_NEAR((moved.world[2] * glm::vec4(0, 0, 0, 1)).z, 2.0f, 1e-6f);
  expectMatrixNear(moved.world[0], rest.world[0]);
  // Clamped after the end.
  EXPECT_EQ(std::get<TRS>(poseAt(scene, 0, 50.0).local[1]).translation, glm::vec3(0, 0, 4));
  // No animation: the rest pose.
  expectMatrixNear(poseAt(scene, -1, 1.0).world[2], rest.world[2]);
}

TEST(Pose, NodesOffTheDrawnSceneAreIdentity) {
  Scene scene = chain(2);
  scene.nodes.push_back(Node{});
  std::get<TRS>(scene.nodes[2].rest).translation = {5, 5, 5};  // a root of another scene
  const Pose pose = restPose(scene);
  expectMatrixNear(pose.world[2], glm::mat4(1.0f));
}

TEST(Pose, UpdatePoseAfterChangingLocalByHand) {
  Scene scene = chain(2);
  Pose pose = restPose(scene);
  std::get<TRS>(pose.local[0]).translation = {0, 3, 0};
  updatePose(scene, pose);
  EXPECT_NEAR((pose.world[1] * glm::vec4(0, 0, 0, 1)).y, 3.0f, 1e-6f);
}

TEST(Pose, MatrixNodesKeepTheirMatrix) {
  Scene scene = chain(1);
  scene.nodes[0].rest = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 7));
  expectMatrixNear(restPose(scene).world[0], std::get<glm::mat4>(scene.nodes[0].rest));
}

Scene morphScene() {
  Scene scene = chain(1);
  Mesh mesh;
  Primitive p = cubeCorners();
  MorphTarget up, out;
  up.position.assign(8, glm::vec3(0, 5, 0));
  out.position.assign(8, glm::vec3(3, 0, 0));
  p.targets = {up, out};
  mesh.primitives.push_back(p);
  mesh.weights = {0.5f, 0.0f};
  scene.meshes.push_back(mesh);
  scene.nodes[0].mesh = 0;
  scene.drawnNodes = {0};
  return scene;
}

TEST(Pose, MorphWeightsMeshThenNodeThenAnimation) {
  Scene scene = morphScene();
  EXPECT_EQ(restPose(scene).weights[0], (std::vector<float>{0.5f, 0.0f}));  // the mesh's
  scene.nodes[0].weights = {0.25f, 1.0f};
  EXPECT_EQ(restPose(scene).weights[0], (std::vector<float>{0.25f, 1.0f}));  // the node's override
  Animation a;
  a.samplers.push_back(sampler(SamplerInterpolation::Linear, {0, 1}, {0, 0, 1, 0.5f}, 2));
  a.channels.push_back(nodeChannel(0, AnimationPath::Weights, 0));
  a.end = 1;
  scene.animations.push_back(a);
  const Pose pose = poseAt(scene, 0, 0.5);
  ASSERT_EQ(pose.weights[0].size(), 2u);  // the animation's override
  EXPECT_FLOAT_EQ(pose.weights[0][0], 0.5f);
  EXPECT_FLOAT_EQ(pose.weights[0][1], 0.25f);
  // A mesh that gives no defaults: zeros, one per target.
  scene.meshes[0].weights.clear();
  scene.nodes[0].weights.clear();
  EXPECT_EQ(restPose(scene).weights[0], (std::vector<float>{0.0f, 0.0f}));
}

// Two joints in a chain (joint 1 a child of joint 0, one unit up), a skinned mesh on node 2.
Scene skinScene(bool withInverseBind) {
  Scene scene = chain(2);
  std::get<TRS>(scene.nodes[0].rest).translation = {0, 1, 0};
  std::get<TRS>(scene.nodes[1].rest).translation = {0, 1, 0};
  Node mesh;
  mesh.mesh = 0;
  mesh.skin = 0;
  std::get<TRS>(mesh.rest).translation = {100, 0, 0};  // must be ignored: a skinned mesh follows its joints only
  scene.nodes.push_back(mesh);
  scene.traversal.push_back(2);
  scene.roots.push_back(2);
  scene.drawnNodes = {2};
  Skin skin;
  skin.joints = {0, 1};
  if (withInverseBind)
    skin.inverseBindMatrices = {glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0)),
                                glm::translate(glm::mat4(1.0f), glm::vec3(0, -2, 0))};
  scene.skins.push_back(skin);
  // Four vertices: two on joint 0, one on joint 1, one half and half.
  Primitive p;
  p.mode = PrimitiveMode::Points;
  VertexStream positions, joints, weights;
  positions.values = {0, 1, 0, 1, 1, 0, 0, 2, 0, 0, 1.5f, 0};
  joints.attribute = Attribute::Joints;
  joints.components = 4;
  joints.values = {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0};
  weights.attribute = Attribute::Weights;
  weights.components = 4;
  weights.values = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0};
  p.streams = {positions, joints, weights};
  Mesh m;
  m.primitives.push_back(p);
  scene.meshes.push_back(m);
  return scene;
}

TEST(Pose, JointMatricesAreWorldTimesInverseBind) {
  Scene scene = skinScene(true);
  const Pose rest = restPose(scene);
  ASSERT_EQ(rest.joints.size(), 1u);
  ASSERT_EQ(rest.joints[0].size(), 2u);
  // At the bind pose world(joint) * inverseBind is the identity.
  expectMatrixNear(rest.joints[0][0], glm::mat4(1.0f));
  expectMatrixNear(rest.joints[0][1], glm::mat4(1.0f));
  std::get<TRS>(scene.nodes[0].rest).rotation = rot({0, 0, 1}, 90);
  const Pose turned = restPose(scene);
  for (int j = 0; j < 2; ++j)
    expectMatrixNear(turned.joints[0][j], turned.world[j] * scene.skins[0].inverseBindMatrices[j]);
  // Without inverse bind matrices: identity, so the joint matrix is the joint's world matrix.
  Scene plain = skinScene(false);
  const Pose pose = restPose(plain);
  expectMatrixNear(pose.joints[0][1], pose.world[1]);
}

TEST(Pose, SteadyStateReusesItsStorage) {
  Scene scene = morphScene();
  Animation a;
  a.samplers.push_back(sampler(SamplerInterpolation::Linear, {0, 1}, {0, 0, 1, 0.5f}, 2));
  a.channels.push_back(nodeChannel(0, AnimationPath::Weights, 0));
  a.end = 1;
  scene.animations.push_back(a);
  Pose pose;
  poseAt(scene, 0, 0.1, pose);
  const auto* local = pose.local.data();
  const auto* world = pose.world.data();
  const float* weights = pose.weights[0].data();
  for (int frame = 0; frame < 10; ++frame) poseAt(scene, 0, 0.1 * frame, pose);
  EXPECT_EQ(pose.local.data(), local);
  EXPECT_EQ(pose.world.data(), world);
  EXPECT_EQ(pose.weights[0].data(), weights);
}

// ---- KHR_animation_pointer ------------------------------------------------------------------------

TEST(AnimationPointer, TokensUnescapeAndTheTableNamesTheProperty) {
  EXPECT_EQ(pointerTokens("/a~1b/~0c/"), (std::vector<std::string>{"a/b", "~c", ""}));
  EXPECT_FALSE(pointerTokens("nodes/0"));
  EXPECT_FALSE(pointerTokens("/nodes/~2"));
  const auto light = matchPointer(*pointerTokens("/extensions/KHR_lights_punctual/lights/3/spot/outerConeAngle"));
  ASSERT_TRUE(light);
  EXPECT_EQ(light->index, 3);
  EXPECT_EQ(light->property->field, AnimationField::LightOuterConeAngle);
  const auto offset =
      matchPointer(*pointerTokens("/materials/1/extensions/KHR_materials_clearcoat/clearcoatNormalTexture/extensions/"
                                  "KHR_texture_transform/offset"));
  ASSERT_TRUE(offset);
  EXPECT_EQ(offset->property->slot, static_cast<int>(TextureSlot::ClearcoatNormal));
  EXPECT_EQ(offset->property->components, 2);
  EXPECT_FALSE(matchPointer(*pointerTokens("/materials/01/alphaCutoff")));  // no leading zeros in an index
  EXPECT_FALSE(matchPointer(*pointerTokens("/materials/0/doubleSided")));   // not animated by quatview
}

// A file without pointer channels leaves the pose's materials, lights and cameras empty (the asset's are
// drawn, nothing is copied); a light's channel copies the lights only, and writes the sampled value there.
TEST(AnimationPointer, OnlyTheAnimatedKindIsCopiedIntoThePose) {
  Scene scene = morphScene();
  scene.materials.resize(2);
  scene.lights.resize(2);
  scene.cameras.resize(1);
  Animation still;
  still.samplers.push_back(sampler(SamplerInterpolation::Linear, {0, 1}, {0, 0, 1, 0.5f}, 2));
  still.channels.push_back(nodeChannel(0, AnimationPath::Weights, 0));
  scene.animations.push_back(still);
  Animation lit;
  lit.samplers.push_back(sampler(SamplerInterpolation::Linear, {0, 2}, {1, 5}, 1));
  AnimationChannel intensity;
  intensity.path = AnimationPath::Pointer;
  intensity.field = AnimationField::LightIntensity;
  intensity.target = 1;
  intensity.sampler = 0;
  intensity.pointer = "/extensions/KHR_lights_punctual/lights/1/intensity";
  lit.channels.push_back(intensity);
  scene.animations.push_back(lit);
  Pose pose = poseAt(scene, 0, 0.5);
  EXPECT_TRUE(pose.materials.empty() && pose.lights.empty() && pose.cameras.empty());
  poseAt(scene, 1, 0.5, pose);
  EXPECT_TRUE(pose.materials.empty() && pose.cameras.empty());
  ASSERT_EQ(pose.lights.size(), 2u);
  EXPECT_EQ(pose.lights[1].intensity, 2.0f);  // (1 - 0.25) * 1 + 0.25 * 5
  EXPECT_EQ(pose.lights[0].intensity, scene.lights[0].intensity);
  EXPECT_EQ(lightAt(scene, pose, 1).intensity, 2.0f);
  EXPECT_EQ(pointerValue(scene, pose, intensity), (std::vector<float>{2.0f}));
  const Light* storage = pose.lights.data();
  poseAt(scene, 1, 1.5, pose);  // the next frame reuses the copy
  EXPECT_EQ(pose.lights.data(), storage);
  EXPECT_EQ(pose.lights[1].intensity, 4.0f);
  poseAt(scene, -1, 0, pose);  // back at rest: the asset's again
  EXPECT_TRUE(pose.lights.empty());
  EXPECT_EQ(pointerValue(scene, pose, intensity), (std::vector<float>{scene.lights[1].intensity}));
}

// ---- Framing over an animation -------------------------------------------------------------------

// Every vertex of drawn node n at `pose`, computed here independently of pose.cpp's visitor.
std::vector<glm::vec3> positionsAt(const Scene& scene, const Pose& pose, int n) {
  std::vector<glm::vec3> out;
  const Node& node = scene.nodes[n];
  for (const Primitive& p : scene.meshes[node.mesh].primitives) {
    const VertexStream& s = p.positions();
    const VertexStream* joints = p.find(Attribute::Joints);
    const VertexStream* weights = p.find(Attribute::Weights);
    for (std::size_t v = 0; v < p.vertexCount(); ++v) {
      glm::vec4 position(s.values[v * 3], s.values[v * 3 + 1], s.values[v * 3 + 2], 1.0f);
      for (std::size_t k = 0; k < p.targets.size(); ++k)
        position += glm::vec4(pose.weights[n][k] * p.targets[k].position[v], 0);
      glm::mat4 m = pose.world[n];
      if (node.skin >= 0) {
        m = glm::mat4(0.0f);
        for (int c = 0; c < 4; ++c)
          m += weights->values[v * 4 + c] * pose.joints[node.skin][static_cast<std::size_t>(joints->values[v * 4 + c])];
      }
      out.emplace_back(m * position);
    }
  }
  return out;
}

// The framing holds every vertex at many times across (and beyond) the animation.
void expectFramingHolds(const Scene& scene, int animation, const Framing& framing) {
  const Animation& a = scene.animations[animation];
  for (int i = 0; i <= 200; ++i) {
    const double t = a.start - 0.5 + (a.duration() + 1.0) * i / 200.0;
    const Pose pose = poseAt(scene, animation, t);
    for (int n : scene.drawnNodes)
      for (const glm::vec3& p : positionsAt(scene, pose, n)) {
        for (int axis = 0; axis < 3; ++axis) {
          EXPECT_GE(p[axis], framing.bounds.min[axis] - 1e-4f) << "t = " << t;
          EXPECT_LE(p[axis], framing.bounds.max[axis] + 1e-4f) << "t = " << t;
        }
        EXPECT_LE(glm::length(p - framing.sphere.center), framing.sphere.radius + 1e-4f) << "t = " << t;
      }
  }
}

TEST(Framing, CoversAMovingNodeAndAStillOne) {
  Scene scene = chain(1);
  scene.meshes.push_back(Mesh{"cube", {cubeCorners()}, {}});
  scene.nodes[0].mesh = 0;
  Node still;
  still.mesh = 0;
  std::get<TRS>(still.rest).translation = {0, -4, 0};
  scene.nodes.push_back(still);
  scene.traversal.push_back(1);
  scene.drawnNodes = {0, 1};
  Animation a;
  a.samplers.push_back(sampler(SamplerInterpolation::Linear, {0, 1, 2}, {0, 0, 0, 10, 0, 0, 0, 0, 0}, 3));
  a.channels.push_back(nodeChannel(0, AnimationPath::Translation, 0));
  a.end = 2;
  scene.animations.push_back(a);
  const Framing framing = animationFraming(scene, 0);
  EXPECT_NEAR(framing.bounds.min.x, -1.0f, 1e-6f);
  EXPECT_NEAR(framing.bounds.max.x, 11.0f, 1e-6f);  // at the middle key
  EXPECT_NEAR(framing.bounds.min.y, -5.0f, 1e-6f);  // the still cube
  EXPECT_NEAR(framing.bounds.max.y, 1.0f, 1e-6f);
  // Centre of the box, radius the farthest corner from it.
  EXPECT_NEAR(framing.sphere.center.x, 5.0f, 1e-6f);
  EXPECT_NEAR(framing.sphere.center.y, -2.0f, 1e-6f);
  EXPECT_NEAR(framing.sphere.radius, std::sqrt(36.0f + 9.0f + 1.0f), 1e-5f);
  expectFramingHolds(scene, 0, framing);
  // -1: the scene's rest framing as given.
  scene.framing.sphere.radius = 123.0f;
  EXPECT_EQ(animationFraming(scene, -1).sphere.radius, 123.0f);
}

TEST(Framing, AChildMovesWithItsAnimatedParent) {
  Scene scene = chain(2);  // node 0 animated, without a mesh; node 1 its child, drawn
  scene.meshes.push_back(Mesh{"cube", {cubeCorners()}, {}});
  scene.nodes[1].mesh = 0;
  scene.drawnNodes = {1};
  Animation a;
  a.samplers.push_back(sampler(SamplerInterpolation::Linear, {0, 1}, {0, 0, 0, 0, 0, -6}, 3));
  a.channels.push_back(nodeChannel(0, AnimationPath::Translation, 0));
  a.end = 1;
  scene.animations.push_back(a);
  const Framing framing = animationFraming(scene, 0);
  EXPECT_NEAR(framing.bounds.min.z, -7.0f, 1e-6f);
  EXPECT_NEAR(framing.bounds.max.z, 1.0f, 1e-6f);
  expectFramingHolds(scene, 0, framing);
}

TEST(Framing, CubicOvershootBetweenKeysIsCovered) {
  // A spline whose keys are both at 0 but whose tangents lift it to 0.25 * td * 4 = 2 at the middle
  // (u = 0.5: h10 = 0.125, h11 = -0.125; b0 = 8, a1 = -8, td = 1).
  Scene scene = chain(1);
  scene.meshes.push_back(Mesh{"cube", {cubeCorners()}, {}});
  scene.nodes[0].mesh = 0;
  scene.drawnNodes = {0};
  Animation a;
  a.samplers.push_back(
      sampler(SamplerInterpolation::CubicSpline, {0, 1}, {0, 0, 0, 0, 0, 0, 0, 8, 0, 0, -8, 0, 0, 0, 0, 0, 0, 0}, 3));
  a.channels.push_back(nodeChannel(0, AnimationPath::Translation, 0));
  a.end = 1;
  scene.animations.push_back(a);
  const Framing framing = animationFraming(scene, 0);
  EXPECT_NEAR(framing.bounds.max.y, 3.0f, 1e-5f);  // 1 (the cube) + 2 (the overshoot at u = 0.5)
  expectFramingHolds(scene, 0, framing);
}

TEST(Framing, CoversSkinnedAndMorphedVertices) {
  Scene scene = skinScene(true);
  Animation a;  // the root joint turns 0 -> 180 degrees about Z over 1 s
  std::vector<float> values = xyzw(rot({0, 0, 1}, 0));
  for (float v : xyzw(rot({0, 0, 1}, 179.9))) values.push_back(v);
  a.samplers.push_back(sampler(SamplerInterpolation::Linear, {0, 1}, values, 4));
  a.channels.push_back(nodeChannel(0, AnimationPath::Rotation, 0));
  a.end = 1;
  scene.animations.push_back(a);
  const Framing skinned = animationFraming(scene, 0);
  // The vertex at (0, 2, 0) on joint 1 swings to (0, -2, 0) (about the root joint at the origin...
  // the root joint sits at (0, 1, 0), so it reaches y = 1 - 1 = 0 and x = -1 on the way).
  EXPECT_LT(skinned.bounds.min.x, -0.99f);
  EXPECT_LT(skinned.bounds.min.y, 0.01f);
  EXPECT_LT(skinned.bounds.max.x, 1.01f);  // the mesh node's (100, 0, 0) is ignored
  expectFramingHolds(scene, 0, skinned);

  Scene morph = morphScene();
  Animation m;
  m.samplers.push_back(sampler(SamplerInterpolation::Linear, {0, 1}, {0, 0, 1, 1}, 2));
  m.channels.push_back(nodeChannel(0, AnimationPath::Weights, 0));
  m.end = 1;
  morph.animations.push_back(m);
  const Framing morphed = animationFraming(morph, 0);
  EXPECT_NEAR(morphed.bounds.max.y, 6.0f, 1e-6f);
  EXPECT_NEAR(morphed.bounds.max.x, 4.0f, 1e-6f);
  EXPECT_NEAR(morphed.bounds.min.y, -1.0f, 1e-6f);
  expectFramingHolds(morph, 0, morphed);
}

}  // namespace
}  // namespace quatview

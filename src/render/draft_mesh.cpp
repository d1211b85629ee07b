#include "render/draft_mesh.h"

#include <meshoptimizer.h>

#include <algorithm>

namespace quatview {

double draftShare(std::size_t drawnTriangles) {
  if (drawnTriangles <= kDraftTriangleBudget) return 1.0;
  return static_cast<double>(kDraftTriangleBudget) / static_cast<double>(drawnTriangles);
}

std::vector<std::uint32_t> draftIndices(const std::vector<float>& positions, const std::vector<std::uint32_t>& indices,
                                        double share) {
  const std::size_t triangles = indices.size() / 3;
  if (share >= 1.0 || triangles <= kDraftMinTriangles) return {};
  const auto target =
      std::max<std::size_t>(static_cast<std::size_t>(static_cast<double>(triangles) * share), kDraftMinTriangles / 2);
  // Without the triangles that have no area (two corners at one place, as at a UV sphere's poles): they
  // draw nothing, and the simplifier's check that a collapse flips no triangle cannot see them turn.
  std::vector<std::uint32_t> drawn;
  drawn.reserve(indices.size());
  const auto at = [&](std::uint32_t i) { return &positions[std::size_t{i} * 3]; };
  const auto same = [&](std::uint32_t a, std::uint32_t b) { return std::equal(at(a), at(a) + 3, at(b)); };
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    if (!same(a, b) && !same(b, c) && !same(a, c)) drawn.insert(drawn.end(), {a, b, c});
  }
  std::vector<std::uint32_t> out(drawn.size());
  // Edge collapses that keep the topology, the attribute seams (a vertex split for its normal or uv is
  // collapsed only along the seam) and the primitive's open borders (where it meets its neighbours), and
  // that stop at kDraftMaxError of the primitive's extent even short of the target.
  const std::size_t count =
      meshopt_simplify(out.data(), drawn.data(), drawn.size(), positions.data(), positions.size() / 3,
                       sizeof(float) * 3, target * 3, kDraftMaxError, meshopt_SimplifyLockBorder, nullptr);
  if (count == indices.size()) return {};
  out.resize(count);
  out.shrink_to_fit();
  return out;
}

}  // namespace quatview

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
  std::vector<std::uint32_t> out(indices.size());
  // Target error 1 (the whole extent): the triangle count alone decides where it stops.
  const std::size_t count = meshopt_simplifySloppy(out.data(), indices.data(), indices.size(), positions.data(),
                                                   positions.size() / 3, sizeof(float) * 3, target * 3, 1.0f, nullptr);
  out.resize(count);
  out.shrink_to_fit();
  return out;
}

}  // namespace quatview

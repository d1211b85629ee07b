#include "render/draft_mesh.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <numeric>

namespace quatview {

namespace {

std::vector<std::uint32_t> coarser(const Primitive& p, std::size_t targetTriangles) {
  const VertexStream& positions = p.positions();
  std::vector<std::uint32_t> source;
  const std::vector<std::uint32_t>* indices = &p.indices;
  if (p.indices.empty()) {  // a non-indexed primitive: its vertices in order
    source.resize(p.vertexCount());
    std::iota(source.begin(), source.end(), 0u);
    indices = &source;
  }
  std::vector<std::uint32_t> out(indices->size());
  // Target error 1 (the whole extent): the triangle count alone decides where it stops.
  const std::size_t count =
      meshopt_simplifySloppy(out.data(), indices->data(), indices->size(), positions.values.data(), p.vertexCount(),
                             sizeof(float) * 3, targetTriangles * 3, 1.0f, nullptr);
  out.resize(count);
  out.shrink_to_fit();
  return out;
}

}  // namespace

DraftIndices draftIndices(const Scene& scene) {
  DraftIndices drafts(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) drafts[m].resize(scene.meshes[m].primitives.size());
  const std::size_t drawn = scene.drawnTriangleCount();  // a mesh drawn by k nodes counts k times
  if (drawn <= kDraftTriangleBudget) return drafts;
  const double share = static_cast<double>(kDraftTriangleBudget) / static_cast<double>(drawn);
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    for (std::size_t i = 0; i < scene.meshes[m].primitives.size(); ++i) {
      const Primitive& p = scene.meshes[m].primitives[i];
      const std::size_t triangles = p.triangleCount();
      if (triangles <= kDraftMinTriangles || p.vertexCount() == 0 || p.positions().components != 3) continue;
      const auto target = static_cast<std::size_t>(static_cast<double>(triangles) * share);
      drafts[m][i] = coarser(p, std::max<std::size_t>(target, kDraftMinTriangles / 2));
    }
  return drafts;
}

}  // namespace quatview

#include "scene/geometry.h"

#include <glm/glm.hpp>

namespace quatview {

std::uint64_t triangleCount(int mode, std::uint64_t corners) {
  if (mode == kTriangles) return corners / 3;
  return corners >= 3 ? corners - 2 : 0;
}

std::vector<std::uint32_t> triangulate(int mode, const std::vector<std::uint32_t>& v) {
  std::vector<std::uint32_t> out;
  if (v.size() < 3) return out;
  out.reserve((v.size() - 2) * 3);
  for (std::size_t i = 2; i < v.size(); ++i) {
    if (mode == kTriangleFan) {
      out.insert(out.end(), {v[0], v[i - 1], v[i]});
    } else if (i % 2 == 0) {
      out.insert(out.end(), {v[i - 2], v[i - 1], v[i]});
    } else {
      out.insert(out.end(), {v[i - 1], v[i - 2], v[i]});
    }
  }
  return out;
}

void generateFlatNormals(Primitive& p) {
  const std::size_t corners = p.indices.empty() ? p.positions.size() : p.indices.size();
  std::vector<glm::vec3> positions(corners), normals(corners);
  std::vector<glm::vec2> texcoords(p.texcoords.empty() ? 0 : corners);
  for (std::size_t c = 0; c < corners; ++c) {
    const std::uint32_t v = p.indices.empty() ? static_cast<std::uint32_t>(c) : p.indices[c];
    positions[c] = p.positions[v];
    if (!texcoords.empty()) texcoords[c] = p.texcoords[v];
  }
  for (std::size_t t = 0; t + 2 < corners; t += 3) {
    const glm::vec3 n = glm::cross(positions[t + 1] - positions[t], positions[t + 2] - positions[t]);
    const float length = glm::length(n);
    const glm::vec3 unit = length > 0 ? n / length : glm::vec3(0, 0, 1);  // degenerate: any unit vector
    normals[t] = normals[t + 1] = normals[t + 2] = unit;
  }
  p.positions = std::move(positions);
  p.normals = std::move(normals);
  p.texcoords = std::move(texcoords);
  p.indices.clear();
}

std::size_t Scene::drawnVertexCount() const {
  std::size_t count = 0;
  for (int n : drawnNodes)
    for (const Primitive& p : meshes[nodes[n].mesh].primitives) count += p.sourceVertexCount;
  return count;
}

std::size_t Scene::drawnTriangleCount() const {
  std::size_t count = 0;
  for (int n : drawnNodes)
    for (const Primitive& p : meshes[nodes[n].mesh].primitives) count += p.triangleCount();
  return count;
}

}  // namespace quatview

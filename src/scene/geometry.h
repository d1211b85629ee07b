#pragma once
// Geometry the loader derives from a glTF primitive: triangle lists from strips and fans, and flat
// normals for primitives without NORMAL. Pure functions on scene.h's types.
#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace quatview {

// glTF primitive modes that make triangles (the glTF = OpenGL enum values).
enum PrimitiveMode : int { kTriangles = 4, kTriangleStrip = 5, kTriangleFan = 6 };

// The triangles `corners` vertices make in `mode` (a list, a strip or a fan).
std::uint64_t triangleCount(int mode, std::uint64_t corners);

// Expands a strip or fan into a triangle list (glTF 2.0 section 3.7.2.1 vertex order).
std::vector<std::uint32_t> triangulate(int mode, const std::vector<std::uint32_t>& v);

// Flat normals for a primitive without NORMAL (the spec asks for them): every triangle gets its own
// three vertices so each can carry the face normal.
void generateFlatNormals(Primitive& p);

}  // namespace quatview

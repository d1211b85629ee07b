#pragma once
// What a draft frame (FrameQuality::Draft: the window while a drag, pan or zoom is in progress) draws
// of a big scene. The policy: a scene that draws at most kDraftTriangleBudget triangles is drawn whole;
// in a bigger one every triangle primitive of more than kDraftMinTriangles triangles gets a coarser
// index list, its share of the budget, into the same vertices, so its skin, morph targets, streams and
// material apply unchanged (a draft's wireframe overlay shows the coarser list). On llvmpipe a draft's
// cost is per triangle (each small triangle shades at least one 4x4 block), not per pixel, so fewer
// triangles is what makes a drag keep up.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace quatview {

constexpr std::size_t kDraftTriangleBudget = 12000;
constexpr std::size_t kDraftMinTriangles = 1024;

// The share of a big primitive's triangles a draft keeps, in a scene that draws `drawnTriangles` (a
// mesh drawn by k nodes counts k times): 1 within kDraftTriangleBudget, where the draft draws it whole.
double draftShare(std::size_t drawnTriangles);

// The draft's triangle list of one triangle primitive: about `share` of its triangles (at least
// kDraftMinTriangles / 2) into the same vertices, or empty where the primitive is drawn whole (`share`
// 1, or at most kDraftMinTriangles triangles). `positions` is xyz per vertex, `indices` its triangle
// list. Simplifies with meshoptimizer's sloppy simplifier (vertex clustering: fast, about 6 ms for
// 100k triangles and 60-75 ms for 1M on this machine, once; blind to seams and topology, which a frame
// shown while moving can afford).
std::vector<std::uint32_t> draftIndices(const std::vector<float>& positions, const std::vector<std::uint32_t>& indices,
                                        double share);

}  // namespace quatview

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
// The furthest a draft's surface may stray from the primitive's, relative to its extent (its bounding
// box's largest side): 1% is about a pixel of a half-size draft of a part a third of a 720-line window.
constexpr float kDraftMaxError = 0.01f;

// The share of a big primitive's triangles a draft keeps, in a scene that draws `drawnTriangles` (a
// mesh drawn by k nodes counts k times): 1 within kDraftTriangleBudget, where the draft draws it whole.
double draftShare(std::size_t drawnTriangles);

// The draft's triangle list of one triangle primitive: about `share` of its triangles (at least
// kDraftMinTriangles / 2), more where fewer would stray further than kDraftMaxError, into the same
// vertices; or empty where the primitive is drawn whole (`share` 1, at most kDraftMinTriangles
// triangles, or nothing to collapse). `positions` is xyz per vertex, `indices` its triangle list.
// meshoptimizer's edge-collapse simplifier (quadric error): it keeps the topology (no part vanishes)
// and refuses a collapse that flips a triangle, keeps the attribute seams (a vertex split for a normal or uv collapses
// only along its seam, so hard edges and texture borders stay) and the open borders (where two primitives meet, no
// crack opens). Made once, at the first draft (bench/draft_quality.cpp times it with the first draft).
std::vector<std::uint32_t> draftIndices(const std::vector<float>& positions, const std::vector<std::uint32_t>& indices,
                                        double share);

}  // namespace quatview

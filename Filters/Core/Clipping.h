// Clipping of triangles against the near and far planes in homogeneous clip coordinates,
// before the perspective divide (so no vertex with w <= 0 is ever divided).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace scanshade
{

/// A vertex of a clipped polygon: its clip coordinates, its eye-space depth and its
/// barycentric coordinates (b1, b2) in the original triangle, through which every other
/// attribute is recovered.
struct ClipVertex
{
  glm::dvec4 Clip;
  double Depth;
  glm::dvec2 Barycentric;
};

/// Outcode bits of a clip-space point: 1 in front of the near plane (z < -w), 2 beyond the
/// far plane (z > w).
inline unsigned DepthOutcode(const glm::dvec4& clip)
{
  return (clip.z < -clip.w ? 1u : 0u) | (clip.z > clip.w ? 2u : 0u);
}

/// Clips triangle in[0..2] against near and far; writes up to kMaxClippedVertices vertices of
/// the convex result to out and returns their count (0 when nothing is left). Each edge is
/// always cut from its inside end towards its outside end, so an edge shared by two triangles
/// is cut at bit-identical points in both and clipped meshes stay free of cracks.
constexpr int kMaxClippedVertices = 5;
int ClipTriangleNearFar(const ClipVertex in[3], ClipVertex out[kMaxClippedVertices]);

} // namespace scanshade

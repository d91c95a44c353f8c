// Bump mapping (Blinn 1978, DESIGN.md §1), VTK-free (GLM only): a height map, its bilinear
// samples and central-difference derivatives in texture space, the per-triangle tangent frame
// and Blinn's perturbation of the normal.
//
// Blinn: the surface P(u,v) displaced by the height F(u,v) along its normal has, to first order,
// the normal
//     N' = N + (F_u (N x P_v) - F_v (N x P_u)) / |N|,    N = P_u x P_v,
// renormalised. With the unit normal n = N/|N| this is n' ~ n + D/|N| where
//     D/|N| = F_u (n x P_v/|N|) - F_v (n x P_u/|N|):
// so a triangle's frame stores P_u/|N| and P_v/|N| once (BumpFrame, MakeBumpFrame) and each
// pixel or vertex needs only two cross products and a normalisation (BlinnOffset,
// PerturbNormal), whatever n is: the interpolated normal of a pixel or a vertex normal stands in
// for the direction of N. When n lies on the other side of the triangle than P_u x P_v (a
// parameterisation mirrored with respect to the normals) the offset changes sign, so a positive
// height always raises the surface towards n: the displaced surface is P + F n in both cases.
//
// Use per pixel (the renderer's Phong path), all pure functions:
//   per triangle:  BumpFrame frame = MakeBumpFrame(p0, p1, p2, uv0, uv1, uv2);
//                  (positions in the same space as the normals that will be perturbed)
//   per pixel:     glm::vec3 n2 = BumpNormal(map, frame, scale, uv, n);
// BumpNormal returns n itself (bit for bit) when scale is 0, the frame is degenerate or the
// height is flat there; otherwise a unit vector. It never returns NaN for finite n.
//
// Conventions of the height map: texel (i, j) is Samples[j * Width + i], row j = 0 at the
// bottom (as vtkImageData stores it), its centre at (u, v) = ((i + 0.5) / Width,
// (j + 0.5) / Height) (OpenGL's convention); the height F = scale * sample.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

namespace scanshade
{

enum class WrapMode
{
  Repeat, // the texture tiles the (u, v) plane (GL_REPEAT)
  Clamp   // beyond the outermost texel centres the edge texels continue (GL_CLAMP_TO_EDGE)
};

struct HeightMap
{
  int Width = 0;
  int Height = 0;
  std::vector<float> Samples; // Width * Height, x fastest, row 0 at the bottom
  WrapMode Wrap = WrapMode::Repeat;

  bool IsValid() const
  {
    return this->Width > 0 && this->Height > 0 &&
      this->Samples.size() == static_cast<std::size_t>(this->Width) * this->Height;
  }
  float At(int i, int j) const
  {
    return this->Samples[static_cast<std::size_t>(j) * this->Width + i];
  }
};

/// Bilinear sample of the height map at (u, v), with its wrap mode at the border. 0 for an
/// invalid map or a non-finite (u, v).
float SampleHeight(const HeightMap& map, const glm::vec2& uv);

/// (F_u, F_v) = (dF/du, dF/dv) in texture space (height units per unit of u and of v, before
/// any scale), at (u, v): the central differences of the samples at the texel centres,
///     dF/du(i, j) = Width * (s(i+1, j) - s(i-1, j)) / 2,
/// bilinearly interpolated between the centres (in Repeat mode this is exactly the central
/// difference, one texel wide, of the bilinear height). Repeat: the neighbours wrap. Clamp: the
/// neighbours are clamped into the map and the difference divided by their actual distance, so
/// the edge texels take a one-sided difference and a linear ramp keeps its slope to the border.
/// A map one texel wide (or, with Repeat, two) has no derivative in that direction: 0.
/// Error for a smooth height: O(texel^2). (0, 0) for an invalid map or a non-finite (u, v).
glm::vec2 HeightGradient(const HeightMap& map, const glm::vec2& uv);

/// A triangle's tangent frame for Blinn's formula, computed once per triangle.
struct BumpFrame
{
  glm::vec3 Pu{ 0.0f };      // dP/du
  glm::vec3 Pv{ 0.0f };      // dP/dv
  glm::vec3 PuOverN{ 0.0f }; // P_u / |N|, N = P_u x P_v
  glm::vec3 PvOverN{ 0.0f }; // P_v / |N|
  glm::vec3 Axis{ 0.0f };    // N / |N|, unit
  bool Valid = false;        // false: degenerate in (u, v) or in space; no perturbation
};

/// The frame of triangle (p0, p1, p2) with texture coordinates (uv0, uv1, uv2): the P_u, P_v
/// of the affine map (u, v) -> P over the triangle, i.e. the solution of
///     p1 - p0 = P_u du1 + P_v dv1,   p2 - p0 = P_u du2 + P_v dv2.
/// Invalid (Valid false, all vectors zero) when the (u, v) triangle has (relatively) zero area,
/// the triangle has zero area, or anything is not finite.
BumpFrame MakeBumpFrame(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2,
  const glm::dvec2& uv0, const glm::dvec2& uv1, const glm::dvec2& uv2);

/// The frame of the triangle's own parameterisation P = p0 + u (p1 - p0) + v (p2 - p0): with a
/// height h given at the three corners, F_u = h1 - h0 and F_v = h2 - h0 (the linear
/// interpolant's derivatives), so BlinnOffset gives the height's surface gradient on the
/// triangle without any texture coordinates.
BumpFrame MakeBumpFrame(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2);

/// Blinn's offset for the normal direction n (unit or not: the offset scales with |n|):
///     sigma * (F_u (n x P_v) - F_v (n x P_u)) / |N|,   dF = (F_u, F_v),
/// sigma = -1 when n points to the other side of the triangle than P_u x P_v, else +1.
/// For n along the frame's axis this is minus the surface gradient of F. Perpendicular to n.
/// (0,0,0) for an invalid frame.
glm::vec3 BlinnOffset(const BumpFrame& frame, const glm::vec3& n, const glm::vec2& dF);

/// normalize(n + scale * offset); n itself (bit for bit) when scale is 0, offset is zero, or the
/// sum has no finite non-zero length.
glm::vec3 PerturbNormal(const glm::vec3& n, const glm::vec3& offset, float scale);

/// Per pixel: the bump-mapped unit normal at texture coordinates uv for the interpolated unit
/// normal n, F = scale * map. Equal to
///     PerturbNormal(n, BlinnOffset(frame, n, HeightGradient(map, uv)), scale),
/// with no sampling at all when scale is 0 or the frame is invalid (n is returned).
glm::vec3 BumpNormal(const HeightMap& map, const BumpFrame& frame, float scale, const glm::vec2& uv,
  const glm::vec3& n);

} // namespace scanshade

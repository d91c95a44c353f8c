// Errors of a rendered image against the analytic reference.
//
// Regions (pixels covered by both the image and the reference):
//   silhouette band  pixels within kBandRadius (Chebyshev distance, 2 px) of a mask boundary of
//                    either image: a pixel whose (2r+1)^2 neighbourhood holds both covered and
//                    uncovered pixels of the reference's mask or of the image's (outside the
//                    image counts as uncovered);
//   interior         the rest.
// RMS and max of |I - I_ref| are reported for each region separately.
//
// Mach band measure (the perceived Mach band is a jump of the intensity *gradient* across a
// triangle edge): at each interior pixel p whose 3-pixel stencil p-e, p, p+e (e = one pixel along
// x, or along y) is interior and crosses a triangle edge (the triangle-id image, made by casting
// the pixel rays at the mesh, changes along the stencil), the jump of the one-sided gradients is
// the second difference D2 I(p) = I(p+e) - 2 I(p) + I(p-e). The exact surface has a smooth
// intensity, so its own D2 is subtracted:
//     J(p, e) = | D2 I(p) - D2 I_ref(p) |        (intensity per pixel, per pixel)
// normalised by G, the 95th percentile of the reference's gradient magnitude |grad I_ref|
// (central differences, intensity per pixel) over the interior:
//     mach_max  = max J / G,    mach_mean = mean J / G   over all such stencils.
// A value of 1 means the slope changes across an edge by as much as the steepest 5% of the true
// image's slopes; flat shading's value jumps give J = |jump|, so large values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace scanshade
{
namespace accuracy
{

constexpr int kBandRadius = 2;

struct ErrorStats
{
  std::size_t InteriorPixels = 0;
  double RmsInterior = 0.0, MaxInterior = 0.0;
  std::size_t SilhouettePixels = 0;
  double RmsSilhouette = 0.0, MaxSilhouette = 0.0;
  double RmsCovered = 0.0;         // both regions together
  std::size_t MaskMismatch = 0;    // pixels covered by exactly one of the two
  std::size_t ReferencePixels = 0; // pixels the reference covers
  double MachMax = 0.0, MachMean = 0.0;
  std::size_t MachStencils = 0;
};

/// The silhouette band of two masks (1 = in the band).
std::vector<std::uint8_t> SilhouetteBand(
  const std::uint8_t* a, const std::uint8_t* b, int width, int height, int radius = kBandRadius);

ErrorStats CompareToReference(const float* image, const std::uint8_t* mask,
  const std::vector<float>& reference, const std::vector<std::uint8_t>& referenceMask,
  const std::vector<std::int32_t>& labels, int width, int height);

} // namespace accuracy
} // namespace scanshade

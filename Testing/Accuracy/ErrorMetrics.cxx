#include "ErrorMetrics.h"

#include <algorithm>
#include <cmath>

namespace scanshade
{
namespace accuracy
{

namespace
{
// out[p] = 1 where the window of the given radius around p holds a 1 of in (separable max).
std::vector<std::uint8_t> Dilate(
  const std::vector<std::uint8_t>& in, int width, int height, int radius)
{
  std::vector<std::uint8_t> rows(in.size(), 0), out(in.size(), 0);
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      std::uint8_t any = 0;
      for (int k = std::max(0, i - radius); k <= std::min(width - 1, i + radius) && !any; ++k)
      {
        any = in[std::size_t(j) * width + k];
      }
      rows[std::size_t(j) * width + i] = any;
    }
  }
  for (int j = 0; j < height; ++j)
  {
    for (int i = 0; i < width; ++i)
    {
      std::uint8_t any = 0;
      for (int k = std::max(0, j - radius); k <= std::min(height - 1, j + radius) && !any; ++k)
      {
        any = rows[std::size_t(k) * width + i];
      }
      out[std::size_t(j) * width + i] = any;
    }
  }
  return out;
}
} // namespace

std::vector<std::uint8_t> SilhouetteBand(
  const std::uint8_t* a, const std::uint8_t* b, int width, int height, int radius)
{
  const std::size_t pixels = std::size_t(width) * height;
  std::vector<std::uint8_t> band(pixels, 0);
  for (const std::uint8_t* mask : { a, b })
  {
    // A window holds both values iff it meets a 1 and meets a 0 (outside the image is 0).
    std::vector<std::uint8_t> ones(mask, mask + pixels), zeros(pixels);
    for (std::size_t p = 0; p < pixels; ++p)
    {
      zeros[p] = mask[p] ? 0 : 1;
    }
    const std::vector<std::uint8_t> nearOne = Dilate(ones, width, height, radius);
    const std::vector<std::uint8_t> nearZero = Dilate(zeros, width, height, radius);
    for (int j = 0; j < height; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        const std::size_t p = std::size_t(j) * width + i;
        const bool nearEdgeOfImage =
          i < radius || j < radius || i >= width - radius || j >= height - radius;
        if (nearOne[p] && (nearZero[p] || nearEdgeOfImage))
        {
          band[p] = 1;
        }
      }
    }
  }
  return band;
}

ErrorStats CompareToReference(const float* image, const std::uint8_t* mask,
  const std::vector<float>& reference, const std::vector<std::uint8_t>& referenceMask,
  const std::vector<std::int32_t>& labels, int width, int height)
{
  ErrorStats s;
  const std::size_t pixels = std::size_t(width) * height;
  const std::vector<std::uint8_t> band = SilhouetteBand(mask, referenceMask.data(), width, height);
  std::vector<std::uint8_t> interior(pixels, 0);
  double sumInterior = 0.0, sumSilhouette = 0.0;
  for (std::size_t p = 0; p < pixels; ++p)
  {
    const bool a = mask[p] != 0, b = referenceMask[p] != 0;
    s.ReferencePixels += b ? 1 : 0;
    if (a != b)
    {
      ++s.MaskMismatch;
    }
    if (!(a && b))
    {
      continue;
    }
    const double e = std::abs(double(image[p]) - double(reference[p]));
    if (band[p])
    {
      ++s.SilhouettePixels;
      sumSilhouette += e * e;
      s.MaxSilhouette = std::max(s.MaxSilhouette, e);
    }
    else
    {
      interior[p] = 1;
      ++s.InteriorPixels;
      sumInterior += e * e;
      s.MaxInterior = std::max(s.MaxInterior, e);
    }
  }
  s.RmsInterior = s.InteriorPixels ? std::sqrt(sumInterior / s.InteriorPixels) : 0.0;
  s.RmsSilhouette = s.SilhouettePixels ? std::sqrt(sumSilhouette / s.SilhouettePixels) : 0.0;
  const std::size_t covered = s.InteriorPixels + s.SilhouettePixels;
  s.RmsCovered = covered ? std::sqrt((sumInterior + sumSilhouette) / covered) : 0.0;

  // G: the 95th percentile of the reference's gradient magnitude over the interior.
  std::vector<float> gradients;
  for (int j = 1; j + 1 < height; ++j)
  {
    for (int i = 1; i + 1 < width; ++i)
    {
      const std::size_t p = std::size_t(j) * width + i;
      if (interior[p] && interior[p - 1] && interior[p + 1] && interior[p - width] &&
        interior[p + width])
      {
        const double gx = 0.5 * (reference[p + 1] - reference[p - 1]);
        const double gy = 0.5 * (reference[p + width] - reference[p - width]);
        gradients.push_back(static_cast<float>(std::sqrt(gx * gx + gy * gy)));
      }
    }
  }
  double g = 0.0;
  if (!gradients.empty())
  {
    const std::size_t k = std::min(gradients.size() - 1, std::size_t(0.95 * gradients.size()));
    std::nth_element(gradients.begin(), gradients.begin() + k, gradients.end());
    g = gradients[k];
  }
  if (!(g > 0.0))
  {
    return s;
  }
  double sum = 0.0;
  for (int j = 1; j + 1 < height; ++j)
  {
    for (int i = 1; i + 1 < width; ++i)
    {
      const std::size_t p = std::size_t(j) * width + i;
      if (!interior[p])
      {
        continue;
      }
      for (const std::size_t e : { std::size_t(1), std::size_t(width) })
      {
        if (!interior[p - e] || !interior[p + e])
        {
          continue;
        }
        const std::int32_t l0 = labels[p - e], l1 = labels[p], l2 = labels[p + e];
        if (l0 < 0 || l1 < 0 || l2 < 0 || (l0 == l1 && l1 == l2))
        {
          continue; // no triangle edge inside the stencil
        }
        const double d2 = double(image[p + e]) - 2.0 * image[p] + image[p - e];
        const double d2Reference = double(reference[p + e]) - 2.0 * reference[p] + reference[p - e];
        const double jump = std::abs(d2 - d2Reference);
        s.MachMax = std::max(s.MachMax, jump);
        sum += jump;
        ++s.MachStencils;
      }
    }
  }
  s.MachMean = s.MachStencils ? sum / s.MachStencils / g : 0.0;
  s.MachMax /= g;
  return s;
}

} // namespace accuracy
} // namespace scanshade

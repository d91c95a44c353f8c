// The lecture's scanline algorithm: a triangle's edges are walked scanline by scanline and each
// scanline's span is filled left to right.
//
// Conventions (DESIGN.md §2): window coordinates, pixel (i, j) covers [i, i+1) x [j, j+1) and is
// sampled at its centre (i + 0.5, j + 0.5); row 0 is the bottom row.
//
// Fill rule: an edge is active on the rows whose centres y satisfy yLo <= y < yHi, and a span
// takes the pixel centres x with xLeft <= x < xRight. A centre on an edge shared by two
// triangles therefore belongs to exactly one of them, provided both compute the edge's x the
// same way: the edge is always evaluated from its lower end, with the same operations, so the
// two results are bit-identical (the build uses -ffp-contract=off to keep them so).
#pragma once

#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace scanshade
{

/// Index of the first pixel whose centre (index + 0.5) is >= coordinate, clamped to
/// [lowest, highest] (lowest >= 0) so that off-screen and huge coordinates never overflow an
/// integer. This is ceil(coordinate - 0.5) without a call to ceil, which baseline x86-64 (no
/// SSE4.1 rounding instruction) makes a library call; inside the clamp range truncation is
/// floor, and the result is the same integer.
inline int FirstCentreAtOrAfter(double coordinate, int lowest, int highest)
{
  // max(lowest, v) is one maxsd and gives lowest for NaN; the upper clamp is a select, so no
  // branch is taken at random on span ends of tiny triangles.
  const double low = std::max(double(lowest), coordinate - 0.5);
  const double v = low < highest ? low : double(highest);
  const int truncated = static_cast<int>(v);
  return truncated + (static_cast<double>(truncated) < v ? 1 : 0);
}

#if defined(__SSE2__)
/// FirstCentreAtOrAfter of both lanes, clamped to [lowest, highest] lane by lane: the same max,
/// select, truncation and comparison per lane, so the same integers, stored to out[0], out[1].
inline void FirstCentresAtOrAfter(__m128d coordinate, __m128d lowest, __m128d highest, int out[2])
{
  // max(lowest, c - 0.5) and (low < highest ? low : highest), NaN giving lowest as in the scalar
  // form: std::max(a, b) is (a < b) ? b : a, and _mm_max_pd(b, a) is (b > a) ? b : a.
  const __m128d low = _mm_max_pd(_mm_sub_pd(coordinate, _mm_set1_pd(0.5)), lowest);
  const __m128d v = _mm_min_pd(low, highest);
  const __m128i truncated = _mm_cvttpd_epi32(v);
  const __m128d below = _mm_cmplt_pd(_mm_cvtepi32_pd(truncated), v);
  // The comparison's 64-bit lanes of all ones (-1) packed to the two low 32-bit lanes.
  const __m128i minusOne = _mm_shuffle_epi32(_mm_castpd_si128(below), _MM_SHUFFLE(2, 0, 2, 0));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(out), _mm_sub_epi32(truncated, minusOne));
}

/// The same, clamped to [0, highest].
inline void FirstCentresAtOrAfter(__m128d coordinate, __m128d highest, int out[2])
{
  FirstCentresAtOrAfter(coordinate, _mm_setzero_pd(), highest, out);
}

/// floor of both lanes, which must lie within int range: truncation, less one where it rounded
/// up (std::floor is a long sequence without SSE4.1).
inline void FloorsOf(__m128d x, int out[2])
{
  const __m128i truncated = _mm_cvttpd_epi32(x);
  const __m128d above = _mm_cmpgt_pd(_mm_cvtepi32_pd(truncated), x);
  const __m128i minusOne = _mm_shuffle_epi32(_mm_castpd_si128(above), _MM_SHUFFLE(2, 0, 2, 0));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(out), _mm_add_epi32(truncated, minusOne));
}

/// The bounding box of count >= 1 corners with x and y in the two lanes: corner by corner
/// glm::min(low, c) and glm::max(high, c), which are _mm_min_pd(c, low) and _mm_max_pd(c, high),
/// so the scalar box's values, NaN and signed zeros included.
inline void CornerBox(const glm::dvec2* corners, int count, __m128d& low, __m128d& high)
{
  low = high = _mm_loadu_pd(&corners[0].x);
  for (int k = 1; k < count; ++k)
  {
    const __m128d corner = _mm_loadu_pd(&corners[k].x);
    low = _mm_min_pd(corner, low);
    high = _mm_max_pd(corner, high);
  }
}
#endif

/// floor(x) for x within int range, as FloorsOf computes it lane by lane: truncation, less one
/// where it rounded up.
inline int FloorOf(double x)
{
  const int truncated = static_cast<int>(x);
  return truncated - (static_cast<double>(truncated) > x ? 1 : 0);
}

/// Twice the signed area of a window-space triangle: positive when counter-clockwise (front
/// facing in VTK's and OpenGL's convention, y up).
inline double SignedArea2(const glm::dvec2 v[3])
{
  return (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
}

/// Calls span(row, columnBegin, columnEnd) for every non-empty span of the triangle within rows
/// [rowBegin, rowEnd) and columns [0, width), bottom row first. Zero-area and non-finite
/// triangles produce nothing.
///
/// Each edge is evaluated from its lower end as x = xLow + (y - yLow) * slope; the long edge
/// (bottom to top) bounds one side of every span, the lower and upper short edges the other.
/// Row ranges come from the three corners' first rows, and a slope is only divided out when
/// its edge has rows here: most triangles of a fine mesh have one short edge without rows.
template <class SpanFunction>
void ScanTriangle(const glm::dvec2 v[3], int rowBegin, int rowEnd, int width, SpanFunction&& span)
{
  const double area2 = SignedArea2(v);
  if (!(area2 != 0.0) || !std::isfinite(area2))
  {
    return;
  }
  // Sort by y: bottom, middle, top (ties keep input order).
  int order[3] = { 0, 1, 2 };
  if (v[order[1]].y < v[order[0]].y)
    std::swap(order[0], order[1]);
  if (v[order[2]].y < v[order[1]].y)
    std::swap(order[1], order[2]);
  if (v[order[1]].y < v[order[0]].y)
    std::swap(order[0], order[1]);
  const glm::dvec2& bottom = v[order[0]];
  const glm::dvec2& middle = v[order[1]];
  const glm::dvec2& top = v[order[2]];

  // An edge is active on rows [first row of its lower end, first row of its upper end).
  const int rowBottom = FirstCentreAtOrAfter(bottom.y, rowBegin, rowEnd);
  const int rowMiddle = FirstCentreAtOrAfter(middle.y, rowBegin, rowEnd);
  const int rowTop = FirstCentreAtOrAfter(top.y, rowBegin, rowEnd);
  if (rowBottom >= rowTop)
  {
    return; // no row centre between bottom and top within these rows
  }
  auto slope = [](const glm::dvec2& low, const glm::dvec2& high)
  { return high.y > low.y ? (high.x - low.x) / (high.y - low.y) : 0.0; };
  const double longSlope = slope(bottom, top);
  // The middle vertex lies left of the long edge when (top - bottom) x (middle - bottom) > 0;
  // then the two short edges bound the spans on the left.
  const double side =
    (top.x - bottom.x) * (middle.y - bottom.y) - (top.y - bottom.y) * (middle.x - bottom.x);
  const bool shortEdgesOnLeft = side > 0.0;

  auto walk = [&](const glm::dvec2& shortLow, double shortSlope, int first, int last)
  {
    for (int row = first; row < last; ++row)
    {
      const double y = row + 0.5;
      const double xShort = shortLow.x + (y - shortLow.y) * shortSlope;
      const double xLong = bottom.x + (y - bottom.y) * longSlope;
      const double xLeft = shortEdgesOnLeft ? xShort : xLong;
      const double xRight = shortEdgesOnLeft ? xLong : xShort;
      const int columnBegin = FirstCentreAtOrAfter(xLeft, 0, width);
      const int columnEnd = FirstCentreAtOrAfter(xRight, 0, width);
      if (columnBegin < columnEnd)
      {
        span(row, columnBegin, columnEnd);
      }
    }
  };
  if (rowBottom < rowMiddle)
  {
    walk(bottom, slope(bottom, middle), rowBottom, rowMiddle);
  }
  if (rowMiddle < rowTop)
  {
    walk(middle, slope(middle, top), rowMiddle, rowTop);
  }
}

} // namespace scanshade

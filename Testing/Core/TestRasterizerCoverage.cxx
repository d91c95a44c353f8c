// The fill rule: a screen-filling random triangulation covers every pixel centre exactly once
// (no crack, no pixel written twice), ties at pixel centres included; a closed mesh covers each
// pixel inside its silhouette exactly once from the front and once from the back; the two-lane
// FirstCentresAtOrAfter gives the scalar one's integers, and FloorsOf and FloorOf std::floor's.
#include "CoreTest.h"
#include "Rasterizer.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <random>
#include <vector>

using namespace scanshade;

namespace
{

struct Coverage
{
  int Width, Height;
  std::vector<int> Front, Back;
  Coverage(int width, int height)
    : Width(width)
    , Height(height)
    , Front(std::size_t(width) * height, 0)
    , Back(std::size_t(width) * height, 0)
  {
  }
  void Add(const glm::dvec2 v[3])
  {
    std::vector<int>& counts = SignedArea2(v) > 0.0 ? this->Front : this->Back;
    ScanTriangle(v, 0, this->Height, this->Width,
      [&](int row, int begin, int end)
      {
        for (int column = begin; column < end; ++column)
        {
          ++counts[std::size_t(row) * this->Width + column];
        }
      });
  }
};

// A grid of (columns+1) x (rows+1) points spanning [x0, x1] x [y0, y1], each moved by up to
// jitter cell sizes (below 0.25 the quads stay convex, so either diagonal splits them without
// overlap), split into triangles along random diagonals; orientation is random too.
void CoverWithGrid(Coverage& coverage, double x0, double y0, double x1, double y1, int columns,
  int rows, double jitter, std::mt19937& random)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::bernoulli_distribution coin(0.5);
  const double dx = (x1 - x0) / columns, dy = (y1 - y0) / rows;
  std::vector<glm::dvec2> points;
  for (int j = 0; j <= rows; ++j)
  {
    for (int i = 0; i <= columns; ++i)
    {
      const bool border = i == 0 || j == 0 || i == columns || j == rows;
      const double jx = border ? 0.0 : jitter * dx * unit(random);
      const double jy = border ? 0.0 : jitter * dy * unit(random);
      points.emplace_back(x0 + i * dx + jx, y0 + j * dy + jy);
    }
  }
  auto at = [&](int i, int j) { return points[std::size_t(j) * (columns + 1) + i]; };
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const glm::dvec2 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      glm::dvec2 t1[3], t2[3];
      if (coin(random))
      {
        t1[0] = a, t1[1] = b, t1[2] = c, t2[0] = a, t2[1] = c, t2[2] = d;
      }
      else
      {
        t1[0] = a, t1[1] = b, t1[2] = d, t2[0] = b, t2[1] = c, t2[2] = d;
      }
      if (coin(random))
        std::swap(t1[1], t1[2]);
      if (coin(random))
        std::swap(t2[1], t2[2]);
      coverage.Add(t1);
      coverage.Add(t2);
    }
  }
}

int CountNotOnce(const Coverage& coverage)
{
  int wrong = 0;
  for (std::size_t p = 0; p < coverage.Front.size(); ++p)
  {
    wrong += (coverage.Front[p] + coverage.Back[p]) != 1;
  }
  return wrong;
}

} // namespace

int main()
{
  std::mt19937 random(20261212);
  // 1. Jittered random triangulations reaching beyond the screen on every side.
  for (int trial = 0; trial < 20; ++trial)
  {
    Coverage coverage(97, 61);
    CoverWithGrid(coverage, -7.3, -5.1, 104.9, 66.7, 23 + trial, 17 + trial, 0.2, random);
    CHECK(CountNotOnce(coverage) == 0);
  }
  // 2. Vertices exactly on pixel centres and on pixel corners: every tie of the fill rule.
  for (double offset : { 0.5, 0.0 })
  {
    Coverage coverage(64, 48);
    CoverWithGrid(
      coverage, -4.0 + offset, -4.0 + offset, 68.0 + offset, 52.0 + offset, 18, 14, 0.0, random);
    CHECK(CountNotOnce(coverage) == 0);
  }
  // 3. A fan of thin slivers around a vertex on a pixel centre.
  {
    Coverage coverage(41, 41);
    const glm::dvec2 centre(20.5, 20.5);
    const int spokes = 997;
    for (int k = 0; k < spokes; ++k)
    {
      const double a0 = 2.0 * M_PI * k / spokes, a1 = 2.0 * M_PI * (k + 1) / spokes;
      const glm::dvec2 tri[3] = { centre, centre + 60.0 * glm::dvec2(std::cos(a0), std::sin(a0)),
        centre + 60.0 * glm::dvec2(std::cos(a1), std::sin(a1)) };
      coverage.Add(tri);
    }
    CHECK(CountNotOnce(coverage) == 0);
  }
  // 4. A closed, consistently wound UV sphere in orthographic view: each pixel centre inside the
  // silhouette is covered once by a front-facing and once by a back-facing triangle.
  {
    const int width = 120, height = 100, stacks = 23, slices = 37;
    const double radius = 40.0;
    const glm::dvec2 centre(60.3, 49.8);
    Coverage coverage(width, height);
    auto point = [&](int stack, int slice)
    {
      const double theta = M_PI * stack / stacks, phi = 2.0 * M_PI * slice / slices + 0.1;
      // Poles along y; a slight tilt so no face is seen exactly edge-on.
      glm::dvec3 p(
        std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      const double tilt = 0.3;
      p = glm::dvec3(p.x, p.y * std::cos(tilt) - p.z * std::sin(tilt),
        p.y * std::sin(tilt) + p.z * std::cos(tilt));
      return p;
    };
    for (int stack = 0; stack < stacks; ++stack)
    {
      for (int slice = 0; slice < slices; ++slice)
      {
        const glm::dvec3 a = point(stack, slice), b = point(stack + 1, slice),
                         c = point(stack + 1, slice + 1), d = point(stack, slice + 1);
        const glm::dvec3 tris[2][3] = { { a, b, c }, { a, c, d } };
        for (const auto& t : tris)
        {
          // Skip the pole triangles that collapse to a segment.
          if (glm::length(glm::cross(t[1] - t[0], t[2] - t[0])) < 1e-12)
            continue;
          glm::dvec2 window[3];
          for (int k = 0; k < 3; ++k)
            window[k] = centre + radius * glm::dvec2(t[k].x, t[k].y);
          coverage.Add(window);
        }
      }
    }
    int inside = 0, wrong = 0;
    for (std::size_t p = 0; p < coverage.Front.size(); ++p)
    {
      wrong += coverage.Front[p] > 1 || coverage.Front[p] != coverage.Back[p];
      inside += coverage.Front[p] == 1;
    }
    CHECK(wrong == 0);
    // The silhouette is a polygon inscribed in the circle: its area is within 2% of pi r^2.
    CHECK(std::abs(inside - M_PI * radius * radius) < 0.02 * M_PI * radius * radius);
  }
  // 5. Degenerate and non-finite triangles produce nothing.
  {
    Coverage coverage(16, 16);
    const glm::dvec2 collinear[3] = { { 1, 1 }, { 5, 5 }, { 9, 9 } };
    const glm::dvec2 repeated[3] = { { 1, 1 }, { 1, 1 }, { 9, 2 } };
    const glm::dvec2 notFinite[3] = { { 1, 1 }, { NAN, 5 }, { 9, 2 } };
    coverage.Add(collinear);
    coverage.Add(repeated);
    coverage.Add(notFinite);
    int written = 0;
    for (std::size_t p = 0; p < coverage.Front.size(); ++p)
      written += coverage.Front[p] + coverage.Back[p];
    CHECK(written == 0);
  }
#if defined(__SSE2__)
  // 6. The two-lane FirstCentresAtOrAfter (binning, spans) gives FirstCentreAtOrAfter's integers
  // for ties at centres, their neighbouring doubles, signed zeros, NaN, infinities and huge or
  // clamped values, in either lane.
  {
    std::vector<double> values = { 0.0, -0.0, 0.5, -0.5, 1.5, 1919.5, 1920.5, 1e300, -1e300,
      INFINITY, -INFINITY, NAN, 3e9, -3e9, 2147483647.5, 1080.0, 1080.5, 1081.0 };
    std::uniform_real_distribution<double> span(-50.0, 2000.0);
    for (int k = 0; k < 2000; ++k)
    {
      values.push_back(span(random));
      values.push_back(std::floor(span(random)) + 0.5);
    }
    for (std::size_t count = values.size(), k = 0; k < count; ++k)
    {
      values.push_back(std::nextafter(values[k], INFINITY));
      values.push_back(std::nextafter(values[k], -INFINITY));
    }
    int mismatches = 0;
    for (std::size_t k = 0; k < values.size(); ++k)
    {
      const double x = values[k], y = values[(k * 7919) % values.size()];
      int paired[2];
      FirstCentresAtOrAfter(_mm_set_pd(y, x), _mm_set_pd(1080.0, 1920.0), paired);
      mismatches += paired[0] != FirstCentreAtOrAfter(x, 0, 1920);
      mismatches += paired[1] != FirstCentreAtOrAfter(y, 0, 1080);
    }
    CHECK(mismatches == 0);
    // The lower clamp the batched set-up uses (a band's first row).
    int clampedMismatches = 0;
    for (std::size_t k = 0; k < values.size(); ++k)
    {
      const double x = values[k], y = values[(k * 104729) % values.size()];
      int paired[2];
      FirstCentresAtOrAfter(
        _mm_set_pd(y, x), _mm_set_pd(64.0, 32.0), _mm_set_pd(96.0, 64.0), paired);
      clampedMismatches += paired[0] != FirstCentreAtOrAfter(x, 32, 64);
      clampedMismatches += paired[1] != FirstCentreAtOrAfter(y, 64, 96);
    }
    CHECK(clampedMismatches == 0);
    // FloorsOf (the hidden back-face test) is std::floor within int range, lane by lane.
    int floorMismatches = 0;
    for (std::size_t k = 0; k < values.size(); ++k)
    {
      const double x = values[k], y = -values[(k * 7919) % values.size()];
      if (!(std::abs(x) < 1e9 && std::abs(y) < 1e9))
      {
        continue;
      }
      int floors[2];
      FloorsOf(_mm_set_pd(y, x), floors);
      floorMismatches += floors[0] != int(std::floor(x)) || floors[1] != int(std::floor(y));
      floorMismatches += FloorOf(x) != int(std::floor(x)) || FloorOf(y) != int(std::floor(y));
    }
    CHECK(floorMismatches == 0);
  }
#endif
  return coretest::Finish();
}

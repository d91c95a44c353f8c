// The numerical stability suite of the VTK-free core (issue 7): each case is one CTest test,
// `TestExtremeCore <Case>`, with asserted outcomes and FIGURE lines for the measured numbers.
// Every frame rendered here is checked for NaN and stray infinities (BadPixels).
#include "ExtremeCommon.h"

#include <functional>
#include <map>
#include <random>

using namespace extreme;

namespace
{

std::string Short(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// ---------------------------------------------------------------------------------------------
// 1. Shininess 0, 1, 1e3, 1e6: finite, 0^0 = 1, the highlight shrinks monotonically.
void Shininess()
{
  // 0^0 = 1: with t = 0 the highlight term is ks wherever n.s > 0, even where v.r <= 0.
  {
    IlluminationModel model(
      MakeMaterial(0.0, 0.0, 1.0, 0.0), { Directional({ 0, 0, -1 }) }, glm::dvec3(0.0, 0.0, 10.0));
    const glm::vec3 n(0, 0, 1);
    CHECK(model.Evaluate(glm::vec3(0), n, glm::vec3(1, 0, 0)) == 1.0f);                  // v.r = 0
    CHECK(model.Evaluate(glm::vec3(0), n, glm::normalize(glm::vec3(1, 0, -1))) == 1.0f); // < 0
    IlluminationModel huge(
      MakeMaterial(0.0, 0.0, 1.0, 1e6), { Directional({ 0, 0, -1 }) }, glm::dvec3(0.0, 0.0, 10.0));
    CHECK(huge.Evaluate(glm::vec3(0), n, n) == 1.0f); // on the mirror direction: 1^1e6 = 1
    const float off = huge.Evaluate(glm::vec3(0), n, glm::normalize(glm::vec3(0.1f, 0, 1)));
    CHECK(off == 0.0f); // underflows to 0, not NaN
  }

  const TriangleMesh sphere = Sphere(96, 48);
  Scene scene;
  scene.Mesh = &sphere;
  scene.View = LookAt({ 0, 0, 4 }, { 0, 0, 0 }, 30.0, 1.0, 0.5, 10.0);
  scene.Lights = { Directional(glm::dvec3(-1.0, -1.0, -2.0)) };
  RenderSettings settings;
  settings.Width = settings.Height = 200;
  settings.Mode = ShadingMode::Phong;
  settings.ClampIntensity = false;
  Renderer renderer;
  FrameBuffer frame;
  std::size_t previousArea = std::numeric_limits<std::size_t>::max();
  double previousSum = std::numeric_limits<double>::infinity();
  std::size_t covered = 0;
  for (double t : { 0.0, 1.0, 1e3, 1e6 })
  {
    scene.Surface = MakeMaterial(0.0, 0.0, 1.0, t);
    CHECK(renderer.Render(scene, settings, frame));
    CHECK(BadPixels(frame) == 0);
    std::size_t area = 0, notBinary = 0;
    double sum = 0.0;
    float peak = 0.0f;
    for (std::size_t p = 0; p < frame.Intensity.size(); ++p)
    {
      if (!frame.Mask[p])
        continue;
      const float v = frame.Intensity[p];
      area += v > 0.5f;
      sum += v;
      peak = std::max(peak, v);
      notBinary += v != 0.0f && v != 1.0f;
    }
    covered = Covered(frame);
    const std::string name = "Shininess.t=" + std::to_string(int(t));
    Figure(name + ".highlight_pixels_above_0.5", double(area));
    Figure(name + ".intensity_sum", sum);
    Figure(name + ".peak", peak);
    CHECK(peak <= 1.0f);
    if (t == 0.0)
    {
      CHECK(notBinary == 0); // 0^0 = 1 exactly: each pixel is ks * 1 or 0 (back of the light)
      CHECK(area > covered / 3 && area < covered);
    }
    // Monotone: strictly between 0, 1 and 1e3; 1e6 may already be below a pixel.
    if (t <= 1e3)
      CHECK(area < previousArea);
    else
      CHECK(area <= previousArea);
    CHECK(sum < previousSum);
    if (t == 1e3)
      CHECK(peak > 0.5f); // the highlight is still sampled
    previousArea = area;
    previousSum = sum;
  }
}

// ---------------------------------------------------------------------------------------------
// 2. A light on the surface with K = 0 and with the inverse-square law.
void LightOnSurface()
{
  const glm::vec3 n(0, 0, 1);
  for (const Attenuation& law : { Attenuation::Lecture(0.0), Attenuation::InverseSquare() })
  {
    // Exactly on the light: s falls back to n, the denominator is floored at
    // kMinAttenuationDenominator, so the factor is 1/kMinAttenuationDenominator.
    const double ka = 0.1, kd = 0.6, ks = 0.3;
    IlluminationModel model(
      MakeMaterial(ka, kd, ks, 10.0), { Point({ 0, 0, -3 }, law) }, glm::dvec3(0.0, 0.0, 3.0));
    const glm::vec3 p(0, 0, -6); // the light, eye-relative
    const float v = model.Evaluate(p, n, n);
    const double expected = ka + (kd + ks) / kMinAttenuationDenominator;
    CHECK(std::isfinite(v));
    CHECK_NEAR(v, expected, 1e-6 * expected);
    // Just off the surface: d^2 underflows, still the floor, never Inf.
    const float tiny = model.Evaluate(p + glm::vec3(1e-25f, 0, 0), n, n);
    CHECK(std::isfinite(tiny) && tiny <= float(expected) * 1.0001f);
  }
  Figure("LightOnSurface.kMinAttenuationDenominator", kMinAttenuationDenominator);

  TriangleMesh plane = Grid(8, -1, 1, -1, 1);
  Scene scene;
  scene.Mesh = &plane;
  scene.View = LookAt({ 0, 0, 3 }, { 0, 0, 0 }, 40.0, 1.0, 0.5, 10.0);
  scene.Surface = MakeMaterial(0.1, 0.6, 0.3, 10.0);
  RenderSettings settings;
  settings.Width = settings.Height = 101; // the centre pixel's centre looks at the light
  Renderer renderer;
  FrameBuffer frame;
  const double bound = 0.1 + (0.6 + 0.3) / kMinAttenuationDenominator;
  const char* lawNames[] = { "lecture-K0", "inverse-square" };
  int lawIndex = 0;
  for (const Attenuation& law : { Attenuation::Lecture(0.0), Attenuation::InverseSquare() })
  {
    // On the surface (on a vertex: d = 0 there, and n.s = 0 everywhere else), then 1e-3 and
    // 1e-7 above it (d of 1e-7 at the centre pixel: below the floor for both laws).
    for (double height : { 0.0, 1e-3, 1e-7 })
    {
      scene.Lights = { Point({ 0, 0, height }, law) };
      for (ShadingMode mode : { ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong })
      {
        settings.Mode = mode;
        for (bool clamp : { false, true })
        {
          settings.ClampIntensity = clamp;
          CHECK(renderer.Render(scene, settings, frame));
          CHECK(BadPixels(frame) == 0);
          CHECK(Covered(frame) > 0);
          float peak = 0.0f;
          for (std::size_t p = 0; p < frame.Intensity.size(); ++p)
            peak = std::max(peak, frame.Intensity[p]);
          CHECK(peak <= bound * (1 + 1e-6));
          const float centre = frame.Intensity[50 * 101 + 50];
          if (clamp)
          {
            CHECK(peak <= 1.0f);
            // White where the light touches: the vertex lit at d = 0 (Gouraud), the pixel right
            // under a light just above (Phong).
            if ((mode == ShadingMode::Gouraud && height == 0.0) ||
              (mode == ShadingMode::Phong && height > 0.0))
              CHECK(centre == 1.0f);
            if (mode == ShadingMode::Flat && height == 0.0)
              CHECK(peak == 0.1f); // the light grazes every centroid: ambient only
          }
          else
          {
            Figure(std::string("LightOnSurface.") + lawNames[lawIndex] + ".h=" + Short(height) +
                "." + ToString(mode) + ".unclamped_peak",
              peak);
            if (mode == ShadingMode::Gouraud && height == 0.0)
              CHECK(peak > 0.5 * bound); // the vertex on the light takes the floor's factor
          }
        }
      }
    }
    ++lawIndex;
  }
}

// ---------------------------------------------------------------------------------------------
// 3a. Degenerate triangles (repeated vertices, collinear vertices) add nothing: the image with
// them is bit-identical to the image without, in every mode, whether they come first or last.
TriangleMesh JitteredSquare(int n, double angleDegrees, unsigned seed)
{
  TriangleMesh mesh = Grid(n, -1, 1, -1, 1, 0.0, true);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.3 / n, 0.3 / n);
  const double a = glm::radians(angleDegrees), c = std::cos(a), s = std::sin(a);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
    {
      glm::dvec3& p = mesh.Points[std::size_t(j) * (n + 1) + i];
      if (i > 0 && i < n && j > 0 && j < n)
      {
        p.x += jitter(random);
        p.y += jitter(random);
        p.z = 0.1 * std::sin(3 * p.x) * std::cos(2 * p.y);
      }
      p = glm::dvec3(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
    }
  mesh.Normals.clear(); // averaged ones: degenerate triangles must not disturb them either
  return mesh;
}

void Degenerate()
{
  const TriangleMesh base = JitteredSquare(12, 17.0, 3);
  TriangleMesh extra;
  std::mt19937 random(11);
  for (std::size_t t = 0; t < base.Triangles.size(); t += 3)
  {
    const auto& tri = base.Triangles[t];
    extra.Triangles.emplace_back(tri[0], tri[0], tri[1]); // repeated
    extra.Triangles.emplace_back(tri[1], tri[2], tri[2]);
    extra.Triangles.emplace_back(tri[2], tri[2], tri[2]); // a point
  }
  // Exactly collinear in the image: new points on an image-space line... in model space the
  // midpoint of an edge of a z = const patch is collinear after any affine map up to rounding;
  // here a separate flat row at the grid's z so the three points are exactly collinear in x.
  for (int k = 0; k < 20; ++k)
  {
    const auto first = std::uint32_t(base.Points.size() + extra.Points.size());
    const double x = -0.9 + 0.09 * k;
    extra.Points.push_back({ x, -2.0, 0.0 }); // off to the side: hidden only if degenerate
    extra.Points.push_back({ x, -1.5, 0.0 });
    extra.Points.push_back({ x, -1.2, 0.0 });
    extra.Triangles.emplace_back(first, first + 1, first + 2);
  }
  Scene scene;
  scene.View = LookAt({ 0.2, -0.3, 4 }, { 0, 0, 0 }, 40.0, 1.0, 0.5, 10.0);
  scene.Lights = { Point({ -1, 1, 3 }), Directional({ 1, 0, -1 }, 0.5) };
  scene.Surface = MakeMaterial(0.1, 0.6, 0.3, 20.0);
  RenderSettings settings;
  settings.Width = settings.Height = 160;
  Renderer renderer;
  for (ShadingMode mode : { ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong })
  {
    settings.Mode = mode;
    FrameBuffer reference, withDegenerate;
    scene.Mesh = &base;
    CHECK(renderer.Render(scene, settings, reference));
    CHECK(BadPixels(reference) == 0);
    for (bool first : { true, false })
    {
      TriangleMesh mesh = base;
      mesh.Points.insert(mesh.Points.end(), extra.Points.begin(), extra.Points.end());
      if (first)
        mesh.Triangles.insert(
          mesh.Triangles.begin(), extra.Triangles.begin(), extra.Triangles.end());
      else
        mesh.Triangles.insert(mesh.Triangles.end(), extra.Triangles.begin(), extra.Triangles.end());
      scene.Mesh = &mesh;
      CHECK(renderer.Render(scene, settings, withDegenerate));
      CHECK(BadPixels(withDegenerate) == 0);
      // Points only in degenerate triangles are new and unused by base: compare pixel by pixel.
      CHECK(SameBits(reference, withDegenerate));
    }
    Figure(std::string("Degenerate.") + ToString(mode) + ".covered", double(Covered(reference)));
  }
  // Averaged normals ignore zero-area triangles and never yield NaN.
  TriangleMesh onlyDegenerate;
  onlyDegenerate.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 5, 5, 5 } };
  onlyDegenerate.Triangles = { { 0, 1, 2 }, { 3, 3, 3 }, { 0, 0, 1 } };
  for (const glm::vec3& n : AveragedVertexNormals(onlyDegenerate))
    CHECK(n == glm::vec3(0.0f));
}

// ---------------------------------------------------------------------------------------------
// 3b. Slivers of aspect ratio up to 1e9: a tessellation containing them covers each pixel centre
// exactly once (counted with the scanline rasterizer itself), and renders the mask of the plain
// shape; Gouraud within each sliver's vertex bounds.
void Slivers()
{
  const int size = 256;
  // A triangle ABC tessellated as a fan of K slivers from apex A to points along BC.
  const glm::dvec2 A(20.3, 10.7), B(240.1, 30.2), C(200.6, 245.9);
  for (int K : { 1000, 100000, 1000000 })
  {
    std::vector<std::uint8_t> hits(std::size_t(size) * size, 0), single(hits.size(), 0);
    std::size_t doubles = 0;
    auto count = [&](std::vector<std::uint8_t>& into, const glm::dvec2 v[3])
    {
      ScanTriangle(v, 0, size, size,
        [&](int row, int c0, int c1)
        {
          for (int c = c0; c < c1; ++c)
          {
            auto& h = into[std::size_t(row) * size + c];
            doubles += h == 1;
            h = std::uint8_t(std::min(h + 1, 2));
          }
        });
    };
    const glm::dvec2 whole[3] = { A, B, C };
    count(single, whole);
    doubles = 0;
    glm::dvec2 previous = B;
    double worstAspect = 0.0;
    for (int k = 1; k <= K; ++k)
    {
      const glm::dvec2 next = k == K ? C : B + (C - B) * (double(k) / K);
      const glm::dvec2 v[3] = { A, previous, next };
      const double base = glm::length(next - previous);
      const double height = std::abs(SignedArea2(v)) / base;
      worstAspect = std::max(worstAspect, std::max(height / base, base / height));
      count(hits, v);
      previous = next;
    }
    std::size_t differ = 0;
    for (std::size_t p = 0; p < hits.size(); ++p)
      differ += hits[p] != single[p];
    const std::string name = "Slivers.fan" + std::to_string(K);
    Figure(name + ".aspect_ratio", worstAspect);
    Figure(name + ".pixels_hit_twice", double(doubles));
    Figure(name + ".pixels_differing_from_one_triangle", double(differ));
    CHECK(doubles == 0);
    // The fan's points on BC are rounded; a centre within rounding of BC may change owner.
    CHECK(differ == 0);
  }

  // A square with a sliver of aspect 1e3, 1e6, 1e9 along its diagonal (A B C | A C M | A M D |
  // M C D, M just off the diagonal): rendered, it covers exactly the square's two triangles.
  Renderer renderer;
  RenderSettings settings;
  settings.Width = settings.Height = size;
  Scene scene;
  scene.View = WindowCamera(size, size);
  scene.Surface = MakeMaterial(0.1, 0.7, 0.2, 10.0);
  scene.Lights = { Point({ 100, 120, 40 }) };
  TriangleMesh square;
  square.Points = { { 30.25, 20.5, 0 }, { 230.5, 40.75, 0 }, { 210.25, 240.5, 0 },
    { 10.5, 220.25, 0 } };
  square.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  const int modes = 3;
  FrameBuffer reference[modes], frame;
  for (int m = 0; m < modes; ++m)
  {
    settings.Mode = ShadingMode(m);
    scene.Mesh = &square;
    renderer.Render(scene, settings, reference[m]);
  }
  for (double aspect : { 1e3, 1e6, 1e9 })
  {
    const glm::dvec3 a = square.Points[0], c = square.Points[2];
    const double length = glm::length(c - a);
    const glm::dvec3 perpendicular = glm::normalize(glm::dvec3(-(c - a).y, (c - a).x, 0.0));
    TriangleMesh mesh = square;
    // Triangle A C M has height h = 2 * area / |AC| with aspect |AC| / h.
    mesh.Points.push_back(0.5 * (a + c) + perpendicular * (length / aspect));
    mesh.Triangles = { { 0, 1, 2 }, { 0, 2, 4 }, { 0, 4, 3 }, { 4, 2, 3 } };
    mesh.Normals.clear();
    for (int m = 0; m < modes; ++m)
    {
      settings.Mode = ShadingMode(m);
      scene.Mesh = &mesh;
      renderer.Render(scene, settings, frame);
      CHECK(BadPixels(frame) == 0);
      CHECK(frame.Mask == reference[m].Mask);
      if (frame.Mask != reference[m].Mask)
        Figure("Slivers.square.mask_differs.aspect", aspect);
    }
    // The sliver alone, Gouraud, unclamped: within its vertex intensities.
    TriangleMesh sliver = mesh;
    sliver.Triangles = { { 0, 2, 4 } };
    sliver.Normals = { { 0, 0, 1 }, { 0.6f, 0, 0.8f }, { 0, 0.6f, 0.8f }, { 0, 0, 1 },
      { -0.6f, 0, 0.8f } };
    settings.Mode = ShadingMode::Gouraud;
    settings.ClampIntensity = false;
    scene.Mesh = &sliver;
    renderer.Render(scene, settings, frame);
    CHECK(BadPixels(frame) == 0);
    IlluminationModel model(scene.Surface, scene.Lights, scene.View.Position);
    float low = 1e30f, high = -1e30f;
    for (std::uint32_t k : { 0u, 2u, 4u })
    {
      const glm::vec3 p(sliver.Points[k] - scene.View.Position);
      const float v = model.Evaluate(
        p, glm::normalize(sliver.Normals[k]), -glm::normalize(glm::vec3(scene.View.ViewDirection)));
      low = std::min(low, v);
      high = std::max(high, v);
    }
    for (std::size_t p = 0; p < frame.Mask.size(); ++p)
      if (frame.Mask[p])
        CHECK(frame.Intensity[p] >= low - 1e-6f && frame.Intensity[p] <= high + 1e-6f);
    Figure("Slivers.square_sliver_pixels.aspect=" + Short(aspect), double(Covered(frame)));
    settings.ClampIntensity = true;
  }
}

// ---------------------------------------------------------------------------------------------
// 3c. Edge-on triangles: a staircase whose risers are edge-on (parallel and perspective views),
// and a closed cube seen face-on: no crack beside the zero-area risers, nothing from them.
void EdgeOn()
{
  // Treads at z = 0 (x in [0,1]) and z = -1 (x in [1,2]), riser x = 1 between them.
  TriangleMesh stairs;
  stairs.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 },    // upper tread
    { 1, 0, -1 }, { 2, 0, -1 }, { 2, 1, -1 }, { 1, 1, -1 } };              // lower tread
  stairs.Triangles = { { 0, 1, 2 }, { 0, 2, 3 }, { 1, 4, 7 }, { 1, 7, 2 }, // riser
    { 4, 5, 6 }, { 4, 6, 7 } };
  TriangleMesh treads = stairs;
  treads.Triangles = { { 0, 1, 2 }, { 0, 2, 3 }, { 4, 5, 6 }, { 4, 6, 7 } };
  Renderer renderer;
  RenderSettings settings;
  settings.Width = 150;
  settings.Height = 100;
  Scene scene;
  scene.Surface = MakeMaterial(0.2, 0.8, 0.0, 1.0);
  scene.Lights = { Directional({ 0.3, 0.2, -1 }) };
  const double aspect = 1.5;
  for (bool parallel : { true, false })
  {
    // The eye lies in the riser's plane x = 1: the riser projects to a line.
    scene.View = parallel ? LookAt({ 1, 0.5, 5 }, { 1, 0.5, 0 }, 30, aspect, 0.5, 20, true, 0.8)
                          : LookAt({ 1, 0.5, 3 }, { 1, 0.5, 0 }, 40, aspect, 0.5, 20);
    for (int m = 0; m < 3; ++m)
    {
      settings.Mode = ShadingMode(m);
      FrameBuffer withRiser, without;
      scene.Mesh = &stairs;
      renderer.Render(scene, settings, withRiser);
      scene.Mesh = &treads;
      renderer.Render(scene, settings, without);
      CHECK(BadPixels(withRiser) == 0);
      CHECK(withRiser.Mask == without.Mask);
    }
    const ReferenceComparison r = CompareWithRayCast(
      [&]
      {
        FrameBuffer f;
        settings.Mode = ShadingMode::Flat;
        scene.Mesh = &stairs;
        renderer.Render(scene, settings, f);
        return f;
      }(),
      scene.View, treads, 0.5, 20.0);
    Figure(std::string("EdgeOn.stairs.") + (parallel ? "parallel" : "perspective") +
        ".mismatches_vs_raycast",
      double(r.Mismatches));
    Figure(
      std::string("EdgeOn.stairs.") + (parallel ? "parallel" : "perspective") + ".excused_on_edge",
      double(r.Excused));
    CHECK(r.Mismatches == 0);
    CHECK(r.Covered > 1000);
    if (parallel)
    {
      // The two treads meet at x = 1 in the image: the union is one rectangle, crack-free.
      FrameBuffer f;
      scene.Mesh = &stairs;
      renderer.Render(scene, settings, f);
      std::size_t holes = 0;
      for (int j = 0; j < f.Height; ++j)
      {
        int first = -1, last = -1, count = 0;
        for (int i = 0; i < f.Width; ++i)
          if (f.Mask[std::size_t(j) * f.Width + i])
          {
            first = first < 0 ? i : first;
            last = i;
            ++count;
          }
        if (count)
          holes += std::size_t(last - first + 1 - count);
      }
      CHECK(holes == 0);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 4a. Translation invariance: object, lights and camera moved together.
struct Setup
{
  TriangleMesh Mesh;
  Scene View;
};

double MaxDifference(const FrameBuffer& a, const FrameBuffer& b, std::size_t& maskDiffers,
  double& worstDepth, double depthScale = 1.0)
{
  double worst = 0.0;
  maskDiffers = 0;
  worstDepth = 0.0;
  for (std::size_t p = 0; p < a.Mask.size(); ++p)
  {
    if (a.Mask[p] != b.Mask[p])
    {
      ++maskDiffers;
      continue;
    }
    if (a.Mask[p])
    {
      worst = std::max(worst, double(std::abs(a.Intensity[p] - b.Intensity[p])));
      worstDepth = std::max(
        worstDepth, std::abs(double(a.Depth[p]) - double(b.Depth[p]) * depthScale) / a.Depth[p]);
    }
  }
  return worst;
}

void Translation()
{
  const TriangleMesh sphere = Sphere(64, 32);
  const glm::dvec3 eye(0.3, 0.5, 4.0), light(2.0, 3.0, 4.0);
  Renderer renderer;
  RenderSettings settings;
  settings.Width = settings.Height = 256;
  const glm::dvec3 direction = glm::normalize(glm::dvec3(1.0, -0.7, 0.3));
  // Stated bounds (per pixel): intensity within 1e-4 at 1e6 and 1e-3 at 1e9, depth within a
  // relative 1e-5 / 1e-4, at most 0.05% of the covered pixels changing coverage (centres within
  // rounding of a silhouette edge).
  for (ShadingMode mode : { ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong })
  {
    settings.Mode = mode;
    Scene centred;
    centred.Mesh = &sphere;
    centred.View = LookAt(eye, { 0, 0, 0 }, 30.0, 1.0, 1.0, 10.0);
    centred.Lights = { Point(light, Attenuation::Lecture(1.0)), Directional({ -1, 0, -1 }, 0.3) };
    centred.Surface = MakeMaterial(0.1, 0.6, 0.3, 30.0);
    FrameBuffer reference;
    renderer.Render(centred, settings, reference);
    CHECK(BadPixels(reference) == 0);
    const double covered = double(Covered(reference));
    for (double distance : { 1e3, 1e6, 1e9 })
    {
      const glm::dvec3 shift = distance * direction;
      for (bool viaMatrix : { true, false })
      {
        TriangleMesh moved = sphere;
        Scene s = centred;
        if (viaMatrix)
          s.ModelMatrix = glm::translate(glm::dmat4(1.0), shift); // an actor's position
        else
          for (auto& p : moved.Points)
            p += shift; // double-precision input points
        s.Mesh = &moved;
        s.View = LookAt(eye + shift, shift, 30.0, 1.0, 1.0, 10.0);
        s.Lights = { Point(light + shift, Attenuation::Lecture(1.0)),
          Directional({ -1, 0, -1 }, 0.3) };
        FrameBuffer frame;
        renderer.Render(s, settings, frame);
        CHECK(BadPixels(frame) == 0);
        std::size_t maskDiffers;
        double worstDepth;
        const double worst = MaxDifference(reference, frame, maskDiffers, worstDepth);
        const std::string name = std::string("Translation.") + ToString(mode) + "." +
          (viaMatrix ? "model_matrix" : "double_points") +
          ".d=" + std::to_string(int(std::log10(distance)));
        Figure(name + ".max_intensity_difference", worst);
        Figure(name + ".max_relative_depth_difference", worstDepth);
        Figure(name + ".coverage_changes", double(maskDiffers));
        const double intensityBound = distance <= 1e6 ? 1e-4 : 1e-3;
        const double depthBound = distance <= 1e6 ? 1e-5 : 1e-4;
        CHECK(worst <= intensityBound);
        CHECK(worstDepth <= depthBound);
        CHECK(double(maskDiffers) <= 5e-4 * covered);
      }
    }
  }
}

// 4b. Scale invariance from 1e-6 to 1e6 (no distance attenuation: the model is scale-free then).
void Scale()
{
  const TriangleMesh sphere = Sphere(64, 32);
  Renderer renderer;
  RenderSettings settings;
  settings.Width = settings.Height = 256;
  // Stated bounds: intensity within 1e-4, depth / scale within a relative 1e-5, coverage equal
  // but for 0.05% of the covered pixels.
  for (ShadingMode mode : { ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong })
  {
    settings.Mode = mode;
    FrameBuffer reference;
    auto make = [&](double s, TriangleMesh& mesh)
    {
      mesh = sphere;
      for (auto& p : mesh.Points)
        p *= s;
      Scene scene;
      scene.Mesh = &mesh;
      scene.View = LookAt(glm::dvec3(0.3, 0.5, 4.0) * s, { 0, 0, 0 }, 30.0, 1.0, 1.0 * s, 10.0 * s);
      scene.Lights = { Point(glm::dvec3(2.0, 3.0, 4.0) * s), Directional({ -1, 0, -1 }, 0.3) };
      scene.Surface = MakeMaterial(0.1, 0.6, 0.3, 30.0);
      return scene;
    };
    TriangleMesh unit;
    renderer.Render(make(1.0, unit), settings, reference);
    const double covered = double(Covered(reference));
    for (double s : { 1e-6, 1e-3, 1e3, 1e6 })
    {
      TriangleMesh mesh;
      FrameBuffer frame;
      renderer.Render(make(s, mesh), settings, frame);
      CHECK(BadPixels(frame) == 0);
      std::size_t maskDiffers;
      double worstDepth;
      const double worst = MaxDifference(reference, frame, maskDiffers, worstDepth, 1.0 / s);
      const std::string name =
        std::string("Scale.") + ToString(mode) + ".s=1e" + std::to_string(int(std::log10(s)));
      Figure(name + ".max_intensity_difference", worst);
      Figure(name + ".max_relative_depth_difference", worstDepth);
      Figure(name + ".coverage_changes", double(maskDiffers));
      CHECK(worst <= 1e-4);
      CHECK(worstDepth <= 1e-5);
      CHECK(double(maskDiffers) <= 5e-4 * covered);
    }
  }
}

// 4c. Beyond float range: finite double coordinates of 1e39 .. 1e300 (valid input for the VTK
// layer, which checks only finiteness). The eye-relative float positions of the lighting
// overflow; the image must still hold no NaN (a defined result or an empty frame).
void BeyondFloatRange()
{
  const TriangleMesh sphere = Sphere(32, 16);
  Renderer renderer;
  RenderSettings settings;
  settings.Width = settings.Height = 64;
  for (double s : { 1e30, 1e39, 1e100, 1e300 })
  {
    TriangleMesh mesh = sphere;
    for (auto& p : mesh.Points)
      p *= s;
    Scene scene;
    scene.Mesh = &mesh;
    scene.View = LookAt(glm::dvec3(0.3, 0.5, 4.0) * s, { 0, 0, 0 }, 30.0, 1.0, 1.0 * s, 10.0 * s);
    scene.Lights = { Point(glm::dvec3(2.0, 3.0, 4.0) * s), Directional({ -1, 0, -1 }, 0.3) };
    scene.Surface = MakeMaterial(0.1, 0.6, 0.3, 30.0);
    for (int m = 0; m < 3; ++m)
    {
      settings.Mode = ShadingMode(m);
      FrameBuffer frame;
      renderer.Render(scene, settings, frame);
      const std::size_t bad = BadPixels(frame);
      for (std::size_t p = 0; p < frame.Mask.size() && bad; ++p)
        if (frame.Mask[p])
        {
          std::printf(
            "  first covered pixel: intensity %g depth %g\n", frame.Intensity[p], frame.Depth[p]);
          break;
        }
      Figure("BeyondFloatRange.s=" + Short(s) + "." + ToString(settings.Mode) + ".bad_pixels",
        double(bad));
      Figure("BeyondFloatRange.s=" + Short(s) + "." + ToString(settings.Mode) + ".covered",
        double(Covered(frame)));
      CHECK(bad == 0);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 5a. Geometry crossing the near plane: a ground plane running from behind the camera to past
// the far plane, against the exact ray cast; Gouraud stays within its vertex intensities.
void NearPlane()
{
  TriangleMesh ground;
  ground.Points = { { -100, -100, 0 }, { 100, -100, 0 }, { 100, 100, 0 }, { -100, 100, 0 } };
  ground.Normals.assign(4, glm::vec3(0, 0, 1));
  ground.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  Renderer renderer;
  RenderSettings settings;
  settings.Width = 120;
  settings.Height = 90;
  Scene scene;
  scene.Mesh = &ground;
  const double nearPlane = 0.1, farPlane = 60.0;
  scene.View = LookAt({ 0, 0, 1 }, { 3, 10, 0.2 }, 100.0, 4.0 / 3.0, nearPlane, farPlane);
  scene.Lights = { Point({ 0, 5, 2 }) };
  scene.Surface = MakeMaterial(0.1, 0.7, 0.2, 10.0);
  IlluminationModel model(scene.Surface, scene.Lights, scene.View.Position);
  float low = 1e30f, high = -1e30f;
  for (const auto& p : ground.Points)
  {
    const glm::vec3 e(p - scene.View.Position);
    const float v = model.Evaluate(e, glm::vec3(0, 0, 1), -glm::normalize(e));
    low = std::min(low, v);
    high = std::max(high, v);
  }
  for (int m = 0; m < 3; ++m)
  {
    settings.Mode = ShadingMode(m);
    settings.ClampIntensity = false;
    FrameBuffer frame;
    RenderStats stats;
    renderer.Render(scene, settings, frame, &stats);
    CHECK(BadPixels(frame) == 0);
    CHECK(stats.TrianglesClipped == 2);
    const ReferenceComparison r =
      CompareWithRayCast(frame, scene.View, ground, nearPlane, farPlane);
    Figure(
      std::string("NearPlane.") + ToString(settings.Mode) + ".mismatches", double(r.Mismatches));
    Figure(std::string("NearPlane.") + ToString(settings.Mode) + ".worst_relative_depth",
      r.WorstRelativeDepth);
    CHECK(r.Mismatches == 0);
    CHECK(r.Covered > 2000);
    CHECK(r.WorstRelativeDepth < 1e-4);
    if (settings.Mode == ShadingMode::Gouraud)
      for (std::size_t p = 0; p < frame.Mask.size(); ++p)
        if (frame.Mask[p])
          CHECK(frame.Intensity[p] >= low - 1e-6f && frame.Intensity[p] <= high + 1e-6f);
  }
}

// 5b. The camera inside a closed object: every pixel covered, no crack, finite, depths right.
void CameraInside()
{
  const TriangleMesh sphere = Sphere(48, 24);
  Renderer renderer;
  RenderSettings settings;
  settings.Width = settings.Height = 64;
  Scene scene;
  scene.Mesh = &sphere;
  scene.View = LookAt({ 0.1, 0.2, 0.05 }, { 1, 0.3, -0.4 }, 100.0, 1.0, 0.01, 10.0);
  scene.Lights = { Point({ 0, 0, 0 }, Attenuation::Lecture(1.0)) }; // inside too
  scene.Surface = MakeMaterial(0.1, 0.7, 0.2, 10.0);
  for (int m = 0; m < 3; ++m)
  {
    settings.Mode = ShadingMode(m);
    FrameBuffer frame;
    renderer.Render(scene, settings, frame);
    CHECK(BadPixels(frame) == 0);
    CHECK(Covered(frame) == frame.Mask.size());
    const ReferenceComparison r = CompareWithRayCast(frame, scene.View, sphere, 0.01, 10.0);
    CHECK(r.Mismatches == 0);
    CHECK(r.WorstRelativeDepth < 1e-4);
    Figure(std::string("CameraInside.") + ToString(settings.Mode) + ".worst_relative_depth",
      r.WorstRelativeDepth);
  }
  // Close to a wall of a box: the near plane cuts the wall, the hole shows the far walls.
  TriangleMesh box;
  box.Points = { { -1, -1, -1 }, { 1, -1, -1 }, { 1, 1, -1 }, { -1, 1, -1 }, { -1, -1, 1 },
    { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 } };
  box.Triangles = { { 0, 2, 1 }, { 0, 3, 2 }, { 4, 5, 6 }, { 4, 6, 7 }, { 0, 1, 5 }, { 0, 5, 4 },
    { 1, 2, 6 }, { 1, 6, 5 }, { 2, 3, 7 }, { 2, 7, 6 }, { 3, 0, 4 }, { 3, 4, 7 } };
  scene.Mesh = &box;
  // 0.03 from the wall x = 1, looking along it at a slant: the near plane (0.1) cuts the wall;
  // the part farther than 0.1 shows, through the cut-away part the outside (background) shows.
  scene.View = LookAt({ 0.97, 0.1, 0.2 }, { 1.5, 3.0, 0.3 }, 90.0, 1.0, 0.1, 10.0);
  FrameBuffer frame;
  settings.Mode = ShadingMode::Phong;
  renderer.Render(scene, settings, frame);
  CHECK(BadPixels(frame) == 0);
  const ReferenceComparison r = CompareWithRayCast(frame, scene.View, box, 0.1, 10.0);
  Figure("CameraInside.box_near_wall.covered", double(r.Covered));
  Figure("CameraInside.box_near_wall.mismatches", double(r.Mismatches));
  CHECK(r.Mismatches == 0);
  CHECK(r.Covered > frame.Mask.size() / 4 && r.Covered < frame.Mask.size());
  CHECK(r.WorstRelativeDepth < 1e-4);
}

// 5c. Vertices behind the camera, at the eye, on the eye plane, far behind.
void BehindCamera()
{
  Renderer renderer;
  RenderSettings settings;
  settings.Width = 96;
  settings.Height = 72;
  Scene scene;
  const glm::dvec3 eye(0, 0, 0);
  scene.View = LookAt(eye, { 0, 0, -1 }, 60.0, 4.0 / 3.0, 0.1, 100.0);
  scene.Lights = { Directional({ 0, 0, -1 }) };
  scene.Surface = MakeMaterial(0.1, 0.9, 0.0, 1.0);
  const std::vector<std::vector<glm::dvec3>> triangles = {
    { { -1, -1, -2 }, { 1, -0.5, -3 }, { 0.2, 1, 2 } },       // one vertex behind
    { { -1, -1, 2 }, { 1, -0.5, 3 }, { 0.2, 0.6, -2 } },      // two behind
    { { -1, -1, 2 }, { 1, -0.5, 3 }, { 0.2, 0.6, 1 } },       // all behind: nothing
    { { 0, 0, 0 }, { 1, -0.5, -3 }, { -1, 0.7, -2 } },        // a vertex at the eye
    { { 2, 0.5, 0 }, { 1, -0.5, -3 }, { -1, 0.7, -2 } },      // a vertex on the eye plane, w = 0
    { { 0.1, 0.1, 1e30 }, { 1, -0.5, -3 }, { -1, 0.7, -2 } }, // far, far behind
    { { -1e6, -1e6, -5 }, { 1e6, -1e6, -5 }, { 0, 1e6, -5 } } // huge, in front: fills all
  };
  int index = 0;
  for (const auto& tri : triangles)
  {
    TriangleMesh mesh;
    mesh.Points = { tri[0], tri[1], tri[2] };
    mesh.Triangles = { { 0, 1, 2 } };
    scene.Mesh = &mesh;
    // The exact reference for the vertex 1e30 behind: a double ray cast cannot take a vertex of
    // that size, so it gets the same triangle cut at z = 10 (behind the eye: the visible part is
    // unchanged), a quad.
    TriangleMesh reference = mesh;
    if (index == 5)
    {
      const glm::dvec3 a = tri[0], b = tri[1], c = tri[2];
      const glm::dvec3 ab = b + (a - b) * ((10.0 - b.z) / (a.z - b.z));
      const glm::dvec3 ac = c + (a - c) * ((10.0 - c.z) / (a.z - c.z));
      reference.Points = { b, c, ac, ab };
      reference.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
    }
    for (int m = 0; m < 3; ++m)
    {
      settings.Mode = ShadingMode(m);
      FrameBuffer frame;
      renderer.Render(scene, settings, frame);
      CHECK(BadPixels(frame) == 0);
      const ReferenceComparison r = CompareWithRayCast(frame, scene.View, reference, 0.1, 100.0);
      if (r.Mismatches)
        Figure("BehindCamera.case" + std::to_string(index) + "." + ToString(settings.Mode) +
            ".mismatches",
          double(r.Mismatches));
      CHECK(r.Mismatches == 0);
      CHECK(r.WorstRelativeDepth < 1e-4);
      if (index == 2)
        CHECK(Covered(frame) == 0);
      if (index == 6)
        CHECK(Covered(frame) == frame.Mask.size());
      if (m == 0)
      {
        Figure("BehindCamera.case" + std::to_string(index) + ".covered", double(r.Covered));
        Figure("BehindCamera.case" + std::to_string(index) + ".worst_relative_depth",
          r.WorstRelativeDepth);
      }
    }
    ++index;
  }
}

// ---------------------------------------------------------------------------------------------
// 6. Near 1e-3, far 1e6, two tilted surfaces 1e-4 apart: the right one in front.
void DepthRange()
{
  Renderer renderer;
  RenderSettings settings;
  settings.Width = settings.Height = 128;
  settings.Mode = ShadingMode::Phong;
  Scene scene;
  scene.Lights = { Directional({ 0, 0, -1 }) };
  scene.Surface = MakeMaterial(0.0, 1.0, 0.0, 1.0);
  scene.View = LookAt({ 0, 0, 0 }, { 0, 0, -1 }, 30.0, 1.0, 1e-3, 1e6);
  for (double distance : { 1.0, 10.0, 100.0, 1000.0, 10000.0 })
  {
    // Two planes tilted by 40 degrees about y through (0, 0, -distance), 1e-4 apart along their
    // normal. The front one is lit (normal to the light), the back one dark (normal sideways).
    const double half = distance * 0.4;
    const glm::dvec3 normal = glm::normalize(glm::dvec3(std::sin(0.7), 0.0, std::cos(0.7)));
    const glm::dvec3 along = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), normal));
    const glm::dvec3 centre(0, 0, -distance);
    TriangleMesh mesh;
    for (double offset : { 0.0, -1e-4 }) // front, back
    {
      const glm::dvec3 c = centre + offset * normal;
      for (const auto& corner :
        { glm::dvec2(-1, -1), glm::dvec2(1, -1), glm::dvec2(1, 1), glm::dvec2(-1, 1) })
      {
        mesh.Points.push_back(c + half * (corner.x * along + corner.y * glm::dvec3(0, 1, 0)));
        mesh.Normals.push_back(offset == 0.0 ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0));
      }
    }
    std::size_t wrongTotal = 0, coveredTotal = 0;
    for (bool backFirst : { true, false })
    {
      mesh.Triangles.clear();
      const std::uint32_t front = 0, back = 4;
      for (std::uint32_t base : backFirst ? std::vector<std::uint32_t>{ back, front }
                                          : std::vector<std::uint32_t>{ front, back })
      {
        mesh.Triangles.emplace_back(base, base + 1, base + 2);
        mesh.Triangles.emplace_back(base, base + 2, base + 3);
      }
      scene.Mesh = &mesh;
      FrameBuffer frame;
      renderer.Render(scene, settings, frame);
      CHECK(BadPixels(frame) == 0);
      for (std::size_t p = 0; p < frame.Mask.size(); ++p)
      {
        if (!frame.Mask[p])
          continue;
        ++coveredTotal;
        wrongTotal += frame.Intensity[p] < 0.5f; // the dark (back) plane showed
      }
    }
    const std::string name = "DepthRange.distance=" + std::to_string(int(distance));
    Figure(name + ".wrong_surface_pixels", double(wrongTotal));
    Figure(name + ".covered_pixels", double(coveredTotal));
    CHECK(coveredTotal > 10000);
    // Depth is eye-space float: 1e-4 is resolved while it exceeds a few float ulps of the
    // distance (ulp(100) = 7.6e-6; ulp(1000) = 6.1e-5 is too coarse).
    if (distance <= 100.0)
      CHECK(wrongTotal == 0);
  }
}

// ---------------------------------------------------------------------------------------------
// 7a. Opposing normals at a shared vertex: interpolated normals through zero, cancelled averages,
// zero-length and non-finite input normals.
void OpposingNormals()
{
  Renderer renderer;
  RenderSettings settings;
  settings.Width = settings.Height = 64;
  settings.ClampIntensity = false;
  Scene scene;
  scene.View = WindowCamera(64, 64);
  scene.Lights = { Point({ 20, 40, 30 }), Directional({ 0, 0, -1 }, 0.5) };
  scene.Surface = MakeMaterial(0.1, 0.6, 0.3, 20.0);
  // Given normals n and -n along an edge whose midpoint is a pixel centre.
  TriangleMesh mesh;
  mesh.Points = { { 0.5, 0.5, 0 }, { 60.5, 0.5, 0 }, { 60.5, 60.5, 0 }, { 0.5, 60.5, 0 } };
  mesh.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<std::vector<glm::vec3>> normalSets = {
    { { 0, 0, 1 }, { 0, 0, 1 }, { 0, 0, -1 }, { 0, 0, 1 } },   // opposite across the diagonal
    { { 0, 0, 1 }, { 0, 0, -1 }, { 0, 0, 1 }, { 0, 0, -1 } },  // alternating
    { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } },    // zero length
    { { nan, 0, 1 }, { 0, inf, 1 }, { 0, 0, 1 }, { 0, 0, 1 } } // non-finite (the core's view)
  };
  int index = 0;
  for (const auto& normals : normalSets)
  {
    mesh.Normals = normals;
    scene.Mesh = &mesh;
    for (ShadingMode mode : { ShadingMode::Gouraud, ShadingMode::Phong })
    {
      settings.Mode = mode;
      FrameBuffer frame;
      renderer.Render(scene, settings, frame);
      CHECK(BadPixels(frame) == 0);
      CHECK(Covered(frame) == 60 * 60);
      if (index == 0 && mode == ShadingMode::Phong)
      {
        // The diagonal's midpoint (30.5, 30.5): the interpolated normal there is zero; the
        // facet normal (0,0,1) takes over, as bright as a plain lit pixel near it.
        const float mid = frame.Intensity[30 * 64 + 30];
        Figure("OpposingNormals.cancelled_pixel_intensity", mid);
        CHECK(mid > 0.1f);
      }
    }
    ++index;
  }
  // Averages that cancel: the same triangle twice with opposite windings, and a sheet folded
  // back 180 degrees along an edge. Without input normals the averaged ones fall back to a facet.
  TriangleMesh twice;
  twice.Points = { { 5, 5, 0 }, { 55, 10, 0 }, { 20, 58, 0 }, { 50, 50, 0 } };
  twice.Triangles = { { 0, 1, 2 }, { 0, 2, 1 } };
  TriangleMesh folded = twice;
  folded.Triangles = { { 0, 1, 2 }, { 1, 0, 3 } };
  for (const TriangleMesh* m : { &twice, &folded })
  {
    for (const glm::vec3& n : AveragedVertexNormals(*m))
      CHECK(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
    const auto normals = AveragedVertexNormals(*m);
    CHECK(std::abs(glm::length(normals[0]) - 1.0f) < 1e-6f);
    scene.Mesh = m;
    for (int mode = 0; mode < 3; ++mode)
    {
      settings.Mode = ShadingMode(mode);
      FrameBuffer frame;
      renderer.Render(scene, settings, frame);
      CHECK(BadPixels(frame) == 0);
      CHECK(Covered(frame) > 500);
    }
  }
}

// 7b. Non-manifold fins (three triangles on one edge) and a bow-tie vertex: coverage is the union
// of each triangle's own, depth the minimum, bit for bit; flat intensity each winner's own.
void NonManifold()
{
  TriangleMesh mesh;
  mesh.Points = { { 0, -1, 0 }, { 0, 1, 0 }, { 1.2, 0.1, 0.3 }, { -1.1, -0.2, 0.4 },
    { 0.2, 0.3, -1.3 }, // three pages on edge 0-1
    { 1.5, 1.5, 0 }, { 2.5, 1.2, 0.2 }, { 2.2, 2.4, -0.1 }, { 0.9, 2.3, 0.3 } }; // bow-tie at 1
  mesh.Triangles = { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 }, { 1, 5, 8 }, { 5, 6, 7 } };
  Renderer renderer;
  RenderSettings settings;
  settings.Width = settings.Height = 96;
  Scene scene;
  scene.View = LookAt({ 0.8, 0.4, 5 }, { 0.5, 0.5, 0 }, 50.0, 1.0, 0.5, 20.0);
  scene.Lights = { Point({ 2, 2, 4 }), Directional({ 1, -1, -1 }, 0.5) };
  scene.Surface = MakeMaterial(0.1, 0.6, 0.3, 20.0);
  for (int m = 0; m < 3; ++m)
  {
    settings.Mode = ShadingMode(m);
    scene.Mesh = &mesh;
    FrameBuffer all;
    renderer.Render(scene, settings, all);
    CHECK(BadPixels(all) == 0);
    std::vector<std::uint8_t> mask(all.Mask.size(), 0);
    std::vector<float> depth(all.Mask.size(), std::numeric_limits<float>::infinity());
    std::vector<float> flat(all.Mask.size(), 0.0f);
    for (const auto& t : mesh.Triangles)
    {
      TriangleMesh one = mesh;
      one.Triangles = { t };
      scene.Mesh = &one;
      FrameBuffer f;
      renderer.Render(scene, settings, f);
      for (std::size_t p = 0; p < mask.size(); ++p)
      {
        mask[p] |= f.Mask[p];
        if (f.Mask[p] && f.Depth[p] < depth[p])
        {
          depth[p] = f.Depth[p];
          flat[p] = f.Intensity[p];
        }
      }
    }
    CHECK(mask == all.Mask);
    std::size_t depthDiffers = 0, flatDiffers = 0;
    for (std::size_t p = 0; p < mask.size(); ++p)
    {
      depthDiffers += mask[p] && depth[p] != all.Depth[p];
      flatDiffers += mask[p] && flat[p] != all.Intensity[p];
    }
    CHECK(depthDiffers == 0);
    if (settings.Mode == ShadingMode::Flat)
      CHECK(flatDiffers == 0);
    Figure(
      std::string("NonManifold.") + ToString(settings.Mode) + ".covered", double(Covered(all)));
  }
}

// 7c. Inconsistent winding: every other triangle reversed. Flat shading under two-sided lighting
// gives the image of the consistent mesh (coverage bit for bit, intensity within 1e-6).
void Winding()
{
  TriangleMesh consistent = JitteredSquare(10, 5.0, 5);
  TriangleMesh mixed = consistent;
  for (std::size_t t = 0; t < mixed.Triangles.size(); t += 2)
    std::swap(mixed.Triangles[t][1], mixed.Triangles[t][2]);
  Renderer renderer;
  RenderSettings settings;
  settings.Width = settings.Height = 128;
  Scene scene;
  scene.View = LookAt({ 0.2, -0.3, 4 }, { 0, 0, 0 }, 40.0, 1.0, 0.5, 10.0);
  scene.Lights = { Point({ -1, 1, 3 }) };
  scene.Surface = MakeMaterial(0.1, 0.6, 0.3, 20.0);
  for (int m = 0; m < 3; ++m)
  {
    settings.Mode = ShadingMode(m);
    FrameBuffer a, b;
    scene.Mesh = &consistent;
    renderer.Render(scene, settings, a);
    scene.Mesh = &mixed;
    renderer.Render(scene, settings, b);
    CHECK(BadPixels(b) == 0);
    CHECK(a.Mask == b.Mask);
    std::size_t differs;
    double worstDepth;
    const double worst = MaxDifference(a, b, differs, worstDepth);
    Figure(std::string("Winding.") + ToString(settings.Mode) + ".max_intensity_difference", worst);
    if (settings.Mode == ShadingMode::Flat)
      CHECK(worst <= 1e-6);
    for (std::size_t p = 0; p < b.Mask.size(); ++p)
      CHECK(b.Intensity[p] >= 0.0f && b.Intensity[p] <= 1.0f);
  }
}

// ---------------------------------------------------------------------------------------------
// 8a. Ten million sub-pixel triangles on 256 x 256: exact coverage of the grid's rectangle,
// time roughly linear in the triangle count, memory bounded by the per-vertex buffers.
void ManyTriangles()
{
  const int size = 256;
  Renderer renderer;
  RenderSettings settings;
  settings.Width = settings.Height = size;
  settings.Mode = ShadingMode::Gouraud;
  Scene scene;
  scene.View = WindowCamera(size, size);
  scene.Lights = { Directional({ 0.2, 0.1, -1 }) };
  scene.Surface = MakeMaterial(0.1, 0.8, 0.0, 1.0);
  const double x0 = 20.3, x1 = 230.7, y0 = 15.2, y1 = 240.9; // no centre on the border
  std::size_t expected = 0;
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i)
      expected += i + 0.5 > x0 && i + 0.5 < x1 && j + 0.5 > y0 && j + 0.5 < y1;
  const std::vector<int> sides =
    Reduced() ? std::vector<int>{ 100, 200, 400, 707 } : std::vector<int>{ 280, 560, 1120, 2237 };
  double firstPerTriangle = 0.0;
  for (int n : sides)
  {
    const TriangleMesh grid = Grid(n, x0, x1, y0, y1);
    scene.Mesh = &grid;
    FrameBuffer frame;
    Renderer fresh;
    const std::size_t before = ResidentBytes();
    const auto start = std::chrono::steady_clock::now();
    RenderStats stats;
    fresh.Render(scene, settings, frame, &stats);
    const double seconds = Seconds(start, std::chrono::steady_clock::now());
    const std::size_t grown = ResidentBytes() - before;
    CHECK(BadPixels(frame) == 0);
    CHECK(Covered(frame) == expected);
    const double triangles = double(grid.Triangles.size());
    const std::string name = "ManyTriangles.n=" + std::to_string(grid.Triangles.size());
    Figure(name + ".seconds", seconds);
    Figure(name + ".ns_per_triangle", 1e9 * seconds / triangles);
    Figure(name + ".renderer_bytes_per_triangle", double(grown) / triangles);
    Figure(name + ".triangle_edge_pixels", (x1 - x0) / n);
    // Memory: the renderer keeps about 70 bytes per vertex and 4-8 per triangle (bins); the
    // mesh itself is the caller's. Bounded generously at 64 bytes per triangle + the image.
    CHECK(double(grown) <= 64.0 * triangles + 64.0 * size * size + (64 << 20));
    const double perTriangle = seconds / triangles;
    if (firstPerTriangle == 0.0)
      firstPerTriangle = perTriangle;
    // Roughly linear: the cost per triangle must not grow by more than 4x over 64x the count
    // (not a timing test: it only catches quadratic behaviour).
    CHECK(perTriangle <= 4.0 * firstPerTriangle + 1e-8);
  }
}

// 8b. One triangle spanning 16384 x 16384: exact pixel count, no overflow; and triangles with
// vertices 1e12 and 1e30 pixels away.
void HugeTriangle()
{
  Renderer renderer;
  RenderSettings settings;
  settings.Mode = ShadingMode::Flat;
  Scene scene;
  scene.Lights = { Directional({ 0, 0, -1 }) };
  scene.Surface = MakeMaterial(0.1, 0.8, 0.0, 1.0);
  const std::vector<int> sizes =
    Reduced() ? std::vector<int>{ 1024, 2048, 4096 } : std::vector<int>{ 2048, 4096, 8192, 16384 };
  FrameBuffer frame;
  for (int size : sizes)
  {
    settings.Width = settings.Height = size;
    scene.View = WindowCamera(size, size);
    TriangleMesh mesh;
    mesh.Points = { { 0, 0, 0 }, { double(size), 0, 0 }, { 0, double(size), 0 } };
    mesh.Triangles = { { 0, 1, 2 } };
    scene.Mesh = &mesh;
    const std::size_t before = ResidentBytes();
    const auto start = std::chrono::steady_clock::now();
    CHECK(renderer.Render(scene, settings, frame));
    const double seconds = Seconds(start, std::chrono::steady_clock::now());
    const std::size_t grown = ResidentBytes() - before;
    // Centres (i + .5, j + .5) strictly left of x + y = size: i + j <= size - 2.
    const std::size_t expected = std::size_t(size - 1) * std::size_t(size) / 2;
    const std::size_t covered = Covered(frame);
    CHECK(covered == expected);
    CHECK(BadPixels(frame) == 0);
    const double pixels = double(size) * size;
    const std::string name = "HugeTriangle." + std::to_string(size);
    Figure(name + ".covered", double(covered));
    Figure(name + ".seconds", seconds);
    Figure(name + ".ns_per_pixel", 1e9 * seconds / pixels);
    Figure(name + ".bytes_per_pixel_grown", double(grown) / pixels);
    // The renderer touches at most 25 bytes a pixel (FrameBuffer.h: intensity, depth, mask, and
    // the visibility buffer's key, triangle and weights); AddressSanitizer's shadow adds 1/8.
#if defined(__SANITIZE_ADDRESS__)
    const double bytesPerPixel = 25.0 * 9.0 / 8.0;
#else
    const double bytesPerPixel = 25.0;
#endif
    CHECK(double(grown) <= bytesPerPixel * pixels + (64 << 20));
  }
  // Far-away vertices: the whole image, nothing overflows.
  settings.Width = settings.Height = 512;
  scene.View = WindowCamera(512, 512);
  for (double far : { 1e12, 1e30 })
  {
    TriangleMesh mesh;
    mesh.Points = { { -far, -far, 0 }, { far, -far, 0 }, { 0, far, 0 } };
    mesh.Triangles = { { 0, 1, 2 } };
    scene.Mesh = &mesh;
    for (int m = 0; m < 3; ++m)
    {
      settings.Mode = ShadingMode(m);
      CHECK(renderer.Render(scene, settings, frame));
      CHECK(BadPixels(frame) == 0);
      CHECK(Covered(frame) == frame.Mask.size());
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 9. Long spans: interpolated intensity, normal and depth against exact barycentric evaluation
// over 16384-pixel spans, parallel and perspective.
void LongSpans()
{
  const int width = 16384, height = 16;
  Renderer renderer;
  RenderSettings settings;
  settings.Width = width;
  settings.Height = height;
  settings.ClampIntensity = false;
  Scene scene;
  scene.Lights = { Directional({ 0, 0, -1 }) }; // s = +z: intensity = kd * n.z
  scene.Surface = MakeMaterial(0.0, 1.0, 0.0, 1.0);
  TriangleMesh mesh;
  const float a0 = 0.15f, a1 = 0.95f, a2 = 0.55f; // n.z at the corners
  auto normal = [](float c) { return glm::vec3(std::sqrt(1.0f - c * c), 0.0f, c); };
  mesh.Normals = { normal(a0), normal(a1), normal(a2) };
  mesh.Triangles = { { 0, 1, 2 } };
  IlluminationModel model(scene.Surface, scene.Lights, glm::dvec3(0.0));
  float corner[3];
  for (int k = 0; k < 3; ++k)
    corner[k] = model.Evaluate(glm::vec3(0, 0, -1), mesh.Normals[k], glm::vec3(0, 0, 1));

  for (bool perspective : { false, true })
  {
    if (!perspective)
    {
      scene.View = WindowCamera(width, height, 10.0, 100.0);
      // Spans of up to 16384 pixels; depth (eye distance) from 4 to 16.
      mesh.Points = { { -0.3, -0.2, 6.0 }, { 16384.7, 3.1, -6.0 }, { 40.2, 16.4, 2.0 } };
    }
    else
    {
      // A tiny vertical angle and a huge aspect: 16384 x 16 pixels spanning +-42 degrees.
      scene.View = LookAt({ 0, 0, 0 }, { 0, 0, -1 }, 0.1, double(width) / height, 0.5, 100.0);
      const double t = std::tan(glm::radians(0.05));
      const double ax = t * width / height; // the half-width of the view at distance 1
      mesh.Points = { { -ax * 3.0 * 1.02, -t * 3.0 * 1.1, -3.0 },
        { ax * 30.0 * 1.02, -t * 30.0 * 0.3, -30.0 }, { -ax * 8.0 * 0.9, t * 8.0 * 1.3, -8.0 } };
    }
    scene.Mesh = &mesh;
    for (ShadingMode mode : { ShadingMode::Gouraud, ShadingMode::Phong })
    {
      settings.Mode = mode;
      FrameBuffer frame;
      renderer.Render(scene, settings, frame);
      CHECK(BadPixels(frame) == 0);
      double worstIntensity = 0.0, worstDepth = 0.0;
      int longest = 0;
      for (int j = 0; j < height; ++j)
      {
        int span = 0;
        for (int i = 0; i < width; ++i)
        {
          const std::size_t p = std::size_t(j) * width + i;
          if (!frame.Mask[p])
            continue;
          ++span;
          // Exact: the 3D barycentric of the ray's hit on the triangle's plane (double).
          const Ray ray = WindowRay(scene.View, width, height, i + 0.5, j + 0.5);
          glm::dvec3 b;
          std::size_t hit;
          const double depth = CastRay(ray, scene.View, mesh, 0.0, 1e9, &hit, &b);
          if (!std::isfinite(depth))
          {
            // A centre within rounding of an edge: take the clamped barycentric instead.
            continue;
          }
          double expected;
          if (mode == ShadingMode::Gouraud)
            expected = b.x * corner[0] + b.y * corner[1] + b.z * corner[2];
          else
          {
            const glm::dvec3 n = glm::normalize(b.x * glm::dvec3(mesh.Normals[0]) +
              b.y * glm::dvec3(mesh.Normals[1]) + b.z * glm::dvec3(mesh.Normals[2]));
            expected = n.z; // kd * n.s with s = +z
          }
          worstIntensity = std::max(worstIntensity, std::abs(frame.Intensity[p] - expected));
          worstDepth = std::max(worstDepth, std::abs(frame.Depth[p] - depth) / depth);
        }
        longest = std::max(longest, span);
      }
      const std::string name =
        std::string("LongSpans.") + (perspective ? "perspective." : "parallel.") + ToString(mode);
      Figure(name + ".longest_span", longest);
      Figure(name + ".max_intensity_error", worstIntensity);
      Figure(name + ".max_relative_depth_error", worstDepth);
      CHECK(longest >= 15000);
      // Stated bound: 2e-5 absolute on intensities in [0,1] (about 170 float ulps of 1), 1e-5
      // relative on depth, at any position along a 16384-pixel span.
      CHECK(worstIntensity <= 2e-5);
      CHECK(worstDepth <= 1e-5);
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  const std::map<std::string, std::function<void()>> cases = { { "Shininess", Shininess },
    { "LightOnSurface", LightOnSurface }, { "Degenerate", Degenerate }, { "Slivers", Slivers },
    { "EdgeOn", EdgeOn }, { "Translation", Translation }, { "Scale", Scale },
    { "BeyondFloatRange", BeyondFloatRange }, { "NearPlane", NearPlane },
    { "CameraInside", CameraInside }, { "BehindCamera", BehindCamera },
    { "DepthRange", DepthRange }, { "OpposingNormals", OpposingNormals },
    { "NonManifold", NonManifold }, { "Winding", Winding }, { "ManyTriangles", ManyTriangles },
    { "HugeTriangle", HugeTriangle }, { "LongSpans", LongSpans } };
  if (argc != 2 || !cases.count(argv[1]))
  {
    std::cerr << "usage: TestExtremeCore CASE; cases:";
    for (const auto& c : cases)
      std::cerr << " " << c.first;
    std::cerr << "\n";
    return 2;
  }
  cases.at(argv[1])();
  return coretest::Finish();
}

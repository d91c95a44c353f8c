// The Accuracy.* tests: the analytic reference's solvers checked against sampled points, the
// reference checked against a huge tessellation (and shown to catch a half-pixel error), the
// measured convergence orders against theory, the methods' ranking on highlight scenes, and
// VTK's OpenGL mapper against the same reference.
//
//   TestAccuracy quartic | wave | reference [--shift S] | orders [--flat-theory X] | ranking | vtk
#include "AccuracySweep.h"
#include "Polynomial.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>

using namespace scanshade;
using namespace scanshade::accuracy;

namespace
{

int failures = 0;

void Check(bool condition, const std::string& what)
{
  std::cout << (condition ? "  ok    " : "  FAIL  ") << what << "\n";
  if (!condition)
  {
    ++failures;
  }
}

std::string Format(double value)
{
  std::ostringstream out;
  out << std::setprecision(3) << value;
  return out.str();
}

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
int TestQuartic()
{
  // Polynomials with known roots, from their factors.
  auto expand = [](std::vector<double> roots, double* c)
  {
    c[0] = 1.0;
    int degree = 0;
    for (double r : roots)
    {
      c[degree + 1] = 0.0;
      for (int k = degree + 1; k >= 1; --k)
      {
        c[k] = c[k - 1] - r * c[k];
      }
      c[0] = -r * c[0];
      ++degree;
    }
  };
  {
    double c[5], roots[4];
    expand({ 1.0, 2.0, 3.0, 4.0 }, c);
    const int n = RealRootsInInterval(c, 4, 0.0, 5.0, roots);
    bool close = n == 4;
    for (int k = 0; close && k < 4; ++k)
    {
      close = std::abs(roots[k] - (k + 1)) < 1e-12;
    }
    Check(close, "four simple roots 1, 2, 3, 4 found to 1e-12");
    Check(RealRootsInInterval(c, 4, 2.5, 3.5, roots) == 1 && std::abs(roots[0] - 3.0) < 1e-12,
      "only the root inside [2.5, 3.5]");
    expand({ 1.0, 1.0 + 1e-6, -2.0, 3.0 }, c);
    const int clustered = RealRootsInInterval(c, 4, -5.0, 5.0, roots);
    Check(clustered == 4 && std::abs(roots[1] - 1.0) < 1e-9 && std::abs(roots[2] - 1.000001) < 1e-9,
      "a pair of roots 1e-6 apart is resolved");
    expand({ 1.0, 1.0, 2.0, 3.0 }, c);
    const int doubled = RealRootsInInterval(c, 4, 0.0, 5.0, roots);
    Check(
      doubled >= 3 && std::abs(roots[0] - 1.0) < 1e-7, "a double root (grazing ray) is reported");
    const double none[5] = { 2.0, 0.0, 3.0, 0.0, 1.0 }; // (x^2 + 1)(x^2 + 2)
    Check(RealRootsInInterval(none, 4, -10.0, 10.0, roots) == 0, "no real root, none reported");
  }

  // The torus against sampled surface points.
  const Torus torus{ { 0.3, -0.2, 0.1 }, 1.0, 0.4 };
  std::mt19937_64 random(6);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  auto randomUnit = [&]()
  {
    const double z = 2.0 * uniform(random) - 1.0, phi = 2.0 * kPi * uniform(random);
    const double s = std::sqrt(1.0 - z * z);
    return glm::dvec3(s * std::cos(phi), s * std::sin(phi), z);
  };
  int found = 0, residualOk = 0, firstOk = 0, countOk = 0, samples = 20000;
  double worst = 0.0;
  for (int k = 0; k < samples; ++k)
  {
    const double u = 2.0 * kPi * uniform(random), v = 2.0 * kPi * uniform(random);
    const glm::dvec3 p = torus.Position(u, v);
    const glm::dvec3 o = torus.Centre + (3.0 + 5.0 * uniform(random)) * randomUnit();
    const Ray ray{ o, glm::normalize(p - o) };
    const double expected = glm::length(p - o);
    double t[4];
    const int n = torus.IntersectAll(ray, 1e9, t);
    double nearest = 1e9;
    bool residuals = true;
    for (int r = 0; r < n; ++r)
    {
      nearest = std::min(nearest, std::abs(t[r] - expected));
      const glm::dvec3 q = ray.Origin + t[r] * ray.Direction;
      // f's gradient is ~ 8 R^2 r: the residual, over it, is the distance from the surface.
      residuals = residuals && std::abs(torus.Implicit(q)) < 1e-10 * 8.0 * 0.4;
    }
    worst = std::max(worst, nearest);
    found += nearest < 1e-9 ? 1 : 0;
    residualOk += residuals ? 1 : 0;
    SurfaceHit hit;
    firstOk += torus.Intersect(ray, hit) && hit.T <= expected + 1e-9 ? 1 : 0;
    // The number of crossings by dense sampling of the implicit function along the ray.
    int crossings = 0;
    const double length = expected + 4.0;
    double previous = torus.Implicit(ray.Origin);
    for (int s = 1; s <= 20000; ++s)
    {
      const double value = torus.Implicit(ray.Origin + (length * s / 20000) * ray.Direction);
      crossings += (value < 0.0) != (previous < 0.0) ? 1 : 0;
      previous = value;
    }
    countOk += crossings == n ? 1 : 0;
  }
  Check(found == samples,
    "torus: the sampled point's distance is among the roots for " + std::to_string(found) + "/" +
      std::to_string(samples) + " rays (worst " + Format(worst) + ")");
  Check(residualOk == samples, "torus: every root lies on the surface to 1e-10");
  Check(firstOk == samples, "torus: the first hit is never beyond the sampled point");
  Check(countOk >= samples - samples / 1000,
    "torus: root count equals dense sampling's sign changes for " + std::to_string(countOk) + "/" +
      std::to_string(samples) + " rays (misses only where the sampling steps over a pair)");

  // Grazing rays: tangent at a point of the outer (convex) half, and moved 1e-6 into the tube,
  // where the two hits are 2 sqrt(2 rho 1e-6) ~ 2e-3 apart.
  int tangentFound = 0, tangentConsistent = 0, nearTangentFound = 0, grazing = 2000;
  for (int k = 0; k < grazing; ++k)
  {
    const double u = 2.0 * kPi * uniform(random), v = (uniform(random) - 0.5) * 0.8 * kPi;
    const glm::dvec3 p = torus.Position(u, v);
    const glm::dvec3 n = torus.Normal(u, v);
    glm::dvec3 tangent = glm::normalize(glm::cross(n, randomUnit()));
    const Ray ray{ p - 3.0 * tangent, tangent };
    double t[4];
    int count = torus.IntersectAll(ray, 1e9, t);
    bool hit = false;
    for (int r = 0; r < count; ++r)
    {
      hit = hit || std::abs(t[r] - 3.0) < 1e-5;
    }
    // Without a root, the ray must pass the surface within rounding (either side): the ray
    // built from p, n and the tangent is itself tangent only to within ~1e-16.
    const double distance = torus.Implicit(ray.Origin + 3.0 * ray.Direction) / (8.0 * 0.4);
    tangentFound += hit ? 1 : 0;
    tangentConsistent += hit || std::abs(distance) < 1e-12 ? 1 : 0;
    const Ray inside{ ray.Origin - 1e-6 * n, tangent };
    count = torus.IntersectAll(inside, 1e9, t);
    int close = 0;
    for (int r = 0; r < count; ++r)
    {
      close += std::abs(t[r] - 3.0) < 5e-3 ? 1 : 0;
    }
    nearTangentFound += close >= 2 ? 1 : 0;
  }
  Check(nearTangentFound == grazing,
    "torus: both hits of a ray 1e-6 inside a tangent found for " +
      std::to_string(nearTangentFound) + "/" + std::to_string(grazing));
  Check(tangentConsistent == grazing && tangentFound >= grazing * 3 / 4,
    "torus: an exactly tangent ray touches (double root) for " + std::to_string(tangentFound) +
      "/" + std::to_string(grazing) + ", the others miss by rounding only");
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}

// ---------------------------------------------------------------------------------------------
int TestWave()
{
  const WavePlane wave;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int samples = 5000, onSurface = 0, notBeyond = 0, matches = 0, noEarlier = 0, visible = 0;
  for (int k = 0; k < samples; ++k)
  {
    const double u = (2.0 * uniform(random) - 1.0) * 0.95, v = (2.0 * uniform(random) - 1.0) * 0.95;
    const glm::dvec3 p = wave.Position(u, v);
    // From above, at elevations of 15 to 90 degrees.
    const double elevation = (15.0 + 75.0 * uniform(random)) * kPi / 180.0;
    const double azimuth = 2.0 * kPi * uniform(random);
    const glm::dvec3 towardsEye(std::cos(elevation) * std::cos(azimuth),
      std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
    const glm::dvec3 o = p + (1.0 + 3.0 * uniform(random)) * towardsEye;
    const Ray ray{ o, -towardsEye };
    const double expected = glm::length(p - o);
    SurfaceHit hit;
    if (!wave.Intersect(ray, hit))
    {
      continue; // its first crossing left the patch
    }
    onSurface += std::abs(hit.Point.z - wave.Height(hit.Point.x)) < 1e-12 ? 1 : 0;
    notBeyond += hit.T <= expected + 1e-9 ? 1 : 0;
    // Dense sampling: the first sign change of z - h(x) along the ray.
    double first = -1.0;
    double previous = o.z - wave.Height(o.x);
    for (int s = 1; s <= 40000 && first < 0.0; ++s)
    {
      const double t = (expected + 0.01) * s / 40000;
      const glm::dvec3 q = o + t * ray.Direction;
      const double value = q.z - wave.Height(q.x);
      // A crossing counts only over the patch: the wave has no surface outside it.
      if ((value < 0.0) != (previous < 0.0) && std::abs(q.x) <= wave.HalfSize &&
        std::abs(q.y) <= wave.HalfSize)
      {
        first = t;
      }
      previous = value;
    }
    noEarlier += first >= hit.T - 1e-3 ? 1 : 0;

    if (first > expected - 1e-3)
    {
      ++visible; // the sampled point is the first crossing: the march must land on it
      matches += std::abs(hit.T - expected) < 1e-9 ? 1 : 0;
    }
  }
  Check(onSurface == notBeyond && onSurface > samples * 9 / 10,
    "wave: " + std::to_string(onSurface) + " hits on the surface to 1e-12");
  Check(notBeyond == onSurface, "wave: no hit beyond the sampled point");
  Check(noEarlier == onSurface, "wave: dense sampling finds no earlier crossing than the march");
  Check(matches == visible && visible > samples / 2,
    "wave: visible sampled points found to 1e-9: " + std::to_string(matches) + "/" +
      std::to_string(visible));
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}

// ---------------------------------------------------------------------------------------------
ErrorStats RenderAndCompare(const ShapeCase& shape, int level, ShadingMode mode, double shininess,
  int lights, double shift, CoreHarness& core)
{
  const int w = 640, h = 480;
  const Camera camera = MakeCamera(shape.View, w, h);
  const ReferenceGeometry geometry = TraceReference(shape, camera, w, h, shift);
  const std::vector<float> reference =
    ShadeReference(geometry, camera, BenchmarkMaterial(shininess), shape.Lights(lights));
  const ParametricMesh mesh = shape.MakeMesh(level);
  Scene scene;
  scene.Mesh = &mesh.Mesh;
  scene.View = camera;
  scene.Lights = shape.Lights(lights);
  scene.Surface = BenchmarkMaterial(shininess);
  RenderSettings settings;
  settings.Width = w;
  settings.Height = h;
  settings.Mode = mode;
  core.Render(scene, settings, 0);
  const std::vector<std::int32_t> noLabels(geometry.Mask.size(), -1);
  return CompareToReference(core.GetFrame().Intensity.data(), core.GetFrame().Mask.data(),
    reference, geometry.Mask, noLabels, w, h);
}

int TestReference(double shift)
{
  // A huge tessellation rendered with Phong shading must converge to the reference: the bounds
  // are 5 to 10 times what the converged renderer shows (sphere m = 1024, 4.2M triangles: 5e-7
  // interior RMS, 6e-6 in the silhouette band; torus m = 512, 1M triangles: 6e-6 and 5e-5) and
  // far below what a half-pixel error in the reference's pixel convention produces (1e-3 to
  // 4e-3): Accuracy.ReferenceDetectsHalfPixelShift runs this with --shift 0.5 and must fail.
  CoreHarness core(2);
  struct Case
  {
    ShapeKind Kind;
    int Level;
    double RmsBound, MaxBound, SilhouetteBound;
  };
  for (const Case& c : { Case{ ShapeKind::Sphere, 1024, 5e-6, 5e-5, 5e-5 },
         Case{ ShapeKind::Torus, 512, 3e-5, 3e-4, 3e-4 } })
  {
    const ShapeCase shape = MakeShapeCase(c.Kind);
    const ErrorStats e = RenderAndCompare(shape, c.Level, ShadingMode::Phong, 30.0, 1, shift, core);
    const std::string name = shape.Name + " m=" + std::to_string(c.Level) + " Phong: ";
    Check(e.RmsInterior < c.RmsBound,
      name + "interior RMS " + Format(e.RmsInterior) + " < " + Format(c.RmsBound));
    Check(e.MaxInterior < c.MaxBound,
      name + "interior max " + Format(e.MaxInterior) + " < " + Format(c.MaxBound));
    Check(e.RmsSilhouette < c.SilhouetteBound,
      name + "silhouette RMS " + Format(e.RmsSilhouette) + " < " + Format(c.SilhouetteBound));
    Check(e.MaskMismatch * 1000 < e.ReferencePixels,
      name + std::to_string(e.MaskMismatch) + " pixels covered by one image only, < 0.1% of " +
        std::to_string(e.ReferencePixels));
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}

// ---------------------------------------------------------------------------------------------
int TestOrders(double flatTheory)
{
  // The reduced sweep: sphere, torus and wave, m = 32 .. 256 (4k to 260k triangles), t = 5 and
  // 30, one light, perspective-correct; slopes fitted over all four levels. Theory, within 0.08:
  //   flat -1/2; Phong -1;
  //   Gouraud between -1 (where the intensity is smooth) and -3/4: across the terminator the
  //   model's max(n.s, 0) has a kink, which linear interpolation misses by O(h) in a band O(h)
  //   wide, an O(h^1.5) contribution to the RMS (slope -3/4) that dominates as h -> 0. The wave
  //   has no terminator in view (-1.0 measured); the sphere and torus do (-0.86 to -0.93).
  // t = 200 is left out: its highlight (half width ~ 0.1 rad) is not resolved by Gouraud until
  // m ~ 512, so its slope over this range is pre-asymptotic (see Results/accuracy.md).
  SweepOptions options;
  options.Shapes = { ShapeKind::Sphere, ShapeKind::Torus, ShapeKind::Wave };
  options.Levels = { 32, 64, 128, 256 };
  options.Shininess = { 5.0, 30.0 };
  options.LightCounts = { 1 };
  options.Methods = { { false, ShadingMode::Flat, Interpolation::PerspectiveCorrect },
    { false, ShadingMode::Gouraud, Interpolation::PerspectiveCorrect },
    { false, ShadingMode::Phong, Interpolation::PerspectiveCorrect } };
  options.Repeats = 1;
  options.Quiet = true;
  const std::vector<SweepRow> rows = RunSweep(options, std::cout);
  for (const OrderFit& fit : FitOrders(rows, 4))
  {
    const bool flat = fit.Method == "flat";
    const bool gouraud = fit.Method.find("gouraud") != std::string::npos;
    const double tolerance = 0.08;
    const double low = (flat ? flatTheory : -1.0) - tolerance;
    const double high = (flat ? flatTheory : gouraud ? -0.75 : -1.0) + tolerance;
    std::ostringstream what;
    what << fit.Shape << " t=" << std::setw(3) << fit.Shininess << " " << std::left << std::setw(20)
         << fit.Method << " slope " << std::fixed << std::setprecision(3) << fit.Interior << " in ["
         << low << ", " << high << "]";
    Check(fit.Interior >= low && fit.Interior <= high, what.str());
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}

// ---------------------------------------------------------------------------------------------
int TestRanking()
{
  // On the highlight scenes (t = 30 and 200, one and two lights, all three shapes, coarse to
  // medium tessellations): Phong's interior RMS is below Gouraud's, and flat's above both, for
  // either interpolation.
  SweepOptions options;
  options.Levels = { 8, 16, 32, 64 };
  options.Shininess = { 30.0, 200.0 };
  options.LightCounts = { 1, 2 };
  options.Repeats = 1;
  options.Quiet = true;
  const std::vector<SweepRow> rows = RunSweep(options, std::cout);
  auto find = [&](const SweepRow& like, const std::string& method) -> const SweepRow*
  {
    for (const SweepRow& r : rows)
    {
      if (r.Shape == like.Shape && r.Lights == like.Lights && r.Shininess == like.Shininess &&
        r.Level == like.Level && r.How.Name() == method)
      {
        return &r;
      }
    }
    return nullptr;
  };
  int phongBelow = 0, flatAbove = 0, compared = 0;
  for (const SweepRow& r : rows)
  {
    if (r.How.Name() != "flat")
    {
      continue;
    }
    for (const char* interpolation : { "perspective", "screen" })
    {
      const SweepRow* gouraud = find(r, std::string("gouraud-") + interpolation);
      const SweepRow* phong = find(r, std::string("phong-") + interpolation);
      ++compared;
      const bool ranked = phong->Errors.RmsInterior < gouraud->Errors.RmsInterior;
      const bool flatWorst = r.Errors.RmsInterior > gouraud->Errors.RmsInterior &&
        r.Errors.RmsInterior > phong->Errors.RmsInterior;
      phongBelow += ranked ? 1 : 0;
      flatAbove += flatWorst ? 1 : 0;
      if (!ranked || !flatWorst)
      {
        std::cout << "  " << r.Shape << " L" << r.Lights << " t=" << r.Shininess << " m=" << r.Level
                  << " " << interpolation << ": flat " << r.Errors.RmsInterior << ", Gouraud "
                  << gouraud->Errors.RmsInterior << ", Phong " << phong->Errors.RmsInterior << "\n";
      }
    }
  }
  Check(phongBelow == compared,
    "Phong below Gouraud in " + std::to_string(phongBelow) + "/" + std::to_string(compared) +
      " highlight configurations");
  Check(flatAbove == compared,
    "flat above both in " + std::to_string(flatAbove) + "/" + std::to_string(compared));
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}

// ---------------------------------------------------------------------------------------------
int TestVtk()
{
  if (!VtkOpenGLHarness::Available())
  {
    std::cout << "no X display (run under xvfb-run)\n";
    return EXIT_FAILURE;
  }
  // VTK's OpenGL mapper, an independent renderer, agrees with the reference to its 8-bit floor
  // (uniform quantisation alone gives RMS 1/(255 sqrt 12) = 1.13e-3) at a fine tessellation:
  // the reference's camera, pixel centres and illumination model are VTK's. And VTK's Gouraud is
  // its Phong: it lights every pixel.
  SweepOptions options;
  options.Shapes = { ShapeKind::Sphere, ShapeKind::Torus, ShapeKind::Wave };
  options.Levels = { 128 };
  options.Shininess = { 30.0 };
  options.LightCounts = { 2 };
  options.Methods = VtkMethods();
  options.Repeats = 1;
  options.Quiet = true;
  const std::vector<SweepRow> rows = RunSweep(options, std::cout);
  Check(rows.size() == 9, "VTK rendered " + std::to_string(rows.size()) + " of 9 configurations");
  for (const SweepRow& r : rows)
  {
    const std::string name = r.Shape + " " + r.How.Name() + " m=128: ";
    if (r.How.Mode == ShadingMode::Flat)
    {
      Check(r.Errors.RmsInterior > 2e-3,
        name + "flat RMS " + Format(r.Errors.RmsInterior) + " above the 8-bit floor (facets show)");
      continue;
    }
    Check(r.Errors.RmsInterior < 1.4e-3 && r.Errors.RmsInterior > 0.9e-3,
      name + "interior RMS " + Format(r.Errors.RmsInterior) + " in [0.9e-3, 1.4e-3]");
    Check(r.Errors.MaxInterior < 4e-3, name + "interior max " + Format(r.Errors.MaxInterior));
    Check(r.Errors.MaskMismatch * 500 < r.Errors.ReferencePixels,
      name + std::to_string(r.Errors.MaskMismatch) + " mismatched pixels < 0.2%");
  }
  for (const SweepRow& g : rows)
  {
    for (const SweepRow& p : rows)
    {
      if (g.Shape == p.Shape && g.How.Mode == ShadingMode::Gouraud &&
        p.How.Mode == ShadingMode::Phong)
      {
        Check(g.Errors.RmsInterior == p.Errors.RmsInterior,
          g.Shape + ": VTK's Gouraud error equals its Phong error (" +
            Format(g.Errors.RmsInterior) + ")");
      }
    }
  }
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}

} // namespace

int main(int argc, char* argv[])
{
  const std::string command = argc > 1 ? argv[1] : "";
  double option = 0.0;
  bool hasOption = false;
  if (argc > 3)
  {
    option = std::atof(argv[3]);
    hasOption = true;
  }
  int result = EXIT_FAILURE;
  if (command == "quartic")
  {
    result = TestQuartic();
  }
  else if (command == "wave")
  {
    result = TestWave();
  }
  else if (command == "reference")
  {
    result = TestReference(hasOption ? option : 0.0);
  }
  else if (command == "orders")
  {
    result = TestOrders(hasOption ? option : -0.5);
  }
  else if (command == "ranking")
  {
    result = TestRanking();
  }
  else if (command == "vtk")
  {
    result = TestVtk();
  }
  else
  {
    std::cerr << "usage: TestAccuracy quartic|wave|reference [--shift S]|orders [--flat-theory X]|"
                 "ranking|vtk\n";
    return 2;
  }
  std::cout << (failures ? std::to_string(failures) + " check(s) failed" : "all checks passed")
            << "\n";
  return result;
}

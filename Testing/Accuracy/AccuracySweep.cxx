#include "AccuracySweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <ostream>
#include <tuple>

namespace scanshade
{
namespace accuracy
{

std::string Method::Name() const
{
  if (this->Vtk)
  {
    return std::string("vtk-") + ToString(this->Mode);
  }
  if (this->Mode == ShadingMode::Flat)
  {
    return "flat";
  }
  return std::string(ToString(this->Mode)) + "-" + ToString(this->Interpolate);
}

std::vector<Method> ScanShadeMethods()
{
  return {
    { false, ShadingMode::Flat, Interpolation::PerspectiveCorrect },
    { false, ShadingMode::Gouraud, Interpolation::PerspectiveCorrect },
    { false, ShadingMode::Gouraud, Interpolation::ScreenSpace },
    { false, ShadingMode::Phong, Interpolation::PerspectiveCorrect },
    { false, ShadingMode::Phong, Interpolation::ScreenSpace },
  };
}

std::vector<Method> VtkMethods()
{
  return {
    { true, ShadingMode::Flat, Interpolation::PerspectiveCorrect },
    { true, ShadingMode::Gouraud, Interpolation::PerspectiveCorrect },
    { true, ShadingMode::Phong, Interpolation::PerspectiveCorrect },
  };
}

std::string TheoreticalSlope(const std::string& method)
{
  if (method.find("flat") != std::string::npos)
  {
    return "-0.50";
  }
  if (method.find("gouraud") != std::string::npos && method.find("vtk") == std::string::npos)
  {
    return "-1.00..-0.75";
  }
  return "-1.00";
}

std::vector<SweepRow> RunSweep(const SweepOptions& options, std::ostream& log)
{
  using Clock = std::chrono::steady_clock;
  std::vector<SweepRow> rows;
  CoreHarness core(options.Threads);
  const bool wantVtk = std::any_of(
    options.Methods.begin(), options.Methods.end(), [](const Method& m) { return m.Vtk; });
  std::unique_ptr<VtkOpenGLHarness> vtk;
  if (wantVtk)
  {
    if (VtkOpenGLHarness::Available())
    {
      vtk.reset(new VtkOpenGLHarness);
      vtk->SetSize(options.Width, options.Height);
    }
    else
    {
      log << "note: no X display: VTK's OpenGL mapper is skipped (run under xvfb-run -a)\n";
    }
  }
  const int w = options.Width, h = options.Height;
  std::vector<float> vtkIntensity;
  std::vector<std::uint8_t> vtkMask;

  for (ShapeKind kind : options.Shapes)
  {
    const ShapeCase shape = MakeShapeCase(kind);
    const Camera camera = MakeCamera(shape.View, w, h);
    const Clock::time_point traceStart = Clock::now();
    const ReferenceGeometry geometry = TraceReference(shape, camera, w, h, 0.0, options.Threads);
    // The reference images of every lighting, keyed by (lights, shininess).
    std::map<std::pair<int, double>, std::vector<float>> references;
    for (int lights : options.LightCounts)
    {
      for (double t : options.Shininess)
      {
        references[{ lights, t }] =
          ShadeReference(geometry, camera, BenchmarkMaterial(t), shape.Lights(lights));
      }
    }
    if (!options.Quiet)
    {
      log << shape.Name << ": reference traced and shaded in " << std::fixed << std::setprecision(0)
          << std::chrono::duration<double, std::milli>(Clock::now() - traceStart).count()
          << " ms\n";
    }
    for (int level : options.Levels)
    {
      const ParametricMesh mesh = shape.MakeMesh(level);
      const std::vector<std::int32_t> labels = CastLabels(geometry, mesh, options.Threads);
      if (vtk)
      {
        vtk->SetMesh(mesh.Mesh);
      }
      for (const Method& method : options.Methods)
      {
        if (method.Vtk && !vtk)
        {
          continue;
        }
        for (int lights : options.LightCounts)
        {
          for (double t : options.Shininess)
          {
            const std::vector<Light> lightList = shape.Lights(lights);
            const Material material = BenchmarkMaterial(t);
            const std::vector<float>& reference = references[{ lights, t }];
            SweepRow row;
            row.Shape = shape.Name;
            row.Lights = lights;
            row.Shininess = t;
            row.How = method;
            row.Level = level;
            row.Triangles = mesh.Mesh.Triangles.size();
            // Fast renders are the noisiest (and decide the headline): three times the repeats
            // below 20 ms; slow ones fewer, at least 3, within the time budget.
            int repeats = options.Repeats;
            if (!rows.empty() && rows.back().Level == level && rows.back().How.Vtk == method.Vtk)
            {
              const double previous = rows.back().Time.MedianMs;
              if (previous < 20.0)
              {
                repeats = 3 * options.Repeats;
              }
              else if (previous * options.Repeats > options.TimeBudgetMs)
              {
                repeats =
                  std::min(options.Repeats, std::max(3, int(options.TimeBudgetMs / previous)));
              }
            }
            if (method.Vtk)
            {
              vtk->SetScene(shape.View, lightList, material, method.Mode);
              row.Time = vtk->Render(repeats, vtkIntensity, vtkMask);
              row.Errors = CompareToReference(
                vtkIntensity.data(), vtkMask.data(), reference, geometry.Mask, labels, w, h);
            }
            else
            {
              Scene scene;
              scene.Mesh = &mesh.Mesh;
              scene.View = camera;
              scene.Lights = lightList;
              scene.Surface = material;
              RenderSettings settings;
              settings.Width = w;
              settings.Height = h;
              settings.Mode = method.Mode;
              settings.Interpolate = method.Interpolate;
              row.Time = core.Render(scene, settings, repeats);
              const FrameBuffer& frame = core.GetFrame();
              row.Errors = CompareToReference(
                frame.Intensity.data(), frame.Mask.data(), reference, geometry.Mask, labels, w, h);
            }
            if (!options.Quiet)
            {
              log << std::left << std::setw(7) << row.Shape << " m=" << std::setw(4) << level
                  << std::right << std::setw(8) << row.Triangles << " tri  " << std::left
                  << std::setw(18) << method.Name() << " L" << lights << " t=" << std::setw(4)
                  << std::defaultfloat << t << std::right << std::fixed << std::setprecision(2)
                  << std::setw(9) << row.Time.MedianMs << " ms  rms " << std::scientific
                  << std::setprecision(3) << row.Errors.RmsInterior << "  max "
                  << row.Errors.MaxInterior << "  sil " << row.Errors.RmsSilhouette << "  mach "
                  << std::fixed << std::setprecision(3) << row.Errors.MachMax << "\n";
            }
            rows.push_back(row);
          }
        }
      }
    }
  }
  return rows;
}

void MarkParetoFront(std::vector<SweepRow>& rows)
{
  for (SweepRow& a : rows)
  {
    a.Pareto = true;
    for (const SweepRow& b : rows)
    {
      if (&a == &b || a.Shape != b.Shape || a.Lights != b.Lights || a.Shininess != b.Shininess)
      {
        continue;
      }
      const bool noWorse =
        b.Time.MedianMs <= a.Time.MedianMs && b.Errors.RmsInterior <= a.Errors.RmsInterior;
      const bool better =
        b.Time.MedianMs < a.Time.MedianMs || b.Errors.RmsInterior < a.Errors.RmsInterior;
      if (noWorse && better)
      {
        a.Pareto = false;
        break;
      }
    }
  }
}

double LogLogSlope(const std::vector<double>& x, const std::vector<double>& y)
{
  const std::size_t n = std::min(x.size(), y.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t used = 0;
  for (std::size_t k = 0; k < n; ++k)
  {
    if (!(x[k] > 0.0) || !(y[k] > 0.0))
    {
      continue;
    }
    const double lx = std::log(x[k]), ly = std::log(y[k]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
    ++used;
  }
  if (used < 2)
  {
    return 0.0;
  }
  const double denominator = used * sxx - sx * sx;
  return denominator != 0.0 ? (used * sxy - sx * sy) / denominator : 0.0;
}

std::vector<OrderFit> FitOrders(const std::vector<SweepRow>& rows, int fitLevels)
{
  using Key = std::tuple<std::string, int, double, std::string>;
  std::map<Key, std::vector<const SweepRow*>> groups;
  std::vector<Key> order;
  for (const SweepRow& row : rows)
  {
    const Key key{ row.Shape, row.Lights, row.Shininess, row.How.Name() };
    if (!groups.count(key))
    {
      order.push_back(key);
    }
    groups[key].push_back(&row);
  }
  std::vector<OrderFit> fits;
  for (const Key& key : order)
  {
    std::vector<const SweepRow*> group = groups[key];
    std::sort(group.begin(), group.end(),
      [](const SweepRow* a, const SweepRow* b) { return a->Level < b->Level; });
    if (group.front()->How.Vtk)
    {
      // VTK's 8-bit output has a floor (RMS ~1.1e-3 from quantisation alone): fit only the
      // levels clearly above it.
      group.erase(std::remove_if(group.begin(), group.end(),
                    [](const SweepRow* r) { return r->Errors.RmsInterior < kVtkFitAbove; }),
        group.end());
    }
    if (group.empty())
    {
      continue;
    }
    const std::size_t first = group.size() > std::size_t(fitLevels) ? group.size() - fitLevels : 0;
    OrderFit fit;
    std::tie(fit.Shape, fit.Lights, fit.Shininess, fit.Method) = key;
    std::vector<double> n, interior, silhouette;
    for (std::size_t k = first; k < group.size(); ++k)
    {
      fit.Levels.push_back(group[k]->Level);
      n.push_back(double(group[k]->Triangles));
      interior.push_back(group[k]->Errors.RmsInterior);
      silhouette.push_back(group[k]->Errors.RmsSilhouette);
    }
    fit.Interior = LogLogSlope(n, interior);
    fit.Silhouette = LogLogSlope(n, silhouette);
    fits.push_back(fit);
  }
  return fits;
}

bool WorkForError(const std::vector<SweepRow>& rows, const std::string& shape, int lights,
  double shininess, const std::string& method, double target, double& triangles, double& ms)
{
  std::vector<const SweepRow*> group;
  for (const SweepRow& row : rows)
  {
    if (row.Shape == shape && row.Lights == lights && row.Shininess == shininess &&
      row.How.Name() == method)
    {
      group.push_back(&row);
    }
  }
  std::sort(group.begin(), group.end(),
    [](const SweepRow* a, const SweepRow* b) { return a->Level < b->Level; });
  for (std::size_t k = 0; k < group.size(); ++k)
  {
    const double e = group[k]->Errors.RmsInterior;
    if (e > target)
    {
      continue;
    }
    if (k == 0)
    {
      triangles = double(group[0]->Triangles);
      ms = group[0]->Time.MedianMs;
      return true;
    }
    // Between levels k-1 (above the target) and k (at or below it), in log-log.
    const double e0 = group[k - 1]->Errors.RmsInterior;
    const double f = (std::log(target) - std::log(e0)) / (std::log(e) - std::log(e0));
    auto lerp = [&](double a, double b)
    { return std::exp(std::log(a) + f * (std::log(b) - std::log(a))); };
    triangles = lerp(double(group[k - 1]->Triangles), double(group[k]->Triangles));
    ms = lerp(group[k - 1]->Time.MedianMs, group[k]->Time.MedianMs);
    return true;
  }
  return false;
}

void WriteCsv(const std::vector<SweepRow>& rows, std::ostream& out)
{
  out << "shape,lights,shininess,renderer,mode,interpolation,method,level,triangles,"
         "time_ms_median,time_ms_min,repeats,interior_pixels,rms_interior,max_interior,"
         "silhouette_pixels,rms_silhouette,max_silhouette,rms_covered,mask_mismatch_pixels,"
         "reference_pixels,mach_max,mach_mean,mach_stencils,pareto\n";
  for (const SweepRow& r : rows)
  {
    out << r.Shape << ',' << r.Lights << ',' << r.Shininess << ','
        << (r.How.Vtk ? "vtk-opengl" : "scanshade") << ',' << ToString(r.How.Mode) << ','
        << (r.How.Mode == ShadingMode::Flat || r.How.Vtk ? "-" : ToString(r.How.Interpolate)) << ','
        << r.How.Name() << ',' << r.Level << ',' << r.Triangles << ',' << std::fixed
        << std::setprecision(3) << r.Time.MedianMs << ',' << r.Time.MinMs << ',' << r.Time.Repeats
        << ',' << r.Errors.InteriorPixels << ',' << std::scientific << std::setprecision(4)
        << r.Errors.RmsInterior << ',' << r.Errors.MaxInterior << ',' << r.Errors.SilhouettePixels
        << ',' << r.Errors.RmsSilhouette << ',' << r.Errors.MaxSilhouette << ','
        << r.Errors.RmsCovered << ',' << r.Errors.MaskMismatch << ',' << r.Errors.ReferencePixels
        << ',' << r.Errors.MachMax << ',' << r.Errors.MachMean << ',' << r.Errors.MachStencils
        << ',' << (r.Pareto ? 1 : 0) << std::defaultfloat << '\n';
  }
}

} // namespace accuracy
} // namespace scanshade

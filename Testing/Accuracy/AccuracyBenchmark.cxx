// AccuracyBenchmark: error against run time for flat, Gouraud and Phong shading (issue 6).
//
// Sweeps shapes (sphere, torus, wave plane) x tessellation levels x methods (ScanShade's flat,
// Gouraud and Phong, perspective-correct and screen-space; VTK's OpenGL flat, Gouraud, Phong) x
// shininess x one or two lights, and writes into --output-dir:
//   accuracy.csv   every configuration: median time, errors, Mach measure, Pareto flag
//   accuracy.md    definitions, the headline, the orders, work for a given error, the details
//   accuracy.png   log-log error against time (gnuplot), one curve per method, Pareto front
// and prints the measured convergence orders beside the theoretical ones.
//
// Run it under `xvfb-run -a -s "-screen 0 1280x1024x24"` (or `ninja accuracy-benchmark`) to
// include VTK's OpenGL mapper; without a display the VTK rows are left out.
#include "AccuracySweep.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>

using namespace scanshade;
using namespace scanshade::accuracy;

namespace
{

std::vector<int> ParseInts(const std::string& text)
{
  std::vector<int> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    values.push_back(std::stoi(item));
  }
  return values;
}

std::string Fixed(double value, int digits)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

std::string Sci(double value)
{
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << value;
  return out.str();
}

std::string Count(double value)
{
  std::ostringstream out;
  if (value >= 1e6)
  {
    out << std::fixed << std::setprecision(2) << value / 1e6 << "M";
  }
  else if (value >= 1e4)
  {
    out << std::fixed << std::setprecision(0) << value / 1e3 << "k";
  }
  else
  {
    out << std::fixed << std::setprecision(0) << value;
  }
  return out.str();
}

std::string LoadAverage()
{
  std::ifstream in("/proc/loadavg");
  std::string value;
  in >> value;
  return value.empty() ? "unknown" : value;
}

const char* kTheory =
  "Theory (h = edge length ~ N^-1/2 for N triangles; vertices lie on the exact surface and carry "
  "its exact normals):\n"
  "- flat: one value per triangle, so the error inside a triangle is the intensity's variation "
  "across it, O(h |grad I|): slope -1/2 in N.\n"
  "- Gouraud: linear interpolation of the vertex intensities, error O(h^2 |I''|) where the "
  "intensity is smooth: slope -1. The constant carries the intensity's second derivative, which a "
  "highlight makes ~t times larger, so the asymptotic range starts later for larger t (at t = 200 "
  "the highlight's half width is ~0.1 rad: not resolved before m ~ 512). Across the terminator "
  "(n.s = 0) the model's max(n.s, 0) has a kink that interpolation misses by O(h) in a band O(h) "
  "wide: an O(h^1.5) RMS contribution, slope -3/4, which wins as h -> 0. So -1 on the wave (no "
  "terminator in view), between -1 and -3/4 on the sphere and torus.\n"
  "- Phong: the interpolated normal is off by O(h^2) (and the mesh point by O(h^2) from the exact "
  "hit), the model is smooth in both: slope -1, with a constant that does not carry the "
  "highlight's curvature t-fold.\n"
  "- screen-space interpolation: the weights err by O(h / depth) times the O(h) spread of the "
  "attribute over the triangle, O(h^2) too: the same slope, a larger constant.\n"
  "- VTK (per-pixel lighting with interpolated normals in all three modes, 8-bit output): like "
  "Phong until the 8-bit floor (uniform quantisation: RMS 1/(255 sqrt 12) = 1.1e-3); VTK's flat "
  "uses per-pixel facet normals, slope -1/2.\n"
  "- silhouette band: measured about -0.9 for Gouraud and Phong and -1/2 for flat, i.e. nearly "
  "the interior's orders with a larger constant: the band holds only pixels both images cover, "
  "and the grazing-ray offset (an O(h^2) depth error moves the hit by O(h) along the surface) "
  "matters only in the outermost sliver of the outline. The pixels covered by one image only "
  "(mismatch) follow the sagitta, O(h^2) times the outline's length, until none are left (from "
  "m = 256 on the sphere).\n";

} // namespace

int main(int argc, char* argv[])
{
  SweepOptions options;
  options.Methods = ScanShadeMethods();
  bool withVtk = true;
  std::string outputDir = ".";
  int fitLevels = 4;
  for (int k = 1; k < argc; ++k)
  {
    const std::string arg = argv[k];
    auto next = [&]() -> std::string
    {
      if (k + 1 >= argc)
      {
        std::cerr << "AccuracyBenchmark: " << arg << " needs a value\n";
        std::exit(2);
      }
      return argv[++k];
    };
    if (arg == "--output-dir")
    {
      outputDir = next();
    }
    else if (arg == "--levels")
    {
      options.Levels = ParseInts(next());
    }
    else if (arg == "--repeats")
    {
      options.Repeats = std::stoi(next());
    }
    else if (arg == "--threads")
    {
      options.Threads = std::stoi(next());
    }
    else if (arg == "--fit-levels")
    {
      fitLevels = std::stoi(next());
    }
    else if (arg == "--no-vtk")
    {
      withVtk = false;
    }
    else if (arg == "--shapes")
    {
      options.Shapes.clear();
      std::stringstream stream(next());
      std::string item;
      while (std::getline(stream, item, ','))
      {
        options.Shapes.push_back(item == "torus" ? ShapeKind::Torus
            : item == "wave"                     ? ShapeKind::Wave
                                                 : ShapeKind::Sphere);
      }
    }
    else
    {
      std::cerr << "usage: AccuracyBenchmark [--output-dir DIR] [--levels 4,8,...] [--repeats N]\n"
                   "       [--threads N] [--fit-levels N] [--shapes sphere,torus,wave] "
                   "[--no-vtk]\n";
      return arg == "--help" ? 0 : 2;
    }
  }
  if (withVtk)
  {
    const std::vector<Method> vtk = VtkMethods();
    options.Methods.insert(options.Methods.end(), vtk.begin(), vtk.end());
  }

  const std::string loadStart = LoadAverage();
  const auto start = std::chrono::steady_clock::now();
  std::vector<SweepRow> rows = RunSweep(options, std::cout);
  const double sweepSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  MarkParetoFront(rows);

  // Rows grouped per scene and method, in level order: each curve is contiguous in the CSV.
  std::vector<std::string> methodOrder;
  for (const Method& m : options.Methods)
  {
    methodOrder.push_back(m.Name());
  }
  auto methodIndex = [&](const SweepRow& r)
  { return std::find(methodOrder.begin(), methodOrder.end(), r.How.Name()) - methodOrder.begin(); };
  std::stable_sort(rows.begin(), rows.end(),
    [&](const SweepRow& a, const SweepRow& b)
    {
      return std::make_tuple(a.Shape, a.Lights, a.Shininess, methodIndex(a), a.Level) <
        std::make_tuple(b.Shape, b.Lights, b.Shininess, methodIndex(b), b.Level);
    });
  std::set<std::string> methodsPresent;
  for (const SweepRow& r : rows)
  {
    methodsPresent.insert(r.How.Name());
  }
  std::vector<std::string> methods;
  for (const std::string& m : methodOrder)
  {
    if (methodsPresent.count(m))
    {
      methods.push_back(m);
    }
  }

  {
    std::ofstream csv(outputDir + "/accuracy.csv");
    WriteCsv(rows, csv);
  }

  const std::vector<OrderFit> fits = FitOrders(rows, fitLevels);
  std::map<std::tuple<std::string, int, double, std::string>, OrderFit> fitOf;
  for (const OrderFit& f : fits)
  {
    fitOf[{ f.Shape, f.Lights, f.Shininess, f.Method }] = f;
  }
  std::vector<std::tuple<std::string, int, double>> scenes;
  for (const SweepRow& r : rows)
  {
    const auto scene = std::make_tuple(r.Shape, r.Lights, r.Shininess);
    if (std::find(scenes.begin(), scenes.end(), scene) == scenes.end())
    {
      scenes.push_back(scene);
    }
  }

  // Printed orders.
  std::ostringstream orders;
  orders << "Convergence orders: slope of log RMS error (interior; silhouette band in brackets) "
            "against log triangle count, fitted over the "
         << fitLevels << " finest levels\n";
  orders << std::left << std::setw(24) << "scene";
  for (const std::string& m : methods)
  {
    orders << std::setw(19) << m;
  }
  orders << "\n" << std::setw(24) << "theory (interior)";
  for (const std::string& m : methods)
  {
    orders << std::setw(19) << TheoreticalSlope(m);
  }
  orders << "\n";
  for (const auto& [shape, lights, t] : scenes)
  {
    std::ostringstream name;
    name << shape << " L" << lights << " t=" << t;
    orders << std::setw(24) << name.str();
    for (const std::string& m : methods)
    {
      const OrderFit& f = fitOf[{ shape, lights, t, m }];
      orders << std::setw(19) << (Fixed(f.Interior, 2) + " (" + Fixed(f.Silhouette, 2) + ")");
    }
    orders << "\n";
  }
  std::cout << "\n" << orders.str();

  // The headline: triangles and time for Phong and Gouraud to reach a given interior RMS.
  std::ostringstream headline;
  for (const double t : { 30.0, 200.0 })
  {
    for (const std::string shape : { "sphere", "torus", "wave" })
    {
      for (const double target : { 0.01, 0.001 })
      {
        double nP, tP, nG, tG;
        headline << "- " << shape << ", one light, t = " << t << ", " << Fixed(100 * target, 1)
                 << "% interior RMS: ";
        if (WorkForError(rows, shape, 1, t, "phong-perspective", target, nP, tP) &&
          WorkForError(rows, shape, 1, t, "gouraud-perspective", target, nG, tG))
        {
          headline << "Phong needs " << Count(nP) << " triangles (" << Fixed(tP, 1)
                   << " ms), Gouraud " << Count(nG) << " (" << Fixed(tG, 1)
                   << " ms): " << Fixed(nG / nP, 1) << " times fewer triangles, "
                   << Fixed(tG / tP, 2) << " times the speed.\n";
        }
        else
        {
          headline << "not reached by Phong or Gouraud within the sweep.\n";
        }
      }
    }
  }
  std::cout << "\nHeadline\n" << headline.str();

  // The Markdown report.
  std::ofstream md(outputDir + "/accuracy.md");
  md << "# ScanShade: error against run time\n\n"
     << "Produced by `AccuracyBenchmark` (Testing/Accuracy) in " << Fixed(sweepSeconds, 0)
     << " s. Image " << options.Width << "x" << options.Height << ", ScanShade's core renderer "
     << "(`Renderer::Render`, vtkSMPTools STDThread backend, " << options.Threads
     << " threads) and VTK "
     << (methodsPresent.count("vtk-phong") ? "9.2's OpenGL2 mapper on "
                                             "Mesa llvmpipe under Xvfb "
                                             "(off-screen, MSAA off)"
                                           : "(not run: no display)")
     << ". Times are medians of " << options.Repeats << " renders after a warm-up (at least 3 "
     << "for the slowest, 3 times as many below 20 ms); VTK's time is `Render()` + `glFinish`, "
        "without the read-back. Load average (1 min) at the start "
     << loadStart << ", at the end " << LoadAverage()
     << " (the sweep's own threads keep it near 2 on this 2-core machine, and the 1-minute average "
        "lags: a start well above 1 means other work was running, and times are then noisy). "
        "vtkProperty clamps SpecularPower to 128: VTK's rows for t = 200 are "
        "rendered with t = 128 and plateau at that model difference.\n\n"
     << "Scenes: a unit sphere (UV mesh, 2m x m cells), a torus (R = 1, r = 0.4, 2m x m cells), "
        "the displaced plane z = 0.06 sin(3 pi x) on [-1,1]^2 (2m x m cells); vertices on the "
        "exact surface with its exact normals; m = "
     <<
    [&]()
  {
    std::ostringstream s;
    for (std::size_t k = 0; k < options.Levels.size(); ++k)
    {
      s << (k ? ", " : "") << options.Levels[k];
    }
    return s.str();
  }()
     << ". Material: Ia*ka = 0.1, kd = 0.6, ks = 0.3, t in {5, 30, 200}; one positional "
        "light (intensity 6) or two (6 and 3; on the wave 6 and 1.5), lecture attenuation "
        "1/(1 + d).\n\n"
     << "Reference: per pixel, the ray through the pixel centre (inverse of the camera's "
        "WorldToClip) hits the exact surface (ray-sphere; ray-torus by quartic root isolation; "
        "the wave by Lipschitz-bounded marching and bisection) and the same IlluminationModel is "
        "evaluated there with the exact normal.\n\n"
     << "Errors |I - I_ref| over pixels covered by both images: *interior* and *silhouette band* "
        "(pixels within 2 px, Chebyshev, of a mask boundary of either image) separately; "
        "*mismatch* = pixels covered by exactly one. *Mach* = max over 3-pixel stencils that are "
        "interior and cross a triangle edge (triangle ids by casting the pixel rays at the mesh) "
        "of |D2 I - D2 I_ref|, D2 the second difference along x or y (the jump of the per-pixel "
        "intensity slope), divided by the 95th percentile of the reference's |grad I| per pixel "
        "over the interior; *mach mean* is the mean over those stencils. VTK's 8-bit output "
        "adds a quantisation floor: RMS about 1.1e-3, and second differences of up to 2/255 "
        "to its Mach values.\n\n"
     << "![error against time](accuracy.png)\n\n"
     << "## Headline\n\n"
     << headline.str() << "\n"
     << "## Convergence orders\n\n"
     << "Slope of log RMS error against log triangle count over the " << fitLevels
     << " finest levels: interior (silhouette band in brackets). VTK's are fitted over its "
        "levels with an interior RMS above "
     << kVtkFitAbove << " (its 8-bit floor is ~1.1e-3): often only the 2 coarsest.\n\n";
  md << "| scene |";
  for (const std::string& m : methods)
  {
    md << " " << m << " |";
  }
  md << "\n|---|";
  for (std::size_t k = 0; k < methods.size(); ++k)
  {
    md << "---|";
  }
  md << "\n| theory |";
  for (const std::string& m : methods)
  {
    md << " " << TheoreticalSlope(m) << " |";
  }
  md << "\n";
  for (const auto& [shape, lights, t] : scenes)
  {
    md << "| " << shape << ", " << lights << (lights == 1 ? " light" : " lights") << ", t = " << t
       << " |";
    for (const std::string& m : methods)
    {
      const OrderFit& f = fitOf[{ shape, lights, t, m }];
      md << " " << Fixed(f.Interior, 2) << " (" << Fixed(f.Silhouette, 2) << ") |";
    }
    md << "\n";
  }
  md << "\n" << kTheory << "\n";

  for (const double target : { 0.01, 0.001 })
  {
    md << "## Work for " << Fixed(100 * target, 1) << "% interior RMS\n\n"
       << "Triangles and median time (log-log interpolation between levels) at which the interior "
          "RMS error first reaches "
       << target << "; - where the sweep never gets there.\n\n| scene |";
    for (const std::string& m : methods)
    {
      md << " " << m << " |";
    }
    md << "\n|---|";
    for (std::size_t k = 0; k < methods.size(); ++k)
    {
      md << "---|";
    }
    md << "\n";
    for (const auto& [shape, lights, t] : scenes)
    {
      md << "| " << shape << ", " << lights << (lights == 1 ? " light" : " lights") << ", t = " << t
         << " |";
      for (const std::string& m : methods)
      {
        double n, ms;
        if (WorkForError(rows, shape, lights, t, m, target, n, ms))
        {
          md << " " << Count(n) << ", " << Fixed(ms, 1) << " ms |";
        }
        else
        {
          md << " - |";
        }
      }
      md << "\n";
    }
    md << "\n";
  }

  md << "## Every configuration of the headline scenes (one light, t = 30)\n\n"
     << "All " << rows.size() << " configurations are in accuracy.csv. P = on the Pareto front "
     << "(no configuration of the scene is both faster and more accurate).\n\n";
  for (const std::string shape : { "sphere", "torus", "wave" })
  {
    bool any = false;
    for (const SweepRow& r : rows)
    {
      if (r.Shape != shape || r.Lights != 1 || r.Shininess != 30.0)
      {
        continue;
      }
      if (!any)
      {
        md << "### " << shape << "\n\n"
           << "| method | m | triangles | ms | RMS interior | max interior | RMS silhouette | "
              "max silhouette | mismatch px | Mach max | Mach mean | P |\n"
           << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
        any = true;
      }
      md << "| " << r.How.Name() << " | " << r.Level << " | " << r.Triangles << " | "
         << Fixed(r.Time.MedianMs, 2) << " | " << Sci(r.Errors.RmsInterior) << " | "
         << Sci(r.Errors.MaxInterior) << " | " << Sci(r.Errors.RmsSilhouette) << " | "
         << Sci(r.Errors.MaxSilhouette) << " | " << r.Errors.MaskMismatch << " | "
         << Fixed(r.Errors.MachMax, 3) << " | " << Fixed(r.Errors.MachMean, 4) << " | "
         << (r.Pareto ? "P" : "") << " |\n";
    }
    md << "\n";
  }
  md.close();

  // The plot.
  const std::string gnuplot = SCANSHADE_GNUPLOT;
  if (gnuplot.empty() || gnuplot.find("NOTFOUND") != std::string::npos)
  {
    std::cerr << "gnuplot not found (apt-get install gnuplot-nox): no plot\n";
  }
  else
  {
    const std::string command = "'" + gnuplot + "' -e \"csv='" + outputDir +
      "/accuracy.csv'; png='" + outputDir + "/accuracy.png'\" '" + SCANSHADE_ACCURACY_SOURCE_DIR +
      "/plot.gp'";
    if (std::system(command.c_str()) != 0)
    {
      std::cerr << "gnuplot failed: " << command << "\n";
      return 1;
    }
  }
  std::cout << "\nwrote " << outputDir << "/accuracy.csv, accuracy.md, accuracy.png ("
            << rows.size() << " configurations, " << Fixed(sweepSeconds, 0) << " s)\n";
  return 0;
}

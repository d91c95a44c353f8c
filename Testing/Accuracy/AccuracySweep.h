// The work-precision sweep: for each shape, tessellation level, method and lighting, the median
// render time and the errors against the analytic reference. Shared by the AccuracyBenchmark
// executable (the full sweep) and the Accuracy.* tests (a reduced one).
#pragma once

#include "AccuracyHarness.h"
#include "ErrorMetrics.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace scanshade
{
namespace accuracy
{

struct Method
{
  bool Vtk = false; // VTK's OpenGL mapper instead of ScanShade's core renderer
  ShadingMode Mode = ShadingMode::Phong;
  Interpolation Interpolate = Interpolation::PerspectiveCorrect;
  /// e.g. "phong-perspective", "gouraud-screen", "flat", "vtk-phong".
  std::string Name() const;
};

/// ScanShade's five (flat; Gouraud and Phong, each perspective-correct and screen-space).
std::vector<Method> ScanShadeMethods();
/// VTK's three interpolation modes.
std::vector<Method> VtkMethods();

struct SweepOptions
{
  std::vector<ShapeKind> Shapes{ ShapeKind::Sphere, ShapeKind::Torus, ShapeKind::Wave };
  std::vector<int> Levels{ 4, 8, 16, 32, 64, 128, 256, 512 };
  std::vector<double> Shininess{ 5.0, 30.0, 200.0 };
  std::vector<int> LightCounts{ 1, 2 };
  std::vector<Method> Methods = ScanShadeMethods();
  int Width = 640, Height = 480;
  int Threads = 2;
  int Repeats = 5;            // timed renders after a warm-up (3x as many below 20 ms)
  double TimeBudgetMs = 1500; // fewer repeats (at least 3) when a render is slower than this/5
  bool Quiet = false;
};

struct SweepRow
{
  std::string Shape;
  int Lights = 1;
  double Shininess = 30.0;
  Method How;
  int Level = 0;
  std::size_t Triangles = 0;
  Timing Time;
  ErrorStats Errors;
  bool Pareto = false;
};

/// Runs the sweep; progress goes to log. VTK methods are skipped (with a note) when
/// VtkOpenGLHarness::Available() is false.
std::vector<SweepRow> RunSweep(const SweepOptions& options, std::ostream& log);

/// Marks, per scene (shape, lights, shininess), the rows no other row beats in both median time
/// and interior RMS error.
void MarkParetoFront(std::vector<SweepRow>& rows);

/// Least-squares slope of log(y) against log(x).
double LogLogSlope(const std::vector<double>& x, const std::vector<double>& y);

struct OrderFit
{
  std::string Shape;
  int Lights = 1;
  double Shininess = 0.0;
  std::string Method;
  std::vector<int> Levels; // the levels fitted
  double Interior = 0.0;   // slope of log RMS (interior) against log triangles
  double Silhouette = 0.0; // the same for the silhouette band
};

/// Theoretical slope of log RMS error against log triangle count (see the benchmark's header):
/// flat -1/2 (VTK's too: a facet normal per pixel), Phong -1 (VTK's until its 8-bit
/// quantisation floor), Gouraud -1 where the intensity is smooth and -3/4 asymptotically when a
/// terminator (the kink of max(n.s, 0)) is in view: returned as "-1.00..-0.75".
std::string TheoreticalSlope(const std::string& method);

/// VTK's levels enter the fit only above this interior RMS (2.2 times its 8-bit floor).
constexpr double kVtkFitAbove = 2.5e-3;

/// Fits each (scene, method) over its `fitLevels` finest levels (VTK's: of those above
/// kVtkFitAbove).
std::vector<OrderFit> FitOrders(const std::vector<SweepRow>& rows, int fitLevels);

/// Log-log interpolation: the triangle count and time at which a method's interior RMS first
/// falls to `target` as the tessellation is refined; false if it never does within the sweep.
bool WorkForError(const std::vector<SweepRow>& rows, const std::string& shape, int lights,
  double shininess, const std::string& method, double target, double& triangles, double& ms);

void WriteCsv(const std::vector<SweepRow>& rows, std::ostream& out);

} // namespace accuracy
} // namespace scanshade

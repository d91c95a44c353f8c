// What the benchmark times and compares: the ScanShade core renderer (Renderer::Render with a
// vtkSMPTools ParallelFor on the STDThread backend) and VTK's own OpenGL mapper (on Mesa
// llvmpipe under Xvfb), both given the same mesh, camera, lights and material.
#pragma once

#include "AccuracyReference.h"

#include "FrameBuffer.h"
#include "Renderer.h"

#include <memory>
#include <string>
#include <vector>

class vtkCamera;

namespace scanshade
{
namespace accuracy
{

/// Sets a vtkCamera from the spec.
void ConfigureVtkCamera(vtkCamera* camera, const CameraSpec& spec);
/// The core Camera for an image of width x height: vtkCamera's composite projection, as
/// ScanShade's VTK layer makes it.
Camera MakeCamera(const CameraSpec& spec, int width, int height);

struct Timing
{
  double MedianMs = 0.0;
  double MinMs = 0.0;
  int Repeats = 0;
};

/// Writes an intensity image (row 0 at the bottom, values clamped to [0, 1]) as an 8-bit PNG.
bool WritePng(const std::string& path, const std::vector<float>& intensity, int width, int height);

/// Median of `values` (copied).
double Median(std::vector<double> values);

class CoreHarness
{
public:
  explicit CoreHarness(int threads);
  /// One warm-up render, then `repeats` timed ones; the frame holds the last image.
  Timing Render(const Scene& scene, const RenderSettings& settings, int repeats);
  const FrameBuffer& GetFrame() const { return this->Frame; }
  int GetThreads() const { return this->Threads; }

private:
  Renderer Core;
  FrameBuffer Frame;
  int Threads;
};

/// VTK's vtkOpenGLPolyDataMapper in an off-screen vtkRenderWindow, MSAA off, set up as the
/// lecture's model: scene lights, positional, cone angle 180, AttenuationValues (K, 1, 0), the
/// renderer's ambient 1 and the property's Ambient = Ia * ka. Needs an X display (Xvfb).
/// vtkProperty clamps SpecularPower to [0, 128]: asked for t = 200, VTK renders t = 128.
class VtkOpenGLHarness
{
public:
  VtkOpenGLHarness();
  ~VtkOpenGLHarness();
  /// False when there is no display to open a window on.
  static bool Available();
  void SetSize(int width, int height);
  void SetMesh(const TriangleMesh& mesh);
  void SetScene(const CameraSpec& camera, const std::vector<Light>& lights,
    const Material& material, ShadingMode mode);
  /// One warm-up render, then `repeats` timed renders (Render() + glFinish, read-back not
  /// included); then reads the image back as float RGBA (8-bit colour buffer) and the depth
  /// buffer, and fills intensity (Rec. 709 luminance) and mask (depth < 1).
  Timing Render(int repeats, std::vector<float>& intensity, std::vector<std::uint8_t>& mask);
  std::string Describe() const; // the OpenGL renderer string

private:
  struct Internals;
  std::unique_ptr<Internals> D;
};

} // namespace accuracy
} // namespace scanshade

// Bump mapping in the renderer against the analytic shading of the displaced plane
// z = a sin(kx): per-pixel bump (Phong) converges as the height image is refined, at a fixed
// coarse mesh; per-vertex bump does not, and converges only as the mesh is refined.
#include "vtkScanlineShade.h"

#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace
{
const double kPi = 3.14159265358979323846;
const double kWave = 2.0 * kPi;        // two periods over x in [-1, 1]: the image repeats
const double kAmplitude = 0.5 / kWave; // slope amplitude a k = 0.5
const double kLightAngle = 30.0 * kPi / 180.0;
const int kImage = 256;

double Exact(double x)
{
  const double slope = kAmplitude * kWave * std::cos(kWave * x);
  const double length = std::sqrt(1.0 + slope * slope);
  const double ns = (-slope * std::sin(kLightAngle) + std::cos(kLightAngle)) / length;
  return std::max(ns, 0.0);
}

struct Result
{
  double Rms, Max, Milliseconds;
};

Result Render(int meshCells, int texels, bool perPixel)
{
  vtkNew<vtkPlaneSource> plane; // (u, v) = ((x + 1) / 2, (y + 1) / 2), normals +z
  plane->SetOrigin(-1.0, -1.0, 0.0);
  plane->SetPoint1(1.0, -1.0, 0.0);
  plane->SetPoint2(-1.0, 1.0, 0.0);
  plane->SetResolution(meshCells, meshCells);
  vtkNew<vtkImageData> heights; // h at texel centres, constant along v
  heights->SetDimensions(texels, 4, 1);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(texels * 4);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < texels; ++i)
      values->SetValue(j * texels + i,
        static_cast<float>(kAmplitude * std::sin(kWave * (-1.0 + 2.0 * (i + 0.5) / texels))));
  heights->GetPointData()->SetScalars(values);

  vtkNew<vtkCamera> camera; // looking straight down, the image covering [-1, 1]^2
  camera->SetPosition(0.0, 0.0, 5.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.0);
  camera->SetClippingRange(1.0, 10.0);
  vtkNew<vtkLight> light; // directional, from 30 degrees towards +x
  light->SetPosition(std::sin(kLightAngle), 0.0, std::cos(kLightAngle));
  light->SetFocalPoint(0.0, 0.0, 0.0);

  vtkNew<vtkScanlineShade> shade;
  shade->SetInputConnection(plane->GetOutputPort());
  shade->SetBumpMapData(heights);
  shade->SetBumpPerPixel(perPixel);
  shade->SetImageSize(kImage, kImage);
  shade->SetCamera(camera);
  shade->AddLight(light);
  shade->SetAmbient(0.0);
  shade->SetDiffuse(1.0);
  shade->SetSpecular(0.0);
  shade->SetShadingModeToPhong();
  const auto start = std::chrono::steady_clock::now();
  shade->Update();
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  vtkImageData* image = shade->GetOutput();
  auto* intensity = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Intensity"));
  auto* mask = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetArray("Mask"));
  double sum = 0.0, worst = 0.0;
  int count = 0;
  for (int j = 0; intensity && mask && j < kImage; ++j)
  {
    for (int i = 0; i < kImage; ++i)
    {
      const vtkIdType p = vtkIdType(j) * kImage + i;
      if (!mask->GetValue(p))
        continue;
      const double error = intensity->GetValue(p) - Exact(-1.0 + 2.0 * (i + 0.5) / kImage);
      sum += error * error;
      worst = std::max(worst, std::abs(error));
      ++count;
    }
  }
  return { count == kImage * kImage ? std::sqrt(sum / count) : 1e30, worst, ms };
}
} // namespace

int main()
{
  int failures = 0;
  auto check = [&](bool ok, const char* what)
  {
    if (!ok)
    {
      std::printf("FAILED: %s\n", what);
      ++failures;
    }
  };
  std::printf("displaced plane z = a sin(kx), a k = 0.5, light at 30 degrees, %dx%d pixels, "
              "intensity error against the analytic shading\n",
    kImage, kImage);
  std::printf("%-28s %6s %7s %12s %12s %9s\n", "method", "mesh", "texels", "RMS", "max", "ms");
  double previous = 0.0, perPixelFinest = 0.0, perVertexCoarse64 = 0.0, perVertexCoarse1024 = 0.0;
  for (int texels : { 32, 64, 128, 256, 512, 1024 })
  {
    const Result r = Render(4, texels, true);
    std::printf("%-28s %6d %7d %12.3e %12.3e %9.2f\n", "per-pixel (Phong)", 4, texels, r.Rms, r.Max,
      r.Milliseconds);
    if (previous > 0.0 && texels <= 256)
      check(previous / r.Rms > 3.0, "per-pixel bump: error falls ~4x per doubling of the image");
    previous = r.Rms;
    perPixelFinest = r.Rms;
  }
  for (int texels : { 64, 1024 })
  {
    const Result r = Render(4, texels, false);
    std::printf("%-28s %6d %7d %12.3e %12.3e %9.2f\n", "per-vertex (Phong)", 4, texels, r.Rms,
      r.Max, r.Milliseconds);
    (texels == 64 ? perVertexCoarse64 : perVertexCoarse1024) = r.Rms;
  }
  previous = 0.0;
  double perVertex8 = 0.0, perVertex128 = 0.0;
  for (int cells : { 8, 16, 32, 64, 128 })
  {
    const Result r = Render(cells, 1024, false);
    std::printf("%-28s %6d %7d %12.3e %12.3e %9.2f\n", "per-vertex (Phong)", cells, 1024, r.Rms,
      r.Max, r.Milliseconds);
    (cells == 8 ? perVertex8 : perVertex128) = r.Rms;
  }
  check(perPixelFinest < 1e-4, "per-pixel bump converges to the analytic shading (RMS < 1e-4)");
  check(perVertexCoarse1024 > 100.0 * perPixelFinest,
    "at the coarse mesh, per-vertex bump stays far from the analytic shading");
  check(std::abs(perVertexCoarse1024 - perVertexCoarse64) < 0.2 * perVertexCoarse64,
    "per-vertex bump does not converge with the height image at a fixed mesh");
  check(perVertex128 < perVertex8 / 20.0, "per-vertex bump converges with the mesh");
  std::printf(failures ? "%d check(s) failed\n" : "all checks passed\n", failures);
  return failures ? 1 : 0;
}

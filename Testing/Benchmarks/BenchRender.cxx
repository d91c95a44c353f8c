// ScanShade against VTK's OpenGL mapper on Mesa llvmpipe, in one process: the same spheres,
// window size, camera, light and material; milliseconds per frame (median of repeated frames
// after a warm-up), their ratio, ScanShade's stages, and a least-squares fit of ScanShade's time
// against triangles and shaded pixels. Run it under xvfb-run; Testing/Benchmarks/
// run-render-benchmark.sh runs it with 1 and 2 threads (LP_NUM_THREADS is set to --threads
// before the first OpenGL context, so llvmpipe gets as many threads as ScanShade).
// With two threads it ends with ScanShade's one thread, on each of the first two CPUs, against
// two threads, in alternating blocks (AlternateThreads; --alternate-only runs just that).
#include "vtkScanlinePolyDataMapper.h"
#include "vtkScanlineRenderBridge.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <pthread.h>

namespace
{

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double TimeMs(const std::function<void()>& f)
{
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}

struct Mode
{
  const char* Name;
  int Interpolation;
  double Specular;
};

struct Row
{
  double Triangles, Pixels, Milliseconds;
};

// Solves the 3x3 normal equations of t = c0 + c1 * triangles + c2 * pixels; returns R^2.
double Fit(const std::vector<Row>& rows, double c[3])
{
  double a[3][4] = {};
  for (const Row& r : rows)
  {
    const double x[3] = { 1.0, r.Triangles, r.Pixels };
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
        a[i][j] += x[i] * x[j];
      a[i][3] += x[i] * r.Milliseconds;
    }
  }
  for (int i = 0; i < 3; ++i) // Gauss-Jordan with partial pivoting
  {
    int pivot = i;
    for (int k = i + 1; k < 3; ++k)
      if (std::abs(a[k][i]) > std::abs(a[pivot][i]))
        pivot = k;
    std::swap(a[i], a[pivot]);
    for (int k = 0; k < 3; ++k)
    {
      if (k == i)
        continue;
      const double factor = a[k][i] / a[i][i];
      for (int j = i; j < 4; ++j)
        a[k][j] -= factor * a[i][j];
    }
  }
  for (int i = 0; i < 3; ++i)
    c[i] = a[i][3] / a[i][i];
  double mean = 0.0, total = 0.0, residual = 0.0;
  for (const Row& r : rows)
    mean += r.Milliseconds / rows.size();
  for (const Row& r : rows)
  {
    const double predicted = c[0] + c[1] * r.Triangles + c[2] * r.Pixels;
    total += (r.Milliseconds - mean) * (r.Milliseconds - mean);
    residual += (r.Milliseconds - predicted) * (r.Milliseconds - predicted);
  }
  return total > 0.0 ? 1.0 - residual / total : 1.0;
}

// The scene both renderers draw: camera, light and material.
void SetUpScene(vtkRenderer* renderer, vtkActor* actor, int interpolation, double specular)
{
  vtkProperty* property = actor->GetProperty();
  property->SetInterpolation(interpolation);
  property->SetAmbient(0.1);
  property->SetDiffuse(0.7);
  property->SetSpecular(specular);
  property->SetSpecularPower(30.0);
  renderer->SetAmbient(1.0, 1.0, 1.0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 3.3);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(1.0, 10.0);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->PositionalOn();
  light->SetConeAngle(180.0);
  light->SetPosition(4.0, 4.0, 8.0);
  renderer->AddLight(light);
}

// Pins the calling thread to cpu, or gives it back the CPUs it had at the first call where
// cpu < 0 (threads it starts inherit the set). False where the thread cannot be placed so
// (and on systems without Linux's affinity calls).
bool PinTo(int cpu)
{
#if defined(__linux__)
  static cpu_set_t original;
  static const bool saved =
    pthread_getaffinity_np(pthread_self(), sizeof(original), &original) == 0;
  if (cpu < 0)
    return saved && pthread_setaffinity_np(pthread_self(), sizeof(original), &original) == 0;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
#else
  (void)cpu;
  return false;
#endif
}

// The machine's own ceiling for two threads: the mapper's frame rendered by the VTK-free core
// (one thread, no vtkSMPTools) on cpu0 alone, on cpu1 alone, and on both at once as two
// independent renders, each on its own pinned thread. Nothing is shared or waited for, so
// what the two together deliver below the sum of their rates alone is the machine's: vCPUs
// that share a physical core or its caches and memory with each other or with other guests.
class IndependentRenders
{
public:
  IndependentRenders(
    vtkPolyData* mesh, vtkRenderer* renderer, vtkActor* actor, int width, int height)
  {
    // As the mapper renders them, with its default options.
    std::string error;
    const int size[2] = { width, height };
    if (!scanshade::ConvertActor(renderer, actor,
          scanshade::MakeAttenuationOverride(scanshade::AttenuationLaw::FromLights, 1.0), size,
          this->Input, this->Settings, error) ||
      !this->Bridge.UpdateMesh(mesh,
        scanshade::MakeMeshRequest(
          this->Settings.Mode, 0, 30.0, true, nullptr, nullptr, true, nullptr, 1.0),
        error))
    {
      std::fprintf(stderr, "BenchRender: %s\n", error.c_str());
      std::exit(1);
    }
    this->Input.Mesh = &this->Bridge.GetMesh();
  }
  // Frame times of kBlock frames on each of cpus at once (each vector one cpu's).
  std::vector<std::vector<double>> Block(const std::vector<int>& cpus, int frames)
  {
    std::vector<std::vector<double>> ms(cpus.size());
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < cpus.size(); ++k)
    {
      threads.emplace_back(
        [&, k]()
        {
          PinTo(cpus[k]);
          for (int f = 0; f < frames; ++f)
          {
            bool rendered = false;
            ms[k].push_back(TimeMs([&]()
              { rendered = this->Core[k].Render(this->Input, this->Settings, this->Frames[k]); }));
            if (!rendered)
            {
              std::fprintf(stderr, "BenchRender: the core's render failed\n");
              std::exit(1);
            }
          }
        });
    }
    for (std::thread& thread : threads)
      thread.join();
    return ms;
  }

private:
  scanshade::RenderBridge Bridge;
  scanshade::Scene Input;
  scanshade::RenderSettings Settings;
  std::array<scanshade::Renderer, 2> Core;
  std::array<scanshade::FrameBuffer, 2> Frames;
};

// One thread on each of the first two CPUs against two threads, ScanShade alone, in blocks
// of frames that alternate within this process. The first frames of a block are dropped: the
// other blocks evicted its buffers, and after a one-thread block the idle vCPU can take several
// frames to run the second thread promptly (frames of 7-8 ms instead of 4.5 at 79k triangles;
// with 5 of 15 frames dropped, one run's two-thread median was still such a frame). This VM's
// vCPUs change speed within seconds, and at times one runs a frame 1.5 times as fast as the
// other, so a one-thread figure depends on where the thread ran, and the two halves of
// run-render-benchmark.sh are minutes apart. Against both, the line gives the share of the two
// vCPUs' summed one-thread rates that the threads deliver: 100% is the best any split of the
// frame could do on these two CPUs.
void AlternateThreads(int frames, const std::vector<int>& resolutions)
{
  constexpr int threads = 2;
  constexpr int kBlock = 30, kDropped = 10;
  const int rounds = std::max(2, (frames + kBlock - kDropped - 1) / (kBlock - kDropped));
  std::printf("ScanShade alone, Phong, 1920x1080: one thread pinned to cpu0, to cpu1, and %d "
              "threads, then the core's one-thread frame on cpu0, on cpu1 and on both at once, "
              "in alternating blocks of %d frames (the first %d of each dropped), %d rounds, "
              "medians of %d frames\n",
    threads, kBlock, kDropped, rounds, rounds * (kBlock - kDropped));
  for (int resolution : resolutions)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(resolution);
    sphere->SetPhiResolution(resolution);
    sphere->Update();
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkActor> actor;
    SetUpScene(renderer, actor, VTK_PHONG, 0.3);
    // One mapper per variant, so that each keeps its own buffers from frame to frame.
    std::array<vtkNew<vtkScanlinePolyDataMapper>, 3> mappers;
    std::array<std::vector<double>, 3> ms;
    const int cpuOf[3] = { 0, 1, -1 };
    for (int k = 0; k < 3; ++k)
    {
      mappers[k]->SetInputData(sphere->GetOutput());
      mappers[k]->SetImageSize(1920, 1080);
      mappers[k]->SetNumberOfThreads(k < 2 ? 1 : threads);
    }
    IndependentRenders independent(sphere->GetOutput(), renderer, actor, 1920, 1080);
    // Core frames: alone on cpu0, alone on cpu1, and on cpu0 and cpu1 at once.
    std::array<std::vector<double>, 4> core;
    bool pinned = true;
    for (int round = 0; round < rounds; ++round)
    {
      for (int k = 0; k < 3; ++k)
      {
        pinned = PinTo(cpuOf[k]) && pinned;
        actor->SetMapper(mappers[k]);
        for (int f = 0; f < kBlock; ++f)
        {
          const double t = TimeMs([&]() { mappers[k]->RenderImage(renderer, actor); });
          if (f >= kDropped)
            ms[k].push_back(t);
        }
      }
      PinTo(-1);
      const std::vector<std::vector<int>> placements = { { 0 }, { 1 }, { 0, 1 } };
      for (std::size_t p = 0; p < placements.size(); ++p)
      {
        const auto block = independent.Block(placements[p], kBlock);
        for (std::size_t k = 0; k < block.size(); ++k)
          core[p + k].insert(core[p + k].end(), block[k].begin() + kDropped, block[k].end());
      }
    }
    const double cpu0 = Median(ms[0]), cpu1 = Median(ms[1]), many = Median(ms[2]);
    const double best = 1.0 / (1.0 / cpu0 + 1.0 / cpu1);
    std::printf("%-9lld 1 thread: %6.2f ms on cpu0, %6.2f ms on cpu1; %d threads %6.2f ms: "
                "%.2fx and %.2fx, %.0f%% of the two vCPUs' summed rates (%.2f ms)%s\n",
      static_cast<long long>(sphere->GetOutput()->GetNumberOfPolys()), cpu0, cpu1, threads, many,
      cpu0 / many, cpu1 / many, 100.0 * best / many, best,
      pinned ? "" : " (pinning failed: the one-thread runs went where the system put them)");
    const double alone0 = Median(core[0]), alone1 = Median(core[1]);
    const double together0 = Median(core[2]), together1 = Median(core[3]);
    std::printf("%-9s ceiling: the core alone %6.2f ms on cpu0, %6.2f ms on cpu1; two "
                "independent renders at once %6.2f and %6.2f ms: %.0f%% of the summed rates\n",
      "", alone0, alone1, together0, together1,
      100.0 * (1.0 / together0 + 1.0 / together1) / (1.0 / alone0 + 1.0 / alone1));
  }
}

} // namespace

int main(int argc, char* argv[])
{
  int threads = 2, frames = 20;
  bool quick = false, alternateOnly = false;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc)
      frames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--alternate-only"))
      alternateOnly = true;
  }
  // llvmpipe reads LP_NUM_THREADS when the first context is made: set it first.
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);

  const std::vector<int> resolutions =
    quick ? std::vector<int>{ 200 } : std::vector<int>{ 200, 810 };
  if (alternateOnly)
  {
    AlternateThreads(frames, resolutions);
    return 0;
  }
  const std::vector<std::array<int, 2>> sizes = { { 1920, 1080 }, { 512, 512 } };
  const std::vector<Mode> modes = { { "flat", VTK_FLAT, 0.3 }, { "gouraud", VTK_GOURAUD, 0.3 },
    { "phong", VTK_PHONG, 0.3 }, { "phong ks=0", VTK_PHONG, 0.0 } };

  std::printf(
    "BenchRender: %d threads (ScanShade vtkSMPTools STDThread, llvmpipe LP_NUM_THREADS=%d), "
    "median of %d frames after 3 warm-up frames, MSAA off\n",
    threads, threads, frames);
  std::printf("%-9s %-10s %-11s %9s %9s | %10s %10s %7s | %6s %6s %6s %6s  %s\n", "triangles",
    "size", "mode", "pixels", "", "ScanShade", "VTK+llvm", "ratio", "setup", "bin", "raster",
    "shade", "kernel");
  std::vector<Row> phongRows;
  for (int resolution : resolutions)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(resolution);
    sphere->SetPhiResolution(resolution);
    sphere->Update();
    const double triangles = sphere->GetOutput()->GetNumberOfPolys();
    for (const auto& size : sizes)
    {
      for (const Mode& mode : modes)
      {
        auto setUp = [&](vtkRenderer* renderer, vtkActor* actor)
        { SetUpScene(renderer, actor, mode.Interpolation, mode.Specular); };

        // ScanShade: the mapper's CPU render into a vtkImageData, no window.
        vtkNew<vtkScanlinePolyDataMapper> scanline;
        scanline->SetInputData(sphere->GetOutput());
        scanline->SetImageSize(size[0], size[1]);
        scanline->SetNumberOfThreads(threads);
        vtkNew<vtkActor> scanlineActor;
        scanlineActor->SetMapper(scanline);
        vtkNew<vtkRenderer> scanlineRenderer;
        scanlineRenderer->AddActor(scanlineActor);
        setUp(scanlineRenderer, scanlineActor);
        std::vector<double> ms;
        std::array<std::vector<double>, 4> stages;
        for (int f = 0; f < frames + 3; ++f)
        {
          const double t =
            TimeMs([&]() { scanline->RenderImage(scanlineRenderer, scanlineActor); });
          if (f < 3)
            continue;
          ms.push_back(t);
          double s[4];
          scanline->GetLastStageMilliseconds(s);
          for (int k = 0; k < 4; ++k)
            stages[k].push_back(s[k]);
        }

        // VTK's OpenGL mapper on llvmpipe, same window size.
        vtkNew<vtkPolyDataMapper> opengl;
        opengl->SetInputData(sphere->GetOutput());
        vtkNew<vtkActor> openglActor;
        openglActor->SetMapper(opengl);
        vtkNew<vtkRenderer> openglRenderer;
        openglRenderer->AddActor(openglActor);
        setUp(openglRenderer, openglActor);
        vtkNew<vtkRenderWindow> window;
        window->SetSize(size[0], size[1]);
        window->SetMultiSamples(0);
        window->AddRenderer(openglRenderer);
        std::vector<double> glMs;
        for (int f = 0; f < frames + 3; ++f)
        {
          const double t = TimeMs(
            [&]()
            {
              window->Render();
              window->WaitForCompletion();
            });
          if (f >= 3)
            glMs.push_back(t);
        }
        const double ours = Median(ms), theirs = Median(glMs);
        const double pixels = double(scanline->GetLastNumberOfShadedPixels());
        std::printf("%-9.0f %4dx%-5d %-11s %9.0f %9s | %8.2f ms %7.2f ms %6.1fx | %6.2f %6.2f "
                    "%6.2f %6.2f  %s\n",
          triangles, size[0], size[1], mode.Name, pixels, "", ours, theirs, theirs / ours,
          Median(stages[0]), Median(stages[1]), Median(stages[2]), Median(stages[3]),
          scanline->GetLastKernel().c_str());
        std::fflush(stdout);
        if (mode.Interpolation == VTK_PHONG && mode.Specular > 0.0)
          phongRows.push_back({ triangles, pixels, ours });
      }
    }
  }
  if (phongRows.size() >= 3)
  {
    double c[3];
    const double r2 = Fit(phongRows, c);
    std::printf("fit (phong, %d threads): ms = %.3f + %.3f per 1M triangles + %.3f per 1M shaded "
                "pixels, R^2 = %.4f over %zu scenes\n",
      threads, c[0], c[1] * 1e6, c[2] * 1e6, r2, phongRows.size());
  }
  if (threads == 2)
    AlternateThreads(frames, resolutions);
  return 0;
}

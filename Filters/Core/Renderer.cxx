#include "Renderer.h"

#include "Clipping.h"
#include "Rasterizer.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <exception>
#include <limits>
#include <mutex>
#if defined(__linux__)
#include <sched.h>
#endif
#include <thread>
#include <utility>

// Lighting loops built three times, for SSE2, AVX2 and AVX-512, where GCC can build for a CPU
// feature and ask for it at run time (x86 builds that do not already target AVX2).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__)
#define SCANSHADE_AVX2_KERNELS 1
#else
#define SCANSHADE_AVX2_KERNELS 0
#endif

// Scan conversion's AVX-512 build, hand-written (the compiler does not vectorise the scalar
// one), chosen at run time on x86 builds by GCC or Clang.
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
#define SCANSHADE_AVX512_SCAN 1
#define SCANSHADE_AVX512_TARGET __attribute__((target("avx512f,avx512vl,avx512dq,avx512bw,bmi2")))
#include <immintrin.h>
#else
#define SCANSHADE_AVX512_SCAN 0
#endif
#if SCANSHADE_AVX2_KERNELS && !SCANSHADE_AVX512_SCAN
#error "the lighting's AVX-512 build asks HasAvx512, which the AVX-512 scan conversion defines"
#endif

namespace scanshade
{

const char* ToString(ShadingMode mode)
{
  switch (mode)
  {
    case ShadingMode::Flat:
      return "flat";
    case ShadingMode::Gouraud:
      return "gouraud";
    case ShadingMode::Phong:
      return "phong";
  }
  return "unknown";
}

const char* ToString(Interpolation interpolation)
{
  return interpolation == Interpolation::PerspectiveCorrect ? "perspective" : "screen";
}

namespace
{

// Triangles binned as one unit of work, into bins of their own. 79k triangles made 5 chunks of
// 16384, which two threads split 3:2; with chunks of 4096 and claims that shrink towards a
// stage's end (then from one shared counter, now per segment: Stage), binning with 2 threads
// went 0.81 -> 0.61 ms (79k, 1920x1080, medians of 12 alternating runs), and 1.3M triangles
// stayed within noise: 320 chunks, whose bins each band merges in input order.
constexpr std::size_t kChunkSize = 4096;
// BandCosts' weights, roughly as the stage times split at 79k triangles, 1920x1080, Phong: a
// front face binned to a band costs about as much to scan-convert and set up as 8 pixels cost to
// shade, a back face (mostly skipped as hidden) a quarter of that.
constexpr std::uint32_t kFrontFaceCost = 8, kBackFaceCost = 2;
// The smallest claim of vertices to set up (about 7 us of work here).
constexpr std::size_t kVertexRun = 1024;
using Clock = std::chrono::steady_clock;

double Milliseconds(Clock::time_point from, Clock::time_point to)
{
  return std::chrono::duration<double, std::milli>(to - from).count();
}

#if SCANSHADE_AVX512_SCAN
// What the AVX-512 builds use: AVX-512 F, VL, DQ, BW and BMI2 (pdep).
bool HasAvx512()
{
  static const bool avx512 = __builtin_cpu_supports("avx512f") &&
    __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq") &&
    __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("bmi2");
  return avx512;
}
#endif

glm::dvec2 ToWindow(const glm::dvec4& clip, int width, int height)
{
  const double inverseW = 1.0 / clip.w;
  return { (clip.x * inverseW * 0.5 + 0.5) * width, (clip.y * inverseW * 0.5 + 0.5) * height };
}

/// The z-test's nearness key of a clip-space vertex: 1/w under perspective (linear in the
/// image), -depth under parallel projection; larger is nearer. Computed once per vertex.
float NearnessKey(bool parallel, double w, double depth)
{
  return static_cast<float>(parallel ? -depth : 1.0 / w);
}

/// Clamps a weight to [0, high]; NaN (from a degenerate setup) becomes 0.
float ClampWeight(float weight, float high)
{
  return weight > 0.0f ? (weight < high ? weight : high) : 0.0f;
}

/// A piece of a clipped triangle ready for scan conversion: window positions and nearness keys
/// at its corners, and the corners' barycentric coordinates in the input triangle.
struct RasterTriangle
{
  glm::dvec2 Window[3];
  float Key[3]; // nearness: 1/w (perspective) or -depth (parallel)
  glm::vec2 Corner[3];
};
// The unit vector towards the viewer from eye-relative point p (the eye at the origin), or
// fallback at the eye itself: one formula for the scalar paths and the vectorised batches, so
// that they agree bit for bit. Branch-free, to stay vectorisable.
SCANSHADE_ALWAYS_INLINE glm::vec3 TowardsViewer(
  float px, float py, float pz, const glm::vec3& fallback)
{
  const float length = std::sqrt((px * px + py * py) + pz * pz);
  const float scale = -1.0f / length;
  const float x = px * scale, y = py * scale, z = pz * scale;
  const bool away = length > 0.0f;
  return { away ? x : fallback.x, away ? y : fallback.y, away ? z : fallback.z };
}

glm::vec3 SafeNormalize(const glm::dvec3& v)
{
  const double length = glm::length(v);
  return length > 0.0 && std::isfinite(length) ? glm::vec3(v / length) : glm::vec3(0.0f);
}

} // namespace

struct Renderer::Frame
{
  const Scene* Input;
  const RenderSettings* Settings;
  FrameBuffer* Output;
  const std::vector<glm::vec3>* Normals; // model-space vertex normals; null for flat shading
  glm::dmat4 ModelToClip;
  glm::dmat3 NormalMatrix;
  bool IdentityModel; // the common case: no actor transform
  IlluminationModel Model;
  glm::vec3 ParallelViewVector; // towards the viewer
  int BandShift;                // log2 of the rows per band: Renderer::BandShift
  int Bands;
  std::size_t Chunks;
  bool Bump;       // a height map to perturb normals with, texture coordinates, a non-zero scale
  bool Avx512Scan; // scan conversion runs its AVX-512 build
  bool Attributes; // scan conversion stores normals and positions (Phong, no bumps, AVX-512)
  bool OutputHoldsLastFrame;  // the output is this renderer's last frame, untouched since
  std::uint32_t* TriangleIds; // where the per-pixel triangle ids go, or null when not asked for

  // The rows [first, second) of a band.
  std::pair<int, int> BandRows(int band) const
  {
    const int rowBegin = band << this->BandShift;
    return { rowBegin, std::min(this->Settings->Height, rowBegin + (1 << this->BandShift)) };
  }

  // The unit vector towards the viewer from eye-relative point p.
  glm::vec3 ViewVector(const glm::vec3& p) const
  {
    if (this->Input->View.Parallel)
    {
      return this->ParallelViewVector;
    }
    return TowardsViewer(p.x, p.y, p.z, this->ParallelViewVector);
  }

  float Shade(const glm::vec3& p, const glm::vec3& n) const
  {
    return this->Model.Evaluate(p, n, this->ViewVector(p));
  }

  /// Vertex i in clip coordinates, relative to the eye in world coordinates, and its depth
  /// along the view direction: computed once per vertex per frame, and again for the corners
  /// of a triangle being clipped (the same operations, so the same values).
  struct Projected
  {
    glm::dvec4 Clip;
    glm::dvec3 EyeRelative;
    float Depth;
  };
  Projected Project(std::size_t i) const
  {
    const glm::dvec3& p = this->Input->Mesh->Points[i];
    const glm::dvec4 point(p, 1.0);
    Projected out;
    out.Clip = this->ModelToClip * point;
    // Lighting happens relative to the eye, in double until the difference is small.
    const glm::dvec3 world = this->IdentityModel ? p : glm::dvec3(this->Input->ModelMatrix * point);
    out.EyeRelative = world - this->Input->View.Position;
    out.Depth = static_cast<float>(glm::dot(out.EyeRelative, this->Input->View.ViewDirection));
    return out;
  }

  glm::vec3 WorldFacetNormal(const glm::u32vec3& t) const
  {
    const auto& points = this->Input->Mesh->Points;
    // The cross product in model coordinates keeps its precision whatever the translation.
    const glm::dvec3 n = FacetNormal(points[t[0]], points[t[1]], points[t[2]]);
    return SafeNormalize(this->NormalMatrix * n);
  }
};

namespace
{

// One stage of a frame over units that the tasks of the frame's one parallel For claim in
// runs. The units are split into one contiguous segment per thread, of equal counts or, where
// the units differ in cost (bands: a sphere covers ten of 1080p's 17, the middle ones most), of
// equal estimated costs (SplitByCost). A task works through its home segment from the front,
// then takes from the backs of the others. The home is the segment of the CPU the task runs
// on (for vertices and chunks, shifted by Renderer::HomeShift): the same CPU then sets up the
// same vertices and bins and draws the same bands frame after frame, so that what the last frame
// left of them (vertex records, bins, keys, the band's visibility buffer and output rows) is in
// that CPU's own cache. Bands whose last frame ran on the other vCPU took 20-25% longer to draw
// (79k triangles, 1920x1080, one thread moved between the vCPUs frame by frame); with claims from
// one shared counter, 8 to 12 of 1080p's 17 bands ran where they had run the frame before, with
// home segments 12 to 14. Each claim takes half of what its segment has left, at least MinimumRun
// and at most MaximumRun granules (a granule is one unit for up to 2^32 - 1 units): large runs
// first, so that claims are few, and small ones at the end, so that the tasks reach the stage's end
// together.
struct Stage
{
  std::size_t Units;
  std::size_t Threads;
  std::size_t MinimumRun, MaximumRun;
  // Segments[s].Range: its [front, back) in granules of Granule units, packed as
  // front << 32 | back, so that one compare-and-swap claims from either end; a cache line each,
  // so that a task's claims on its own segment do not take the others' line from their task.
  std::size_t Granule;
  struct alignas(64) Segment
  {
    std::atomic<std::uint64_t> Range{ 0 };
  };
  std::unique_ptr<Segment[]> Segments;
  alignas(64) std::atomic<std::size_t> Done{ 0 }; // apart from the segments: no false sharing
  Clock::time_point Finished;
  Stage(std::size_t units, std::size_t threads, std::size_t minimumRun = 1,
    std::size_t maximumRun = std::numeric_limits<std::size_t>::max())
    : Units(units)
    , Threads(std::max<std::size_t>(1, threads))
    , MinimumRun(std::max<std::size_t>(1, minimumRun))
    , MaximumRun(std::max(this->MinimumRun, maximumRun))
    , Granule(units > kMaxGranules ? (units + kMaxGranules - 1) / kMaxGranules : 1)
    , Segments(std::make_unique<Segment[]>(this->Threads))
  {
    for (std::size_t s = 0; s < this->Threads; ++s)
    {
      this->Segments[s].Range.store(Pack(this->EvenFrontGranule(s), this->EvenFrontGranule(s + 1)));
    }
  }
  // The first unit of segment s as the constructor splits them (before any claim); Units for
  // s = Threads.
  std::size_t EvenFront(std::size_t s) const
  {
    return std::min(this->Units, this->EvenFrontGranule(s) * this->Granule);
  }
  // Segments of nearly equal summed cost, costs[u] that of unit u (Granule is 1 for so few).
  // Returns the first unit of each segment, and Units.
  std::vector<std::size_t> SplitByCost(const std::vector<std::size_t>& costs)
  {
    assert(costs.size() == this->Units && this->Granule == 1);
    std::uint64_t total = 0;
    for (std::size_t cost : costs)
    {
      total += cost;
    }
    std::size_t unit = 0;
    std::uint64_t before = 0;
    std::vector<std::size_t> fronts(this->Threads + 1, this->Units);
    for (std::size_t s = 0; s < this->Threads; ++s)
    {
      fronts[s] = unit;
      // Up to the unit boundary nearest its share of the cost; the last takes what is left.
      const std::uint64_t target = total * (s + 1) / this->Threads;
      while (
        unit < this->Units && (s + 1 == this->Threads || 2 * before + costs[unit] <= 2 * target))
      {
        before += costs[unit++];
      }
      this->Segments[s].Range.store(Pack(fronts[s], unit));
    }
    return fronts;
  }
  // The home segment of a task that runs on cpu (any where it is not known).
  std::size_t HomeOf(int cpu, std::size_t task) const
  {
    return (cpu >= 0 ? std::size_t(cpu) : task) % this->Threads;
  }
  // Runs body(begin, end) on runs of units until none is left, or until a task failed.
  template <class Body>
  void Work(const std::atomic<bool>& failed, std::size_t home, Body&& body)
  {
    for (std::size_t k = 0; k < this->Threads && !failed.load(std::memory_order_relaxed);)
    {
      const std::size_t segment = (home + k) % this->Threads;
      std::size_t begin, end;
      if (!this->Claim(segment, k == 0, begin, end))
      {
        ++k; // empty: the next segment's back
        continue;
      }
      begin *= this->Granule;
      end = std::min(this->Units, end * this->Granule);
      body(begin, end);
      // Read before the run is counted: a later stage, which starts only once it is, then
      // always ends later.
      const Clock::time_point now = Clock::now();
      if (this->Done.fetch_add(end - begin, std::memory_order_acq_rel) + (end - begin) ==
        this->Units)
      {
        this->Finished = now;
      }
    }
  }
  // Waits until every unit is done, or a task failed: only runs some running task claimed can
  // be outstanding, and a task that throws says so before it leaves.
  void Await(const std::atomic<bool>& failed) const
  {
    while (this->Done.load(std::memory_order_acquire) < this->Units &&
      !failed.load(std::memory_order_acquire))
    {
      std::this_thread::yield();
    }
  }

private:
  // The constructor's split: segment s starts at granule s * granules / Threads.
  std::size_t EvenFrontGranule(std::size_t s) const
  {
    const std::size_t granules = (this->Units + this->Granule - 1) / this->Granule;
    return std::size_t(std::uint64_t(granules) * s / this->Threads);
  }
  // 2^32 - 1 granules at most, so that a segment's ends pack into 64 bits.
  static constexpr std::size_t kMaxGranules = 0xffffffffu;
  static std::uint64_t Pack(std::size_t front, std::size_t back)
  {
    return std::uint64_t(front) << 32 | std::uint64_t(back);
  }
  // Claims granules [begin, end) of a segment, from its front or its back.
  bool Claim(std::size_t segment, bool fromFront, std::size_t& begin, std::size_t& end)
  {
    std::uint64_t packed = this->Segments[segment].Range.load(std::memory_order_relaxed);
    for (;;)
    {
      const std::size_t front = std::size_t(packed >> 32), back = std::size_t(packed & 0xffffffffu);
      if (front >= back)
      {
        return false;
      }
      const std::size_t left = back - front;
      const std::size_t run =
        std::min(left, std::min(this->MaximumRun, std::max(this->MinimumRun, left / 2)));
      begin = fromFront ? front : back - run;
      end = begin + run;
      const std::uint64_t claimed = fromFront ? Pack(end, back) : Pack(front, begin);
      if (this->Segments[segment].Range.compare_exchange_weak(
            packed, claimed, std::memory_order_relaxed))
      {
        return true;
      }
    }
  }
};

// The cyclic shift k under which the task whose bands are segment h, setting up vertex segment
// and binning chunk segment (h + k) % threads, binned the most of what its own bands draw: the
// sum over h of what chunk segment (h + k) % threads binned to band segment h (the chunk and
// vertex orders of a mesh go together). Its bands then read vertex records and bins its own
// core wrote, and the next frame's vertex stage writes lines its own core read last. On the
// benchmark's sphere the even mapping is the worst: each chunk half binned 86-100% of its cost
// to the other task's bands; shifted, two-thread frames took 3.49 -> 3.24, 3.45 -> 3.20 and
// 3.36 -> 3.14 ms at 79k triangles and 23.66 -> 22.60, 23.43 -> 22.37 ms at 1.3M (1920x1080,
// Phong, alternating blocks in one process). Ties keep current.
std::size_t ChooseHomeShift(const std::vector<std::uint32_t>& chunkBandCosts, const Stage& chunks,
  const std::vector<std::size_t>& bandFronts, std::size_t current)
{
  const std::size_t threads = chunks.Threads;
  const std::size_t bands = bandFronts.back();
  // votes[s * threads + h]: what chunk segment s binned to band segment h.
  std::vector<std::uint64_t> votes(threads * threads, 0);
  for (std::size_t s = 0; s < threads; ++s)
  {
    for (std::size_t chunk = chunks.EvenFront(s); chunk < chunks.EvenFront(s + 1); ++chunk)
    {
      const std::uint32_t* costs = chunkBandCosts.data() + chunk * bands;
      for (std::size_t h = 0; h < threads; ++h)
      {
        for (std::size_t band = bandFronts[h]; band < bandFronts[h + 1]; ++band)
        {
          votes[s * threads + h] += costs[band];
        }
      }
    }
  }
  auto score = [&](std::size_t k)
  {
    std::uint64_t sum = 0;
    for (std::size_t h = 0; h < threads; ++h)
    {
      sum += votes[(h + k) % threads * threads + h];
    }
    return sum;
  };
  std::size_t best = current % threads;
  std::uint64_t bestScore = score(best);
  for (std::size_t k = 0; k < threads; ++k)
  {
    const std::uint64_t candidate = score(k);
    if (candidate > bestScore)
    {
      best = k;
      bestScore = candidate;
    }
  }
  return best;
}

} // namespace

Renderer::Renderer()
{
  this->For = [](std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
  {
    if (count > 0)
    {
      body(0, count);
    }
  };
}

void Renderer::SetParallelFor(ParallelFor parallelFor, int threads)
{
  if (parallelFor)
  {
    this->For = std::move(parallelFor);
    this->Threads = std::max(threads, 1);
  }
}

bool Renderer::Render(
  const Scene& scene, const RenderSettings& settings, FrameBuffer& frame, RenderStats* stats)
{
  const Clock::time_point start = Clock::now();
  if (!frame.Resize(settings.Width, settings.Height))
  {
    return false;
  }
  static const TriangleMesh emptyMesh;
  Scene input = scene;
  if (!input.Mesh)
  {
    input.Mesh = &emptyMesh;
  }
  const TriangleMesh& mesh = *input.Mesh;

  Frame f;
  f.Input = &input;
  f.Settings = &settings;
  f.Output = &frame;
  f.ModelToClip = input.View.WorldToClip * input.ModelMatrix;
  f.NormalMatrix = glm::transpose(glm::inverse(glm::dmat3(input.ModelMatrix)));
  f.IdentityModel = input.ModelMatrix == glm::dmat4(1.0);
  f.Model = IlluminationModel(input.Surface, input.Lights, input.View.Position);
  f.ParallelViewVector = SafeNormalize(-input.View.ViewDirection);
  f.BandShift = BandShift(settings.Height);
  f.Bands = (settings.Height + (1 << f.BandShift) - 1) >> f.BandShift;
  f.Chunks = (mesh.Triangles.size() + kChunkSize - 1) / kChunkSize;
  f.Bump = input.Bump && input.Bump->IsValid() && input.BumpScale != 0.0f && mesh.HasTexCoords() &&
    settings.Mode != ShadingMode::Gouraud;
#if SCANSHADE_AVX512_SCAN
  f.Avx512Scan = HasAvx512() && settings.Instructions == InstructionLimit::None;
#else
  f.Avx512Scan = false;
#endif
  // Where scan conversion runs in AVX-512 (Phong, no bumps): the portable build keeps the
  // weights, which the kernel-equivalence test then compares the attributes against.
  f.Attributes = settings.Mode == ShadingMode::Phong && !f.Bump && f.Avx512Scan;
  f.Normals = nullptr;
  if (settings.Mode != ShadingMode::Flat)
  {
    if (mesh.HasNormals())
    {
      f.Normals = &mesh.Normals;
    }
    else
    {
      this->FallbackNormals = AveragedVertexNormals(mesh);
      f.Normals = &this->FallbackNormals;
    }
  }
  if (mesh.Triangles.size() > kMaxTriangles)
  {
    return false;
  }
  // Decided before anything below resets the row ranges. Both stamps are cleared until this
  // frame is complete, so that a frame that fails or throws half-way (into this buffer or, with
  // the row ranges half rebuilt, into another) is never taken for background.
  f.OutputHoldsLastFrame = this->LastStamp != 0 && frame.RenderStamp == this->LastStamp &&
    this->KeyWidth == settings.Width && this->KeyHeight == settings.Height &&
    frame.IntensityData() == this->LastIntensity && frame.DepthData() == this->LastDepth &&
    frame.MaskData() == this->LastMask &&
    glm::floatBitsToUint(settings.Background) == glm::floatBitsToUint(this->LastBackground);
  frame.ForgetContents();
  this->LastStamp = 0;
  f.TriangleIds = settings.TriangleIds ? frame.PrepareTriangleIds() : nullptr;
  this->PixelKey.resize(frame.GetNumberOfPixels());
  this->PixelTriangle.resize(frame.GetNumberOfPixels());
  this->PixelWeights.resize(frame.GetNumberOfPixels());
  if (this->KeyWidth != settings.Width || this->KeyHeight != settings.Height)
  {
    // A new size: every key is cleared once here; later frames clear only what they touched.
    std::fill(
      this->PixelKey.begin(), this->PixelKey.end(), -std::numeric_limits<float>::infinity());
    this->RowFirst.assign(settings.Height, settings.Width);
    this->RowLast.assign(settings.Height, 0);
    this->BandSpanned.clear(); // and no band spanned anything
    this->KeyWidth = settings.Width;
    this->KeyHeight = settings.Height;
  }
  if (this->BandSpanned.size() != std::size_t(f.Bands))
  {
    this->BandSpanned.assign(std::size_t(f.Bands), 0);
  }
  this->CoveredFirst.resize(settings.Height);
  this->CoveredLast.resize(settings.Height);

  RenderStats local;
  this->PrepareVertices(f);
  this->PrepareBins(f);
  struct BandOutcome
  {
    std::size_t Skipped = 0; // back faces skipped as hidden
    std::size_t Shaded = 0;  // pixels
    double RasterMs = 0.0;
    double ShadingMs = 0.0;
  };
  std::vector<BandOutcome> outcomes(f.Bands);
  // One parallel For a frame, not one per stage: VTK 9.2's STDThread backend starts a thread
  // pool for every For (about 0.2 ms with two threads here). Each task claims vertex blocks,
  // then chunks of the input to bin, then bands to scan-convert and shade, in turn; between
  // stages it waits until every unit of the stage is done. Only units some running task has
  // claimed can be outstanding, so the wait always ends, however the backend schedules the
  // tasks (a sequential one runs the first task through the whole frame and the others find
  // nothing left). Every unit writes its own part of the buffers, whichever thread runs it, so
  // the images do not depend on the schedule.
  const std::size_t threads = std::size_t(this->Threads);
  Stage vertices(mesh.Points.size(), threads, kVertexRun);
  Stage chunks(f.Chunks, threads);
  Stage bands(std::size_t(f.Bands), threads, 1, 1); // bands are coarse: one a claim
  // The bins' sizes are known only once binning is done; the first task there splits the bands
  // (0: not yet, 1: splitting, 2: split) and the others spin until it has: the wait is a few
  // microseconds, where std::call_once put them to sleep and waking one took tens.
  std::atomic<int> bandsCosted{ 0 };
  // The last frame's choice; one made for another thread count is only a worse guess.
  const std::size_t homeShift = this->HomeShift % threads;
  // An exception in a task ends the frame: the others stop claiming and waiting, and the first
  // exception is rethrown here once the For is over (the frame buffer's stamp is already clear).
  std::atomic<bool> failed{ false };
  std::mutex failureMutex;
  std::exception_ptr failure;
  // Progress only on the calling thread, which observers (a GUI's progress bar) expect, and each
  // fraction once however many of the tasks that thread runs.
  const std::thread::id caller = std::this_thread::get_id();
  double reported = 0.0; // the calling thread's alone
  auto report = [&](double fraction)
  {
    if (settings.Progress && std::this_thread::get_id() == caller && fraction > reported)
    {
      reported = fraction;
      settings.Progress(fraction);
    }
  };
  this->For(threads,
    [&](std::size_t task, std::size_t)
    {
      int cpu = -1;
#if defined(__linux__)
      cpu = sched_getcpu();
#endif
      const std::size_t home = vertices.HomeOf(cpu, task);       // of the bands
      const std::size_t dataHome = (home + homeShift) % threads; // of vertices and chunks
      try
      {
        vertices.Work(failed, dataHome,
          [&](std::size_t begin, std::size_t end) { this->SetUpVertices(f, begin, end); });
        vertices.Await(failed);
        report(0.2);
        chunks.Work(failed, dataHome,
          [&](std::size_t begin, std::size_t end) { this->BinTriangles(f, begin, end); });
        chunks.Await(failed);
        report(0.3);
        if (failed.load(std::memory_order_acquire))
        {
          return; // Await gave up: binning may still be writing the bins BandCosts reads
        }
        int unsplit = 0;
        if (bandsCosted.compare_exchange_strong(unsplit, 1, std::memory_order_acq_rel))
        {
          const std::vector<std::size_t> bandFronts = bands.SplitByCost(this->BandCosts(f));
          this->HomeShift = ChooseHomeShift(this->ChunkBandCosts, chunks, bandFronts, homeShift);
          bandsCosted.store(2, std::memory_order_release);
        }
        // A task that failed while splitting has said so, and the frame ends.
        while (bandsCosted.load(std::memory_order_acquire) != 2)
        {
          if (failed.load(std::memory_order_acquire))
          {
            return;
          }
          std::this_thread::yield();
        }
        // Each band is scan-converted and shaded by one task: shading needs only its own band's
        // visibility buffer. The split between the two is each band's own time, summed.
        std::unique_ptr<Scratch> scratch = this->AcquireScratch(home);
        bands.Work(failed, home,
          [&](std::size_t begin, std::size_t end)
          {
            for (std::size_t band = begin; band < end; ++band)
            {
              BandOutcome& outcome = outcomes[band];
              const Clock::time_point bandStart = Clock::now();
              outcome.Skipped = this->RasterizeBand(f, *scratch, int(band));
              this->BandSpanned[band] = this->SpannedPixels(f, int(band));
              const Clock::time_point bandRasterized = Clock::now();
              outcome.Shaded = this->ShadeBand(f, *scratch, int(band));
              if (f.TriangleIds)
              {
                this->WriteTriangleIds(f, int(band));
              }
              outcome.RasterMs = Milliseconds(bandStart, bandRasterized);
              outcome.ShadingMs = Milliseconds(bandRasterized, Clock::now());
            }
          });
        this->ReleaseScratch(std::move(scratch));
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure)
        {
          failure = std::current_exception();
        }
        failed.store(true, std::memory_order_release);
      }
    });
  if (failure)
  {
    std::rethrow_exception(failure);
  }
  // A stage without units ended where the one before it did.
  const Clock::time_point setUp = vertices.Units ? vertices.Finished : start;
  const Clock::time_point binned = chunks.Units ? chunks.Finished : setUp;
  report(1.0);
  const Clock::time_point shaded = Clock::now();
  static std::atomic<std::uint64_t> stamps{ 0 };
  this->LastStamp = frame.RenderStamp = ++stamps;
  this->LastIntensity = frame.IntensityData();
  this->LastDepth = frame.DepthData();
  this->LastMask = frame.MaskData();
  this->LastBackground = settings.Background;

  if (stats)
  {
    local.Triangles = mesh.Triangles.size();
    // The pass's wall time is split as the bands' own times split.
    double rasterMs = 0.0, shadingMs = 0.0;
    for (const BandOutcome& outcome : outcomes)
    {
      local.PixelsShaded += outcome.Shaded;
      local.BackFacesSkipped += outcome.Skipped;
      rasterMs += outcome.RasterMs;
      shadingMs += outcome.ShadingMs;
    }
    for (std::size_t clipped : this->ChunkClipped)
    {
      local.TrianglesClipped += clipped;
    }
    local.Threads = this->Threads;
    local.HomeShift = this->HomeShift;
    local.SetupMs = Milliseconds(start, setUp);
    local.BinningMs = Milliseconds(setUp, binned);
    const double passMs = Milliseconds(binned, shaded);
    const double rasterShare = rasterMs + shadingMs > 0.0 ? rasterMs / (rasterMs + shadingMs) : 0.5;
    local.RasterMs = passMs * rasterShare;
    local.ShadingMs = passMs - local.RasterMs;
    local.TotalMs = Milliseconds(start, shaded);
    local.Terms = f.Model.Terms();
    local.Kernel = KernelName(f);
    *stats = std::move(local);
  }
  return true;
}

void Renderer::PrepareVertices(const Frame& f)
{
  const std::size_t count = f.Input->Mesh->Points.size();
  this->VertexRaster.resize(count);
  this->VertexShading.resize(count);
  if (f.Settings->Mode == ShadingMode::Gouraud)
  {
    this->VertexIntensity.resize(count);
  }
}

#if SCANSHADE_AVX512_SCAN
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
// GCC 12's AVX-512 intrinsics pass _mm512_undefined_* values on (GCC bug 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
namespace
{

// What SetUpVertices reads besides the mesh, for SetUpVertexOctets.
struct VertexTransform
{
  const glm::dmat4* ModelToClip;
  const glm::dmat4* Model; // null for the identity
  const glm::dmat3* NormalMatrix;
  glm::dvec3 Eye, ViewDirection;
  bool Parallel;
  int Width, Height;
};

// x, y and z of eight packed dvec3 (24 doubles from a), each in a vector.
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET void Deinterleave3(
  const double* a, __m512d& x, __m512d& y, __m512d& z)
{
  const __m512d a0 = _mm512_loadu_pd(a), a1 = _mm512_loadu_pd(a + 8), a2 = _mm512_loadu_pd(a + 16);
  // Lanes 0-5 from a0 and a1 (indices 0-15), then lanes 6-7 from a2 (indices 8-15 of the second).
  const __m512i firstX = _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0);
  const __m512i firstY = _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0);
  const __m512i firstZ = _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0);
  x = _mm512_permutex2var_pd(
    _mm512_permutex2var_pd(a0, firstX, a1), _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13), a2);
  y = _mm512_permutex2var_pd(
    _mm512_permutex2var_pd(a0, firstY, a1), _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14), a2);
  z = _mm512_permutex2var_pd(
    _mm512_permutex2var_pd(a0, firstZ, a1), _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15), a2);
}

// Row r of m times (x, y, z, 1) as glm computes it: (m0 x + m1 y) + (m2 z + m3 1).
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET __m512d TransformRow(
  const glm::dmat4& m, int r, __m512d x, __m512d y, __m512d z)
{
  const __m512d one = _mm512_set1_pd(1.0);
  return _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(_mm512_set1_pd(m[0][r]), x),
                         _mm512_mul_pd(_mm512_set1_pd(m[1][r]), y)),
    _mm512_add_pd(
      _mm512_mul_pd(_mm512_set1_pd(m[2][r]), z), _mm512_mul_pd(_mm512_set1_pd(m[3][r]), one)));
}

// SetUpVertices' loop eight vertices at a time where scan conversion runs in AVX-512: each
// lane performs the scalar loop's double operations in glm's order (mat4 * vec4 as in
// TransformRow, mat3 * vec3 as (m0 x + m1 y) + m2 z, dot and length adding left to right), so
// the records are the same bit for bit. The scalar loop was bound by its divisions and square
// root, one vertex at a time. Returns where it stopped: the scalar loop sets up the rest.
template <class RasterRecord, class ShadingRecord>
SCANSHADE_AVX512_TARGET std::size_t SetUpVertexOctets(const VertexTransform& t,
  const glm::dvec3* points, const glm::vec3* normals, std::size_t begin, std::size_t end,
  RasterRecord* raster, ShadingRecord* shading)
{
  static_assert(sizeof(glm::dvec3) == 3 * sizeof(double) && sizeof(glm::vec3) == 3 * sizeof(float),
    "packed vectors");
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  const __m512d half = _mm512_set1_pd(0.5), sign = _mm512_set1_pd(-0.0);
  const __m512d width = _mm512_set1_pd(double(t.Width)), height = _mm512_set1_pd(double(t.Height));
  const __m512d largest = _mm512_set1_pd(std::numeric_limits<double>::max());
  std::size_t i = begin;
  for (; i + 8 <= end; i += 8)
  {
    __m512d x, y, z;
    Deinterleave3(&points[i].x, x, y, z);
    const __m512d clipX = TransformRow(*t.ModelToClip, 0, x, y, z);
    const __m512d clipY = TransformRow(*t.ModelToClip, 1, x, y, z);
    const __m512d clipZ = TransformRow(*t.ModelToClip, 2, x, y, z);
    const __m512d clipW = TransformRow(*t.ModelToClip, 3, x, y, z);
    __m512d world[3] = { x, y, z };
    if (t.Model)
    {
      for (int r = 0; r < 3; ++r)
      {
        world[r] = TransformRow(*t.Model, r, x, y, z);
      }
    }
    const __m512d eye[3] = { _mm512_sub_pd(world[0], _mm512_set1_pd(t.Eye.x)),
      _mm512_sub_pd(world[1], _mm512_set1_pd(t.Eye.y)),
      _mm512_sub_pd(world[2], _mm512_set1_pd(t.Eye.z)) };
    const __m256 depth = _mm512_cvtpd_ps(
      _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(eye[0], _mm512_set1_pd(t.ViewDirection.x)),
                      _mm512_mul_pd(eye[1], _mm512_set1_pd(t.ViewDirection.y))),
        _mm512_mul_pd(eye[2], _mm512_set1_pd(t.ViewDirection.z))));
    // DepthOutcode: ordered comparisons, false for NaN as the scalar < and >.
    const __mmask8 nearOut = _mm512_cmp_pd_mask(clipZ, _mm512_xor_pd(clipW, sign), _CMP_LT_OQ);
    const __mmask8 farOut = _mm512_cmp_pd_mask(clipZ, clipW, _CMP_GT_OQ);
    const __m256i outcode = _mm256_or_si256(_mm256_maskz_mov_epi32(nearOut, _mm256_set1_epi32(1)),
      _mm256_maskz_mov_epi32(farOut, _mm256_set1_epi32(2)));
    // ToWindow and NearnessKey each divide 1 by the same w: one quotient serves both.
    const __m512d inverseW = _mm512_div_pd(one, clipW);
    const __m512d windowX = _mm512_mul_pd(
      _mm512_add_pd(_mm512_mul_pd(_mm512_mul_pd(clipX, inverseW), half), half), width);
    const __m512d windowY = _mm512_mul_pd(
      _mm512_add_pd(_mm512_mul_pd(_mm512_mul_pd(clipY, inverseW), half), half), height);
    // -depth in double rounds to the float -depth exactly.
    const __m256 key = _mm256_maskz_mov_ps(__mmask8(~(nearOut | farOut)),
      t.Parallel ? _mm256_xor_ps(depth, _mm256_set1_ps(-0.0f)) : _mm512_cvtpd_ps(inverseW));
    __m256 normal[3] = { _mm256_setzero_ps(), _mm256_setzero_ps(), _mm256_setzero_ps() };
    if (normals)
    {
      __m512d n[3];
      {
        // Eight packed vec3 of float: 24 floats, widened to double as the scalar dvec3(n).
        const __m512 low = _mm512_loadu_ps(&normals[i].x);
        const __m512 high = _mm512_castps256_ps512(_mm256_loadu_ps(&normals[i].x + 16));
        for (int k = 0; k < 3; ++k)
        {
          const __m512i lanes = _mm512_setr_epi32(
            k, k + 3, k + 6, k + 9, k + 12, k + 15, k + 18, k + 21, 0, 0, 0, 0, 0, 0, 0, 0);
          n[k] = _mm512_cvtps_pd(_mm512_castps512_ps256(_mm512_permutex2var_ps(low, lanes, high)));
        }
      }
      if (t.Model)
      {
        const glm::dmat3& m = *t.NormalMatrix;
        __m512d turned[3];
        for (int r = 0; r < 3; ++r)
        {
          turned[r] = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(_mm512_set1_pd(m[0][r]), n[0]),
                                      _mm512_mul_pd(_mm512_set1_pd(m[1][r]), n[1])),
            _mm512_mul_pd(_mm512_set1_pd(m[2][r]), n[2]));
        }
        for (int r = 0; r < 3; ++r)
        {
          n[r] = turned[r];
        }
      }
      // SafeNormalize: n / |n| where |n| is positive and finite, else zero.
      const __m512d length = _mm512_sqrt_pd(
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(n[0], n[0]), _mm512_mul_pd(n[1], n[1])),
          _mm512_mul_pd(n[2], n[2])));
      const __mmask8 whole = _mm512_cmp_pd_mask(length, zero, _CMP_GT_OQ) &
        _mm512_cmp_pd_mask(length, largest, _CMP_LE_OQ);
      for (int k = 0; k < 3; ++k)
      {
        normal[k] = _mm256_maskz_mov_ps(whole, _mm512_cvtpd_ps(_mm512_div_pd(n[k], length)));
      }
    }
    // The records are stored as the scalar loop stores them, from lanes kept on the stack.
    alignas(64) double wx[8], wy[8];
    alignas(32) float keys[8], fields[6][8];
    alignas(32) std::uint32_t codes[8];
    _mm512_store_pd(wx, windowX);
    _mm512_store_pd(wy, windowY);
    _mm256_store_ps(keys, key);
    _mm256_store_si256(reinterpret_cast<__m256i*>(codes), outcode);
    for (int k = 0; k < 3; ++k)
    {
      _mm256_store_ps(fields[k], _mm512_cvtpd_ps(eye[k]));
      _mm256_store_ps(fields[3 + k], normal[k]);
    }
    for (int lane = 0; lane < 8; ++lane)
    {
      RasterRecord& r = raster[i + std::size_t(lane)];
      r.Window = glm::dvec2(wx[lane], wy[lane]);
      r.Key = keys[lane];
      r.Outcode = codes[lane];
      ShadingRecord& v = shading[i + std::size_t(lane)];
      v.EyePosition = glm::vec3(fields[0][lane], fields[1][lane], fields[2][lane]);
      v.Normal = glm::vec3(fields[3][lane], fields[4][lane], fields[5][lane]);
    }
  }
  return i;
}

} // namespace
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic pop
#endif
#endif

void Renderer::SetUpVertices(const Frame& f, std::size_t begin, std::size_t end)
{
  const Camera& camera = f.Input->View;
  const bool gouraud = f.Settings->Mode == ShadingMode::Gouraud;
  const int width = f.Settings->Width;
  const int height = f.Settings->Height;
  const bool identityModel = f.IdentityModel;
  const std::size_t first = begin;
#if SCANSHADE_AVX512_SCAN
  if (f.Avx512Scan)
  {
    const VertexTransform transform{ &f.ModelToClip,
      identityModel ? nullptr : &f.Input->ModelMatrix, &f.NormalMatrix, camera.Position,
      camera.ViewDirection, camera.Parallel, width, height };
    begin = SetUpVertexOctets(transform, f.Input->Mesh->Points.data(),
      f.Normals ? f.Normals->data() : nullptr, begin, end, this->VertexRaster.data(),
      this->VertexShading.data());
  }
#endif
  for (std::size_t i = begin; i < end; ++i)
  {
    const Frame::Projected projected = f.Project(i);
    const glm::dvec4& clip = projected.Clip;
    const std::uint32_t outcode = DepthOutcode(clip);
    // Only vertices between the near and far planes are ever keyed (the others belong to
    // clipped triangles, keyed per clipped corner); their w >= near > 0.
    const float key = outcode == 0 ? NearnessKey(camera.Parallel, clip.w, projected.Depth) : 0.0f;
    this->VertexRaster[i] = { ToWindow(clip, width, height), key, outcode };
    ShadingVertex& shading = this->VertexShading[i];
    shading.EyePosition = glm::vec3(projected.EyeRelative);
    shading.Normal = glm::vec3(0.0f);
    if (f.Normals)
    {
      const glm::dvec3 normal((*f.Normals)[i]);
      shading.Normal = SafeNormalize(identityModel ? normal : f.NormalMatrix * normal);
    }
  }
  if (gouraud)
  {
    // Lit with the normal as given: right for every front-facing triangle. Back-facing ones
    // under two-sided lighting relight their corners with flipped normals when they show.
    std::unique_ptr<Scratch> scratch = this->AcquireScratch();
    this->LightVertices(f, *scratch, first, end);
    this->ReleaseScratch(std::move(scratch));
  }
}

namespace
{

// The clipped polygon of a triangle whose corners straddle the near or far plane, from its
// corners projected again (rare: not worth keeping every vertex's clip coordinates).
// project(i) is Frame::Project.
template <class Project>
int ClipToPolygon(
  const Project& project, const glm::u32vec3& t, ClipVertex polygon[kMaxClippedVertices])
{
  ClipVertex corners[3];
  const glm::dvec2 identity[3] = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 0.0, 1.0 } };
  for (int k = 0; k < 3; ++k)
  {
    const auto projected = project(t[k]);
    corners[k] = { projected.Clip, double(projected.Depth), identity[k] };
  }
  return ClipTriangleNearFar(corners, polygon);
}

} // namespace

// An unclipped back face as binning leaves it for scan conversion, which skips it in a band
// whose front faces hide it: what that test needs, worked out once from the corners binning
// has at hand, so that a skipped face is never read again. Gathering the corners again in
// every band cost scan conversion a fifth of its time at 1.3M triangles (23.9 -> 18.5 ms, one
// thread; binning 9.2 -> 11.4 ms).
struct Renderer::BackFace
{
  std::uint32_t Triangle;
  float Nearest; // the largest key a pixel it covers can get, with the margin; +inf: drawn
  std::int16_t ColumnLow, ColumnHigh, RowLow, RowHigh; // the widened box, inclusive, unclamped
};

namespace
{

// The face's record, from its corners' keys, box (low, high) and SignedArea2. It loses the
// z-test at every pixel it could cover where the keys there all exceed Nearest. A pixel's key
// is K0 + b1 (K1 - K0) + b2 (K2 - K0) in float, from the weights at a covered pixel centre,
// which are within the triangle up to roundings: the key exceeds the largest corner key by at
// most a few float ulps of |K| plus (K differences) times the weights' excess. That excess stays
// below 1e-3 only for triangles that are not slivers (twice the area at least 1e-6 of the squared
// bounding box side: the weight planes keep about ten correct digits), not tiny (side at least 1/16
// pixel) and not far outside the image (|coordinates| <= 16384: the coverage of a centre is decided
// within about 2e-11 pixels); other triangles are drawn. The margin below is ten times that bound.
// Keys must not all be subnormal: there each operation rounds by a fixed step the relative margin
// does not cover (with the largest |K| at least FLT_MIN the margin is above 80 such steps). The
// bounding box is widened by a pixel, so a span end rounded past a corner stays inside it.
Renderer::BackFace MakeBackFace(std::uint32_t triangle, const float (&key)[3], double area2,
  const glm::dvec2& low, const glm::dvec2& high)
{
  const double side = std::max(high.x - low.x, high.y - low.y);
  constexpr double kFar = 16384.0;
  const float largest = std::max({ std::abs(key[0]), std::abs(key[1]), std::abs(key[2]) });
  // Non-short-circuit &: one well-predicted branch instead of seven (every one false for NaN).
  const bool drawable = (side >= 1.0 / 16.0) & (std::abs(area2) >= 1e-6 * side * side) &
    (low.x >= -kFar) & (low.y >= -kFar) & (high.x <= kFar) & (high.y <= kFar) &
    (largest >= std::numeric_limits<float>::min());
  Renderer::BackFace face;
  face.Triangle = triangle;
  if (!drawable)
  {
    // Never hidden: HiddenBackFace draws a face whose Nearest is +inf.
    face.Nearest = std::numeric_limits<float>::infinity();
    face.ColumnLow = face.RowLow = face.ColumnHigh = face.RowHigh = 0;
    return face;
  }
  face.Nearest = std::max({ key[0], key[1], key[2] }) +
    1e-5f * (std::abs(key[0]) + std::abs(key[1]) + std::abs(key[2])) +
    1e-2f * (std::abs(key[1] - key[0]) + std::abs(key[2] - key[0]));
  // floor as truncation and a correction (FloorOf): exact within +-16384, and without SSE4.1
  // (the portable build) std::floor is a long sequence. Widened by one: int16 holds them.
  face.RowLow = std::int16_t(FloorOf(low.y) - 1);
  face.RowHigh = std::int16_t(FloorOf(high.y) + 1);
  face.ColumnLow = std::int16_t(FloorOf(low.x) - 1);
  face.ColumnHigh = std::int16_t(FloorOf(high.x) + 1);
  return face;
}

#if SCANSHADE_AVX512_SCAN
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
// GCC 12's AVX-512 intrinsics pass _mm512_undefined_* values on, which its own
// -Wmaybe-uninitialized and -Wuninitialized then report (GCC bug 105593, fixed in GCC 13).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
// FirstCentresAtOrAfter in eight lanes, clamped to [lowest, highest]: the same subtraction, max,
// min, truncation and comparison lane by lane (vmaxpd, like maxpd, gives its second operand for
// NaN), so the same integers.
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET __m256i FirstCentresAtOrAfter8(
  __m512d coordinate, __m512d lowest, __m512d highest)
{
  const __m512d low = _mm512_max_pd(_mm512_sub_pd(coordinate, _mm512_set1_pd(0.5)), lowest);
  const __m512d v = _mm512_min_pd(low, highest);
  const __m256i truncated = _mm512_cvttpd_epi32(v);
  const __mmask8 below = _mm512_cmp_pd_mask(_mm512_cvtepi32_pd(truncated), v, _CMP_LT_OQ);
  return _mm256_mask_add_epi32(truncated, below, truncated, _mm256_set1_epi32(1));
}

// The same, clamped to [0, highest].
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET __m256i FirstCentresAtOrAfter8(
  __m512d coordinate, __m512d highest)
{
  return FirstCentresAtOrAfter8(coordinate, _mm512_setzero_pd(), highest);
}

// What BinTriangles does with eight consecutive triangles, by lane (bit i: triangle i).
struct BinnedOctet
{
  unsigned Scalar; // clipped or wholly beyond a plane: binned by the scalar loop
  unsigned Front;  // binned with the front faces, into bands BandFirst..BandLast
  unsigned Back;   // deferred as a back face: the BackFace fields below
  alignas(32) std::int32_t BandFirst[8], BandLast[8];
  alignas(32) float Nearest[8];
  alignas(32) std::int32_t ColumnLow[8], ColumnHigh[8], RowLow[8], RowHigh[8];
};

// std::max(a, b) lane by lane, (a < b) ? b : a: NaN in either gives a (vmaxps and vmaxpd give
// their second operand).
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET __m512d StdMax(__m512d a, __m512d b)
{
  return _mm512_mask_blend_pd(_mm512_cmp_pd_mask(a, b, _CMP_LT_OQ), a, b);
}

SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET __m256 StdMax(__m256 a, __m256 b)
{
  return _mm256_mask_blend_ps(_mm256_cmp_ps_mask(a, b, _CMP_LT_OQ), a, b);
}

SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET __m512 StdMax(__m512 a, __m512 b)
{
  return _mm512_mask_blend_ps(_mm512_cmp_ps_mask(a, b, _CMP_LT_OQ), a, b);
}

// std::min(a, b) lane by lane, (b < a) ? b : a: NaN in either gives a.
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET __m512 StdMin(__m512 a, __m512 b)
{
  return _mm512_mask_blend_ps(_mm512_cmp_ps_mask(b, a, _CMP_LT_OQ), a, b);
}

// FloorOf lane by lane: truncation, less one where it rounded up.
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET __m256i FloorsOf8(__m512d x)
{
  const __m256i truncated = _mm512_cvttpd_epi32(x);
  const __mmask8 above = _mm512_cmp_pd_mask(_mm512_cvtepi32_pd(truncated), x, _CMP_GT_OQ);
  return _mm256_mask_sub_epi32(truncated, above, truncated, _mm256_set1_epi32(1));
}

// BinTriangles' decisions for triangles[0..8) where scan conversion runs in AVX-512: the
// corners' records gathered into lanes, and lane by lane the scalar loop's operations on
// unclipped triangles (CornerBox's vminpd and vmaxpd, FirstCentresAtOrAfter8, the shoelace and
// SignedArea2 in the same order, MakeBackFace's comparisons as std::max and std::abs make them),
// so the same bins and back-face records. Lanes with an outcode go to the scalar loop. Binning
// (medians of alternating blocks in one process, 1920x1080): 0.86 -> 0.75 ms at 79k triangles
// with one thread, 0.46-0.55 -> 0.42-0.43 ms with two, 19.7 -> 16.7 ms at 1.3M with one. What is
// left is mostly the gathers' wait for the records and the bins' pushes.
template <class RasterRecord>
SCANSHADE_AVX512_TARGET void BinTriangleOctet(const glm::u32vec3* triangles,
  const RasterRecord* vertices, int width, int height, bool cullBack, bool cullFront,
  bool deferBackFaces, unsigned bandShift, BinnedOctet& out)
{
  static_assert(sizeof(RasterRecord) == 24 && offsetof(RasterRecord, Window) == 0 &&
      offsetof(RasterRecord, Key) == 16 && offsetof(RasterRecord, Outcode) == 20,
    "a record is three 64-bit words: x, y, key and outcode");
  static_assert(sizeof(glm::u32vec3) == 3 * sizeof(std::uint32_t), "packed triangles");
  const auto* indices = reinterpret_cast<const std::uint32_t*>(triangles);
  const __m512i first16 = _mm512_loadu_si512(indices);
  const __m512i last8 =
    _mm512_castsi256_si512(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(indices + 16)));
  __m512d x[3], y[3];
  __m256 key[3];
  __m256i outcodes = _mm256_setzero_si256();
  const auto* words = reinterpret_cast<const long long*>(vertices);
  for (int c = 0; c < 3; ++c)
  {
    // Corner c of each triangle (indices c, c + 3, ... of the 24), times 3 words a record.
    const __m512i pick = _mm512_setr_epi32(
      c, c + 3, c + 6, c + 9, c + 12, c + 15, c + 18, c + 21, 0, 0, 0, 0, 0, 0, 0, 0);
    const __m512i corner = _mm512_cvtepu32_epi64(
      _mm512_castsi512_si256(_mm512_permutex2var_epi32(first16, pick, last8)));
    const __m512i word = _mm512_add_epi64(_mm512_slli_epi64(corner, 1), corner);
    x[c] = _mm512_i64gather_pd(word, words, 8);
    y[c] = _mm512_i64gather_pd(word, words + 1, 8);
    const __m512i keyAndOutcode = _mm512_i64gather_epi64(word, words + 2, 8);
    key[c] = _mm256_castsi256_ps(_mm512_cvtepi64_epi32(keyAndOutcode));
    outcodes =
      _mm256_or_si256(outcodes, _mm512_cvtepi64_epi32(_mm512_srli_epi64(keyAndOutcode, 32)));
  }
  const __mmask8 scalar = _mm256_test_epi32_mask(outcodes, outcodes);
  __m512d lowX = x[0], lowY = y[0], highX = x[0], highY = y[0];
  for (int c = 1; c < 3; ++c)
  {
    lowX = _mm512_min_pd(x[c], lowX);
    lowY = _mm512_min_pd(y[c], lowY);
    highX = _mm512_max_pd(x[c], highX);
    highY = _mm512_max_pd(y[c], highY);
  }
  const __m512d widths = _mm512_set1_pd(double(width)), heights = _mm512_set1_pd(double(height));
  const __m256i columnBegin = FirstCentresAtOrAfter8(lowX, widths);
  const __m256i rowBegin = FirstCentresAtOrAfter8(lowY, heights);
  const __m256i columnEnd = FirstCentresAtOrAfter8(highX, widths);
  const __m256i rowEnd = FirstCentresAtOrAfter8(highY, heights);
  __mmask8 kept =
    _mm256_mask_cmplt_epi32_mask(_mm256_cmplt_epi32_mask(rowBegin, rowEnd), columnBegin, columnEnd);
  const __m512d zero = _mm512_setzero_pd();
  if (cullBack || cullFront)
  {
    __m512d area2 = zero;
    for (int c = 0; c < 3; ++c)
    {
      const int n = c + 1 < 3 ? c + 1 : 0;
      area2 =
        _mm512_add_pd(area2, _mm512_sub_pd(_mm512_mul_pd(x[c], y[n]), _mm512_mul_pd(x[n], y[c])));
    }
    if (cullBack)
    {
      kept &= _mm512_cmp_pd_mask(area2, zero, _CMP_GT_OQ);
    }
    if (cullFront)
    {
      kept &= _mm512_cmp_pd_mask(area2, zero, _CMP_LT_OQ);
    }
  }
  _mm256_store_si256(
    reinterpret_cast<__m256i*>(out.BandFirst), _mm256_srli_epi32(rowBegin, bandShift));
  _mm256_store_si256(reinterpret_cast<__m256i*>(out.BandLast),
    _mm256_srli_epi32(_mm256_sub_epi32(rowEnd, _mm256_set1_epi32(1)), bandShift));
  out.Scalar = scalar;
  kept &= __mmask8(~scalar);
  if (!deferBackFaces)
  {
    out.Front = kept;
    out.Back = 0;
    return;
  }
  const __m512d area2 =
    _mm512_sub_pd(_mm512_mul_pd(_mm512_sub_pd(x[1], x[0]), _mm512_sub_pd(y[2], y[0])),
      _mm512_mul_pd(_mm512_sub_pd(x[2], x[0]), _mm512_sub_pd(y[1], y[0])));
  const __mmask8 back = kept & _mm512_cmp_pd_mask(area2, zero, _CMP_LT_OQ);
  out.Front = kept & ~back;
  out.Back = back;
  if (!back)
  {
    return;
  }
  // MakeBackFace.
  const __m512d side = StdMax(_mm512_sub_pd(highX, lowX), _mm512_sub_pd(highY, lowY));
  const __m512d far = _mm512_set1_pd(16384.0), minusFar = _mm512_set1_pd(-16384.0);
  const __m256 signBit = _mm256_set1_ps(-0.0f);
  const __m256 size0 = _mm256_andnot_ps(signBit, key[0]);
  const __m256 size1 = _mm256_andnot_ps(signBit, key[1]);
  const __m256 size2 = _mm256_andnot_ps(signBit, key[2]);
  const __m256 largest = StdMax(StdMax(size0, size1), size2);
  const __mmask8 drawable = _mm512_cmp_pd_mask(side, _mm512_set1_pd(1.0 / 16.0), _CMP_GE_OQ) &
    _mm512_cmp_pd_mask(_mm512_andnot_pd(_mm512_set1_pd(-0.0), area2),
      _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(1e-6), side), side), _CMP_GE_OQ) &
    _mm512_cmp_pd_mask(lowX, minusFar, _CMP_GE_OQ) &
    _mm512_cmp_pd_mask(lowY, minusFar, _CMP_GE_OQ) & _mm512_cmp_pd_mask(highX, far, _CMP_LE_OQ) &
    _mm512_cmp_pd_mask(highY, far, _CMP_LE_OQ) &
    _mm256_cmp_ps_mask(largest, _mm256_set1_ps(std::numeric_limits<float>::min()), _CMP_GE_OQ);
  const __m256 margin =
    _mm256_mul_ps(_mm256_set1_ps(1e-5f), _mm256_add_ps(_mm256_add_ps(size0, size1), size2));
  const __m256 spread = _mm256_mul_ps(_mm256_set1_ps(1e-2f),
    _mm256_add_ps(_mm256_andnot_ps(signBit, _mm256_sub_ps(key[1], key[0])),
      _mm256_andnot_ps(signBit, _mm256_sub_ps(key[2], key[0]))));
  const __m256 nearest =
    _mm256_add_ps(_mm256_add_ps(StdMax(StdMax(key[0], key[1]), key[2]), margin), spread);
  _mm256_store_ps(out.Nearest,
    _mm256_mask_blend_ps(
      drawable, _mm256_set1_ps(std::numeric_limits<float>::infinity()), nearest));
  const __m256i one = _mm256_set1_epi32(1);
  _mm256_store_si256(
    reinterpret_cast<__m256i*>(out.RowLow), _mm256_maskz_sub_epi32(drawable, FloorsOf8(lowY), one));
  _mm256_store_si256(reinterpret_cast<__m256i*>(out.RowHigh),
    _mm256_maskz_add_epi32(drawable, FloorsOf8(highY), one));
  _mm256_store_si256(reinterpret_cast<__m256i*>(out.ColumnLow),
    _mm256_maskz_sub_epi32(drawable, FloorsOf8(lowX), one));
  _mm256_store_si256(reinterpret_cast<__m256i*>(out.ColumnHigh),
    _mm256_maskz_add_epi32(drawable, FloorsOf8(highX), one));
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic pop
#endif
#endif

} // namespace

void Renderer::PrepareBins(const Frame& f)
{
  this->BandTriangles.resize(f.Bands);
  this->ChunkClipped.assign(f.Chunks, 0);
  this->ChunkBandCosts.resize(f.Chunks * std::size_t(f.Bands));
  auto reset = [&f](auto& bins)
  {
    bins.resize(f.Chunks);
    for (auto& chunk : bins)
    {
      chunk.resize(f.Bands);
      for (auto& band : chunk)
      {
        band.clear(); // keeps its capacity for the next frame
      }
    }
  };
  reset(this->Bins);
  reset(this->BackBins);
}

std::vector<std::size_t> Renderer::BandCosts(const Frame& f) const
{
  // Relative costs: the faces binned to the band, weighted by kFrontFaceCost and kBackFaceCost
  // (ChunkBandCosts), and the pixels the band's rows spanned in the last frame (BandSpanned;
  // none after a resize), a guess that is right for a scene redrawn. Only the schedule depends
  // on it, never the image.
  const std::size_t bands = std::size_t(f.Bands);
  std::vector<std::size_t> costs(bands, 64); // clearing the rows and merging the bins
  for (std::size_t band = 0; band < bands; ++band)
  {
    costs[band] += this->BandSpanned[band];
  }
  for (std::size_t chunk = 0; chunk < f.Chunks; ++chunk)
  {
    const std::uint32_t* chunkCosts = this->ChunkBandCosts.data() + chunk * bands;
    for (std::size_t band = 0; band < bands; ++band)
    {
      costs[band] += chunkCosts[band];
    }
  }
  return costs;
}

std::size_t Renderer::SpannedPixels(const Frame& f, int band) const
{
  std::size_t pixels = 0;
  const std::pair<int, int> rows = f.BandRows(band);
  for (int row = rows.first; row < rows.second; ++row)
  {
    pixels += std::size_t(std::max(0, this->RowLast[row] - this->RowFirst[row]));
  }
  return pixels;
}

void Renderer::BinTriangles(const Frame& f, std::size_t chunkBegin, std::size_t chunkEnd)
{
  const TriangleMesh& mesh = *f.Input->Mesh;
  const int width = f.Settings->Width;
  const int height = f.Settings->Height;
  const bool deferBackFaces = !f.Settings->DrawHiddenBackFaces;
  const bool cullBack = f.Settings->BackfaceCulling;
  const bool cullFront = f.Settings->FrontfaceCulling;
  const unsigned bandShift = unsigned(f.BandShift);
  // Locals, not members read through this: the bins' push_back could alias them, so the
  // compiler would reload each of them for every triangle.
  const glm::u32vec3* triangles = mesh.Triangles.data();
  const RasterVertex* vertices = this->VertexRaster.data();
  for (std::size_t chunk = chunkBegin; chunk < chunkEnd; ++chunk)
  {
    const std::size_t first = chunk * kChunkSize;
    const std::size_t last = std::min(first + kChunkSize, mesh.Triangles.size());
    std::vector<std::uint32_t>* front = this->Bins[chunk].data();
    std::vector<BackFace>* back = this->BackBins[chunk].data();
    auto binFront = [front](std::size_t t, unsigned bandFirst, unsigned bandLast)
    {
      for (unsigned band = bandFirst; band <= bandLast; ++band)
      {
        front[band].push_back(static_cast<std::uint32_t>(t));
      }
    };
    auto binBack = [back](const BackFace& face, unsigned bandFirst, unsigned bandLast)
    {
      for (unsigned band = bandFirst; band <= bandLast; ++band)
      {
        // Field by field from registers: push_back(face) stored the fields to the stack
        // one by one and loaded them as one 16-byte copy, a store-forwarding stall that
        // cost binning 15% of its time.
        BackFace& slot = back[band].emplace_back();
        slot.Triangle = face.Triangle;
        slot.Nearest = face.Nearest;
        slot.ColumnLow = face.ColumnLow;
        slot.ColumnHigh = face.ColumnHigh;
        slot.RowLow = face.RowLow;
        slot.RowHigh = face.RowHigh;
      }
    };
    auto bin = [&](std::size_t t)
    {
      const glm::u32vec3& tri = triangles[t];
      const unsigned o0 = vertices[tri[0]].Outcode;
      const unsigned o1 = vertices[tri[1]].Outcode;
      const unsigned o2 = vertices[tri[2]].Outcode;
      if (o0 & o1 & o2)
      {
        return; // wholly in front of the near plane or beyond the far plane
      }
      glm::dvec2 window[kMaxClippedVertices];
      int corners = 3;
      const bool clipped = (o0 | o1 | o2) != 0;
      if (!clipped)
      {
        for (int k = 0; k < 3; ++k)
        {
          window[k] = vertices[tri[k]].Window;
        }
      }
      else
      {
        ++this->ChunkClipped[chunk];
        ClipVertex polygon[kMaxClippedVertices];
        corners = ClipToPolygon([&f](std::size_t i) { return f.Project(i); }, tri, polygon);
        for (int k = 0; k < corners; ++k)
        {
          window[k] = ToWindow(polygon[k].Clip, width, height);
        }
      }
      if (corners < 3)
      {
        return;
      }
#if defined(__SSE2__)
      // x and y in the two lanes of one register: the same min, max, truncation and
      // comparison as glm::min, glm::max and FirstCentreAtOrAfter, lane by lane, so the
      // same integers in half the instructions (binning is bound by their count).
      __m128d lowPair, highPair;
      CornerBox(window, corners, lowPair, highPair);
      const __m128d size = _mm_set_pd(double(height), double(width));
      int begins[2], ends[2];
      FirstCentresAtOrAfter(lowPair, size, begins);
      FirstCentresAtOrAfter(highPair, size, ends);
      const int columnBegin = begins[0], rowBegin = begins[1];
      const int columnEnd = ends[0], rowEnd = ends[1];
#else
      glm::dvec2 low = window[0];
      glm::dvec2 high = window[0];
      for (int k = 1; k < corners; ++k)
      {
        low = glm::min(low, window[k]);
        high = glm::max(high, window[k]);
      }
      const int rowBegin = FirstCentreAtOrAfter(low.y, 0, height);
      const int rowEnd = FirstCentreAtOrAfter(high.y, 0, height);
      const int columnBegin = FirstCentreAtOrAfter(low.x, 0, width);
      const int columnEnd = FirstCentreAtOrAfter(high.x, 0, width);
#endif
      if (cullBack || cullFront)
      {
        double area2 = 0.0; // shoelace: positive when counter-clockwise (front facing)
        for (int k = 0; k < corners; ++k)
        {
          const glm::dvec2& next = window[k + 1 < corners ? k + 1 : 0];
          area2 += window[k].x * next.y - next.x * window[k].y;
        }
        // A zero (or NaN) area faces neither way and is culled either way: it covers nothing.
        if ((cullBack && !(area2 > 0.0)) || (cullFront && !(area2 < 0.0)))
        {
          return;
        }
      }
      // Bounding box in pixel centres: a triangle that holds no centre is dropped here.
      if (rowBegin >= rowEnd || columnBegin >= columnEnd)
      {
        return;
      }
      // Rows are non-negative here: their band is a plain shift.
      const unsigned bandFirst = unsigned(rowBegin) >> bandShift;
      const unsigned bandLast = unsigned(rowEnd - 1) >> bandShift;
      // Unclipped back faces wait in bins of their own until the front faces are drawn (the
      // set-up's signed area, by the same operations).
      const double area2 = deferBackFaces && !clipped ? SignedArea2(window) : 0.0;
      if (area2 < 0.0)
      {
        const float key[3] = { vertices[tri[0]].Key, vertices[tri[1]].Key, vertices[tri[2]].Key };
#if defined(__SSE2__)
        glm::dvec2 low, high;
        _mm_storeu_pd(&low.x, lowPair);
        _mm_storeu_pd(&high.x, highPair);
#endif
        binBack(
          MakeBackFace(static_cast<std::uint32_t>(t), key, area2, low, high), bandFirst, bandLast);
        return;
      }
      binFront(t, bandFirst, bandLast);
    };
#if SCANSHADE_AVX512_SCAN
    // Eight at a time where scan conversion runs in AVX-512, binned in input order lane by lane,
    // so that the bins are the scalar loop's. The scalar body, for the octets' clipped lanes and
    // the tail, is written once: with two copies GCC stopped inlining MakeBackFace and the bins'
    // push_back into the portable build's loop.
    BinnedOctet octet;
    bool inOctet = false;
#endif
    for (std::size_t t = first; t < last; ++t)
    {
#if SCANSHADE_AVX512_SCAN
      const unsigned lane = unsigned(t - first) % 8;
      if (lane == 0)
      {
        inOctet = f.Avx512Scan && t + 8 <= last;
        if (inOctet)
        {
          BinTriangleOctet(triangles + t, vertices, width, height, cullBack, cullFront,
            deferBackFaces, bandShift, octet);
        }
      }
      if (inOctet)
      {
        const unsigned bit = 1u << lane;
        const unsigned bandFirst = unsigned(octet.BandFirst[lane]);
        const unsigned bandLast = unsigned(octet.BandLast[lane]);
        if (octet.Front & bit)
        {
          binFront(t, bandFirst, bandLast);
          continue;
        }
        if (octet.Back & bit)
        {
          BackFace face;
          face.Triangle = static_cast<std::uint32_t>(t);
          face.Nearest = octet.Nearest[lane];
          face.ColumnLow = std::int16_t(octet.ColumnLow[lane]);
          face.ColumnHigh = std::int16_t(octet.ColumnHigh[lane]);
          face.RowLow = std::int16_t(octet.RowLow[lane]);
          face.RowHigh = std::int16_t(octet.RowHigh[lane]);
          binBack(face, bandFirst, bandLast);
          continue;
        }
        if (!(octet.Scalar & bit))
        {
          continue; // dropped: no pixel centre in its box, or culled
        }
      }
#endif
      bin(t);
    }
    // At most (kFrontFaceCost + kBackFaceCost) kChunkSize: no overflow.
    std::uint32_t* costs = this->ChunkBandCosts.data() + chunk * std::size_t(f.Bands);
    for (int band = 0; band < f.Bands; ++band)
    {
      costs[band] =
        std::uint32_t(kFrontFaceCost * front[band].size() + kBackFaceCost * back[band].size());
    }
  }
}

namespace
{

// What shading a pixel of one triangle needs, set up once per triangle and band: one entry per
// entry of the band's triangle list, so nothing is set up twice and nothing evicts anything.
// Only the shading mode's part is filled in; the entry is kept small (84 bytes) because a fine
// mesh sets up nearly one triangle per pixel and the array is read at random.
struct TriangleSetup
{
  float Q1, Q2; // 1/w at corners 1 and 2: perspective weights
  float Sign;   // -1: back-facing under two-sided lighting
  // Each corner's (or step's) position and normal together, as a ShadingVertex holds them: the
  // AVX-512 set-up makes each pair in one register.
  struct PhongPart
  {
    glm::vec3 P0, N0;   // eye-relative position, normal (flipped when back-facing)
    glm::vec3 P10, N10; // their steps to corner 1
    glm::vec3 P20, N20; // and to corner 2
  };
  struct GouraudPart
  {
    float I0, I10, I20;
    float IMin, IMax;
  };
  union
  {
    PhongPart Phong;
    GouraudPart Gouraud;
    float Intensity; // flat
  };
};
static_assert(offsetof(TriangleSetup::PhongPart, N0) == 3 * sizeof(float) &&
    offsetof(TriangleSetup::PhongPart, P10) == 6 * sizeof(float) &&
    offsetof(TriangleSetup::PhongPart, P20) == 12 * sizeof(float) &&
    offsetof(TriangleSetup::PhongPart, N20) == 15 * sizeof(float),
  "each position next to its normal (Kernels::SetUpUnclippedPhongAvx512)");
static_assert(offsetof(TriangleSetup, Gouraud) + sizeof(TriangleSetup::GouraudPart) <= 32,
  "flat and Gouraud read a set-up's first 32 bytes (the prefetch in ShadeRows)");
// How many pixels ahead shading asks for a pixel's set-up (16 and 32 measured alike).
constexpr std::size_t kSetUpsAhead = 16;

// A pixel's final weights from the screen weights stored for its unclipped triangle: with
// perspective weights divided by w and renormalised by the pixel's 1/w (depth is 1/key), then
// held to the triangle, which rounding may leave by an ulp. Shading and the attributes scan
// conversion stores both use it, so the two give the same bits.
SCANSHADE_ALWAYS_INLINE glm::vec2 ResolveWeights(
  glm::vec2 w, const TriangleSetup& s, bool perspectiveWeights, float depth)
{
  if (perspectiveWeights)
  {
    w.x = w.x * s.Q1 * depth;
    w.y = w.y * s.Q2 * depth;
  }
  w.x = ClampWeight(w.x, 1.0f);
  w.y = ClampWeight(w.y, 1.0f - w.x);
  return w;
}

// The interpolated normal (not yet unit) and eye-relative position at final weights w.
// Opposing vertex normals can cancel: there the triangle's own facet normal, facetNormal() (rare:
// only then is it worth computing), flipped when the triangle faces away.
struct PhongSample
{
  glm::vec3 Normal, Position;
};
template <class FacetNormal>
SCANSHADE_ALWAYS_INLINE PhongSample PhongAt(
  const TriangleSetup& s, glm::vec2 w, FacetNormal&& facetNormal)
{
  const TriangleSetup::PhongPart& phong = s.Phong;
  glm::vec3 n = phong.N0 + w.x * phong.N10 + w.y * phong.N20;
  if (!(glm::dot(n, n) > 1e-12f))
  {
    n = s.Sign * facetNormal();
  }
  return { n, phong.P0 + w.x * phong.P10 + w.y * phong.P20 };
}

// Scan conversion writes the visibility buffers of rows [rowBegin, rowEnd): per pixel the
// nearness key (1/w under perspective, -depth under parallel projection: linear in the image,
// larger is nearer), the triangle and the two screen-space weights. The perspective division
// waits for the shading pass, which does it once per visible pixel instead of once per pixel
// tested. A clipped piece stores its final weights in the input triangle instead, and says so
// with kClippedBit.
//
// Phong without bump mapping, where scan conversion runs in AVX-512, stores instead of the
// weights each pixel's interpolated normal and eye-relative position, in six planes over the
// band's rows (the task's own, which shades the band next): scan conversion has the triangle's
// set-up at hand when it stores a pixel, where shading gathered each pixel's set-up at random
// (a fifth of a 79k-triangle frame). They are what shading computed from the weights, by the
// same operations, so the images are the same (but for a normal that cancels, which the
// vector path leaves for shading to replace); a pixel drawn again stores them again.
struct AttributePlanes
{
  float* Plane[6]; // n.x, n.y, n.z, p.x, p.y, p.z; row r, column c at (r - FirstRow) Width + c
  int FirstRow;
};

struct RasterTarget
{
  int Width;
  float* Key;
  std::uint32_t* Triangle;
  glm::vec2* Weights;
  int* RowFirst; // the columns each row's spans covered, widened span by span
  int* RowLast;
  const std::uint32_t* Order; // the band's triangle list, which stored entries index
  bool Perspective;           // key = 1/w
  bool PerspectiveWeights;    // attributes interpolated perspective-correctly
  bool StoresAttributes;      // Phong without bumps: Attributes, not Weights
  AttributePlanes Attributes;
  // A triangle's facet normal, for a pixel whose interpolated normal cancels (rare):
  // FacetNormal(FacetContext, entry).
  glm::vec3 (*FacetNormal)(const void* context, std::uint32_t entry);
  const void* FacetContext;
};

// The planes of rows [rowBegin, rowEnd) in storage, grown to hold them if grow, else empty
// where storage does not hold them.
inline AttributePlanes PlanesOf(
  std::vector<float>& storage, int width, int rowBegin, int rowEnd, bool grow)
{
  const std::size_t plane = std::size_t(rowEnd - rowBegin) * std::size_t(width);
  if (grow && storage.size() < 6 * plane)
  {
    storage.resize(6 * plane);
  }
  AttributePlanes planes{ { nullptr, nullptr, nullptr, nullptr, nullptr, nullptr }, rowBegin };
  if (storage.size() >= 6 * plane)
  {
    for (int k = 0; k < 6; ++k)
    {
      planes.Plane[k] = storage.data() + k * plane;
    }
  }
  return planes;
}

// The attribute planes' index of a pixel.
inline std::size_t AttributeIndex(const RasterTarget& target, int row, int column)
{
  return std::size_t(row - target.Attributes.FirstRow) * std::size_t(target.Width) +
    std::size_t(column);
}

// Stores a pixel's normal and position from its triangle's set-up and weights w, resolved here
// (perspective division, clamping) unless final already (a clipped piece): ShadeRows' former
// per-pixel code, operation for operation.
SCANSHADE_ALWAYS_INLINE void StoreAttributes(const RasterTarget& target, const TriangleSetup& s,
  std::uint32_t entry, int row, int column, glm::vec2 w, float key, bool resolve)
{
  if (resolve)
  {
    const bool perspectiveWeights = target.Perspective && target.PerspectiveWeights;
    w = ResolveWeights(w, s, perspectiveWeights, perspectiveWeights ? 1.0f / key : 0.0f);
  }
  const PhongSample sample =
    PhongAt(s, w, [&]() { return target.FacetNormal(target.FacetContext, entry); });
  const glm::vec3& n = sample.Normal;
  const glm::vec3& p = sample.Position;
  const std::size_t i = AttributeIndex(target, row, column);
  float* const* planes = target.Attributes.Plane;
  planes[0][i] = n.x;
  planes[1][i] = n.y;
  planes[2][i] = n.z;
  planes[3][i] = p.x;
  planes[4][i] = p.y;
  planes[5][i] = p.z;
}

// On an exact tie of keys at a pixel, whether the triangle drawn now (stored) comes before the
// one the pixel holds in the input, so that it wins as it would drawing in input order. A
// background pixel (key -inf) holds a stale entry, never compared.
SCANSHADE_ALWAYS_INLINE bool EarlierInInput(
  const RasterTarget& target, std::uint32_t stored, std::uint32_t held, float heldKey)
{
  return heldKey != -std::numeric_limits<float>::infinity() &&
    target.Order[stored & Renderer::kIdBits] < target.Order[held & Renderer::kIdBits];
}

// A triangle's weight and key planes in the image, about its corner 0.
struct SpanPlanes
{
  double OriginX, OriginY;
  double B1x, B1y, B2x, B2y; // screen weights of corners 1 and 2: w = b.x dx + b.y dy
  float K0, K10, K20;        // nearness key at corner 0, and its steps to corners 1 and 2
};

// One span: each pixel's weights are the span start plus k steps (no error accumulates along a
// span, and the value depends only on the pixel), its key from the key plane; the z-test keeps
// the strictly nearer, and of equal keys the triangle earlier in the input, whatever order they
// are drawn in; it stores weights(b1, b2, key). Drawing every triangle in input order with
// "nearer wins, ties keep the first drawn" gives the same pixels, so a band may draw its back
// faces last.
// store(row, column, b1, b2, key) stores the weights or the attributes.
template <class Store>
SCANSHADE_ALWAYS_INLINE void ScanSpan(const RasterTarget& target, int row, int columnBegin,
  int columnEnd, const SpanPlanes& p, std::uint32_t stored, Store&& store)
{
  const double dy = row + 0.5 - p.OriginY;
  const double dx = columnBegin + 0.5 - p.OriginX;
  const float b1Start = static_cast<float>(p.B1x * dx + p.B1y * dy);
  const float b2Start = static_cast<float>(p.B2x * dx + p.B2y * dy);
  const float b1Step = static_cast<float>(p.B1x);
  const float b2Step = static_cast<float>(p.B2x);
  target.RowFirst[row] = std::min(target.RowFirst[row], columnBegin);
  target.RowLast[row] = std::max(target.RowLast[row], columnEnd);
  const std::size_t rowOffset = std::size_t(row) * target.Width;
  float* keyRow = target.Key + rowOffset;
  std::uint32_t* triangleRow = target.Triangle + rowOffset;
  for (int column = columnBegin; column < columnEnd; ++column)
  {
    const float k = static_cast<float>(column - columnBegin);
    const float b1 = b1Start + k * b1Step;
    const float b2 = b2Start + k * b2Step;
    const float key = p.K0 + b1 * p.K10 + b2 * p.K20;
    if (key > keyRow[column] ||
      (key == keyRow[column] &&
        EarlierInInput(target, stored, triangleRow[column], keyRow[column])))
    {
      keyRow[column] = key;
      triangleRow[column] = stored;
      store(row, column, b1, b2, key);
    }
  }
}

// setUp: the input triangle's set-up where the target stores attributes, else null.
void ScanClippedPiece(const RasterTriangle& rt, std::uint32_t entry, int rowBegin, int rowEnd,
  const RasterTarget& target, const TriangleSetup* setUp)
{
  const double area2 = SignedArea2(rt.Window);
  if (!(area2 != 0.0) || !std::isfinite(area2))
  {
    return; // zero area in the image: no pixel centre to cover
  }
  const glm::dvec2& origin = rt.Window[0];
  const double inverseArea2 = 1.0 / area2;
  const SpanPlanes planes{ origin.x, origin.y, (rt.Window[2].y - origin.y) * inverseArea2,
    -(rt.Window[2].x - origin.x) * inverseArea2, -(rt.Window[1].y - origin.y) * inverseArea2,
    (rt.Window[1].x - origin.x) * inverseArea2, rt.Key[0], rt.Key[1] - rt.Key[0],
    rt.Key[2] - rt.Key[0] };
  const float q1 = rt.Key[1], q2 = rt.Key[2];
  const glm::vec2 c0 = rt.Corner[0], c10 = rt.Corner[1] - c0, c20 = rt.Corner[2] - c0;
  // The piece's weights are resolved now (rare) and mapped into the input triangle.
  auto inputWeights = [&](float b1, float b2, float key)
  {
    glm::vec2 weights(b1, b2);
    if (target.Perspective && target.PerspectiveWeights)
    {
      weights.x = b1 * q1 / key;
      weights.y = b2 * q2 / key;
    }
    weights.x = ClampWeight(weights.x, 1.0f);
    weights.y = ClampWeight(weights.y, 1.0f - weights.x);
    return c0 + weights.x * c10 + weights.y * c20;
  };
  auto store = [&](int row, int column, float b1, float b2, float key)
  {
    const glm::vec2 weights = inputWeights(b1, b2, key);
    if (setUp)
    {
      StoreAttributes(target, *setUp, entry, row, column, weights, key, false);
    }
    else
    {
      target.Weights[std::size_t(row) * target.Width + column] = weights;
    }
  };
  ScanTriangle(rt.Window, rowBegin, rowEnd, target.Width,
    [&](int row, int columnBegin, int columnEnd) {
      ScanSpan(target, row, columnBegin, columnEnd, planes, entry | Renderer::kClippedBit, store);
    });
}

// Unclipped triangles of a band, scan-converted kSize at a time in two passes. The first sets
// every triangle up at once: ScanTriangle's sort, first rows, slopes and side, and the weight
// planes, all as selects and unconditional divisions over small arrays, so the long latency
// chain of one triangle's set-up (two divisions, three roundings to rows) overlaps with the
// others' instead of stalling each triangle in turn. The second walks rows and spans exactly
// as ScanTriangle does, from those values. Every value is computed by the same operations as
// ScanTriangle computes it, so coverage and weights are bit-identical to scanning each
// triangle alone (Core.Renderer checks the coverage against ScanTriangle's).
struct TriangleBatch
{
  static constexpr int kSize = 64;
  double X0[kSize], Y0[kSize], X1[kSize], Y1[kSize], X2[kSize], Y2[kSize];
  float Key0[kSize], Key1[kSize], Key2[kSize];
  std::uint32_t Entry[kSize]; // the triangle's position in the band's list
  double BottomX[kSize], BottomY[kSize], MiddleX[kSize], MiddleY[kSize], TopX[kSize], TopY[kSize];
  double LongSlope[kSize], LowerSlope[kSize], UpperSlope[kSize];
  double B1x[kSize], B1y[kSize], B2x[kSize], B2y[kSize];
  float Key10[kSize], Key20[kSize];
  int RowBottom[kSize], RowMiddle[kSize], RowTop[kSize];
  bool Live[kSize], Left[kSize];
  std::uint32_t Stored[kSize];
  // Where scan conversion stores attributes: each triangle's shading set-up, made by the
  // AVX-512 build as it lists the triangle's spans, else at its first span (only triangles that
  // have a span are set up).
  TriangleSetup SetUp[kSize];
  bool HasSetUp[kSize];
  int Count = 0;
};

#if defined(__SSE2__)
// SetUpTriangleBatch's loop body for triangles k and k + 1, one per lane: every operation is
// the scalar one lane by lane (selects are and/andnot/or, negation flips the sign bit), so the
// values are bit for bit those of the scalar body, except the sign of a NaN weight step (GCC
// rewrites the scalar -(a) * b), which only a triangle that is not Live has and which is never
// read. GCC does not vectorise the scalar loop (its int and bool results), and two lanes halve
// its instruction count, divisions included.
SCANSHADE_ALWAYS_INLINE void SetUpTrianglePair(
  TriangleBatch& b, int k, __m128d rowLow, __m128d rowHigh)
{
  auto select = [](__m128d mask, __m128d yes, __m128d no)
  { return _mm_or_pd(_mm_and_pd(mask, yes), _mm_andnot_pd(mask, no)); };
  const __m128d sign = _mm_set1_pd(-0.0);
  const __m128d x0 = _mm_loadu_pd(&b.X0[k]), y0 = _mm_loadu_pd(&b.Y0[k]);
  const __m128d x1 = _mm_loadu_pd(&b.X1[k]), y1 = _mm_loadu_pd(&b.Y1[k]);
  const __m128d x2 = _mm_loadu_pd(&b.X2[k]), y2 = _mm_loadu_pd(&b.Y2[k]);
  const __m128d area2 = _mm_sub_pd(_mm_mul_pd(_mm_sub_pd(x1, x0), _mm_sub_pd(y2, y0)),
    _mm_mul_pd(_mm_sub_pd(x2, x0), _mm_sub_pd(y1, y0)));
  const __m128d swap01 = _mm_cmplt_pd(y1, y0);
  const __m128d ax = select(swap01, x1, x0), ay = select(swap01, y1, y0);
  const __m128d bx = select(swap01, x0, x1), by = select(swap01, y0, y1);
  const __m128d swap12 = _mm_cmplt_pd(y2, by);
  const __m128d topX = select(swap12, bx, x2), topY = select(swap12, by, y2);
  const __m128d cx = select(swap12, x2, bx), cy = select(swap12, y2, by);
  const __m128d swapAgain = _mm_cmplt_pd(cy, ay);
  const __m128d bottomX = select(swapAgain, cx, ax), bottomY = select(swapAgain, cy, ay);
  const __m128d middleX = select(swapAgain, ax, cx), middleY = select(swapAgain, ay, cy);
  _mm_storeu_pd(&b.BottomX[k], bottomX);
  _mm_storeu_pd(&b.BottomY[k], bottomY);
  _mm_storeu_pd(&b.MiddleX[k], middleX);
  _mm_storeu_pd(&b.MiddleY[k], middleY);
  _mm_storeu_pd(&b.TopX[k], topX);
  _mm_storeu_pd(&b.TopY[k], topY);
  FirstCentresAtOrAfter(bottomY, rowLow, rowHigh, &b.RowBottom[k]);
  FirstCentresAtOrAfter(middleY, rowLow, rowHigh, &b.RowMiddle[k]);
  FirstCentresAtOrAfter(topY, rowLow, rowHigh, &b.RowTop[k]);
  const __m128d longSlope = _mm_div_pd(_mm_sub_pd(topX, bottomX), _mm_sub_pd(topY, bottomY));
  const __m128d lowerSlope = _mm_div_pd(_mm_sub_pd(middleX, bottomX), _mm_sub_pd(middleY, bottomY));
  const __m128d upperSlope = _mm_div_pd(_mm_sub_pd(topX, middleX), _mm_sub_pd(topY, middleY));
  // mask ? slope : 0.0, and +0.0 is all zero bits.
  _mm_storeu_pd(&b.LongSlope[k], _mm_and_pd(_mm_cmpgt_pd(topY, bottomY), longSlope));
  _mm_storeu_pd(&b.LowerSlope[k], _mm_and_pd(_mm_cmpgt_pd(middleY, bottomY), lowerSlope));
  _mm_storeu_pd(&b.UpperSlope[k], _mm_and_pd(_mm_cmpgt_pd(topY, middleY), upperSlope));
  const __m128d side =
    _mm_sub_pd(_mm_mul_pd(_mm_sub_pd(topX, bottomX), _mm_sub_pd(middleY, bottomY)),
      _mm_mul_pd(_mm_sub_pd(topY, bottomY), _mm_sub_pd(middleX, bottomX)));
  const int left = _mm_movemask_pd(_mm_cmpgt_pd(side, _mm_setzero_pd()));
  const __m128d inverseArea2 = _mm_div_pd(_mm_set1_pd(1.0), area2);
  _mm_storeu_pd(&b.B1x[k], _mm_mul_pd(_mm_sub_pd(y2, y0), inverseArea2));
  _mm_storeu_pd(&b.B1y[k], _mm_mul_pd(_mm_xor_pd(_mm_sub_pd(x2, x0), sign), inverseArea2));
  _mm_storeu_pd(&b.B2x[k], _mm_mul_pd(_mm_xor_pd(_mm_sub_pd(y1, y0), sign), inverseArea2));
  _mm_storeu_pd(&b.B2y[k], _mm_mul_pd(_mm_sub_pd(x1, x0), inverseArea2));
  // area2 != 0 (true for NaN) and |area2| <= max (false for NaN and infinities).
  const int live = _mm_movemask_pd(_mm_and_pd(_mm_cmpneq_pd(area2, _mm_setzero_pd()),
    _mm_cmple_pd(_mm_andnot_pd(sign, area2), _mm_set1_pd(std::numeric_limits<double>::max()))));
  const int back = _mm_movemask_pd(_mm_cmplt_pd(area2, _mm_setzero_pd()));
  for (int lane = 0; lane < 2; ++lane)
  {
    b.Left[k + lane] = (left >> lane) & 1;
    b.Live[k + lane] = (live >> lane) & 1;
    b.Stored[k + lane] =
      (back >> lane) & 1 ? (b.Entry[k + lane] | Renderer::kBackFacingBit) : b.Entry[k + lane];
    b.Key10[k + lane] = b.Key1[k + lane] - b.Key0[k + lane];
    b.Key20[k + lane] = b.Key2[k + lane] - b.Key0[k + lane];
  }
}
#endif

// SetUpTriangleBatch from triangle k on.
void SetUpTriangleBatchFrom(TriangleBatch& b, int k, int rowBegin, int rowEnd)
{
#if defined(__SSE2__)
  const __m128d rowLow = _mm_set1_pd(double(rowBegin)), rowHigh = _mm_set1_pd(double(rowEnd));
  for (; k + 1 < b.Count; k += 2)
  {
    SetUpTrianglePair(b, k, rowLow, rowHigh);
  }
#endif
  for (; k < b.Count; ++k) // the scalar body: an odd last triangle, or a target without SSE2
  {
    const double x0 = b.X0[k], y0 = b.Y0[k], x1 = b.X1[k], y1 = b.Y1[k], x2 = b.X2[k], y2 = b.Y2[k];
    const double area2 = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0); // SignedArea2
    // ScanTriangle's sorting network on values: swap 0-1, then 1-2, then 0-1, on strict <.
    const bool swap01 = y1 < y0;
    const double ax = swap01 ? x1 : x0, ay = swap01 ? y1 : y0;
    const double bx = swap01 ? x0 : x1, by = swap01 ? y0 : y1;
    const bool swap12 = y2 < by;
    const double topX = swap12 ? bx : x2, topY = swap12 ? by : y2;
    const double cx = swap12 ? x2 : bx, cy = swap12 ? y2 : by;
    const bool swapAgain = cy < ay;
    const double bottomX = swapAgain ? cx : ax, bottomY = swapAgain ? cy : ay;
    const double middleX = swapAgain ? ax : cx, middleY = swapAgain ? ay : cy;
    b.BottomX[k] = bottomX;
    b.BottomY[k] = bottomY;
    b.MiddleX[k] = middleX;
    b.MiddleY[k] = middleY;
    b.TopX[k] = topX;
    b.TopY[k] = topY;
    b.RowBottom[k] = FirstCentreAtOrAfter(bottomY, rowBegin, rowEnd);
    b.RowMiddle[k] = FirstCentreAtOrAfter(middleY, rowBegin, rowEnd);
    b.RowTop[k] = FirstCentreAtOrAfter(topY, rowBegin, rowEnd);
    const double longSlope = (topX - bottomX) / (topY - bottomY);
    const double lowerSlope = (middleX - bottomX) / (middleY - bottomY);
    const double upperSlope = (topX - middleX) / (topY - middleY);
    b.LongSlope[k] = topY > bottomY ? longSlope : 0.0;
    b.LowerSlope[k] = middleY > bottomY ? lowerSlope : 0.0;
    b.UpperSlope[k] = topY > middleY ? upperSlope : 0.0;
    const double side =
      (topX - bottomX) * (middleY - bottomY) - (topY - bottomY) * (middleX - bottomX);
    b.Left[k] = side > 0.0;
    const double inverseArea2 = 1.0 / area2;
    b.B1x[k] = (y2 - y0) * inverseArea2;
    b.B1y[k] = -(x2 - x0) * inverseArea2;
    b.B2x[k] = -(y1 - y0) * inverseArea2;
    b.B2y[k] = (x1 - x0) * inverseArea2;
    b.Key10[k] = b.Key1[k] - b.Key0[k];
    b.Key20[k] = b.Key2[k] - b.Key0[k];
    // Zero area or not finite: no pixel centre to cover (std::isfinite, as a comparison).
    b.Live[k] = area2 != 0.0 && std::abs(area2) <= std::numeric_limits<double>::max();
    b.Stored[k] = area2 < 0.0 ? (b.Entry[k] | Renderer::kBackFacingBit) : b.Entry[k];
  }
}

void SetUpTriangleBatch(TriangleBatch& b, int rowBegin, int rowEnd)
{
  SetUpTriangleBatchFrom(b, 0, rowBegin, rowEnd);
}

#if SCANSHADE_AVX512_SCAN
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
// GCC 12's AVX-512 intrinsics pass _mm512_undefined_* values on, which its own
// -Wmaybe-uninitialized then reports (GCC bug 105593, fixed in GCC 13).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// SetUpTrianglePair in eight lanes: the same operations lane by lane, selects as mask blends
// (which, like and/andnot/or, take one operand's bits) and comparisons with SSE2's predicates
// (cmplt and cmple signalling, cmpneq unordered), so the values are SetUpTrianglePair's bit
// for bit. 64 triangles make 8 steps instead of 32, divisions included.
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET void SetUpTriangleOctet(
  TriangleBatch& b, int k, __m512d rowLow, __m512d rowHigh)
{
  const __m512d sign = _mm512_set1_pd(-0.0), zero = _mm512_setzero_pd();
  const __m512d x0 = _mm512_loadu_pd(&b.X0[k]), y0 = _mm512_loadu_pd(&b.Y0[k]);
  const __m512d x1 = _mm512_loadu_pd(&b.X1[k]), y1 = _mm512_loadu_pd(&b.Y1[k]);
  const __m512d x2 = _mm512_loadu_pd(&b.X2[k]), y2 = _mm512_loadu_pd(&b.Y2[k]);
  const __m512d area2 = _mm512_sub_pd(_mm512_mul_pd(_mm512_sub_pd(x1, x0), _mm512_sub_pd(y2, y0)),
    _mm512_mul_pd(_mm512_sub_pd(x2, x0), _mm512_sub_pd(y1, y0)));
  // _mm512_mask_blend_pd(m, no, yes) is m ? yes : no lane by lane.
  const __mmask8 swap01 = _mm512_cmp_pd_mask(y1, y0, _CMP_LT_OS);
  const __m512d ax = _mm512_mask_blend_pd(swap01, x0, x1),
                ay = _mm512_mask_blend_pd(swap01, y0, y1);
  const __m512d bx = _mm512_mask_blend_pd(swap01, x1, x0),
                by = _mm512_mask_blend_pd(swap01, y1, y0);
  const __mmask8 swap12 = _mm512_cmp_pd_mask(y2, by, _CMP_LT_OS);
  const __m512d topX = _mm512_mask_blend_pd(swap12, x2, bx);
  const __m512d topY = _mm512_mask_blend_pd(swap12, y2, by);
  const __m512d cx = _mm512_mask_blend_pd(swap12, bx, x2),
                cy = _mm512_mask_blend_pd(swap12, by, y2);
  const __mmask8 swapAgain = _mm512_cmp_pd_mask(cy, ay, _CMP_LT_OS);
  const __m512d bottomX = _mm512_mask_blend_pd(swapAgain, ax, cx);
  const __m512d bottomY = _mm512_mask_blend_pd(swapAgain, ay, cy);
  const __m512d middleX = _mm512_mask_blend_pd(swapAgain, cx, ax);
  const __m512d middleY = _mm512_mask_blend_pd(swapAgain, cy, ay);
  _mm512_storeu_pd(&b.BottomX[k], bottomX);
  _mm512_storeu_pd(&b.BottomY[k], bottomY);
  _mm512_storeu_pd(&b.MiddleX[k], middleX);
  _mm512_storeu_pd(&b.MiddleY[k], middleY);
  _mm512_storeu_pd(&b.TopX[k], topX);
  _mm512_storeu_pd(&b.TopY[k], topY);
  auto rows = [&](__m512d y, int* out) SCANSHADE_INLINE_LAMBDA SCANSHADE_AVX512_TARGET
  {
    _mm256_storeu_si256(
      reinterpret_cast<__m256i*>(out), FirstCentresAtOrAfter8(y, rowLow, rowHigh));
  };
  rows(bottomY, &b.RowBottom[k]);
  rows(middleY, &b.RowMiddle[k]);
  rows(topY, &b.RowTop[k]);
  const __m512d longSlope =
    _mm512_div_pd(_mm512_sub_pd(topX, bottomX), _mm512_sub_pd(topY, bottomY));
  const __m512d lowerSlope =
    _mm512_div_pd(_mm512_sub_pd(middleX, bottomX), _mm512_sub_pd(middleY, bottomY));
  const __m512d upperSlope =
    _mm512_div_pd(_mm512_sub_pd(topX, middleX), _mm512_sub_pd(topY, middleY));
  // mask ? slope : +0.0 (all zero bits).
  _mm512_storeu_pd(
    &b.LongSlope[k], _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(topY, bottomY, _CMP_GT_OS), longSlope));
  _mm512_storeu_pd(&b.LowerSlope[k],
    _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(middleY, bottomY, _CMP_GT_OS), lowerSlope));
  _mm512_storeu_pd(&b.UpperSlope[k],
    _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(topY, middleY, _CMP_GT_OS), upperSlope));
  const __m512d side =
    _mm512_sub_pd(_mm512_mul_pd(_mm512_sub_pd(topX, bottomX), _mm512_sub_pd(middleY, bottomY)),
      _mm512_mul_pd(_mm512_sub_pd(topY, bottomY), _mm512_sub_pd(middleX, bottomX)));
  const __mmask8 left = _mm512_cmp_pd_mask(side, zero, _CMP_GT_OS);
  const __m512d inverseArea2 = _mm512_div_pd(_mm512_set1_pd(1.0), area2);
  _mm512_storeu_pd(&b.B1x[k], _mm512_mul_pd(_mm512_sub_pd(y2, y0), inverseArea2));
  _mm512_storeu_pd(
    &b.B1y[k], _mm512_mul_pd(_mm512_xor_pd(_mm512_sub_pd(x2, x0), sign), inverseArea2));
  _mm512_storeu_pd(
    &b.B2x[k], _mm512_mul_pd(_mm512_xor_pd(_mm512_sub_pd(y1, y0), sign), inverseArea2));
  _mm512_storeu_pd(&b.B2y[k], _mm512_mul_pd(_mm512_sub_pd(x1, x0), inverseArea2));
  // area2 != 0 (true for NaN) and |area2| <= max (false for NaN and infinities).
  const __mmask8 live = _mm512_cmp_pd_mask(area2, zero, _CMP_NEQ_UQ) &
    _mm512_cmp_pd_mask(_mm512_andnot_pd(sign, area2),
      _mm512_set1_pd(std::numeric_limits<double>::max()), _CMP_LE_OS);
  const __mmask8 back = _mm512_cmp_pd_mask(area2, zero, _CMP_LT_OS);
  // Each mask's lanes as bools (bytes of 0 or 1).
  const __m128i one = _mm_set1_epi8(1);
  _mm_storel_epi64(reinterpret_cast<__m128i*>(&b.Left[k]), _mm_maskz_mov_epi8(left, one));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(&b.Live[k]), _mm_maskz_mov_epi8(live, one));
  const __m256i entry = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&b.Entry[k]));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(&b.Stored[k]),
    _mm256_mask_or_epi32(entry, back, entry, _mm256_set1_epi32(int(Renderer::kBackFacingBit))));
  const __m256 key0 = _mm256_loadu_ps(&b.Key0[k]);
  _mm256_storeu_ps(&b.Key10[k], _mm256_sub_ps(_mm256_loadu_ps(&b.Key1[k]), key0));
  _mm256_storeu_ps(&b.Key20[k], _mm256_sub_ps(_mm256_loadu_ps(&b.Key2[k]), key0));
}

SCANSHADE_AVX512_TARGET void SetUpTriangleBatchAvx512(TriangleBatch& b, int rowBegin, int rowEnd)
{
  const __m512d rowLow = _mm512_set1_pd(double(rowBegin)), rowHigh = _mm512_set1_pd(double(rowEnd));
  int k = 0;
  for (; k + 8 <= b.Count; k += 8)
  {
    SetUpTriangleOctet(b, k, rowLow, rowHigh);
  }
  SetUpTriangleBatchFrom(b, k, rowBegin, rowEnd);
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic pop
#endif
#endif

// Triangle k of the batch, which must be Live and have rows. setUpOf(k): its shading set-up,
// asked for only where the target stores attributes, at its first span.
template <class SetUpOf>
SCANSHADE_ALWAYS_INLINE void ScanBatchedTriangle(
  const TriangleBatch& b, int k, const RasterTarget& target, SetUpOf& setUpOf)
{
  const double bottomX = b.BottomX[k], bottomY = b.BottomY[k], longSlope = b.LongSlope[k];
  const bool left = b.Left[k];
  // Inlined into both calls: as a function of its own it reloaded the triangle's values and
  // paid a call per half triangle (scan conversion 8.8 -> 8.3 ms at 79k triangles, 36.8 ->
  // 33.5 ms at 1.3M, one thread).
  auto walk = [&](double shortX, double shortY, double shortSlope, int first, int last)
                SCANSHADE_INLINE_LAMBDA
  {
#if defined(__SSE2__)
    // Both edges in one register, the span's start in lane 0: per lane the same operations
    // as the scalar form below, so the same columns in half the instructions.
    const __m128d originX = left ? _mm_set_pd(bottomX, shortX) : _mm_set_pd(shortX, bottomX);
    const __m128d originY = left ? _mm_set_pd(bottomY, shortY) : _mm_set_pd(shortY, bottomY);
    const __m128d slope =
      left ? _mm_set_pd(longSlope, shortSlope) : _mm_set_pd(shortSlope, longSlope);
    const __m128d widthPair = _mm_set1_pd(double(target.Width));
#endif
    for (int row = first; row < last; ++row)
    {
      const double y = row + 0.5;
#if defined(__SSE2__)
      const __m128d x = _mm_add_pd(originX, _mm_mul_pd(_mm_sub_pd(_mm_set1_pd(y), originY), slope));
      int columns[2];
      FirstCentresAtOrAfter(x, widthPair, columns);
      const int columnBegin = columns[0], columnEnd = columns[1];
#else
      const double xShort = shortX + (y - shortY) * shortSlope;
      const double xLong = bottomX + (y - bottomY) * longSlope;
      const int columnBegin = FirstCentreAtOrAfter(left ? xShort : xLong, 0, target.Width);
      const int columnEnd = FirstCentreAtOrAfter(left ? xLong : xShort, 0, target.Width);
#endif
      if (columnBegin < columnEnd)
      {
        // The planes are read only for a row that has a span: most triangles have none.
        const SpanPlanes planes{ b.X0[k], b.Y0[k], b.B1x[k], b.B1y[k], b.B2x[k], b.B2y[k],
          b.Key0[k], b.Key10[k], b.Key20[k] };
        const std::uint32_t stored = b.Stored[k];
        if (target.StoresAttributes)
        {
          const TriangleSetup& s = setUpOf(k);
          ScanSpan(target, row, columnBegin, columnEnd, planes, stored,
            [&](int r, int column, float b1, float b2, float key) {
              StoreAttributes(
                target, s, stored & Renderer::kIdBits, r, column, { b1, b2 }, key, true);
            });
        }
        else
        {
          // Screen weights as they are: shading divides them by w.
          ScanSpan(target, row, columnBegin, columnEnd, planes, stored,
            [&](int r, int column, float b1, float b2, float) {
              target.Weights[std::size_t(r) * target.Width + column] = { b1, b2 };
            });
        }
      }
    }
  };
  if (b.RowBottom[k] < b.RowMiddle[k])
  {
    walk(bottomX, bottomY, b.LowerSlope[k], b.RowBottom[k], b.RowMiddle[k]);
  }
  if (b.RowMiddle[k] < b.RowTop[k])
  {
    walk(b.MiddleX[k], b.MiddleY[k], b.UpperSlope[k], b.RowMiddle[k], b.RowTop[k]);
  }
}

template <class SetUpOf>
void ScanTriangleBatch(const TriangleBatch& b, const RasterTarget& target, SetUpOf& setUpOf)
{
  for (int k = 0; k < b.Count; ++k)
  {
    if (b.Live[k] && b.RowBottom[k] < b.RowTop[k])
    {
      ScanBatchedTriangle(b, k, target, setUpOf);
    }
  }
}

#if SCANSHADE_AVX512_SCAN
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
// GCC 12's AVX-512 intrinsics pass _mm512_undefined_* values on, which its own
// -Wmaybe-uninitialized then reports (GCC bug 105593, fixed in GCC 13).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// A masked store of the lanes of mask, in 128 bits where they are among the first four (nine
// spans in ten at 79k triangles): a 512-bit store at an arbitrary column nearly always crosses
// a cache line, which costs a second store, and eight of them per span were a quarter of scan
// conversion's time (79k triangles, 1920x1080); the narrow ones made it 9% faster.
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET void StoreLanes(float* to, __mmask16 mask, __m512 v)
{
  if (mask <= 0xFu)
  {
    _mm_mask_storeu_ps(to, __mmask8(mask), _mm512_castps512_ps128(v));
    return;
  }
  _mm512_mask_storeu_ps(to, mask, v);
}

SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET void StoreLanes(
  std::uint32_t* to, __mmask16 mask, __m512i v)
{
  if (mask <= 0xFu)
  {
    _mm_mask_storeu_epi32(to, __mmask8(mask), _mm512_castsi512_si128(v));
    return;
  }
  _mm512_mask_storeu_epi32(to, mask, v);
}

// ClampWeight lane by lane, w > 0 ? (w < high ? w : high) : 0 (NaN giving 0), for high > 0 or
// high = +0 (1 and 1 - wx are; 1 - 1 is +0 when rounding to nearest): vmaxps(w, 0) is w > 0 ?
// w : +0 (its second operand for NaN and for zeros), and vminps(m, high) is m < high ? m : high,
// which for m = +0 is high, +0 too, when high is +0 (it would be -0 for high = -0). Two
// instructions of short latency instead of two comparisons and two blends: scan conversion
// 4.5% faster.
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET __m512 ClampWeights(__m512 w, __m512 high)
{
  return _mm512_min_ps(_mm512_max_ps(w, _mm512_setzero_ps()), high);
}

// origin + wx step1 + wy step2 for one component, as glm computes a + w.x b + w.y c.
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET __m512 Interpolate(
  __m512 wx, __m512 wy, float origin, float step1, float step2)
{
  return _mm512_add_ps(
    _mm512_add_ps(_mm512_set1_ps(origin), _mm512_mul_ps(wx, _mm512_set1_ps(step1))),
    _mm512_mul_ps(wy, _mm512_set1_ps(step2)));
}

// StoreAttributes for the lanes of mask: the same operations lane by lane, except that a normal
// which cancels is stored as it is. ClassifyPixelsAvx512 puts the facet normal in its place:
// the test at the end of this long dependency chain was 6% of scan conversion's time.
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET void StoreAttributes16(const RasterTarget& target,
  const TriangleSetup& s, int row, int column, __m512 wx, __m512 wy, __m512 key, __mmask16 mask)
{
  const __m512 one = _mm512_set1_ps(1.0f);
  if (target.Perspective && target.PerspectiveWeights)
  {
    const __m512 depth = _mm512_div_ps(one, key);
    wx = _mm512_mul_ps(_mm512_mul_ps(wx, _mm512_set1_ps(s.Q1)), depth);
    wy = _mm512_mul_ps(_mm512_mul_ps(wy, _mm512_set1_ps(s.Q2)), depth);
  }
  wx = ClampWeights(wx, one);
  wy = ClampWeights(wy, _mm512_sub_ps(one, wx));
  const TriangleSetup::PhongPart& phong = s.Phong;
  const __m512 n[3] = { Interpolate(wx, wy, phong.N0.x, phong.N10.x, phong.N20.x),
    Interpolate(wx, wy, phong.N0.y, phong.N10.y, phong.N20.y),
    Interpolate(wx, wy, phong.N0.z, phong.N10.z, phong.N20.z) };
  const __m512 p[3] = { Interpolate(wx, wy, phong.P0.x, phong.P10.x, phong.P20.x),
    Interpolate(wx, wy, phong.P0.y, phong.P10.y, phong.P20.y),
    Interpolate(wx, wy, phong.P0.z, phong.P10.z, phong.P20.z) };
  const std::size_t i = AttributeIndex(target, row, column);
  float* const* planes = target.Attributes.Plane;
  for (int axis = 0; axis < 3; ++axis)
  {
    StoreLanes(planes[axis] + i, mask, n[axis]);
    StoreLanes(planes[3 + axis] + i, mask, p[axis]);
  }
}

// ScanSpan sixteen pixels at a time under a mask: each lane computes its pixel's weights and key
// by the scalar operations (k is exact, and -ffp-contract=off keeps every multiply and add
// apart), and a span covers each pixel once, so testing all of them against the keys held
// before any is stored is testing them one after the other. Exact ties (rare) are broken by the
// scalar EarlierInInput. Stores the weights, or with setUp (the triangle's shading set-up, where
// the target stores attributes) the attributes.
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET void ScanSpan16(const RasterTarget& target, int row,
  int columnBegin, int columnEnd, float b1Start, float b2Start, __m512 b1Step, __m512 b2Step,
  __m512 k0, __m512 k10, __m512 k20, std::uint32_t stored, const TriangleSetup* setUp)
{
  const std::size_t rowOffset = std::size_t(row) * target.Width;
  float* keyRow = target.Key + rowOffset;
  std::uint32_t* triangleRow = target.Triangle + rowOffset;
  float* weightRow = reinterpret_cast<float*>(target.Weights + rowOffset);
  const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  // b1 and b2 of pixels 0-7 interleaved, then of pixels 8-15 (glm::vec2 per pixel).
  const __m512i lowPairs =
    _mm512_setr_epi32(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
  const __m512i highPairs =
    _mm512_setr_epi32(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31);
  const __m512i storedLanes = _mm512_set1_epi32(int(stored));
  for (int column = columnBegin; column < columnEnd; column += 16)
  {
    const int count = columnEnd - column;
    const __mmask16 inside = count >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << count) - 1u);
    const __m512 k =
      _mm512_cvtepi32_ps(_mm512_add_epi32(_mm512_set1_epi32(column - columnBegin), lanes));
    const __m512 b1 = _mm512_add_ps(_mm512_set1_ps(b1Start), _mm512_mul_ps(k, b1Step));
    const __m512 b2 = _mm512_add_ps(_mm512_set1_ps(b2Start), _mm512_mul_ps(k, b2Step));
    const __m512 key =
      _mm512_add_ps(_mm512_add_ps(k0, _mm512_mul_ps(b1, k10)), _mm512_mul_ps(b2, k20));
    const __m512 held = _mm512_maskz_loadu_ps(inside, keyRow + column);
    // Ordered comparisons: false for NaN, as the scalar > and ==.
    unsigned nearer = _mm512_mask_cmp_ps_mask(inside, key, held, _CMP_GT_OQ);
    for (unsigned tied = _mm512_mask_cmp_ps_mask(inside, key, held, _CMP_EQ_OQ); tied;
         tied &= tied - 1)
    {
      const int lane = __builtin_ctz(tied);
      if (EarlierInInput(target, stored, triangleRow[column + lane], keyRow[column + lane]))
      {
        nearer |= 1u << lane;
      }
    }
    if (nearer == 0)
    {
      continue;
    }
    StoreLanes(keyRow + column, __mmask16(nearer), key);
    StoreLanes(triangleRow + column, __mmask16(nearer), storedLanes);
    if (setUp)
    {
      StoreAttributes16(target, *setUp, row, column, b1, b2, key, __mmask16(nearer));
      continue;
    }
    // Each pixel's bit twice, for its two weights (no carries: the deposited bits are apart).
    // The first four pixels' weights in 256 bits, as in StoreLanes (Gouraud's scan conversion
    // at 79k triangles 7% faster).
    const __mmask16 lowWeights = __mmask16(_pdep_u32(nearer, 0x5555u) * 3u);
    const __m512 low = _mm512_permutex2var_ps(b1, lowPairs, b2);
    if (nearer <= 0xFu)
    {
      _mm256_mask_storeu_ps(
        weightRow + 2 * column, __mmask8(lowWeights), _mm512_castps512_ps256(low));
      continue;
    }
    _mm512_mask_storeu_ps(weightRow + 2 * column, lowWeights, low);
    if (nearer > 0xFFu)
    {
      _mm512_mask_storeu_ps(weightRow + 2 * column + 16,
        __mmask16(_pdep_u32(nearer >> 8, 0x5555u) * 3u), _mm512_permutex2var_ps(b1, highPairs, b2));
    }
  }
}

// A batch's spans, listed by ScanTriangleBatchAvx512 before any is drawn.
struct SpanList
{
  // A batch of 64 lists about 215 at 79k triangles. A group of eight rows stores eight entries
  // whatever its spans, so the list is drawn first when fewer than eight are free.
  static constexpr int kSize = 512;
  alignas(32) int Row[kSize];
  alignas(32) int Begin[kSize];
  alignas(32) int End[kSize];
  alignas(32) float B1Start[kSize]; // ScanSpan's weights at the span's first centre
  alignas(32) float B2Start[kSize];
  alignas(32) int Triangle[kSize]; // its triangle's position in the batch
  int Count = 0;
};

// ScanTriangleBatchAvx512's second pass: the listed spans, then an empty list. b1Steps and
// b2Steps: each triangle's weight steps along a row, in float.
template <class SetUpOf>
SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET void DrawSpans(const TriangleBatch& b,
  const float* b1Steps, const float* b2Steps, SpanList& list, const RasterTarget& target,
  SetUpOf& setUpOf)
{
  for (int i = 0; i < list.Count; ++i)
  {
    const int k = list.Triangle[i];
    const int row = list.Row[i], begin = list.Begin[i], end = list.End[i];
    target.RowFirst[row] = std::min(target.RowFirst[row], begin);
    target.RowLast[row] = std::max(target.RowLast[row], end);
    ScanSpan16(target, row, begin, end, list.B1Start[i], list.B2Start[i],
      _mm512_set1_ps(b1Steps[k]), _mm512_set1_ps(b2Steps[k]), _mm512_set1_ps(b.Key0[k]),
      _mm512_set1_ps(b.Key10[k]), _mm512_set1_ps(b.Key20[k]), b.Stored[k],
      target.StoresAttributes ? &setUpOf(k) : nullptr);
  }
  list.Count = 0;
}

// ScanTriangleBatch on a CPU that has AVX-512, in two passes. The first lists the spans of the
// batch's triangles of more rows than the scalar walk takes: a triangle's rows eight at a time,
// both edges of each row in lanes by the scalar walk's operations (the lower rows from the bottom
// corner, the upper ones from the middle corner, selected per lane), the rows that have a span
// compressed into the list. It branches only on a triangle's row count (in groups of eight), so the
// long latency chain from a triangle's corners to its columns overlaps from triangle to triangle;
// drawing each triangle's spans as its rows were found stalled every triangle in turn on a
// mispredicted branch. It also makes the shading set-up of every triangle that has a span,
// whose vertex loads then overlap too (made lazily at the first span drawn, scan conversion
// took 6-10% longer). The second pass draws the listed spans in ScanSpan16. The z-test makes
// the drawing order irrelevant. 79k triangles, 1920x1080, one thread, with StoreLanes: scan
// conversion 4.92 -> 4.33 ms (minima), the frame 8.02 -> 7.26 ms (medians), 10 alternating
// rounds. Coverage, keys and weights are those of ScanTriangleBatch bit for bit
// (Core.KernelEquivalence compares the two; RenderSettings::Instructions).
template <class SetUpOf, class SetUpNow>
SCANSHADE_AVX512_TARGET void ScanTriangleBatchAvx512(const TriangleBatch& b, SpanList& list,
  const RasterTarget& target, SetUpOf& setUpOf, SetUpNow& setUpNow)
{
  alignas(64) float b1Steps[TriangleBatch::kSize], b2Steps[TriangleBatch::kSize];
  const __m512d half = _mm512_set1_pd(0.5);
  const __m512d width = _mm512_set1_pd(double(target.Width));
  const __m256i laneRows = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  list.Count = 0;
  // Which triangles the scalar walk draws: those of one or two rows, or of one row only where
  // the batch's triangles average three rows or more (a mesh about as fine as the pixels). Scan
  // conversion at 79k triangles, 1920x1080, 2-3% faster; at 1.3M, where most triangles have one
  // row or two, the same.
  int rowsOfBatch = 0;
  for (int k = 0; k < b.Count; ++k)
  {
    rowsOfBatch += b.RowTop[k] - b.RowBottom[k];
  }
  const int scalarRows = rowsOfBatch >= 3 * b.Count ? 1 : 2;
  for (int k = 0; k < b.Count; ++k)
  {
    b1Steps[k] = static_cast<float>(b.B1x[k]);
    b2Steps[k] = static_cast<float>(b.B2x[k]);
    const int rowBottom = b.RowBottom[k];
    // A triangle that is not Live has no rows (and may have NaN edges).
    const int rowTop = b.Live[k] ? b.RowTop[k] : rowBottom;
    if (rowTop - rowBottom <= scalarRows)
    {
      // Few rows (most triangles of a mesh finer than the pixels): the scalar walk, drawing at
      // once, costs less. Scan conversion at 1.3M triangles, 1920x1080, one thread: 20% less
      // time than listing those of two rows; at 79k, 2.5% more (4% less for one row).
      if (rowBottom < rowTop)
      {
        ScanBatchedTriangle(b, k, target, setUpOf);
      }
      continue;
    }
    const bool left = b.Left[k];
    const __m512d bottomX = _mm512_set1_pd(b.BottomX[k]), bottomY = _mm512_set1_pd(b.BottomY[k]);
    const __m512d middleX = _mm512_set1_pd(b.MiddleX[k]), middleY = _mm512_set1_pd(b.MiddleY[k]);
    const __m512d longSlope = _mm512_set1_pd(b.LongSlope[k]);
    const __m512d lowerSlope = _mm512_set1_pd(b.LowerSlope[k]);
    const __m512d upperSlope = _mm512_set1_pd(b.UpperSlope[k]);
    const __m512d originX = _mm512_set1_pd(b.X0[k]), originY = _mm512_set1_pd(b.Y0[k]);
    const __m512d b1x = _mm512_set1_pd(b.B1x[k]), b1y = _mm512_set1_pd(b.B1y[k]);
    const __m512d b2x = _mm512_set1_pd(b.B2x[k]), b2y = _mm512_set1_pd(b.B2y[k]);
    const __m256i middleRow = _mm256_set1_epi32(b.RowMiddle[k]);
    const __m256i topRow = _mm256_set1_epi32(rowTop);
    const __m256i triangle = _mm256_set1_epi32(k);
    unsigned listed = 0;
    for (int first = rowBottom; first < rowTop; first += 8)
    {
      if (list.Count > SpanList::kSize - 8)
      {
        DrawSpans(b, b1Steps, b2Steps, list, target, setUpOf);
      }
      const __m256i rows = _mm256_add_epi32(_mm256_set1_epi32(first), laneRows);
      const __mmask8 lower = _mm256_cmplt_epi32_mask(rows, middleRow);
      const __m512d y = _mm512_add_pd(_mm512_cvtepi32_pd(rows), half);
      const __m512d shortX = _mm512_mask_blend_pd(lower, middleX, bottomX);
      const __m512d shortY = _mm512_mask_blend_pd(lower, middleY, bottomY);
      const __m512d shortSlope = _mm512_mask_blend_pd(lower, upperSlope, lowerSlope);
      const __m512d xShort =
        _mm512_add_pd(shortX, _mm512_mul_pd(_mm512_sub_pd(y, shortY), shortSlope));
      const __m512d xLong =
        _mm512_add_pd(bottomX, _mm512_mul_pd(_mm512_sub_pd(y, bottomY), longSlope));
      const __m256i begin = FirstCentresAtOrAfter8(left ? xShort : xLong, width);
      const __m256i end = FirstCentresAtOrAfter8(left ? xLong : xShort, width);
      const __mmask8 spans =
        _mm256_mask_cmplt_epi32_mask(_mm256_cmplt_epi32_mask(rows, topRow), begin, end);
      // ScanSpan's weights at each span's first centre, in double and rounded to float.
      const __m512d dy = _mm512_sub_pd(y, originY);
      const __m512d dx = _mm512_sub_pd(_mm512_add_pd(_mm512_cvtepi32_pd(begin), half), originX);
      const __m256 b1Start =
        _mm512_cvtpd_ps(_mm512_add_pd(_mm512_mul_pd(b1x, dx), _mm512_mul_pd(b1y, dy)));
      const __m256 b2Start =
        _mm512_cvtpd_ps(_mm512_add_pd(_mm512_mul_pd(b2x, dx), _mm512_mul_pd(b2y, dy)));
      // Compressed in registers, stored whole: compressing stores are slow on AMD.
      const int n = list.Count;
      _mm256_storeu_si256(
        reinterpret_cast<__m256i*>(list.Row + n), _mm256_maskz_compress_epi32(spans, rows));
      _mm256_storeu_si256(
        reinterpret_cast<__m256i*>(list.Begin + n), _mm256_maskz_compress_epi32(spans, begin));
      _mm256_storeu_si256(
        reinterpret_cast<__m256i*>(list.End + n), _mm256_maskz_compress_epi32(spans, end));
      _mm256_storeu_ps(list.B1Start + n, _mm256_maskz_compress_ps(spans, b1Start));
      _mm256_storeu_ps(list.B2Start + n, _mm256_maskz_compress_ps(spans, b2Start));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(list.Triangle + n), triangle);
      list.Count = n + __builtin_popcount(spans);
      listed |= spans;
    }
    if (target.StoresAttributes && listed)
    {
      setUpNow(k);
    }
  }
  DrawSpans(b, b1Steps, b2Steps, list, target, setUpOf);
}

#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic pop
#endif
#endif

} // namespace

namespace
{

// Hidden back faces. A band draws its front-facing triangles first and then skips each
// back-facing one that provably loses the z-test at every pixel: its nearest possible key is
// below the farthest key already drawn in every 8x8 tile its bounding box touches. On a closed
// surface seen from outside that is nearly every back face away from the silhouette. The z-test
// breaks ties by input position, so the result does not depend on the drawing order, and a
// skipped triangle would have changed no pixel: images are the same bit for bit.
constexpr int kTileSize = 8;

// Tiles per tile row: the layout FarthestPerTile writes and HiddenBackFace reads.
int TileColumns(int width)
{
  return (width + kTileSize - 1) / kTileSize;
}

// The smallest key of each tile of the band (-inf where a pixel is background), tiles in rows
// of TileColumns(width); only columns some row of the band touched are read, the rest are -inf.
void FarthestPerTile(const float* keys, int width, int rowBegin, int rowEnd, const int* rowFirst,
  const int* rowLast, std::vector<float>& columnMin, std::vector<float>& tiles)
{
  const int tileColumns = TileColumns(width);
  const int tileRows = (rowEnd - rowBegin + kTileSize - 1) / kTileSize;
  tiles.assign(std::size_t(tileColumns) * tileRows, -std::numeric_limits<float>::infinity());
  columnMin.resize(std::size_t(width));
  for (int tileRow = 0; tileRow < tileRows; ++tileRow)
  {
    const int first = rowBegin + tileRow * kTileSize;
    const int last = std::min(rowEnd, first + kTileSize);
    int low = width, high = 0;
    for (int row = first; row < last; ++row)
    {
      low = std::min(low, rowFirst[row]);
      high = std::max(high, rowLast[row]);
    }
    low = low / kTileSize * kTileSize;
    high = std::min(width, (high + kTileSize - 1) / kTileSize * kTileSize);
    if (low >= high)
    {
      continue;
    }
    float* __restrict minima = columnMin.data();
    std::copy(keys + std::size_t(first) * width + low, keys + std::size_t(first) * width + high,
      minima + low);
    for (int row = first + 1; row < last; ++row)
    {
      const float* __restrict rowKeys = keys + std::size_t(row) * width;
      for (int column = low; column < high; ++column) // [vectorised]: Core.Vectorisation checks it
      {
        minima[column] = rowKeys[column] < minima[column] ? rowKeys[column] : minima[column];
      }
    }
    float* tileRowMinima = tiles.data() + std::size_t(tileRow) * tileColumns;
    for (int tile = low / kTileSize; tile * kTileSize < high; ++tile)
    {
      float farthest = minima[tile * kTileSize];
      for (int column = tile * kTileSize + 1; column < std::min(high, (tile + 1) * kTileSize);
           ++column)
      {
        farthest = minima[column] < farthest ? minima[column] : farthest;
      }
      tileRowMinima[tile] = farthest;
    }
  }
}

// Whether a back face binning prepared (MakeBackFace) loses the z-test at every pixel of the
// band it could cover.
bool HiddenBackFace(const Renderer::BackFace& face, int width, int rowBegin, int rowEnd,
  const std::vector<float>& tiles)
{
  const float nearest = face.Nearest;
  if (nearest == std::numeric_limits<float>::infinity())
  {
    // Not drawable (or a key at +inf, which no tile key exceeds): drawn. Before the box test,
    // since a box beyond int16, in a tall image, would miss the band.
    return false;
  }
  const int rowLow = std::max(rowBegin, int(face.RowLow));
  const int rowHigh = std::min(rowEnd - 1, int(face.RowHigh));
  const int columnLow = std::max(0, int(face.ColumnLow));
  const int columnHigh = std::min(width - 1, int(face.ColumnHigh));
  if (rowHigh < rowLow || columnHigh < columnLow)
  {
    return true; // the widened box misses the band or the image: nothing to cover
  }
  const int tileColumns = TileColumns(width);
  const int tileRowLow = (rowLow - rowBegin) / kTileSize;
  const int tileRowHigh = (rowHigh - rowBegin) / kTileSize;
  const int tileLow = columnLow / kTileSize;
  const int tileHigh = columnHigh / kTileSize;
  // A fine mesh's triangle touches at most 2x2 tiles: four comparisons without a loop, whose
  // trip counts would be mispredicted triangle after triangle (repeated tiles compare twice).
  if (tileRowHigh - tileRowLow <= 1 && tileHigh - tileLow <= 1)
  {
    const float* lower = tiles.data() + std::size_t(tileRowLow) * tileColumns;
    const float* upper = tiles.data() + std::size_t(tileRowHigh) * tileColumns;
    return (nearest < lower[tileLow]) & (nearest < lower[tileHigh]) & (nearest < upper[tileLow]) &
      (nearest < upper[tileHigh]); // NaN: not hidden
  }
  for (int tileRow = tileRowLow; tileRow <= tileRowHigh; ++tileRow)
  {
    const float* row = tiles.data() + std::size_t(tileRow) * tileColumns;
    for (int tile = tileLow; tile <= tileHigh; ++tile)
    {
      if (!(nearest < row[tile])) // NaN: not hidden
      {
        return false;
      }
    }
  }
  return true;
}

// Bump mapping's part of a set-up, in an array of its own that only bump-mapped frames fill.
struct BumpSetup
{
  BumpFrame Tangents;     // P_u, P_v of the triangle
  glm::vec2 T0, T10, T20; // texture coordinates
};

// The arrays a batch of points is lit from and into (Kernels::LightBatch): a PixelBatch's own,
// or a row of the attribute planes scan conversion stored.
struct PointArrays
{
  float *Nx = nullptr, *Ny = nullptr, *Nz = nullptr;
  float *Px = nullptr, *Py = nullptr, *Pz = nullptr;
  float *Vx = nullptr, *Vy = nullptr, *Vz = nullptr;
  float* Value = nullptr;
  glm::vec3 ParallelView{ 0.0f };
  InstructionLimit Instructions = InstructionLimit::None; // RenderSettings::Instructions
};

// Points to light, structure of arrays so that lighting them vectorises: a row's covered Phong
// pixels (interpolated normals, made unit in place under several lights), a block of vertices
// for Gouraud, or a band's flat facets (unit normals, kept), with their indices, eye-relative
// positions, view vectors and intensities. Per thread; grows to the widest row and stays.
struct PixelBatch : PointArrays
{
  std::vector<float> Storage;
  std::vector<std::size_t> Pixel;
  // ClassifyPixelsAvx512's: which pixels of each group of sixteen a row shows.
  std::vector<std::uint16_t> Shown;

  void Reserve(std::size_t count)
  {
    if (this->Pixel.size() >= count)
    {
      return;
    }
    this->Pixel.resize(count);
    this->Shown.resize(count / 16 + 1);
    this->Storage.resize(10 * count);
    float* base = this->Storage.data();
    float** fields[10] = { &this->Nx, &this->Ny, &this->Nz, &this->Px, &this->Py, &this->Pz,
      &this->Vx, &this->Vy, &this->Vz, &this->Value };
    for (float** field : fields)
    {
      *field = base;
      base += count;
    }
  }
};

} // namespace

struct Renderer::Scratch
{
  // The home segment of the task that last used it (Stage): the same segment's task gets it
  // back, and with it caches that still hold it.
  std::size_t Home = 0;
  TriangleBatch Triangles;
  std::vector<float> ColumnMin, TileFarthest;
  PixelBatch Batch; // shading rows, lighting Gouraud's vertices
  // The set-ups only grow; each band shading fills in the entries its pixels show.
  std::vector<TriangleSetup> SetUps;
  std::vector<BumpSetup> BumpSetUps;
  std::vector<std::uint8_t> Shown; // per entry of the band's list: shown, and its flag bits
  std::vector<float> Attributes;   // the band's attribute planes (RasterTarget::Attributes)
#if SCANSHADE_AVX512_SCAN
  SpanList Spans; // ScanTriangleBatchAvx512's
#endif
};

// The per-pixel kernels. Everything a scene does not need is decided before the pixel loop:
// the mode, the interpolation, the projection, and for Phong with one light its kind.
struct Renderer::Kernels
{
  enum class Lighting
  {
    General,     // any lights, runtime flags
    Directional, // one light without position
    Positional,  // one light at a point, no attenuation
    Attenuated   // one light at a point, attenuated
  };

  struct Context
  {
    const Renderer* Self;
    const Frame* F;
    const TriangleMesh* Mesh;
    const std::uint32_t* Triangles; // the band's triangle list, which pixels index
    std::size_t Listed;             // its length
    TriangleSetup* SetUps;          // one per entry of the list
    BumpSetup* BumpSetUps;          // one per entry when bump mapping, else null
    PixelBatch* Batch;
    float* Intensity;
    float* Depth;
    std::uint8_t* Mask;
    float Background;
    bool Clamp;
    AttributePlanes Attributes; // where scan conversion stored them (Frame::Attributes), or null
  };

  // Shading's AVX-512 loops load and store whole vectors: a batch holds this many entries past a
  // row.
  static constexpr std::size_t kBatchSlack = 16;

  // stored: the visibility-buffer entry, whose flag bits say whether the triangle was clipped
  // and, if not, whether it faces away in the image.
  // Flat: the facet is not lit here but queued in the batch (entry, centroid, facet), which
  // SetUpShown lights in vectorised runs: one evaluation per triangle is all flat shading's
  // lighting, and scalar it was a tenth of a 79k-triangle frame.
  static void SetUp(const Context& c, std::uint32_t stored, TriangleSetup& s, std::size_t& queued)
  {
    const Frame& f = *c.F;
    const std::uint32_t entry = stored & kIdBits;
    const glm::u32vec3& tri = c.Mesh->Triangles[c.Triangles[entry]];
    const ShadingVertex* v[3] = { &c.Self->VertexShading[tri[0]], &c.Self->VertexShading[tri[1]],
      &c.Self->VertexShading[tri[2]] };
    const RasterVertex& raster1 = c.Self->VertexRaster[tri[1]];
    const RasterVertex& raster2 = c.Self->VertexRaster[tri[2]];
    // 1/w at corners 1 and 2 (used only under perspective, where it is the nearness key).
    s.Q1 = raster1.Key;
    s.Q2 = raster2.Key;
    // Two-sided lighting as VTK does it (gl_FrontFacing): a triangle wound clockwise in the
    // image faces away and is lit with its normals flipped. Decided per triangle, not per
    // pixel, so interpolated normals near a silhouette are never flipped one pixel at a time;
    // scan conversion, which has the winding at hand, marks it. A clipped triangle has no
    // image of all its corners: there the facet normal against the view vector decides, which
    // is the same test in 3D.
    const bool flat = f.Settings->Mode == ShadingMode::Flat;
    const bool clipped = (stored & kClippedBit) != 0;
    const glm::vec3 centroid = flat || clipped
      ? (v[0]->EyePosition + v[1]->EyePosition + v[2]->EyePosition) / 3.0f
      : glm::vec3(0.0f);
    glm::vec3 facet =
      flat || clipped ? f.WorldFacetNormal(tri) : glm::vec3(0.0f); // Phong: on demand
    bool backFacing = false;
    if (f.Settings->TwoSidedLighting)
    {
      backFacing =
        clipped ? glm::dot(facet, f.ViewVector(centroid)) < 0.0f : (stored & kBackFacingBit) != 0;
    }
    const float sign = backFacing ? -1.0f : 1.0f;
    s.Sign = sign;
    if (f.Bump)
    {
      const auto& uv = c.Mesh->TexCoords;
      glm::dvec3 world[3];
      for (int k = 0; k < 3; ++k)
      {
        world[k] = glm::dvec3(f.Input->ModelMatrix * glm::dvec4(c.Mesh->Points[tri[k]], 1.0));
      }
      BumpSetup& bump = c.BumpSetUps[entry];
      bump.Tangents = MakeBumpFrame(world[0], world[1], world[2], glm::dvec2(uv[tri[0]]),
        glm::dvec2(uv[tri[1]]), glm::dvec2(uv[tri[2]]));
      bump.T0 = uv[tri[0]];
      bump.T10 = uv[tri[1]] - bump.T0;
      bump.T20 = uv[tri[2]] - bump.T0;
    }
    switch (f.Settings->Mode)
    {
      case ShadingMode::Flat:
        if (f.Bump)
        {
          // One perturbation per facet, at the centroid, like the rest of flat shading.
          const BumpSetup& bump = c.BumpSetUps[entry];
          const glm::vec2 uv = bump.T0 + (bump.T10 + bump.T20) / 3.0f;
          facet = BumpNormal(*f.Input->Bump, bump.Tangents, f.Input->BumpScale, uv, facet);
        }
        facet *= sign;
        {
          PixelBatch& b = *c.Batch;
          const std::size_t k = queued++;
          b.Pixel[k] = entry;
          b.Nx[k] = facet.x;
          b.Ny[k] = facet.y;
          b.Nz[k] = facet.z;
          b.Px[k] = centroid.x;
          b.Py[k] = centroid.y;
          b.Pz[k] = centroid.z;
        }
        break;
      case ShadingMode::Gouraud:
      {
        // Front-facing corners were lit once per vertex; a back-facing triangle relights its
        // corners with flipped normals.
        float corner[3];
        for (int k = 0; k < 3; ++k)
        {
          corner[k] = backFacing ? f.Shade(v[k]->EyePosition, -v[k]->Normal)
                                 : c.Self->VertexIntensity[tri[k]];
        }
        s.Gouraud.I0 = corner[0];
        s.Gouraud.I10 = corner[1] - corner[0];
        s.Gouraud.I20 = corner[2] - corner[0];
        s.Gouraud.IMin = std::min({ corner[0], corner[1], corner[2] });
        s.Gouraud.IMax = std::max({ corner[0], corner[1], corner[2] });
        break;
      }
      case ShadingMode::Phong:
        SetUpPhongPart(v, sign, s.Phong);
        break;
    }
  }

  SCANSHADE_ALWAYS_INLINE static void SetUpPhongPart(
    const ShadingVertex* const v[3], float sign, TriangleSetup::PhongPart& phong)
  {
    phong.N0 = sign * v[0]->Normal;
    phong.N10 = sign * v[1]->Normal - phong.N0;
    phong.N20 = sign * v[2]->Normal - phong.N0;
    phong.P0 = v[0]->EyePosition;
    phong.P10 = v[1]->EyePosition - phong.P0;
    phong.P20 = v[2]->EyePosition - phong.P0;
  }

  // SetUp of an unclipped triangle for Phong without bumps, the part of SetUp it runs, inlined
  // into scan conversion, which asks for a set-up per triangle it draws.
  SCANSHADE_ALWAYS_INLINE static void SetUpUnclippedPhong(
    const Context& c, std::uint32_t stored, TriangleSetup& s)
  {
    const glm::u32vec3& tri = SetUpUnclippedWeights(c, stored, s);
    const ShadingVertex* v[3] = { &c.Self->VertexShading[tri[0]], &c.Self->VertexShading[tri[1]],
      &c.Self->VertexShading[tri[2]] };
    SetUpPhongPart(v, s.Sign, s.Phong);
  }

  // What both builds of SetUpUnclippedPhong set up before the Phong part: the perspective
  // weights' 1/w and the sign. Returns the triangle's corners.
  SCANSHADE_ALWAYS_INLINE static const glm::u32vec3& SetUpUnclippedWeights(
    const Context& c, std::uint32_t stored, TriangleSetup& s)
  {
    const glm::u32vec3& tri = c.Mesh->Triangles[c.Triangles[stored & kIdBits]];
    s.Q1 = c.Self->VertexRaster[tri[1]].Key;
    s.Q2 = c.Self->VertexRaster[tri[2]].Key;
    s.Sign = UnclippedSign(c, stored);
    return tri;
  }

  // An unclipped triangle's normals are flipped under two-sided lighting when it is wound
  // clockwise in the image (the visibility-buffer entry's flag): -1, else 1.
  static float UnclippedSign(const Context& c, std::uint32_t stored)
  {
    return c.F->Settings->TwoSidedLighting && (stored & kBackFacingBit) != 0 ? -1.0f : 1.0f;
  }

#if SCANSHADE_AVX512_SCAN
  // SetUpUnclippedPhong in AVX-512, for the AVX-512 scan conversion's first pass: a corner's
  // position and normal in one register, multiplied by (1, 1, 1, sign, sign, sign) (times one is
  // exact), so the values glm computes component by component, in a sixth of the instructions.
  SCANSHADE_ALWAYS_INLINE SCANSHADE_AVX512_TARGET static void SetUpUnclippedPhongAvx512(
    const Context& c, std::uint32_t stored, TriangleSetup& s)
  {
    static_assert(sizeof(ShadingVertex) == 6 * sizeof(float) &&
        offsetof(ShadingVertex, Normal) == 3 * sizeof(float),
      "a vertex's position, then its normal");
    const glm::u32vec3& tri = SetUpUnclippedWeights(c, stored, s);
    const ShadingVertex* const shading = c.Self->VertexShading.data();
    const __m256 signs = _mm256_setr_ps(1.0f, 1.0f, 1.0f, s.Sign, s.Sign, s.Sign, 1.0f, 1.0f);
    const __mmask8 six = 0x3F;
    auto corner = [&](int k) SCANSHADE_INLINE_LAMBDA SCANSHADE_AVX512_TARGET
    { return _mm256_mul_ps(_mm256_maskz_loadu_ps(six, &shading[tri[k]]), signs); };
    const __m256 first = corner(0);
    float* const phong = reinterpret_cast<float*>(&s.Phong);
    _mm256_mask_storeu_ps(phong, six, first);
    _mm256_mask_storeu_ps(phong + 6, six, _mm256_sub_ps(corner(1), first));
    _mm256_mask_storeu_ps(phong + 12, six, _mm256_sub_ps(corner(2), first));
  }
#endif

  // Background: no facet covers these pixels of the output.
  static void FillBackground(const Context& c, std::size_t begin, std::size_t end)
  {
    std::fill(c.Intensity + begin, c.Intensity + end, c.Background);
    std::fill(c.Depth + begin, c.Depth + end, std::numeric_limits<float>::infinity());
    std::fill(c.Mask + begin, c.Mask + end, std::uint8_t(0));
  }

  // The lighting of a batch of points (PointArrays): normals made unit unless they are already,
  // view vectors, then each light's term added for all points at once (in one loop for a single
  // light, in registers; with several, in place in the arrays first). Every loop here is
  // branch-free over plain float arrays, so the compiler vectorises it (SSE2 by default, and
  // AVX2 in LightBatchAvx2); lanes compute exactly what a scalar evaluation would, so images do
  // not depend on it. All of it is inlined into LightBatch's two builds.
  // Restrict-qualified parameters, not locals: GCC proves the arrays disjoint only so.
  template <bool ParallelView, bool Specular, bool UnitNormals>
  SCANSHADE_ALWAYS_INLINE static void NormaliseBatch(std::size_t count, float* __restrict nx,
    float* __restrict ny, float* __restrict nz, const float* __restrict px,
    const float* __restrict py, const float* __restrict pz, float* __restrict vx,
    float* __restrict vy, float* __restrict vz, glm::vec3 parallelView)
  {
    for (std::size_t k = 0; k < count; ++k) // [vectorised]: Core.Vectorisation checks it
    {
      if constexpr (!UnitNormals)
      {
        const float inverseLength =
          1.0f / std::sqrt((nx[k] * nx[k] + ny[k] * ny[k]) + nz[k] * nz[k]);
        nx[k] *= inverseLength;
        ny[k] *= inverseLength;
        nz[k] *= inverseLength;
      }
      // Under parallel projection the view vector is constant; without highlights unused.
      if constexpr (!ParallelView && Specular)
      {
        const glm::vec3 v = TowardsViewer(px[k], py[k], pz[k], parallelView);
        vx[k] = v.x;
        vy[k] = v.y;
        vz[k] = v.z;
      }
    }
  }

  template <bool ParallelView, bool Specular, bool UnitNormals>
  SCANSHADE_ALWAYS_INLINE static void NormaliseBatch(PointArrays& b, std::size_t count)
  {
    NormaliseBatch<ParallelView, Specular, UnitNormals>(
      count, b.Nx, b.Ny, b.Nz, b.Px, b.Py, b.Pz, b.Vx, b.Vy, b.Vz, b.ParallelView);
  }

  // One light's term added to each point's value. Fresh: the batch's only light, in one loop
  // with NormaliseBatch and the ambient term, by the same operations (the ambient term plus the
  // light's, as adding it to the filled ambient), so that normals and view vectors stay in
  // registers instead of going through the batch.
  template <bool ParallelView, bool Positional, bool Attenuated, bool Spot, bool Specular,
    bool Fresh = false, bool UnitNormals = true>
  SCANSHADE_ALWAYS_INLINE static void AddLight(const IlluminationModel& model,
    const IlluminationModel::PreparedLight& light, PointArrays& b, std::size_t count)
  {
    const float* __restrict nx = b.Nx;
    const float* __restrict ny = b.Ny;
    const float* __restrict nz = b.Nz;
    const float* __restrict px = b.Px;
    const float* __restrict py = b.Py;
    const float* __restrict pz = b.Pz;
    const float* __restrict vx = b.Vx;
    const float* __restrict vy = b.Vy;
    const float* __restrict vz = b.Vz;
    float* __restrict value = b.Value;
    const glm::vec3 parallelView = b.ParallelView;
    // Local copies: nothing written in the loop can alias them, so they stay in registers.
    const IlluminationModel::PreparedLight local = light;
    const IlluminationModel::SurfaceTerms surface = model.GetSurfaceTerms();
    const float ambient = model.GetAmbient();
    for (std::size_t k = 0; k < count; ++k) // [vectorised]: Core.Vectorisation checks it
    {
      glm::vec3 n(nx[k], ny[k], nz[k]);
      if constexpr (Fresh && !UnitNormals)
      {
        const float inverseLength = 1.0f / std::sqrt((n.x * n.x + n.y * n.y) + n.z * n.z);
        n = glm::vec3(n.x * inverseLength, n.y * inverseLength, n.z * inverseLength);
      }
      const glm::vec3 p(px[k], py[k], pz[k]);
      glm::vec3 v = parallelView;
      if constexpr (!ParallelView && Specular)
      {
        v =
          Fresh ? TowardsViewer(px[k], py[k], pz[k], parallelView) : glm::vec3(vx[k], vy[k], vz[k]);
      }
      const float term = IlluminationModel::LightTerm<Positional, Attenuated, Spot, Specular>(
        local, surface, p, n, v);
      value[k] = (Fresh ? ambient : value[k]) + term;
    }
  }

  template <bool ParallelView, Lighting Light, bool Specular, bool UnitNormals>
  SCANSHADE_ALWAYS_INLINE static void LightBatchBody(
    const IlluminationModel& model, PointArrays& b, std::size_t count)
  {
    if (Light == Lighting::General)
    {
      std::fill(b.Value, b.Value + count, model.GetAmbient());
      NormaliseBatch<ParallelView, Specular, UnitNormals>(b, count);
      for (const auto& light : model.GetLights())
      {
        model.DispatchLight(light,
          [&](auto positional, auto attenuated, auto spot, auto specular) SCANSHADE_INLINE_LAMBDA
          {
            AddLight<ParallelView, positional(), attenuated(), spot(), specular()>(
              model, light, b, count);
          });
      }
      return;
    }
    constexpr bool positional = Light != Lighting::Directional;
    constexpr bool attenuated = Light == Lighting::Attenuated;
    AddLight<ParallelView, positional, attenuated, false, Specular, true, UnitNormals>(
      model, model.GetLights().front(), b, count);
  }

#if SCANSHADE_AVX2_KERNELS
  // The same loops in 8 lanes on a CPU that has AVX2, chosen when the program runs, so that
  // the default build stays portable. Bit-identical to the SSE2 build: -ffp-contract=off
  // still forbids fused multiply-adds, and AVX2's +, *, /, sqrt, comparisons and conversions
  // round each lane as SSE2's do. Core.KernelEquivalence compares the two builds' images bit for
  // bit (RenderSettings::Instructions), on a CPU that has AVX2.
  template <bool ParallelView, Lighting Light, bool Specular, bool UnitNormals>
  __attribute__((target("avx2"))) static void LightBatchAvx2(
    const IlluminationModel& model, PointArrays& b, std::size_t count)
  {
    LightBatchBody<ParallelView, Light, Specular, UnitNormals>(model, b, count);
  }

  // And in 16 lanes where the CPU has AVX-512 (GCC would otherwise keep to 256-bit vectors),
  // rounding as SSE2 does for the same reasons.
  template <bool ParallelView, Lighting Light, bool Specular, bool UnitNormals>
  __attribute__((target("avx512f,avx512vl,avx512dq,avx512bw,prefer-vector-width=512"))) static void
  LightBatchAvx512(const IlluminationModel& model, PointArrays& b, std::size_t count)
  {
    LightBatchBody<ParallelView, Light, Specular, UnitNormals>(model, b, count);
  }

  static bool HasAvx2()
  {
    static const bool avx2 = __builtin_cpu_supports("avx2");
    return avx2;
  }
#endif

  // UnitNormals: the batch's normals are unit already and kept as they are (flat facets).
  template <bool ParallelView, Lighting Light, bool Specular, bool UnitNormals = false>
  static void LightBatch(const IlluminationModel& model, PointArrays& b, std::size_t count)
  {
#if SCANSHADE_AVX2_KERNELS
    if (HasAvx512() && b.Instructions == InstructionLimit::None)
    {
      LightBatchAvx512<ParallelView, Light, Specular, UnitNormals>(model, b, count);
      return;
    }
    if (HasAvx2() && b.Instructions != InstructionLimit::SSE2)
    {
      LightBatchAvx2<ParallelView, Light, Specular, UnitNormals>(model, b, count);
      return;
    }
#endif
    LightBatchBody<ParallelView, Light, Specular, UnitNormals>(
      model, b, count); // the default build
  }

  // Every triangle that shows in rows [rowBegin, rowEnd) set up before any pixel is shaded, in
  // the band list's order, which is the input's: its corners are then read in the mesh's own
  // order, mostly from lines just read, instead of at random in pixel order (on a fine mesh
  // nearly every pixel has a triangle of its own, and shading waited on those reads). The
  // pixels' flag bits go with each entry, as SetUp reads them.
  static void SetUpShown(const Context& c, int rowBegin, int rowEnd, std::size_t listed,
    std::vector<std::uint8_t>& shown)
  {
    const Renderer& r = *c.Self;
    const std::size_t width = std::size_t(c.F->Settings->Width);
    shown.assign(listed, 0);
    std::uint8_t* const marks = shown.data();
    const float* const keys = r.PixelKey.data();
    const std::uint32_t* const pixelTriangles = r.PixelTriangle.data();
    for (int row = rowBegin; row < rowEnd; ++row)
    {
      const std::size_t rowOffset = std::size_t(row) * width;
      const std::size_t first = std::min<std::size_t>(r.RowFirst[row], width);
      const std::size_t last = std::max<std::size_t>(r.RowLast[row], first);
      for (std::size_t pixel = rowOffset + first; pixel < rowOffset + last; ++pixel)
      {
        if (keys[pixel] != -std::numeric_limits<float>::infinity())
        {
          const std::uint32_t stored = pixelTriangles[pixel];
          marks[stored & kIdBits] = static_cast<std::uint8_t>(1u | (stored >> 29));
        }
      }
    }
    std::size_t queued = 0; // flat facets waiting in the batch to be lit
    const std::size_t capacity = c.Batch->Pixel.size();
    for (std::size_t entry = 0; entry < listed; ++entry)
    {
      if (marks[entry])
      {
        const std::uint32_t flags = std::uint32_t(marks[entry] & 6u) << 29;
        SetUp(c, std::uint32_t(entry) | flags, c.SetUps[entry], queued);
        if (queued == capacity)
        {
          LightQueuedFacets(c, queued);
        }
      }
    }
    LightQueuedFacets(c, queued);
  }

  // The flat facets SetUp queued, lit as f.Shade(centroid, facet) would light them, bit for
  // bit: the facet normal is unit already and is not normalised again.
  static void LightQueuedFacets(const Context& c, std::size_t& queued)
  {
    if (queued == 0)
    {
      return;
    }
    PixelBatch& b = *c.Batch;
    const IlluminationModel& model = c.F->Model;
    // Without highlights no view vector is needed (the general lighting's Specular flag says
    // only whether to make them; each light's term still follows the model).
    const bool specular = model.UsesSpecular();
    if (c.F->Input->View.Parallel)
    {
      LightBatch<true, Lighting::General, true, true>(model, b, queued);
    }
    else if (specular)
    {
      LightBatch<false, Lighting::General, true, true>(model, b, queued);
    }
    else
    {
      LightBatch<false, Lighting::General, false, true>(model, b, queued);
    }
    for (std::size_t k = 0; k < queued; ++k)
    {
      c.SetUps[b.Pixel[k]].Intensity = b.Value[k];
    }
    queued = 0;
  }

  // The lanes of cancelled (pixels pixel + lane, attribute plane index attributes + lane) get
  // their unclipped triangle's facet normal, with SetUpUnclippedPhong's sign: what PhongAt gives
  // there.
  static void ReplaceCancelledNormals(
    const Context& c, std::size_t pixel, std::size_t attributes, unsigned cancelled)
  {
    for (; cancelled; cancelled &= cancelled - 1)
    {
      const unsigned lane = unsigned(__builtin_ctz(cancelled));
      const std::uint32_t stored = c.Self->PixelTriangle[pixel + lane];
      if (stored & kClippedBit)
      {
        continue;
      }
      const glm::vec3 facet = UnclippedSign(c, stored) *
        c.F->WorldFacetNormal(c.Mesh->Triangles[c.Triangles[stored & kIdBits]]);
      for (int k = 0; k < 3; ++k)
      {
        c.Attributes.Plane[k][attributes + lane] = facet[k];
      }
    }
  }

#if SCANSHADE_AVX512_SCAN
  // ShadeRows' first pass for batched Phong over pixels [begin, end) of a row in AVX-512,
  // sixteen at a time: the same background tests, depth and mask lane by lane; each group's
  // shown lanes in batch.Shown, and the normals among them that cancel replaced in the planes
  // (from index attributes on). Returns how many pixels show.
  template <bool Perspective>
  SCANSHADE_AVX512_TARGET static std::size_t ClassifyPixelsAvx512(
    const Context& c, std::size_t begin, std::size_t end, std::size_t attributes)
  {
    const float* const keys = c.Self->PixelKey.data();
    std::uint16_t* const shownOf = c.Batch->Shown.data();
    const __m512 minusInfinity = _mm512_set1_ps(-std::numeric_limits<float>::infinity());
    const __m512 largest = _mm512_set1_ps(std::numeric_limits<float>::max());
    const __m512 sign = _mm512_set1_ps(-0.0f);
    std::size_t shownCount = 0;
    for (std::size_t pixel = begin; pixel < end; pixel += 16, attributes += 16)
    {
      const std::size_t count = end - pixel;
      const __mmask16 inside = count >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << count) - 1u);
      const __m512 key = _mm512_maskz_loadu_ps(inside, keys + pixel);
      // key == -inf, then !(|depth| <= max): background, as in the scalar loop.
      const __mmask16 covered = _mm512_mask_cmp_ps_mask(inside, key, minusInfinity, _CMP_NEQ_UQ);
      const __m512 depth =
        Perspective ? _mm512_div_ps(_mm512_set1_ps(1.0f), key) : _mm512_xor_ps(key, sign);
      const __mmask16 shown =
        _mm512_mask_cmp_ps_mask(covered, _mm512_andnot_ps(sign, depth), largest, _CMP_LE_OQ);
      const __mmask16 background = inside & ~shown;
      shownOf[(pixel - begin) / 16] = shown;
      if (background)
      {
        _mm512_mask_storeu_ps(c.Intensity + pixel, background, _mm512_set1_ps(c.Background));
        _mm512_mask_storeu_ps(
          c.Depth + pixel, background, _mm512_set1_ps(std::numeric_limits<float>::infinity()));
        _mm_mask_storeu_epi8(c.Mask + pixel, background, _mm_setzero_si128());
      }
      if (!shown)
      {
        continue;
      }
      _mm512_mask_storeu_ps(c.Depth + pixel, shown, depth);
      _mm_mask_storeu_epi8(c.Mask + pixel, shown, _mm_set1_epi8(1));
      // StoreAttributes16 leaves a normal that cancels as it is: here, as PhongAt does, the
      // facet normal replaces it, flipped for a back face under two-sided lighting. glm::dot(n,
      // n) is (x x + y y) + z z. The scalar walk's and clipped pieces' normals were made whole as
      // they were stored (a zero facet normal tested again is replaced by itself).
      __m512 normal[3];
      for (int k = 0; k < 3; ++k)
      {
        normal[k] = _mm512_maskz_loadu_ps(shown, c.Attributes.Plane[k] + attributes);
      }
      const __m512 length2 = _mm512_add_ps(
        _mm512_add_ps(_mm512_mul_ps(normal[0], normal[0]), _mm512_mul_ps(normal[1], normal[1])),
        _mm512_mul_ps(normal[2], normal[2]));
      const unsigned cancelled =
        shown & ~unsigned(_mm512_cmp_ps_mask(length2, _mm512_set1_ps(1e-12f), _CMP_GT_OQ));
      if (cancelled)
      {
        ReplaceCancelledNormals(c, pixel, attributes, cancelled);
      }
      shownCount += unsigned(__builtin_popcount(shown));
    }
    return shownCount;
  }

  // A sparse row's shown pixels' attributes (ClassifyPixelsAvx512's masks; from index attributes
  // on) compressed into the batch, in order. Every store writes 16 entries: the batch holds
  // kBatchSlack past a row.
  SCANSHADE_AVX512_TARGET static void CompactAttributesAvx512(
    const Context& c, std::size_t begin, std::size_t end, std::size_t attributes)
  {
    PixelBatch& batch = *c.Batch;
    const std::uint16_t* const shownOf = batch.Shown.data();
    float* const fields[6] = { batch.Nx, batch.Ny, batch.Nz, batch.Px, batch.Py, batch.Pz };
    std::size_t gathered = 0;
    for (std::size_t pixel = begin; pixel < end; pixel += 16, attributes += 16)
    {
      const __mmask16 shown = shownOf[(pixel - begin) / 16];
      for (int k = 0; k < 6 && shown; ++k)
      {
        _mm512_storeu_ps(fields[k] + gathered,
          _mm512_maskz_compress_ps(
            shown, _mm512_maskz_loadu_ps(shown, c.Attributes.Plane[k] + attributes)));
      }
      gathered += unsigned(__builtin_popcount(shown));
    }
  }

  // The lit values of a row back to its shown pixels (ClassifyPixelsAvx512's masks), clamped as
  // the scalar loop clamps them, a group of sixteen under its mask at a time: values one per
  // pixel from begin on, or Compacted, one per shown pixel, each group's expanded to its lanes in
  // a register. The scalar loop stored them one index at a time (a quarter of the shading pass's
  // own time, 79k triangles). The clamp is std::min(std::max(v, 0), 1) lane by lane (StdMin,
  // StdMax), NaN and -0 included; vmaxps and vminps differ on NaN.
  template <bool Compacted>
  SCANSHADE_AVX512_TARGET static void StoreValuesAvx512(
    const Context& c, std::size_t begin, std::size_t end, const float* values)
  {
    const std::uint16_t* const shownOf = c.Batch->Shown.data();
    const __m512 zero = _mm512_setzero_ps(), one = _mm512_set1_ps(1.0f);
    for (std::size_t pixel = begin; pixel < end; pixel += 16)
    {
      const __mmask16 shown = shownOf[(pixel - begin) / 16];
      // Every group reads 16 values: the batch holds kBatchSlack past a row.
      __m512 value = _mm512_loadu_ps(values);
      values += Compacted ? unsigned(__builtin_popcount(shown)) : 16u;
      if (!shown)
      {
        continue;
      }
      if (Compacted)
      {
        value = _mm512_maskz_expand_ps(shown, value);
      }
      if (c.Clamp)
      {
        value = StdMin(StdMax(value, zero), one);
      }
      _mm512_mask_storeu_ps(c.Intensity + pixel, shown, value);
    }
  }
#endif

  template <ShadingMode Mode, bool Perspective, bool PerspectiveWeights, bool ParallelView,
    Lighting Light, bool Specular, bool Bump = false>
  static std::size_t ShadeRows(const Context& c, int rowBegin, int rowEnd)
  {
    // Phong without bumps gathers each row's covered pixels and lights them together.
    constexpr bool batched = Mode == ShadingMode::Phong && !Bump;
    const Renderer& r = *c.Self;
    const IlluminationModel& model = c.F->Model;
    const glm::vec3 parallelView = c.F->ParallelViewVector;
    const std::size_t width = std::size_t(c.F->Settings->Width);
    PixelBatch& batch = *c.Batch;
    // Every array through a local pointer: the uint8_t mask may alias anything, so after each
    // store to it the compiler would reload whatever it reached through c, r or batch.
    const float* const keys = r.PixelKey.data();
    const std::uint32_t* const pixelTriangles = r.PixelTriangle.data();
    const glm::vec2* const pixelWeights = r.PixelWeights.data();
    const TriangleSetup* const setUps = c.SetUps;
    const std::size_t listed = c.Listed;
    float* const intensityOut = c.Intensity;
    float* const depthOut = c.Depth;
    std::uint8_t* const maskOut = c.Mask;
    const bool clamp = c.Clamp;
    std::size_t* const gatheredPixel = batch.Pixel.data();
    float* const nx = batch.Nx;
    float* const ny = batch.Ny;
    float* const nz = batch.Nz;
    float* const px = batch.Px;
    float* const py = batch.Py;
    float* const pz = batch.Pz;
    std::size_t shaded = 0;
    for (int row = rowBegin; row < rowEnd; ++row)
    {
      const std::size_t rowOffset = std::size_t(row) * width;
      // Only [first, last) of the row was scan-converted; the rest is background, which needs
      // writing only where the output may hold something else: [coveredFirst, coveredLast).
      const std::size_t first = std::min<std::size_t>(r.RowFirst[row], width);
      const std::size_t last = std::max<std::size_t>(r.RowLast[row], first);
      const std::size_t coveredFirst = std::min<std::size_t>(r.CoveredFirst[row], width);
      const std::size_t coveredLast = std::max<std::size_t>(r.CoveredLast[row], coveredFirst);
      FillBackground(c, rowOffset + coveredFirst,
        rowOffset + std::max(coveredFirst, std::min(first, coveredLast)));
      FillBackground(c, rowOffset + std::min(coveredLast, std::max(last, coveredFirst)),
        rowOffset + coveredLast);
      std::size_t gathered = 0;
      const std::size_t rowEnd = rowOffset + last;
#if SCANSHADE_AVX512_SCAN
      // Batched Phong reads the attributes scan conversion stored, where it stored them, in
      // order, and no set-up.
      if (batched && c.Attributes.Plane[0])
      {
        const std::size_t attributes = std::size_t(row - c.Attributes.FirstRow) * width + first;
        const std::size_t shown =
          ClassifyPixelsAvx512<Perspective>(c, rowOffset + first, rowEnd, attributes);
        shaded += shown;
        if (shown > 0 && 2 * shown >= last - first)
        {
          // Most of the row shows (one surface across it): lit where scan conversion stored
          // the attributes, the few background lanes lit for nothing and not stored, instead of
          // compressed into the batch first (shading at 79k triangles, one thread, 20% faster).
          // Several lights normalise the planes' normals in place: nothing reads them after.
          PointArrays planes = batch;
          float** const fields[6] = { &planes.Nx, &planes.Ny, &planes.Nz, &planes.Px, &planes.Py,
            &planes.Pz };
          for (int k = 0; k < 6; ++k)
          {
            *fields[k] = c.Attributes.Plane[k] + attributes;
          }
          LightBatch<ParallelView, Light, Specular>(model, planes, last - first);
          StoreValuesAvx512<false>(c, rowOffset + first, rowEnd, batch.Value);
        }
        else if (shown > 0)
        {
          CompactAttributesAvx512(c, rowOffset + first, rowEnd, attributes);
          LightBatch<ParallelView, Light, Specular>(model, batch, shown);
          StoreValuesAvx512<true>(c, rowOffset + first, rowEnd, batch.Value);
        }
        continue;
      }
#endif
      for (std::size_t pixel = rowOffset + first; pixel < rowEnd; ++pixel)
      {
        // On a fine mesh nearly every pixel shows a triangle of its own, whose set-up is seldom
        // in cache: ask for the one a few pixels ahead (a stale entry of a background pixel may
        // lie past the list; it asks for the first instead).
        const std::uint32_t ahead =
          pixelTriangles[std::min(pixel + kSetUpsAhead, rowEnd - 1)] & kIdBits;
        const char* const aheadSetUp =
          reinterpret_cast<const char*>(setUps + (ahead < listed ? ahead : 0));
#if defined(__GNUC__) || defined(__clang__)
        // Its first and last byte, and for Phong's 84 bytes, which may straddle three lines, the
        // middle one; flat and Gouraud read only the first 32.
        __builtin_prefetch(aheadSetUp);
        if constexpr (Mode == ShadingMode::Phong)
        {
          __builtin_prefetch(aheadSetUp + sizeof(TriangleSetup) / 2);
          __builtin_prefetch(aheadSetUp + sizeof(TriangleSetup) - 1);
        }
        else
        {
          __builtin_prefetch(aheadSetUp + 31);
        }
#endif
        const float key = keys[pixel];
        if (key == -std::numeric_limits<float>::infinity())
        {
          FillBackground(c, pixel, pixel + 1);
          continue;
        }
        const std::uint32_t stored = pixelTriangles[pixel];
        const std::uint32_t entry = stored & kIdBits;
        const TriangleSetup& s = setUps[entry]; // SetUpShown set up every entry a pixel shows
        // Depth straight from the key: clip w is the eye depth along the view direction
        // (vtkCamera's and glm's projections), and the key is 1/w interpolated linearly in the
        // image (or -depth under a parallel projection). Interpolating the input triangle's
        // corner depths instead cancels catastrophically when a clipped-away corner is far
        // behind the eye (a corner at depth -1e30 gave relative errors of 1e23) and gives NaN
        // (inf - inf) once a corner's float depth overflows. A depth beyond float range is no
        // depth: the pixel stays background.
        const float depth = Perspective ? 1.0f / key : -key;
        if (!(std::abs(depth) <= std::numeric_limits<float>::max()))
        {
          FillBackground(c, pixel, pixel + 1);
          continue;
        }
        glm::vec2 w = pixelWeights[pixel];
        if (!(stored & kClippedBit))
        {
          w = ResolveWeights(w, s, Perspective && PerspectiveWeights, depth);
        }
        depthOut[pixel] = depth;
        maskOut[pixel] = 1;
        ++shaded;
        float value;
        if (Mode == ShadingMode::Flat)
        {
          value = s.Intensity;
        }
        else if (Mode == ShadingMode::Gouraud)
        {
          // The lecture's I = I1 + a1 (I2 - I1) + a2 (I3 - I1); rounding may overshoot the
          // corners by an ulp, so the result is held to their range.
          const TriangleSetup::GouraudPart& g = s.Gouraud;
          value = g.I0 + w.x * g.I10 + w.y * g.I20;
          value = std::min(std::max(value, g.IMin), g.IMax);
        }
        else
        {
          const PhongSample sample = PhongAt(
            s, w, [&]() { return c.F->WorldFacetNormal(c.Mesh->Triangles[c.Triangles[entry]]); });
          glm::vec3 n = sample.Normal;
          const glm::vec3& p = sample.Position;
          if (batched)
          {
            gatheredPixel[gathered] = pixel;
            nx[gathered] = n.x;
            ny[gathered] = n.y;
            nz[gathered] = n.z;
            px[gathered] = p.x;
            py[gathered] = p.y;
            pz[gathered] = p.z;
            ++gathered;
            continue;
          }
          n = glm::normalize(n);
          // Perturb the surface's own normal, then flip it for a back-facing triangle.
          const BumpSetup& bump = c.BumpSetUps[entry];
          const glm::vec2 uv = bump.T0 + w.x * bump.T10 + w.y * bump.T20;
          n = s.Sign *
            BumpNormal(*c.F->Input->Bump, bump.Tangents, c.F->Input->BumpScale, uv, s.Sign * n);
          const glm::vec3 v =
            ParallelView ? parallelView : TowardsViewer(p.x, p.y, p.z, parallelView);
          value = model.Evaluate(p, n, v);
        }
        intensityOut[pixel] = clamp ? std::min(std::max(value, 0.0f), 1.0f) : value;
      }
      if (batched && gathered > 0)
      {
        LightBatch<ParallelView, Light, Specular>(model, batch, gathered);
        const float* const values = batch.Value;
        for (std::size_t k = 0; k < gathered; ++k)
        {
          const float value = values[k];
          intensityOut[gatheredPixel[k]] = clamp ? std::min(std::max(value, 0.0f), 1.0f) : value;
        }
      }
    }
    return shaded;
  }

  using RowShader = std::size_t (*)(const Context&, int, int);

  static void Append(std::string* name, const char* part)
  {
    if (name)
    {
      *name += part;
    }
  }

  template <ShadingMode Mode, bool Perspective, bool PerspectiveWeights>
  static RowShader ChooseLighting(const Frame& f, bool general, std::string* name)
  {
    const bool parallel = f.Input->View.Parallel;
    const IlluminationModel& model = f.Model;
    const auto& lights = model.GetLights();
    const bool one = !general && lights.size() == 1 && !lights.front().spot;
    const bool specular = model.UsesSpecular();
    if (Mode == ShadingMode::Phong && f.Bump)
    {
      Append(name, "-general-bump");
      return parallel
        ? &ShadeRows<Mode, Perspective, PerspectiveWeights, true, Lighting::General, true, true>
        : &ShadeRows<Mode, Perspective, PerspectiveWeights, false, Lighting::General, true, true>;
    }
    if (Mode != ShadingMode::Phong || !one)
    {
      Append(name, Mode == ShadingMode::Phong ? "-general" : "");
      return parallel
        ? &ShadeRows<Mode, Perspective, PerspectiveWeights, true, Lighting::General, true>
        : &ShadeRows<Mode, Perspective, PerspectiveWeights, false, Lighting::General, true>;
    }
    const auto& light = lights.front();
    const Lighting kind = !light.positional ? Lighting::Directional
      : light.attenuated                    ? Lighting::Attenuated
                                            : Lighting::Positional;
    Append(name,
      kind == Lighting::Directional    ? "-1light-directional"
        : kind == Lighting::Positional ? "-1light-positional"
                                       : "-1light-attenuated");
    Append(name, specular ? "-specular" : "-diffuse");
#define SCANSHADE_PICK(KIND)                                                                       \
  if (kind == Lighting::KIND)                                                                      \
  {                                                                                                \
    if (parallel)                                                                                  \
      return specular                                                                              \
        ? &ShadeRows<Mode, Perspective, PerspectiveWeights, true, Lighting::KIND, true>            \
        : &ShadeRows<Mode, Perspective, PerspectiveWeights, true, Lighting::KIND, false>;          \
    return specular                                                                                \
      ? &ShadeRows<Mode, Perspective, PerspectiveWeights, false, Lighting::KIND, true>             \
      : &ShadeRows<Mode, Perspective, PerspectiveWeights, false, Lighting::KIND, false>;           \
  }
    SCANSHADE_PICK(Directional)
    SCANSHADE_PICK(Positional)
    SCANSHADE_PICK(Attenuated)
#undef SCANSHADE_PICK
    return nullptr;
  }

  template <ShadingMode Mode>
  static RowShader ChooseInterpolation(const Frame& f, bool general, std::string* name)
  {
    const bool perspective = !f.Input->View.Parallel;
    const bool perspectiveWeights = f.Settings->Interpolate == Interpolation::PerspectiveCorrect;
    Append(name, perspective ? (perspectiveWeights ? "-perspective" : "-screen") : "-parallel");
    if (!perspective)
      return ChooseLighting<Mode, false, true>(f, general, name);
    return perspectiveWeights ? ChooseLighting<Mode, true, true>(f, general, name)
                              : ChooseLighting<Mode, true, false>(f, general, name);
  }

  /// The kernel for this frame and its name, e.g. "phong-perspective-1light-attenuated-specular".
  static RowShader Choose(const Frame& f, bool general, std::string* name)
  {
    if (name)
    {
      *name = ToString(f.Settings->Mode);
    }
    switch (f.Settings->Mode)
    {
      case ShadingMode::Flat:
        return ChooseInterpolation<ShadingMode::Flat>(f, general, name);
      case ShadingMode::Gouraud:
        return ChooseInterpolation<ShadingMode::Gouraud>(f, general, name);
      default:
        return ChooseInterpolation<ShadingMode::Phong>(f, general, name);
    }
  }
};

const char* Renderer::LightingInstructions()
{
#if SCANSHADE_AVX2_KERNELS
  return HasAvx512() ? "AVX-512" : Kernels::HasAvx2() ? "AVX2" : "SSE2";
#elif defined(__AVX2__)
  return "the build's (AVX2 or wider)";
#elif defined(__SSE2__)
  return "SSE2";
#else
  return "the build's";
#endif
}

const char* Renderer::ScanInstructions()
{
#if SCANSHADE_AVX512_SCAN
  return HasAvx512() ? "AVX-512" : "SSE2";
#elif defined(__SSE2__)
  return "SSE2";
#else
  return "the build's";
#endif
}

std::string Renderer::KernelName(const Frame& f)
{
  std::string name;
  Kernels::Choose(f, f.Settings->GeneralKernel, &name);
  return name;
}

Renderer::~Renderer() = default;

std::unique_ptr<Renderer::Scratch> Renderer::AcquireScratch(std::size_t home)
{
  std::unique_ptr<Scratch> scratch;
  {
    std::lock_guard<std::mutex> lock(this->ScratchMutex);
    auto& spare = this->SpareScratch;
    if (!spare.empty())
    {
      auto same = std::find_if(spare.begin(), spare.end(),
        [home](const std::unique_ptr<Scratch>& s) { return s->Home == home; });
      if (same == spare.end())
      {
        same = spare.end() - 1;
      }
      scratch = std::move(*same);
      spare.erase(same);
    }
  }
  if (!scratch)
  {
    scratch = std::make_unique<Scratch>();
  }
  if (home != kAnyHome)
  {
    scratch->Home = home;
  }
  return scratch;
}

void Renderer::ReleaseScratch(std::unique_ptr<Scratch> scratch)
{
  std::lock_guard<std::mutex> lock(this->ScratchMutex);
  this->SpareScratch.push_back(std::move(scratch));
}

void Renderer::LightVertices(const Frame& f, Scratch& scratch, std::size_t begin, std::size_t end)
{
  constexpr std::size_t kBlock = 256;
  PixelBatch& batch = scratch.Batch;
  batch.Reserve(kBlock);
  batch.ParallelView = f.ParallelViewVector;
  batch.Instructions = f.Settings->Instructions;
  const bool parallel = f.Input->View.Parallel;
  for (std::size_t first = begin; first < end; first += kBlock)
  {
    const std::size_t count = std::min(kBlock, end - first);
    for (std::size_t k = 0; k < count; ++k)
    {
      const ShadingVertex& v = this->VertexShading[first + k];
      batch.Nx[k] = v.Normal.x;
      batch.Ny[k] = v.Normal.y;
      batch.Nz[k] = v.Normal.z;
      batch.Px[k] = v.EyePosition.x;
      batch.Py[k] = v.EyePosition.y;
      batch.Pz[k] = v.EyePosition.z;
    }
    if (parallel)
    {
      Kernels::LightBatch<true, Kernels::Lighting::General, true>(f.Model, batch, count);
    }
    else
    {
      Kernels::LightBatch<false, Kernels::Lighting::General, true>(f.Model, batch, count);
    }
    for (std::size_t k = 0; k < count; ++k)
    {
      this->VertexIntensity[first + k] = batch.Value[k];
    }
  }
}

std::size_t Renderer::RasterizeBand(const Frame& f, Scratch& scratch, int band)
{
  const int width = f.Settings->Width;
  const int height = f.Settings->Height;
  const std::pair<int, int> rows = f.BandRows(band);
  const int rowBegin = rows.first, rowEnd = rows.second;
  // Only the keys the last frame touched are cleared: a pixel whose key stays -inf is
  // background, whatever its stale triangle and weights say.
  const bool keepBackground = f.OutputHoldsLastFrame;
  for (int row = rowBegin; row < rowEnd; ++row)
  {
    this->CoveredFirst[row] = keepBackground ? this->RowFirst[row] : 0;
    this->CoveredLast[row] = keepBackground ? this->RowLast[row] : width;
    const auto rowStart = this->PixelKey.begin() + std::ptrdiff_t(row) * width;
    std::fill(rowStart + this->RowFirst[row],
      rowStart + std::max(this->RowLast[row], this->RowFirst[row]),
      -std::numeric_limits<float>::infinity());
    this->RowFirst[row] = width;
    this->RowLast[row] = 0;
  }
  // Pixels store the triangle's position in the band's list; the z-test makes the drawing
  // order irrelevant, so the unclipped back faces binned apart are drawn last, if at all.
  std::vector<std::uint32_t>& order = this->BandTriangles[band];
  order.clear();
  std::size_t binned = 0;
  for (std::size_t chunk = 0; chunk < f.Chunks; ++chunk)
  {
    binned += this->Bins[chunk][band].size() + this->BackBins[chunk][band].size();
  }
  order.reserve(binned); // target.Order stays valid while the list grows
  const bool perspective = !f.Input->View.Parallel;
  const AttributePlanes planes =
    PlanesOf(scratch.Attributes, width, rowBegin, rowEnd, f.Attributes);
  // The facet normal of an entry, for a pixel whose interpolated normal cancels.
  struct FacetSource
  {
    const Frame* F;
    const std::uint32_t* Order;
  };
  const FacetSource facets{ &f, order.data() };
  const RasterTarget target{ width, this->PixelKey.data(), this->PixelTriangle.data(),
    this->PixelWeights.data(), this->RowFirst.data(), this->RowLast.data(), order.data(),
    perspective, f.Settings->Interpolate == Interpolation::PerspectiveCorrect, f.Attributes, planes,
    [](const void* context, std::uint32_t entry)
    {
      const FacetSource& source = *static_cast<const FacetSource*>(context);
      return source.F->WorldFacetNormal(source.F->Input->Mesh->Triangles[source.Order[entry]]);
    },
    &facets };
  const TriangleMesh& mesh = *f.Input->Mesh;
  // What Kernels::SetUp and SetUpUnclippedPhong read: the renderer (its vertex records), the
  // frame (settings, facet normals), the mesh and the band's list (Phong, no bumps).
  const Kernels::Context context{ this, &f, &mesh, order.data(), binned, nullptr, nullptr,
    &scratch.Batch, nullptr, nullptr, nullptr, 0.0f, false, planes };
  TriangleBatch& batch = scratch.Triangles;
  batch.Count = 0;
  auto setUpOf = [&](int k) -> const TriangleSetup&
  {
    if (!batch.HasSetUp[k])
    {
      Kernels::SetUpUnclippedPhong(context, batch.Stored[k], batch.SetUp[k]);
      batch.HasSetUp[k] = true;
    }
    return batch.SetUp[k];
  };
#if SCANSHADE_AVX512_SCAN
  // The AVX-512 scan conversion's first pass sets up the triangles it lists spans of.
  auto setUpNow = [&](int k) SCANSHADE_INLINE_LAMBDA SCANSHADE_AVX512_TARGET
  {
    if (!batch.HasSetUp[k])
    {
      Kernels::SetUpUnclippedPhongAvx512(context, batch.Stored[k], batch.SetUp[k]);
      batch.HasSetUp[k] = true;
    }
  };
#endif
  auto flush = [&]()
  {
    std::fill(batch.HasSetUp, batch.HasSetUp + batch.Count, false);
#if SCANSHADE_AVX512_SCAN
    if (f.Avx512Scan)
    {
      SetUpTriangleBatchAvx512(batch, rowBegin, rowEnd);
      ScanTriangleBatchAvx512(batch, scratch.Spans, target, setUpOf, setUpNow);
      batch.Count = 0;
      return;
    }
#endif
    SetUpTriangleBatch(batch, rowBegin, rowEnd);
    ScanTriangleBatch(batch, target, setUpOf);
    batch.Count = 0;
  };

  auto add =
    [&](std::uint32_t entry, const RasterVertex& v0, const RasterVertex& v1, const RasterVertex& v2)
  {
    const int k = batch.Count++;
    batch.X0[k] = v0.Window.x;
    batch.Y0[k] = v0.Window.y;
    batch.X1[k] = v1.Window.x;
    batch.Y1[k] = v1.Window.y;
    batch.X2[k] = v2.Window.x;
    batch.Y2[k] = v2.Window.y;
    batch.Key0[k] = v0.Key;
    batch.Key1[k] = v1.Key;
    batch.Key2[k] = v2.Key;
    batch.Entry[k] = entry;
    if (batch.Count == TriangleBatch::kSize)
    {
      flush();
    }
  };

  for (std::size_t chunk = 0; chunk < f.Chunks; ++chunk)
  {
    for (std::uint32_t t : this->Bins[chunk][band])
    {
      const auto entry = static_cast<std::uint32_t>(order.size());
      order.push_back(t);
      const glm::u32vec3& tri = mesh.Triangles[t];
      const RasterVertex& v0 = this->VertexRaster[tri[0]];
      const RasterVertex& v1 = this->VertexRaster[tri[1]];
      const RasterVertex& v2 = this->VertexRaster[tri[2]];
      if ((v0.Outcode | v1.Outcode | v2.Outcode) == 0)
      {
        add(entry, v0, v1, v2);
        continue;
      }
      TriangleSetup clippedSetUp;
      if (f.Attributes)
      {
        std::size_t unused = 0;
        Kernels::SetUp(context, entry | kClippedBit, clippedSetUp, unused);
      }
      RasterTriangle rt;
      // Clipped: the polygon is re-derived here exactly as when binning (same operations, same
      // result) and fanned into triangles that carry their corners' input barycentrics.
      ClipVertex polygon[kMaxClippedVertices];
      const int corners = ClipToPolygon([&f](std::size_t i) { return f.Project(i); }, tri, polygon);
      for (int k = 1; k + 1 < corners; ++k)
      {
        const ClipVertex* fan[3] = { &polygon[0], &polygon[k], &polygon[k + 1] };
        for (int c = 0; c < 3; ++c)
        {
          rt.Window[c] = ToWindow(fan[c]->Clip, width, height);
          rt.Key[c] = NearnessKey(!perspective, fan[c]->Clip.w, fan[c]->Depth);
          rt.Corner[c] = glm::vec2(fan[c]->Barycentric);
        }
        ScanClippedPiece(
          rt, entry, rowBegin, rowEnd, target, f.Attributes ? &clippedSetUp : nullptr);
      }
    }
  }
  flush();
  if (order.size() == binned)
  {
    return 0; // no back face waits
  }
  FarthestPerTile(this->PixelKey.data(), width, rowBegin, rowEnd, this->RowFirst.data(),
    this->RowLast.data(), scratch.ColumnMin, scratch.TileFarthest);
  std::size_t skipped = 0;
  for (std::size_t chunk = 0; chunk < f.Chunks; ++chunk)
  {
    for (const BackFace& face : this->BackBins[chunk][band])
    {
      if (HiddenBackFace(face, width, rowBegin, rowEnd, scratch.TileFarthest))
      {
        ++skipped;
        continue;
      }
      const auto entry = static_cast<std::uint32_t>(order.size());
      order.push_back(face.Triangle);
      const glm::u32vec3& tri = mesh.Triangles[face.Triangle];
      add(
        entry, this->VertexRaster[tri[0]], this->VertexRaster[tri[1]], this->VertexRaster[tri[2]]);
    }
  }
  flush();
  return skipped;
}

std::size_t Renderer::ShadeBand(const Frame& f, Scratch& scratch, int band)
{
  const int width = f.Settings->Width;
  const std::pair<int, int> rows = f.BandRows(band);
  const int rowBegin = rows.first, rowEnd = rows.second;
  PixelBatch& batch = scratch.Batch;
  batch.Reserve(std::size_t(width) + Kernels::kBatchSlack);
  batch.ParallelView = f.ParallelViewVector;
  batch.Instructions = f.Settings->Instructions;
  const std::vector<std::uint32_t>& triangles = this->BandTriangles[band];
  // With attributes stored, shading reads no set-up.
  if (!f.Attributes && scratch.SetUps.size() < triangles.size())
  {
    scratch.SetUps.resize(triangles.size());
  }
  if (f.Bump && scratch.BumpSetUps.size() < triangles.size())
  {
    scratch.BumpSetUps.resize(triangles.size());
  }
  const Kernels::Context context{
    this, &f, f.Input->Mesh, triangles.data(), triangles.size(), scratch.SetUps.data(),
    f.Bump ? scratch.BumpSetUps.data() : nullptr, &batch, f.Output->IntensityData(),
    f.Output->DepthData(), f.Output->MaskData(), f.Settings->Background, f.Settings->ClampIntensity,
    f.Attributes ? PlanesOf(scratch.Attributes, width, rowBegin, rowEnd, false) : AttributePlanes{}
  };
  if (!f.Attributes)
  {
    Kernels::SetUpShown(context, rowBegin, rowEnd, triangles.size(), scratch.Shown);
  }
  const Kernels::RowShader shader = Kernels::Choose(f, f.Settings->GeneralKernel, nullptr);
  return shader(context, rowBegin, rowEnd);
}

void Renderer::WriteTriangleIds(const Frame& f, int band) const
{
  // From the shaded output's mask, not the keys: shading leaves a pixel whose depth is beyond
  // float range as background, and so must the ids. Whole rows every time, whatever the last
  // frame held: the ids may have been off then, and the row ranges say nothing about them.
  const std::size_t width = std::size_t(f.Settings->Width);
  const std::pair<int, int> rows = f.BandRows(band);
  const std::uint32_t* const order = this->BandTriangles[band].data();
  const std::uint32_t* const pixelTriangles = this->PixelTriangle.data();
  const std::uint8_t* const mask = f.Output->MaskData();
  std::uint32_t* const ids = f.TriangleIds;
  for (int row = rows.first; row < rows.second; ++row)
  {
    const std::size_t rowOffset = std::size_t(row) * width;
    const std::size_t first = std::min<std::size_t>(this->RowFirst[row], width);
    const std::size_t last = std::max<std::size_t>(this->RowLast[row], first);
    std::fill(ids + rowOffset, ids + rowOffset + first, FrameBuffer::kNoTriangleId);
    for (std::size_t pixel = rowOffset + first; pixel < rowOffset + last; ++pixel)
    {
      ids[pixel] =
        mask[pixel] ? order[pixelTriangles[pixel] & kIdBits] : FrameBuffer::kNoTriangleId;
    }
    std::fill(ids + rowOffset + last, ids + rowOffset + width, FrameBuffer::kNoTriangleId);
  }
}

} // namespace scanshade

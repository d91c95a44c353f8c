// The core renderer: one mesh, one camera, any number of lights, flat / Gouraud / Phong, into a
// FrameBuffer. The only render path: the VTK mapper, the image filter, the ParaView
// representation and the command line all call Renderer::Render.
//
// Stages, each timed, all in one parallel For whose tasks claim each stage's units in turn (3
// and 4 run together per band; their time is split as the bands' own times for the two split):
//  1. setup     per vertex: clip and window coordinates (double), nearness key, eye-relative
//               position, world normal (Gouraud, Phong), in one record for scan conversion and
//               one for shading set-up; Gouraud lights each shared vertex once, in batches.
//  2. binning   triangles sorted into horizontal bands of rows by their y-range, in input order,
//               unclipped back faces into bins of their own, as records for the hidden test.
//  3. raster    per band: triangles set up 64 at a time (the set-up chains overlap), then each
//               one's edges walked scanline by scanline; along each span the nearness key and
//               the two barycentric weights are interpolated (span start + k * step) and the
//               z-test keeps the nearer (ties keep the cell earlier in the input, whatever the
//               drawing order). Front faces first; then each back face not provably hidden by
//               what they drew.
//  4. shading   per band, right after its scan conversion: the triangles its pixels show set up
//               once each, in list order; then each covered pixel is shaded once, from the
//               triangle that won it and its interpolated weights; Phong lights a row's pixels
//               together in vectorised loops.
// Bands are independent and each pixel's arithmetic depends only on its triangle and position,
// never on how bands are shared among threads: images are bit-identical for any thread count.
#pragma once

#include "BumpMap.h"
#include "Camera.h"
#include "FrameBuffer.h"
#include "Illumination.h"
#include "Mesh.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace scanshade
{

enum class ShadingMode
{
  Flat,
  Gouraud,
  Phong
};

enum class Interpolation
{
  PerspectiveCorrect, // attributes interpolated linearly on the 3D triangle
  ScreenSpace         // the lecture's 2D shortcut: linear in the projected triangle
};

const char* ToString(ShadingMode mode);
const char* ToString(Interpolation interpolation);

/// The widest instructions the kernels built for several may use (tests only; every choice
/// gives bit-identical images): on x86-64, scan conversion is built for AVX-512 and SSE2, and
/// with GCC the lighting loops for AVX-512, AVX2 and SSE2 (with Clang for SSE2 only); each picks
/// the widest the CPU has within the limit.
enum class InstructionLimit
{
  None,
  AVX2,
  SSE2
};

struct RenderSettings
{
  int Width = 512;
  int Height = 512;
  ShadingMode Mode = ShadingMode::Phong;
  Interpolation Interpolate = Interpolation::PerspectiveCorrect;
  bool ClampIntensity = true;
  float Background = 0.0f;
  bool TwoSidedLighting = true; // VTK's default: back-facing triangles are lit from behind
  bool BackfaceCulling = false;
  /// Drops the triangles that face the camera (OpenGL's GL_FRONT culling, vtkProperty's
  /// FrontfaceCulling), as BackfaceCulling drops those that face away; both drop everything.
  bool FrontfaceCulling = false;
  /// Also write FrameBuffer's per-pixel triangle ids (e.g. for hardware selection). Off, the
  /// frame costs nothing more and the ids are not touched.
  bool TriangleIds = false;
  /// Called on the thread that called Render with the fraction done (0..1], increasing, e.g. to
  /// move a progress bar: 1 when the frame is done, and 0.2 and 0.3 after set-up and binning
  /// when the calling thread takes part in the frame's parallel For (as with one thread); may be
  /// empty. An exception it throws ends the frame and reaches Render's caller.
  std::function<void(double)> Progress;
  /// Tests only: shade with the general kernel instead of the one specialised for the scene
  /// (the two give bit-identical images).
  bool GeneralKernel = false;
  /// Tests only: the widest instructions the kernels built for several may use.
  InstructionLimit Instructions = InstructionLimit::None;
  /// Tests only: scan-convert every back-facing triangle instead of skipping those provably
  /// hidden behind what the front-facing ones drew (the two give bit-identical images).
  bool DrawHiddenBackFaces = false;
};

struct Scene
{
  const TriangleMesh* Mesh = nullptr;
  glm::dmat4 ModelMatrix{ 1.0 };
  Camera View;
  std::vector<Light> Lights;
  Material Surface;
  /// Blinn bump mapping from a height map through the mesh's texture coordinates: per pixel in
  /// Phong shading, per facet (at the centroid) in flat shading. Gouraud takes per-vertex
  /// perturbed normals instead (vtkBumpNormals). Ignored without texture coordinates.
  const HeightMap* Bump = nullptr;
  float BumpScale = 1.0f;
};

struct RenderStats
{
  std::size_t Triangles = 0;
  std::size_t TrianglesClipped = 0;
  // Back faces not scan-converted in a band because its front faces hide them there, counted
  // per band (a triangle across two bands may count twice).
  std::size_t BackFacesSkipped = 0;
  std::size_t PixelsShaded = 0;
  int Threads = 1;
  // The shift of the next frame's vertex and chunk homes (Renderer::HomeShift), chosen by this
  // frame's binning; 0 with one thread.
  std::size_t HomeShift = 0;
  double SetupMs = 0.0;
  double BinningMs = 0.0;
  // Scan conversion and shading run as one parallel pass; its wall time is split as the
  // bands' own times for the two split.
  double RasterMs = 0.0;
  double ShadingMs = 0.0;
  double TotalMs = 0.0;
  std::vector<std::string> Terms;
  std::string Kernel;
};

/// Runs body(begin, end) over sub-ranges covering [0, count); the sub-ranges may run
/// concurrently. The VTK layer passes vtkSMPTools::For; the default is sequential.
using ParallelFor =
  std::function<void(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)>;

class Renderer
{
public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  /// A frame runs one parallel For over `threads` tasks, which share out its stages' work
  /// between them; it must not need any two sub-ranges to run at the same time.
  void SetParallelFor(ParallelFor parallelFor, int threads);

  /// Renders the scene; returns false (frame buffer untouched) on an invalid image size. Into
  /// a frame buffer that still holds this renderer's last frame (FrameBuffer::RenderStamp), only
  /// the pixels that frame covered are written as background again.
  bool Render(const Scene& scene, const RenderSettings& settings, FrameBuffer& frame,
    RenderStats* stats = nullptr);

  /// The instructions the batched lighting loops run on here: "AVX-512", "AVX2" or "SSE2" (or the
  /// build's own target where it has no second build).
  static const char* LightingInstructions();

  /// The instructions scan conversion runs on here: "AVX-512" or "SSE2" (or the build's own
  /// target where it has no second build).
  static const char* ScanInstructions();

  /// log2 of the rows per band, the unit of work handed to a thread: 64 rows where the image
  /// has at least 16 such bands (fewer triangles cross bands, and each band's fixed costs cover
  /// more rows), else 32, so that a small image still splits into enough bands to keep two or
  /// more threads evenly busy.
  static int BandShift(int height) { return height >= 16 * 64 ? 6 : 5; }
  static constexpr std::uint32_t kNoTriangle = 0xffffffffu;
  /// Marks a visibility-buffer entry whose weights are already final (a clipped triangle).
  static constexpr std::uint32_t kClippedBit = 0x80000000u;
  /// Marks a visibility-buffer entry of an unclipped triangle wound clockwise in the image.
  static constexpr std::uint32_t kBackFacingBit = 0x40000000u;
  static constexpr std::uint32_t kIdBits = kBackFacingBit - 1;
  /// Triangles per mesh: a visibility-buffer entry (the triangle's position in its band's list)
  /// must leave the two flag bits free.
  static constexpr std::size_t kMaxTriangles = kIdBits;
  /// An unclipped back face as binning leaves it for scan conversion (defined in Renderer.cxx).
  struct BackFace;

private:
  struct Frame;
  struct Kernels;
  struct Scratch;
  // The frame's stages, each over units any thread may claim: vertex blocks, chunks of the
  // input, bands. The arrays are sized before the frame's one parallel For.
  void PrepareVertices(const Frame& f);
  void SetUpVertices(const Frame& f, std::size_t begin, std::size_t end);
  void LightVertices(const Frame& f, Scratch& scratch, std::size_t begin, std::size_t end);
  void PrepareBins(const Frame& f);
  void BinTriangles(const Frame& f, std::size_t chunkBegin, std::size_t chunkEnd);
  /// Each band's estimated cost to scan-convert and shade (relative units).
  std::vector<std::size_t> BandCosts(const Frame& f) const;
  // The pixels that band's rows spanned, [RowFirst, RowLast), once it is scan-converted.
  std::size_t SpannedPixels(const Frame& f, int band) const;
  // Returns the back faces it skipped as hidden.
  std::size_t RasterizeBand(const Frame& f, Scratch& scratch, int band);
  std::size_t ShadeBand(const Frame& f, Scratch& scratch, int band);
  // The band's FrameBuffer::TriangleId values, once it is shaded (RenderSettings::TriangleIds).
  void WriteTriangleIds(const Frame& f, int band) const;
  // Working memory of one task that runs concurrently with others (set-up caches, batches),
  // lent out and returned per task and kept between frames: nothing large is allocated per
  // frame, whether or not the thread library reuses its threads.
  // home: the stage segment the task works in, whose task gets back the spare it used last
  // (kAnyHome: any spare, whose home stays as it was).
  static constexpr std::size_t kAnyHome = ~std::size_t(0);
  std::unique_ptr<Scratch> AcquireScratch(std::size_t home = kAnyHome);
  void ReleaseScratch(std::unique_ptr<Scratch> scratch);
  std::mutex ScratchMutex;
  std::vector<std::unique_ptr<Scratch>> SpareScratch;
  static std::string KernelName(const Frame& f);

  ParallelFor For;
  int Threads = 1;

  // Per vertex, rebuilt each frame in buffers that keep their capacity. What scan conversion
  // reads of a vertex is one record, so that a triangle's vertex accesses touch one cache line
  // per corner, not one per attribute; shading set-up reads its own record and the key of the
  // raster one (and Gouraud's intensity).
  struct RasterVertex
  {
    glm::dvec2 Window;
    float Key; // nearness: 1/w, or -depth under parallel projection
    std::uint32_t Outcode;
  };
  // 24 bytes: writing these records is most of the vertex stage's memory traffic, which bounds
  // it on a fine mesh. Shading reads the key (1/w, for perspective weights) from RasterVertex,
  // whose lines scan conversion of the same band has just read.
  struct ShadingVertex
  {
    glm::vec3 EyePosition; // eye-relative world coordinates
    glm::vec3 Normal;      // world, unit (Gouraud, Phong)
  };
  std::vector<RasterVertex> VertexRaster;
  std::vector<ShadingVertex> VertexShading;
  std::vector<float> VertexIntensity;     // Gouraud: each vertex lit once; unused otherwise
  std::vector<glm::vec3> FallbackNormals; // when the mesh has none

  // Visibility buffer: each pixel's nearness key (1/w, or -depth under parallel projection;
  // -inf on background), the winning triangle's position in its band's list (BandTriangles) with
  // the flag bits, and its interpolation weights.
  std::vector<float> PixelKey;
  std::vector<std::uint32_t> PixelTriangle;
  std::vector<glm::vec2> PixelWeights;
  // Per row, the columns [RowFirst, RowLast) scan conversion touched this frame: outside them
  // the keys are -inf, so the next frame clears only these and shading skips the rest.
  std::vector<int> RowFirst;
  std::vector<int> RowLast;
  int KeyWidth = 0; // the image size the keys and row ranges describe
  int KeyHeight = 0;
  // The last frame this renderer wrote: its stamp (FrameBuffer::RenderStamp), storage and
  // background. An output that still carries them holds background outside each row's
  // [RowFirst, RowLast) of that frame, which a band copies to [CoveredFirst, CoveredLast)
  // before scan conversion rebuilds the ranges; shading writes background only inside those.
  // Otherwise the copies span whole rows.
  std::uint64_t LastStamp = 0;
  const float* LastIntensity = nullptr;
  const float* LastDepth = nullptr;
  const std::uint8_t* LastMask = nullptr;
  float LastBackground = 0.0f;
  std::vector<int> CoveredFirst;
  std::vector<int> CoveredLast;

  // Bins[chunk][band]: triangle ids of a chunk of the input touching a band, in input order;
  // BackBins the same for unclipped back faces, as records of what the hidden test needs: they
  // are drawn after the rest unless hidden.
  std::vector<std::vector<std::vector<std::uint32_t>>> Bins;
  std::vector<std::vector<std::vector<BackFace>>> BackBins;
  // BandTriangles[band]: the band's binned triangles in drawing order. Scan conversion stores
  // a pixel's position in this list, not its triangle id, so that shading keeps one set-up per
  // entry in a dense array instead of hashing ids.
  std::vector<std::vector<std::uint32_t>> BandTriangles;
  std::vector<std::size_t> ChunkClipped;
  // What BandCosts sums, written where it is known: ChunkBandCosts[chunk * bands + band], the
  // weighted faces a chunk binned to a band, by the task that binned it; BandSpanned[band], the
  // pixels the band's rows spanned in the last frame, by the task that drew it. BandCosts
  // reading every bin and row range instead, half of them from the other core's cache, took
  // 30-40 us of a 4 ms frame while every task waited (79k triangles, 1920x1080, 2 threads).
  std::vector<std::uint32_t> ChunkBandCosts;
  std::vector<std::size_t> BandSpanned;
  // The task whose bands are segment h sets up vertex segment and bins chunk segment
  // (h + HomeShift) % threads: the shift under which, in the last frame, most of each chunk
  // segment's binned cost fell in that task's own bands (Render).
  std::size_t HomeShift = 0;
};

} // namespace scanshade

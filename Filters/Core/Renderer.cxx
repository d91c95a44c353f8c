#include "Renderer.h"

#include "Clipping.h"
#include "Rasterizer.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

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

constexpr std::size_t kChunkSize = 16384;
using Clock = std::chrono::steady_clock;

double Milliseconds(Clock::time_point from, Clock::time_point to)
{
  return std::chrono::duration<double, std::milli>(to - from).count();
}

glm::dvec2 ToWindow(const glm::dvec4& clip, int width, int height)
{
  const double inverseW = 1.0 / clip.w;
  return { (clip.x * inverseW * 0.5 + 0.5) * width, (clip.y * inverseW * 0.5 + 0.5) * height };
}

/// Clamps a weight to [0, high]; NaN (from a degenerate setup) becomes 0.
float ClampWeight(float weight, float high)
{
  return weight > 0.0f ? (weight < high ? weight : high) : 0.0f;
}

/// A triangle ready for scan conversion: window positions, 1/w and eye depth at its corners,
/// and the corners' barycentric coordinates in the input triangle (only when clipped; an
/// unclipped triangle's corners are the identity and need no remapping).
struct RasterTriangle
{
  glm::dvec2 Window[3];
  float InverseW[3];
  float Depth[3];
  glm::vec2 Corner[3];
  bool Clipped;
};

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
  IlluminationModel Model;
  glm::vec3 ParallelViewVector; // towards the viewer
  int Bands;
  std::size_t Chunks;

  // The unit vector towards the viewer from eye-relative point p.
  glm::vec3 ViewVector(const glm::vec3& p) const
  {
    if (this->Input->View.Parallel)
    {
      return this->ParallelViewVector;
    }
    const float length = glm::length(p);
    return length > 0.0f ? -p / length : this->ParallelViewVector;
  }

  float Shade(const glm::vec3& p, const glm::vec3& n) const
  {
    return this->Model.Evaluate(p, n, this->ViewVector(p));
  }

  glm::vec3 WorldFacetNormal(const glm::u32vec3& t) const
  {
    const auto& points = this->Input->Mesh->Points;
    // The cross product in model coordinates keeps its precision whatever the translation.
    const glm::dvec3 n = FacetNormal(points[t[0]], points[t[1]], points[t[2]]);
    return SafeNormalize(this->NormalMatrix * n);
  }
};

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
  f.Model = IlluminationModel(input.Surface, input.Lights, input.View.Position);
  f.ParallelViewVector = SafeNormalize(-input.View.ViewDirection);
  f.Bands = (settings.Height + kBandHeight - 1) / kBandHeight;
  f.Chunks = (mesh.Triangles.size() + kChunkSize - 1) / kChunkSize;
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
  this->PixelTriangle.resize(frame.GetNumberOfPixels());
  this->PixelWeights.resize(frame.GetNumberOfPixels());

  RenderStats local;
  this->SetUpVertices(f);
  const Clock::time_point setUp = Clock::now();
  this->BinTriangles(f, local);
  const Clock::time_point binned = Clock::now();
  this->For(std::size_t(f.Bands),
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t band = begin; band < end; ++band)
      {
        this->RasterizeBand(f, int(band));
      }
    });
  const Clock::time_point rasterized = Clock::now();
  std::vector<std::size_t> shadedPerBand(f.Bands, 0);
  this->For(std::size_t(f.Bands),
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t band = begin; band < end; ++band)
      {
        shadedPerBand[band] = this->ShadeBand(f, int(band));
      }
    });
  const Clock::time_point shaded = Clock::now();

  if (stats)
  {
    local.Triangles = mesh.Triangles.size();
    for (std::size_t count : shadedPerBand)
    {
      local.PixelsShaded += count;
    }
    local.Threads = this->Threads;
    local.SetupMs = Milliseconds(start, setUp);
    local.BinningMs = Milliseconds(setUp, binned);
    local.RasterMs = Milliseconds(binned, rasterized);
    local.ShadingMs = Milliseconds(rasterized, shaded);
    local.TotalMs = Milliseconds(start, shaded);
    local.Terms = f.Model.Terms();
    local.Kernel =
      std::string("generic-") + ToString(settings.Mode) + "-" + ToString(settings.Interpolate);
    *stats = std::move(local);
  }
  return true;
}

void Renderer::SetUpVertices(const Frame& f)
{
  const TriangleMesh& mesh = *f.Input->Mesh;
  const Camera& camera = f.Input->View;
  const std::size_t count = mesh.Points.size();
  const bool gouraud = f.Settings->Mode == ShadingMode::Gouraud;
  this->VertexClip.resize(count);
  this->VertexWindow.resize(count);
  this->VertexDepth.resize(count);
  this->VertexOutcode.resize(count);
  this->VertexEyePosition.resize(count);
  this->VertexNormal.resize(f.Normals ? count : 0);
  this->VertexIntensity.resize(gouraud ? count : 0);
  const int width = f.Settings->Width;
  const int height = f.Settings->Height;

  this->For(count,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t i = begin; i < end; ++i)
      {
        const glm::dvec4 point(mesh.Points[i], 1.0);
        const glm::dvec4 clip = f.ModelToClip * point;
        // Lighting happens relative to the eye, in double until the difference is small.
        const glm::dvec3 eyeRelative = glm::dvec3(f.Input->ModelMatrix * point) - camera.Position;
        this->VertexClip[i] = clip;
        this->VertexOutcode[i] = static_cast<unsigned char>(DepthOutcode(clip));
        this->VertexWindow[i] = ToWindow(clip, width, height);
        this->VertexDepth[i] = static_cast<float>(glm::dot(eyeRelative, camera.ViewDirection));
        this->VertexEyePosition[i] = glm::vec3(eyeRelative);
        if (f.Normals)
        {
          this->VertexNormal[i] = SafeNormalize(f.NormalMatrix * glm::dvec3((*f.Normals)[i]));
        }
        if (gouraud)
        {
          // Lit with the normal as given: right for every front-facing triangle. Back-facing ones
          // under two-sided lighting relight their corners with flipped normals when they show.
          this->VertexIntensity[i] = f.Shade(this->VertexEyePosition[i], this->VertexNormal[i]);
        }
      }
    });
}

namespace
{

// The clipped polygon of a triangle whose corners straddle the near or far plane.
int ClipToPolygon(const glm::u32vec3& t, const std::vector<glm::dvec4>& clip,
  const std::vector<float>& depth, ClipVertex polygon[kMaxClippedVertices])
{
  ClipVertex corners[3];
  const glm::dvec2 identity[3] = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 0.0, 1.0 } };
  for (int k = 0; k < 3; ++k)
  {
    corners[k] = { clip[t[k]], double(depth[t[k]]), identity[k] };
  }
  return ClipTriangleNearFar(corners, polygon);
}

} // namespace

void Renderer::BinTriangles(const Frame& f, RenderStats& stats)
{
  const TriangleMesh& mesh = *f.Input->Mesh;
  const int width = f.Settings->Width;
  const int height = f.Settings->Height;
  this->Bins.resize(f.Chunks);
  this->ChunkClipped.assign(f.Chunks, 0);
  for (auto& chunk : this->Bins)
  {
    chunk.resize(f.Bands);
    for (auto& band : chunk)
    {
      band.clear(); // keeps its capacity for the next frame
    }
  }

  this->For(f.Chunks,
    [&](std::size_t chunkBegin, std::size_t chunkEnd)
    {
      for (std::size_t chunk = chunkBegin; chunk < chunkEnd; ++chunk)
      {
        const std::size_t first = chunk * kChunkSize;
        const std::size_t last = std::min(first + kChunkSize, mesh.Triangles.size());
        for (std::size_t t = first; t < last; ++t)
        {
          const glm::u32vec3& tri = mesh.Triangles[t];
          const unsigned o0 = this->VertexOutcode[tri[0]];
          const unsigned o1 = this->VertexOutcode[tri[1]];
          const unsigned o2 = this->VertexOutcode[tri[2]];
          if (o0 & o1 & o2)
          {
            continue; // wholly in front of the near plane or beyond the far plane
          }
          glm::dvec2 window[kMaxClippedVertices];
          int corners = 3;
          if ((o0 | o1 | o2) == 0)
          {
            for (int k = 0; k < 3; ++k)
            {
              window[k] = this->VertexWindow[tri[k]];
            }
          }
          else
          {
            ++this->ChunkClipped[chunk];
            ClipVertex polygon[kMaxClippedVertices];
            corners = ClipToPolygon(tri, this->VertexClip, this->VertexDepth, polygon);
            for (int k = 0; k < corners; ++k)
            {
              window[k] = ToWindow(polygon[k].Clip, width, height);
            }
          }
          if (corners < 3)
          {
            continue;
          }
          glm::dvec2 low = window[0];
          glm::dvec2 high = window[0];
          double area2 = 0.0;
          for (int k = 0; k < corners; ++k)
          {
            low = glm::min(low, window[k]);
            high = glm::max(high, window[k]);
            const glm::dvec2& next = window[(k + 1) % corners];
            area2 += window[k].x * next.y - next.x * window[k].y;
          }
          if (f.Settings->BackfaceCulling && !(area2 > 0.0))
          {
            continue;
          }
          // Bounding box in pixel centres: a triangle that holds no centre is dropped here.
          const int rowBegin = FirstCentreAtOrAfter(low.y, 0, height);
          const int rowEnd = FirstCentreAtOrAfter(high.y, 0, height);
          const int columnBegin = FirstCentreAtOrAfter(low.x, 0, width);
          const int columnEnd = FirstCentreAtOrAfter(high.x, 0, width);
          if (rowBegin >= rowEnd || columnBegin >= columnEnd)
          {
            continue;
          }
          for (int band = rowBegin / kBandHeight; band <= (rowEnd - 1) / kBandHeight; ++band)
          {
            this->Bins[chunk][band].push_back(static_cast<std::uint32_t>(t));
          }
        }
      }
    });
  for (std::size_t clipped : this->ChunkClipped)
  {
    stats.TrianglesClipped += clipped;
  }
}

namespace
{

// Scan-converts one triangle into the depth and visibility buffers of rows [rowBegin, rowEnd).
void ScanIntoBuffers(const RasterTriangle& rt, std::uint32_t id, bool perspectiveWeights,
  int rowBegin, int rowEnd, int width, float* depthBuffer, std::uint32_t* triangleBuffer,
  glm::vec2* weightBuffer)
{
  const double area2 = SignedArea2(rt.Window);
  if (!(area2 != 0.0) || !std::isfinite(area2))
  {
    return; // zero area in the image: no pixel centre to cover
  }
  // Screen-space barycentric weights as plane equations about corner 0.
  const double inverseArea2 = 1.0 / area2;
  const glm::dvec2& origin = rt.Window[0];
  const double b1x = (rt.Window[2].y - origin.y) * inverseArea2;
  const double b1y = -(rt.Window[2].x - origin.x) * inverseArea2;
  const double b2x = -(rt.Window[1].y - origin.y) * inverseArea2;
  const double b2y = (rt.Window[1].x - origin.x) * inverseArea2;
  const float q0 = rt.InverseW[0], q1 = rt.InverseW[1], q2 = rt.InverseW[2];
  const float d0 = rt.Depth[0], d10 = rt.Depth[1] - d0, d20 = rt.Depth[2] - d0;
  const glm::vec2 c0 = rt.Corner[0], c10 = rt.Corner[1] - c0, c20 = rt.Corner[2] - c0;

  ScanTriangle(rt.Window, rowBegin, rowEnd, width,
    [&](int row, int columnBegin, int columnEnd)
    {
      const double dy = row + 0.5 - origin.y;
      const double dx = columnBegin + 0.5 - origin.x;
      // Each pixel's weights are the span start plus k steps: no error accumulates along a span
      // and the value depends only on the pixel, not on where a band or thread began.
      const float b1Start = static_cast<float>(b1x * dx + b1y * dy);
      const float b2Start = static_cast<float>(b2x * dx + b2y * dy);
      const float b1Step = static_cast<float>(b1x);
      const float b2Step = static_cast<float>(b2x);
      const std::size_t rowOffset = std::size_t(row) * width;
      float* depthRow = depthBuffer + rowOffset;
      std::uint32_t* triangleRow = triangleBuffer + rowOffset;
      glm::vec2* weightRow = weightBuffer + rowOffset;
      for (int column = columnBegin; column < columnEnd; ++column)
      {
        const float k = static_cast<float>(column - columnBegin);
        const float b1 = b1Start + k * b1Step;
        const float b2 = b2Start + k * b2Step;
        // Perspective-correct weights: screen weights divided by w, renormalised by 1/w.
        const float q = q0 + b1 * (q1 - q0) + b2 * (q2 - q0);
        const float w1 = ClampWeight(b1 * q1 / q, 1.0f);
        const float w2 = ClampWeight(b2 * q2 / q, 1.0f - w1);
        const float depth = d0 + w1 * d10 + w2 * d20;
        if (depth < depthRow[column])
        {
          depthRow[column] = depth;
          triangleRow[column] = id;
          glm::vec2 weights(w1, w2);
          if (!perspectiveWeights)
          {
            weights.x = ClampWeight(b1, 1.0f);
            weights.y = ClampWeight(b2, 1.0f - weights.x);
          }
          if (rt.Clipped)
          {
            weights = c0 + weights.x * c10 + weights.y * c20;
          }
          weightRow[column] = weights;
        }
      }
    });
}

} // namespace

void Renderer::RasterizeBand(const Frame& f, int band)
{
  const int width = f.Settings->Width;
  const int height = f.Settings->Height;
  const int rowBegin = band * kBandHeight;
  const int rowEnd = std::min(height, rowBegin + kBandHeight);
  const std::size_t pixelBegin = std::size_t(rowBegin) * width;
  const std::size_t pixelEnd = std::size_t(rowEnd) * width;
  float* depth = f.Output->Depth.data();
  std::fill(depth + pixelBegin, depth + pixelEnd, std::numeric_limits<float>::infinity());
  std::fill(
    this->PixelTriangle.begin() + pixelBegin, this->PixelTriangle.begin() + pixelEnd, kNoTriangle);
  const bool perspectiveWeights = f.Settings->Interpolate == Interpolation::PerspectiveCorrect;
  const TriangleMesh& mesh = *f.Input->Mesh;

  for (std::size_t chunk = 0; chunk < f.Chunks; ++chunk)
  {
    for (std::uint32_t t : this->Bins[chunk][band])
    {
      const glm::u32vec3& tri = mesh.Triangles[t];
      RasterTriangle rt;
      if ((this->VertexOutcode[tri[0]] | this->VertexOutcode[tri[1]] |
            this->VertexOutcode[tri[2]]) == 0)
      {
        for (int k = 0; k < 3; ++k)
        {
          rt.Window[k] = this->VertexWindow[tri[k]];
          rt.InverseW[k] = static_cast<float>(1.0 / this->VertexClip[tri[k]].w);
          rt.Depth[k] = this->VertexDepth[tri[k]];
        }
        rt.Clipped = false;
        ScanIntoBuffers(rt, t, perspectiveWeights, rowBegin, rowEnd, width, depth,
          this->PixelTriangle.data(), this->PixelWeights.data());
        continue;
      }
      // Clipped: the polygon is re-derived here exactly as when binning (same operations, same
      // result) and fanned into triangles that carry their corners' input barycentrics.
      ClipVertex polygon[kMaxClippedVertices];
      const int corners = ClipToPolygon(tri, this->VertexClip, this->VertexDepth, polygon);
      rt.Clipped = true;
      for (int k = 1; k + 1 < corners; ++k)
      {
        const ClipVertex* fan[3] = { &polygon[0], &polygon[k], &polygon[k + 1] };
        for (int c = 0; c < 3; ++c)
        {
          rt.Window[c] = ToWindow(fan[c]->Clip, width, height);
          rt.InverseW[c] = static_cast<float>(1.0 / fan[c]->Clip.w);
          rt.Depth[c] = static_cast<float>(fan[c]->Depth);
          rt.Corner[c] = glm::vec2(fan[c]->Barycentric);
        }
        ScanIntoBuffers(rt, t, perspectiveWeights, rowBegin, rowEnd, width, depth,
          this->PixelTriangle.data(), this->PixelWeights.data());
      }
    }
  }
}

namespace
{

// What shading a pixel of one triangle needs, set up when the triangle changes along a row.
struct TriangleSetup
{
  std::uint32_t Id = Renderer::kNoTriangle;
  float Intensity = 0.0f;                  // flat
  float I0 = 0.0f, I10 = 0.0f, I20 = 0.0f; // Gouraud
  float IMin = 0.0f, IMax = 0.0f;
  glm::vec3 N0{ 0.0f }, N10{ 0.0f }, N20{ 0.0f }; // Phong normals
  glm::vec3 P0{ 0.0f }, P10{ 0.0f }, P20{ 0.0f }; // Phong eye-relative positions
  glm::vec3 Facet{ 0.0f };                        // Phong fallback for a cancelled normal
  float NormalSign = 1.0f; // -1 for a back-facing triangle under two-sided lighting
};

} // namespace

std::size_t Renderer::ShadeBand(const Frame& f, int band)
{
  const int width = f.Settings->Width;
  const int rowBegin = band * kBandHeight;
  const int rowEnd = std::min(f.Settings->Height, rowBegin + kBandHeight);
  const std::size_t pixelBegin = std::size_t(rowBegin) * width;
  const std::size_t pixelEnd = std::size_t(rowEnd) * width;
  const TriangleMesh& mesh = *f.Input->Mesh;
  const ShadingMode mode = f.Settings->Mode;
  const bool clamp = f.Settings->ClampIntensity;
  float* intensity = f.Output->Intensity.data();
  std::uint8_t* mask = f.Output->Mask.data();
  TriangleSetup setup;
  std::size_t shaded = 0;

  for (std::size_t pixel = pixelBegin; pixel < pixelEnd; ++pixel)
  {
    const std::uint32_t t = this->PixelTriangle[pixel];
    if (t == kNoTriangle)
    {
      intensity[pixel] = f.Settings->Background;
      mask[pixel] = 0;
      continue;
    }
    const glm::u32vec3& tri = mesh.Triangles[t];
    if (t != setup.Id)
    {
      setup.Id = t;
      // Two-sided lighting as VTK does it: a triangle facing away from the viewer (by its
      // winding) is lit with its normals flipped. Decided per triangle, not per pixel, so
      // interpolated normals near a silhouette are never flipped one pixel at a time.
      const glm::vec3 centroid =
        (this->VertexEyePosition[tri[0]] + this->VertexEyePosition[tri[1]] +
          this->VertexEyePosition[tri[2]]) /
        3.0f;
      setup.Facet = f.WorldFacetNormal(tri);
      const bool backFacing =
        f.Settings->TwoSidedLighting && glm::dot(setup.Facet, f.ViewVector(centroid)) < 0.0f;
      setup.NormalSign = backFacing ? -1.0f : 1.0f;
      setup.Facet *= setup.NormalSign;
      if (mode == ShadingMode::Flat)
      {
        setup.Intensity = f.Shade(centroid, setup.Facet);
      }
      else if (mode == ShadingMode::Gouraud)
      {
        float corner[3];
        for (int k = 0; k < 3; ++k)
        {
          corner[k] = backFacing
            ? f.Shade(this->VertexEyePosition[tri[k]], -this->VertexNormal[tri[k]])
            : this->VertexIntensity[tri[k]];
        }
        setup.I0 = corner[0];
        setup.I10 = corner[1] - corner[0];
        setup.I20 = corner[2] - corner[0];
        setup.IMin = std::min({ corner[0], corner[1], corner[2] });
        setup.IMax = std::max({ corner[0], corner[1], corner[2] });
      }
      else
      {
        setup.N0 = setup.NormalSign * this->VertexNormal[tri[0]];
        setup.N10 = setup.NormalSign * this->VertexNormal[tri[1]] - setup.N0;
        setup.N20 = setup.NormalSign * this->VertexNormal[tri[2]] - setup.N0;
        setup.P0 = this->VertexEyePosition[tri[0]];
        setup.P10 = this->VertexEyePosition[tri[1]] - setup.P0;
        setup.P20 = this->VertexEyePosition[tri[2]] - setup.P0;
      }
    }
    const glm::vec2 w = this->PixelWeights[pixel];
    float value;
    if (mode == ShadingMode::Flat)
    {
      value = setup.Intensity;
    }
    else if (mode == ShadingMode::Gouraud)
    {
      // The lecture's I = I1 + a1 (I2 - I1) + a2 (I3 - I1); rounding may overshoot the corners
      // by an ulp, so the result is held to their range.
      value = setup.I0 + w.x * setup.I10 + w.y * setup.I20;
      value = std::min(std::max(value, setup.IMin), setup.IMax);
    }
    else
    {
      glm::vec3 n = setup.N0 + w.x * setup.N10 + w.y * setup.N20;
      const float length2 = glm::dot(n, n);
      // Opposing vertex normals can cancel: fall back to the facet's own normal.
      n = length2 > 1e-12f ? n / std::sqrt(length2) : setup.Facet;
      const glm::vec3 p = setup.P0 + w.x * setup.P10 + w.y * setup.P20;
      value = f.Shade(p, n);
    }
    if (clamp)
    {
      value = std::min(std::max(value, 0.0f), 1.0f);
    }
    intensity[pixel] = value;
    mask[pixel] = 1;
    ++shaded;
  }
  return shaded;
}

} // namespace scanshade

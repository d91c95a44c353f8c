// The image the core renders into. Row 0 is the bottom row and x varies fastest, as
// vtkImageData stores it. Buffers grow but never shrink, so rendering frame after frame at one
// size allocates nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace scanshade
{

/// The largest image the core accepts: 16384 x 16384 pixels. Rendering keeps 25 bytes per pixel
/// (intensity, depth and mask here; the renderer's visibility buffer of nearness key, triangle id
/// and two weights), so this is about 6.7 GB (4 bytes a pixel more with triangle ids).
constexpr std::size_t kMaxPixels = std::size_t(16384) * 16384;

struct FrameBuffer
{
  int Width = 0;
  int Height = 0;
  std::vector<float> Intensity;   // the model's value, clamped to [0,1] unless asked not to
  std::vector<float> Depth;       // eye-space distance along the view direction, +inf on background
  std::vector<std::uint8_t> Mask; // 1 where a facet covers the pixel centre

  /// Optional caller-owned storage of GetNumberOfPixels() values each, e.g. a vtkImageData's
  /// own arrays, so that a frame is rendered in place and never copied: when all three are set,
  /// Resize leaves the vectors empty and rendering writes here instead.
  float* ExternalIntensity = nullptr;
  float* ExternalDepth = nullptr;
  std::uint8_t* ExternalMask = nullptr;

  /// Optional (RenderSettings::TriangleIds): per pixel, the index in the mesh's Triangles of the
  /// triangle whose shading the pixel shows, kNoTriangleId where it shows background. A frame
  /// rendered with the option writes every pixel of it (so toggling it between frames needs no
  /// care); one rendered without leaves it as it was, unallocated if never asked for. Into
  /// ExternalTriangleId when set (GetNumberOfPixels() values), else into TriangleId.
  static constexpr std::uint32_t kNoTriangleId = 0xffffffffu;
  std::vector<std::uint32_t> TriangleId;
  std::uint32_t* ExternalTriangleId = nullptr;

  /// Which render wrote the pixels: set by Renderer::Render to a number no other render in the
  /// process uses, 0 while the pixels may hold anything else. A renderer that finds its own last
  /// stamp here (on the same storage, size and background) knows the pixels outside that frame's
  /// covered columns are background already and does not write them again: at 1920x1080 most of
  /// a frame is background, 9 bytes a pixel. Whoever writes the pixels otherwise, or moves the
  /// external storage, must call ForgetContents() first.
  std::uint64_t RenderStamp = 0;
  void ForgetContents() { this->RenderStamp = 0; }

  /// False (and nothing changed) when the size is not positive or exceeds kMaxPixels. A new
  /// size forgets the contents.
  bool Resize(int width, int height);
  bool IsExternal() const
  {
    return this->ExternalIntensity && this->ExternalDepth && this->ExternalMask;
  }
  float* IntensityData()
  {
    return this->IsExternal() ? this->ExternalIntensity : this->Intensity.data();
  }
  float* DepthData() { return this->IsExternal() ? this->ExternalDepth : this->Depth.data(); }
  std::uint8_t* MaskData() { return this->IsExternal() ? this->ExternalMask : this->Mask.data(); }
  /// Sizes TriangleId to the frame unless external storage is set; returns where ids go.
  std::uint32_t* PrepareTriangleIds();
  std::size_t GetNumberOfPixels() const { return std::size_t(this->Width) * this->Height; }
};

} // namespace scanshade

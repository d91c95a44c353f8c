#include "FrameBuffer.h"

namespace scanshade
{

bool FrameBuffer::Resize(int width, int height)
{
  if (width <= 0 || height <= 0 || std::size_t(width) * std::size_t(height) > kMaxPixels)
  {
    return false;
  }
  if (width != this->Width || height != this->Height)
  {
    this->ForgetContents();
  }
  this->Width = width;
  this->Height = height;
  if (this->IsExternal())
  {
    // Rendered in place elsewhere: no stale copy of an earlier frame stays here.
    std::vector<float>().swap(this->Intensity);
    std::vector<float>().swap(this->Depth);
    std::vector<std::uint8_t>().swap(this->Mask);
    return true;
  }
  const std::size_t count = this->GetNumberOfPixels();
  if (this->Intensity.size() != count || this->Depth.size() != count || this->Mask.size() != count)
  {
    // New storage (after a move from this buffer, or a switch from external storage), which
    // may even sit where the old one was.
    this->ForgetContents();
  }
  this->Intensity.resize(count);
  this->Depth.resize(count);
  this->Mask.resize(count);
  return true;
}

std::uint32_t* FrameBuffer::PrepareTriangleIds()
{
  if (this->ExternalTriangleId)
  {
    std::vector<std::uint32_t>().swap(this->TriangleId);
    return this->ExternalTriangleId;
  }
  this->TriangleId.resize(this->GetNumberOfPixels());
  return this->TriangleId.data();
}

} // namespace scanshade

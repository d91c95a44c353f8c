// Rendering into a frame buffer that holds the renderer's last frame rewrites the background
// only where that frame covered pixels. Every image here must equal, bit for bit, the same scene
// rendered by a fresh renderer into a fresh buffer, after whatever came before: a scene that
// covered other pixels, another background, another size, another renderer or other storage,
// and pixels written by the caller who then forgot the contents. One check shows the
// optimisation is real: pixels the caller scribbled on without forgetting stay as they were.
#include "CoreScenes.h"
#include "CoreTest.h"
#include "Renderer.h"

#include <utility>
#include <vector>

using namespace scanshade;
using coretest::LookAt;
using coretest::SameBits;

namespace
{

constexpr int kWidth = 150;
constexpr int kHeight = 130; // with 32-row bands, a partial last band

Scene MakeScene(const TriangleMesh& mesh, const glm::dvec3& eye, const glm::dvec3& target)
{
  Scene scene;
  scene.Mesh = &mesh;
  scene.View = LookAt(eye, target, 40.0, double(kWidth) / kHeight, 0.5, 20.0);
  scene.Lights = { coretest::Point({ 2.0, 3.0, 4.0 }) };
  scene.Surface = coretest::MakeMaterial(0.1, 0.6, 0.4, 20.0);
  return scene;
}

RenderSettings Settings(ShadingMode mode, float background = 0.0f)
{
  RenderSettings settings;
  settings.Width = kWidth;
  settings.Height = kHeight;
  settings.Mode = mode;
  settings.Background = background;
  return settings;
}

// The scene by a renderer and buffer that have seen nothing else.
FrameBuffer Fresh(const Scene& scene, const RenderSettings& settings)
{
  Renderer renderer;
  FrameBuffer frame;
  renderer.Render(scene, settings, frame);
  return frame;
}

} // namespace

int main()
{
  const TriangleMesh sphere = coretest::UvSphere(30, 40);
  // Near: the sphere fills most of the image. Far and to the lower left: it covers fewer
  // pixels, some of them in the near frame's covered columns, some outside them.
  const Scene near = MakeScene(sphere, { 0.2, 0.1, 3.2 }, { 0.0, 0.0, 0.0 });
  const Scene far = MakeScene(sphere, { 0.0, 0.0, 6.0 }, { 1.5, 1.0, 0.0 });
  for (ShadingMode mode : { ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong })
  {
    const RenderSettings settings = Settings(mode);
    const FrameBuffer expectedFar = Fresh(far, settings);
    const FrameBuffer expectedNear = Fresh(near, settings);
    CHECK(!SameBits(expectedFar, expectedNear));

    // The same buffer, scene after scene, both ways round and twice over.
    Renderer renderer;
    FrameBuffer frame;
    for (int round = 0; round < 2; ++round)
    {
      renderer.Render(near, settings, frame);
      CHECK(frame.RenderStamp != 0);
      CHECK(SameBits(frame, expectedNear));
      renderer.Render(far, settings, frame);
      CHECK(SameBits(frame, expectedFar));
    }

    // Another background: every background pixel changes, covered or not last frame.
    const RenderSettings grey = Settings(mode, 0.25f);
    renderer.Render(far, grey, frame);
    CHECK(SameBits(frame, Fresh(far, grey)));
    renderer.Render(near, settings, frame);
    CHECK(SameBits(frame, expectedNear));

    // The caller writes pixels, then forgets the contents: all of them are written again.
    renderer.Render(far, settings, frame);
    frame.Intensity.assign(frame.Intensity.size(), 0.5f);
    frame.ForgetContents();
    renderer.Render(far, settings, frame);
    CHECK(SameBits(frame, expectedFar));
    // Without forgetting, the pixels outside the last frame's covered columns are left as
    // they are: the corner is background in every frame here.
    frame.Intensity[0] = 0.5f;
    renderer.Render(far, settings, frame);
    CHECK(frame.Intensity[0] == 0.5f);
    frame.ForgetContents();

    // Another renderer writes the buffer in between: the first one's row ranges (the far
    // sphere's) no longer describe it, and the near sphere outside them must go.
    Renderer other;
    renderer.Render(far, settings, frame);
    other.Render(near, settings, frame);
    CHECK(SameBits(frame, expectedNear));
    renderer.Render(far, settings, frame);
    CHECK(SameBits(frame, expectedFar));

    // A render that fails (an image size past the cap) leaves the buffer as it was, and still
    // known: the next frame is right either way.
    RenderSettings huge = settings;
    huge.Width = 1 << 15;
    huge.Height = 1 << 15;
    CHECK(!renderer.Render(near, huge, frame));
    renderer.Render(near, settings, frame);
    CHECK(SameBits(frame, expectedNear));

    // A buffer moved away: the one left behind has new storage, which may sit at the old
    // address.
    {
      FrameBuffer moved = std::move(frame);
      CHECK(SameBits(moved, expectedNear));
    }
    renderer.Render(far, settings, frame);
    CHECK(SameBits(frame, expectedFar));

    // The renderer draws into another buffer in between: this one is no longer its last.
    FrameBuffer second;
    renderer.Render(near, settings, frame);
    renderer.Render(far, settings, second);
    renderer.Render(far, settings, frame);
    CHECK(SameBits(frame, expectedFar));

    // A new size.
    RenderSettings smaller = settings;
    smaller.Height = kHeight - 37;
    renderer.Render(near, smaller, frame);
    CHECK(SameBits(frame, Fresh(near, smaller)));
    renderer.Render(far, settings, frame);
    CHECK(SameBits(frame, expectedFar));

    // External storage moved to memory that holds anything: the stamp still matches, the
    // storage does not.
    std::vector<float> intensity(frame.GetNumberOfPixels(), 0.5f);
    std::vector<float> depth(frame.GetNumberOfPixels(), 0.5f);
    std::vector<std::uint8_t> mask(frame.GetNumberOfPixels(), 1);
    frame.ExternalIntensity = intensity.data();
    frame.ExternalDepth = depth.data();
    frame.ExternalMask = mask.data();
    renderer.Render(far, settings, frame);
    FrameBuffer written;
    written.Intensity = intensity;
    written.Depth = depth;
    written.Mask = mask;
    CHECK(SameBits(written, expectedFar));
  }
  return coretest::Finish();
}

// The optional per-pixel triangle ids (RenderSettings::TriangleIds, FrameBuffer::TriangleId):
// each covered pixel names the triangle its shading comes from, background pixels the sentinel,
// whatever the thread count, the frame before or the option's state in earlier frames; and
// asking for them changes no bit of the image.
#include "CoreScenes.h"
#include "CoreTest.h"
#include "Renderer.h"

#include <cstring>
#include <functional>
#include <set>
#include <thread>
#include <vector>

using namespace scanshade;
using coretest::LookAt;
using coretest::SameBits;

namespace
{

constexpr int kWidth = 96;
constexpr int kHeight = 80; // 32-row bands: a partial last band

// A coarse sphere and, in front of it, a floor quad that crosses the near plane (clipped
// triangles) and a small quad that faces away (back faces).
TriangleMesh MakeMesh()
{
  TriangleMesh mesh = coretest::UvSphere(7, 9);
  auto quad = [&mesh](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d)
  {
    const auto base = static_cast<std::uint32_t>(mesh.Points.size());
    mesh.Points.insert(mesh.Points.end(), { a, b, c, d });
    mesh.Triangles.emplace_back(base, base + 1, base + 2);
    mesh.Triangles.emplace_back(base, base + 2, base + 3);
  };
  quad({ -3.0, -1.2, 5.0 }, { 3.0, -1.2, 5.0 }, { 3.0, -1.2, -3.0 }, { -3.0, -1.2, -3.0 });
  quad({ 0.2, 0.0, 1.6 }, { 0.2, 0.4, 1.6 }, { 0.6, 0.4, 1.6 }, { 0.6, 0.0, 1.6 }); // clockwise
  return mesh;
}

Scene MakeScene(const TriangleMesh& mesh, const glm::dvec3& eye)
{
  Scene scene;
  scene.Mesh = &mesh;
  scene.View = LookAt(eye, { 0.0, 0.0, 0.0 }, 50.0, double(kWidth) / kHeight, 0.5, 20.0);
  scene.Lights = { coretest::Point({ 2.0, 3.0, 4.0 }) };
  scene.Surface = coretest::MakeMaterial(0.1, 0.6, 0.4, 20.0);
  return scene;
}

RenderSettings Settings(ShadingMode mode, bool ids)
{
  RenderSettings settings;
  settings.Width = kWidth;
  settings.Height = kHeight;
  settings.Mode = mode;
  settings.TriangleIds = ids;
  return settings;
}

bool SameFloat(float a, float b)
{
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

ParallelFor ThreadsFor(std::size_t threadCount)
{
  return [threadCount](std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
  {
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < threadCount; ++t)
      threads.emplace_back(
        [&, t]()
        {
          for (std::size_t k = t; k < count; k += threadCount)
            body(k, k + 1);
        });
    for (auto& thread : threads)
      thread.join();
  };
}

// Every covered pixel's id is the triangle that, rendered alone, covers that pixel with the same
// depth and (flat shading) the same intensity, bit for bit; background pixels carry the
// sentinel. Returns the set of ids seen.
std::set<std::uint32_t> CheckIdsMatchTriangles(
  const Scene& scene, const RenderSettings& settings, const FrameBuffer& frame)
{
  std::set<std::uint32_t> seen;
  const TriangleMesh& mesh = *scene.Mesh;
  CHECK(frame.TriangleId.size() == frame.GetNumberOfPixels());
  for (std::size_t p = 0; p < frame.GetNumberOfPixels(); ++p)
  {
    const std::uint32_t id = frame.TriangleId[p];
    if (!frame.Mask[p])
    {
      CHECK(id == FrameBuffer::kNoTriangleId);
      continue;
    }
    CHECK(id < mesh.Triangles.size());
    if (id < mesh.Triangles.size())
    {
      seen.insert(id);
    }
  }
  RenderSettings alone = settings;
  alone.TriangleIds = false;
  for (std::uint32_t id : seen)
  {
    TriangleMesh single = mesh;
    single.Triangles = { mesh.Triangles[id] };
    Scene one = scene;
    one.Mesh = &single;
    Renderer renderer;
    FrameBuffer singleFrame;
    renderer.Render(one, alone, singleFrame);
    for (std::size_t p = 0; p < frame.GetNumberOfPixels(); ++p)
    {
      if (frame.TriangleId[p] != id)
      {
        continue;
      }
      CHECK(singleFrame.Mask[p] == 1);
      CHECK(SameFloat(singleFrame.Depth[p], frame.Depth[p]));
      if (settings.Mode == ShadingMode::Flat)
      {
        CHECK(SameFloat(singleFrame.Intensity[p], frame.Intensity[p]));
      }
    }
  }
  return seen;
}

} // namespace

int main()
{
  const TriangleMesh mesh = MakeMesh();
  const Scene near = MakeScene(mesh, { 0.3, 0.4, 3.0 });
  const Scene far = MakeScene(mesh, { -2.0, 1.5, 6.0 });

  for (ShadingMode mode : { ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong })
  {
    // The ids change no bit of the image.
    Renderer plain, withIds;
    FrameBuffer plainFrame, idFrame;
    plain.Render(near, Settings(mode, false), plainFrame);
    withIds.Render(near, Settings(mode, true), idFrame);
    CHECK(SameBits(plainFrame, idFrame));
    CHECK(plainFrame.TriangleId.empty()); // never asked for: never allocated

    const std::set<std::uint32_t> seen =
      CheckIdsMatchTriangles(near, Settings(mode, true), idFrame);
    // The scene shows sphere triangles, clipped floor triangles and the back-facing quad.
    CHECK(seen.size() > 40);
    const auto floor = static_cast<std::uint32_t>(mesh.Triangles.size() - 4);
    CHECK(seen.count(floor) + seen.count(floor + 1) > 0);
    CHECK(seen.count(floor + 2) + seen.count(floor + 3) > 0);

    // Identical for 1, 2 and 3 threads.
    for (std::size_t threads : { 2, 3 })
    {
      Renderer several;
      several.SetParallelFor(ThreadsFor(threads), int(threads));
      FrameBuffer threaded;
      several.Render(near, Settings(mode, true), threaded);
      CHECK(SameBits(idFrame, threaded));
      CHECK(threaded.TriangleId == idFrame.TriangleId);
    }

    // Frame after frame into one buffer (the background of the last frame is not rewritten),
    // the ids switched on and off: every frame with ids equals a fresh render, and a frame
    // without leaves the ids of the last one that had them.
    Renderer reused;
    FrameBuffer frame;
    auto fresh = [mode](const Scene& scene)
    {
      Renderer renderer;
      FrameBuffer buffer;
      renderer.Render(scene, Settings(mode, true), buffer);
      return buffer;
    };
    const FrameBuffer nearFresh = fresh(near), farFresh = fresh(far);
    reused.Render(near, Settings(mode, true), frame);
    CHECK(frame.TriangleId == nearFresh.TriangleId);
    reused.Render(far, Settings(mode, false), frame);
    CHECK(SameBits(frame, farFresh));
    CHECK(frame.TriangleId == nearFresh.TriangleId); // untouched
    reused.Render(near, Settings(mode, false), frame);
    reused.Render(far, Settings(mode, true), frame);
    CHECK(SameBits(frame, farFresh));
    CHECK(frame.TriangleId == farFresh.TriangleId);
    reused.Render(near, Settings(mode, true), frame);
    CHECK(SameBits(frame, nearFresh));
    CHECK(frame.TriangleId == nearFresh.TriangleId);
    CheckIdsMatchTriangles(far, Settings(mode, true), farFresh);

    // External storage: written there, the vector left empty.
    std::vector<std::uint32_t> external(std::size_t(kWidth) * kHeight, 7u);
    FrameBuffer outside;
    outside.ExternalTriangleId = external.data();
    Renderer renderer;
    renderer.Render(near, Settings(mode, true), outside);
    CHECK(outside.TriangleId.empty());
    CHECK(external == nearFresh.TriangleId);
  }

  // An empty mesh: every pixel is background.
  {
    TriangleMesh empty;
    Scene scene = near;
    scene.Mesh = &empty;
    Renderer renderer;
    FrameBuffer frame;
    frame.TriangleId.assign(std::size_t(kWidth) * kHeight, 3u);
    renderer.Render(scene, Settings(ShadingMode::Phong, true), frame);
    bool allBackground = true;
    for (std::uint32_t id : frame.TriangleId)
    {
      allBackground = allBackground && id == FrameBuffer::kNoTriangleId;
    }
    CHECK(allBackground);
  }
  return coretest::Finish();
}

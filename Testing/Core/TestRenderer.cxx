// The renderer end to end, VTK-free: Gouraud stays within its vertex intensities, the two
// interpolations agree under parallel projection and differ under strong perspective, the
// z-buffer keeps the nearer (and the first on ties), the near plane clips without NaN, Depth
// is the eye-space distance, and images are bit-identical however the bands are scheduled.
#include "CoreScenes.h"
#include "CoreTest.h"
#include "Rasterizer.h"
#include "Renderer.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <thread>

using namespace scanshade;

namespace
{

using coretest::LookAt;
using coretest::SameBits;

Material Shiny()
{
  return coretest::MakeMaterial(0.1, 0.6, 0.4, 20.0);
}

Light PointLight(const glm::dvec3& position)
{
  return coretest::Point(position);
}

// How many pixels of the frame are covered, and how many of those have an intensity that passes.
template <class Pass>
std::pair<int, int> CountCovered(const FrameBuffer& frame, Pass&& pass)
{
  int covered = 0, passed = 0;
  for (std::size_t p = 0; p < frame.Mask.size(); ++p)
  {
    if (frame.Mask[p])
    {
      ++covered;
      passed += pass(frame.Intensity[p]) ? 1 : 0;
    }
  }
  return { covered, passed };
}

// A bumpy height-field grid z = f(x, y) in [-1,1]^2 with its analytic normals.
TriangleMesh Terrain(int n)
{
  TriangleMesh mesh;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
      const double z = 0.2 * std::sin(3.0 * x) * std::cos(2.0 * y);
      mesh.Points.emplace_back(x, y, z);
      const glm::dvec3 n3(-0.6 * std::cos(3.0 * x) * std::cos(2.0 * y),
        0.4 * std::sin(3.0 * x) * std::sin(2.0 * y), 1.0);
      mesh.Normals.emplace_back(glm::normalize(n3));
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const auto a = std::uint32_t(j * (n + 1) + i);
      mesh.Triangles.emplace_back(a, a + 1, a + n + 2);
      mesh.Triangles.emplace_back(a, a + n + 2, a + n + 1);
    }
  }
  return mesh;
}

bool AllFinite(const FrameBuffer& f)
{
  for (std::size_t p = 0; p < f.Intensity.size(); ++p)
  {
    if (!std::isfinite(f.Intensity[p]) || (f.Mask[p] && !std::isfinite(f.Depth[p])))
      return false;
  }
  return true;
}

} // namespace

int main()
{
  const TriangleMesh terrain = Terrain(24);
  Scene scene;
  scene.Mesh = &terrain;
  scene.View = LookAt({ 0.3, -2.2, 1.6 }, { 0.0, 0.0, 0.0 }, 40.0, 4.0 / 3.0, 0.1, 10.0);
  scene.Lights = { PointLight({ -1.0, -1.0, 2.0 }) };
  scene.Surface = Shiny();
  RenderSettings settings;
  settings.Width = 160;
  settings.Height = 120;
  Renderer renderer;

  // Gouraud: each triangle alone, its pixels within the range of its three vertex intensities
  // (computed here independently, with the model the renderer uses).
  {
    std::mt19937 random(7);
    std::uniform_int_distribution<std::size_t> pick(0, terrain.Triangles.size() - 1);
    settings.Mode = ShadingMode::Gouraud;
    settings.TwoSidedLighting = false;
    settings.ClampIntensity = false;
    IlluminationModel model(scene.Surface, scene.Lights, scene.View.Position);
    int trialsCovering = 0;
    for (int trial = 0; trial < 25; ++trial)
    {
      TriangleMesh single = terrain;
      const glm::u32vec3 t = terrain.Triangles[pick(random)];
      single.Triangles = { t };
      float low = 1e30f, high = -1e30f;
      for (int k = 0; k < 3; ++k)
      {
        const glm::vec3 p(terrain.Points[t[k]] - scene.View.Position);
        const float value = model.Evaluate(p, terrain.Normals[t[k]], -glm::normalize(p));
        low = std::min(low, value);
        high = std::max(high, value);
      }
      Scene one = scene;
      one.Mesh = &single;
      FrameBuffer frame;
      renderer.Render(one, settings, frame);
      const auto [covered, inside] =
        CountCovered(frame, [&](float value) { return value >= low && value <= high; });
      CHECK(inside == covered);
      trialsCovering += covered > 0;
    }
    CHECK(trialsCovering >= 20); // most of the terrain is in view
    settings.TwoSidedLighting = true;
    settings.ClampIntensity = true;
  }

  // Perspective-correct and screen-space interpolation: bit-identical under a parallel
  // projection (w = 1), clearly different under strong perspective.
  for (ShadingMode mode : { ShadingMode::Gouraud, ShadingMode::Phong })
  {
    settings.Mode = mode;
    Scene parallel = scene;
    parallel.View = LookAt({ 0.3, -2.2, 1.6 }, { 0, 0, 0 }, 40.0, 4.0 / 3.0, 0.1, 10.0, true, 1.2);
    FrameBuffer perspectiveCorrect, screenSpace;
    settings.Interpolate = Interpolation::PerspectiveCorrect;
    renderer.Render(parallel, settings, perspectiveCorrect);
    settings.Interpolate = Interpolation::ScreenSpace;
    renderer.Render(parallel, settings, screenSpace);
    CHECK(SameBits(perspectiveCorrect, screenSpace));

    // A coarse plane seen at a grazing angle through a wide lens.
    TriangleMesh plane = Terrain(2);
    for (auto& p : plane.Points)
      p = glm::dvec3(4.0 * p.x, 4.0 * p.y, 0.0);
    for (auto& n : plane.Normals)
      n = glm::vec3(0.0f, 0.0f, 1.0f);
    Scene grazing = scene;
    grazing.Mesh = &plane;
    grazing.View = LookAt({ 0.0, -4.5, 0.6 }, { 0.0, 0.0, 0.0 }, 90.0, 4.0 / 3.0, 0.1, 20.0);
    grazing.Lights = { PointLight({ 0.0, -1.0, 0.5 }) };
    settings.Interpolate = Interpolation::PerspectiveCorrect;
    renderer.Render(grazing, settings, perspectiveCorrect);
    settings.Interpolate = Interpolation::ScreenSpace;
    renderer.Render(grazing, settings, screenSpace);
    float largest = 0.0f;
    for (std::size_t p = 0; p < perspectiveCorrect.Intensity.size(); ++p)
      largest =
        std::max(largest, std::abs(perspectiveCorrect.Intensity[p] - screenSpace.Intensity[p]));
    CHECK(largest > 0.05f);
    CHECK(perspectiveCorrect.Mask == screenSpace.Mask); // coverage never depends on it
  }
  settings.Interpolate = Interpolation::PerspectiveCorrect;

  // Flat: every pixel of a triangle holds the model's scalar Evaluate at its centroid with its
  // facet normal, bit for bit, although the renderer lights the facets in vectorised batches
  // (SSE2, or AVX2 where the CPU has it). Lights of every kind, with and without highlights.
  {
    TriangleMesh single;
    single.Triangles = { { 0, 1, 2 } };
    Light directional;
    directional.direction = glm::normalize(glm::dvec3(0.3, -0.2, -1.0));
    directional.intensity = 0.8;
    Light attenuated = PointLight({ 0.4, 0.7, 1.3 });
    attenuated.attenuation = Attenuation::Lecture(0.5);
    Light spot = PointLight({ -0.2, 0.1, 2.0 });
    spot.direction = glm::normalize(glm::dvec3(0.1, 0.0, -1.0));
    spot.coneAngleDegrees = 60.0;
    spot.spotExponent = 3.0;
    const std::vector<std::vector<Light>> lightSets = { { PointLight({ 0.5, -0.4, 1.5 }) },
      { directional }, { attenuated }, { spot }, { directional, attenuated, spot } };
    Scene s = scene;
    s.Mesh = &single;
    s.View = LookAt({ 0.3, 0.2, 4.0 }, { 0, 0, 0 }, 40.0, 1.0, 0.5, 50.0);
    RenderSettings flat = settings;
    flat.Mode = ShadingMode::Flat;
    flat.Width = flat.Height = 64;
    flat.ClampIntensity = false;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> coordinate(-0.9, 0.9);
    int compared = 0;
    for (int trial = 0; trial < 40; ++trial)
    {
      // Corners in the plane z = 0, counter-clockwise seen from the camera: the facet normal
      // is (0, 0, 1) exactly.
      glm::dvec3 a(coordinate(random), coordinate(random), 0.0);
      glm::dvec3 b(coordinate(random), coordinate(random), 0.0);
      const glm::dvec3 c(coordinate(random), coordinate(random), 0.0);
      if ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y) < 0.0)
      {
        std::swap(a, b);
      }
      single.Points = { a, b, c };
      s.Lights = lightSets[std::size_t(trial) % lightSets.size()];
      s.Surface = trial % 3 == 2 ? coretest::MakeMaterial(0.1, 0.6, 0.0, 20.0) : Shiny();
      FrameBuffer frame;
      renderer.Render(s, flat, frame);
      const glm::vec3 eyeA(a - s.View.Position), eyeB(b - s.View.Position),
        eyeC(c - s.View.Position);
      const glm::vec3 centroid = (eyeA + eyeB + eyeC) / 3.0f;
      const float length =
        std::sqrt((centroid.x * centroid.x + centroid.y * centroid.y) + centroid.z * centroid.z);
      const glm::vec3 view = centroid * (-1.0f / length);
      const float expected = IlluminationModel(s.Surface, s.Lights, s.View.Position)
                               .Evaluate(centroid, glm::vec3(0.0f, 0.0f, 1.0f), view);
      const auto [covered, equal] = CountCovered(frame,
        [&](float value) { return glm::floatBitsToUint(value) == glm::floatBitsToUint(expected); });
      CHECK(equal == covered);
      compared += covered;
    }
    CHECK(compared > 1000);
  }

  // Flat on a fine mesh, under perspective and parallel views: more facets show in a band than
  // the batch they are lit in holds (the image's width), and every pixel still holds the scalar
  // Evaluate of one of the mesh's facets, at its centroid with its facet normal (flipped when
  // it faces away), bit for bit.
  {
    const TriangleMesh fine = Terrain(40);
    Scene s = scene;
    s.Mesh = &fine;
    RenderSettings flat = settings;
    flat.Mode = ShadingMode::Flat;
    flat.Width = 48;
    flat.Height = 40;
    flat.ClampIntensity = false;
    for (bool parallel : { false, true })
    {
      s.View = LookAt({ 0.3, -2.2, 1.6 }, { 0, 0, 0 }, 40.0, 1.2, 0.1, 10.0, parallel, 1.2);
      const IlluminationModel model(s.Surface, s.Lights, s.View.Position);
      const glm::dvec3 back = -s.View.ViewDirection;
      const glm::vec3 parallelView(back / glm::length(back));
      std::vector<std::uint32_t> expected;
      for (const glm::u32vec3& t : fine.Triangles)
      {
        const glm::dvec3 &a = fine.Points[t[0]], &b = fine.Points[t[1]], &c = fine.Points[t[2]];
        const glm::vec3 centroid =
          (glm::vec3(a - s.View.Position) + glm::vec3(b - s.View.Position) +
            glm::vec3(c - s.View.Position)) /
          3.0f;
        const glm::dvec3 normal = FacetNormal(a, b, c);
        const glm::vec3 facet(normal / glm::length(normal));
        const float length =
          std::sqrt((centroid.x * centroid.x + centroid.y * centroid.y) + centroid.z * centroid.z);
        const glm::vec3 view = parallel ? parallelView : centroid * (-1.0f / length);
        for (float sign : { 1.0f, -1.0f })
        {
          expected.push_back(glm::floatBitsToUint(model.Evaluate(centroid, sign * facet, view)));
        }
      }
      std::sort(expected.begin(), expected.end());
      FrameBuffer frame;
      renderer.Render(s, flat, frame);
      const auto [covered, matched] = CountCovered(frame,
        [&](float value) {
          return std::binary_search(expected.begin(), expected.end(), glm::floatBitsToUint(value));
        });
      CHECK(covered > 500);
      CHECK(matched == covered);
    }
  }

  // Depth is the eye-space distance along the view direction: a plane facing the camera at
  // distance 5 reads 5 everywhere it covers; the background reads +inf.
  {
    TriangleMesh wall;
    wall.Points = { { -1, -1, 0 }, { 1, -1, 0 }, { 1, 1, 0 }, { -1, 1, 0 } };
    wall.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
    Scene s = scene;
    s.Mesh = &wall;
    s.View = LookAt({ 0, 0, 5 }, { 0, 0, 0 }, 30.0, 4.0 / 3.0, 0.5, 50.0);
    settings.Mode = ShadingMode::Flat;
    FrameBuffer frame;
    renderer.Render(s, settings, frame);
    int covered = 0;
    float worst = 0.0f;
    bool backgroundInfinite = true;
    for (std::size_t p = 0; p < frame.Mask.size(); ++p)
    {
      if (frame.Mask[p])
      {
        ++covered;
        worst = std::max(worst, std::abs(frame.Depth[p] - 5.0f));
      }
      else
      {
        backgroundInfinite = backgroundInfinite && std::isinf(frame.Depth[p]);
      }
    }
    CHECK(covered > 0);
    CHECK(worst < 1e-5f);
    CHECK(backgroundInfinite);
  }

  // The z-buffer: nearer wins whatever the order; on a tie the first cell drawn stays.
  {
    TriangleMesh two;
    two.Points = { { -1, -1, 0 }, { 1, -1, 0 }, { 0, 1, 0 }, { -1, -1, 0.5 }, { 1, -1, 0.5 },
      { 0, 1, 0.5 } };
    two.Normals = { { 0, 0, 1 }, { 0, 0, 1 }, { 0, 0, 1 }, { 0.6f, 0, 0.8f }, { 0.6f, 0, 0.8f },
      { 0.6f, 0, 0.8f } };
    Scene s = scene;
    s.Mesh = &two;
    s.View = LookAt({ 0, 0, 5 }, { 0, 0, 0 }, 30.0, 1.0, 0.5, 50.0);
    s.Lights = { PointLight({ 0, 0, 5 }) };
    settings.Mode = ShadingMode::Gouraud;
    settings.Width = settings.Height = 64;
    auto render = [&](std::vector<glm::u32vec3> order)
    {
      two.Triangles = std::move(order);
      FrameBuffer frame;
      renderer.Render(s, settings, frame);
      return frame;
    };
    const FrameBuffer nearOnly = render({ { 3, 4, 5 } });
    CHECK(SameBits(render({ { 0, 1, 2 }, { 3, 4, 5 } }), nearOnly));
    CHECK(SameBits(render({ { 3, 4, 5 }, { 0, 1, 2 } }), nearOnly));
    // Tie: the same triangle position with two different normals; the first drawn shows.
    two.Points[3].z = two.Points[4].z = two.Points[5].z = 0.0;
    const FrameBuffer firstAlone = render({ { 0, 1, 2 } });
    const FrameBuffer secondAlone = render({ { 3, 4, 5 } });
    CHECK(!SameBits(firstAlone, secondAlone));
    CHECK(SameBits(render({ { 0, 1, 2 }, { 3, 4, 5 } }), firstAlone));
    CHECK(SameBits(render({ { 3, 4, 5 }, { 0, 1, 2 } }), secondAlone));
    settings.Width = 160;
    settings.Height = 120;
  }

  // Face culling, as OpenGL's GL_BACK and GL_FRONT: a closed sphere with its back faces culled
  // shows its near side; with its front faces culled, its far side (farther at every pixel)
  // over the same silhouette; with both, nothing. An open wall facing the camera is culled by
  // front-face culling alone, and one facing away is drawn with it as without any culling.
  {
    const TriangleMesh ball = coretest::UvSphere(24, 48);
    Scene s = scene;
    s.Mesh = &ball;
    s.View = LookAt({ 0.4, 3.0, 2.5 }, { 0, 0, 0 }, 30.0, 4.0 / 3.0, 0.5, 50.0);
    settings.Mode = ShadingMode::Phong;
    auto render = [&](const Scene& in, bool back, bool front)
    {
      settings.BackfaceCulling = back;
      settings.FrontfaceCulling = front;
      FrameBuffer frame;
      renderer.Render(in, settings, frame);
      return frame;
    };
    const FrameBuffer all = render(s, false, false);
    const FrameBuffer nearSide = render(s, true, false);
    const FrameBuffer farSide = render(s, false, true);
    const FrameBuffer nothing = render(s, true, true);
    int covered = 0, nearer = 0, silhouette = 0;
    for (std::size_t p = 0; p < all.Mask.size(); ++p)
    {
      covered += all.Mask[p];
      silhouette += nearSide.Mask[p] != farSide.Mask[p];
      nearer += nearSide.Mask[p] && farSide.Mask[p] && !(farSide.Depth[p] > nearSide.Depth[p]);
    }
    std::printf("face culling: %d pixels covered, %d differ in coverage between the near and the "
                "far side, %d where the far side is not farther\n",
      covered, silhouette, nearer);
    CHECK(covered > 2000);
    CHECK(SameBits(all, nearSide));     // the back faces are hidden anyway
    CHECK(silhouette <= covered / 200); // only pixel centres on the outline may change side
    CHECK(nearer == 0);
    CHECK(std::count(nothing.Mask.begin(), nothing.Mask.end(), 1) == 0);

    TriangleMesh wall;
    wall.Points = { { -1, -1, 0 }, { 1, -1, 0 }, { 1, 1, 0 }, { -1, 1, 0 } };
    wall.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } }; // counter-clockwise seen from +z
    Scene w = scene;
    w.Mesh = &wall;
    w.View = LookAt({ 0, 0, 5 }, { 0, 0, 0 }, 30.0, 4.0 / 3.0, 0.5, 50.0);
    const FrameBuffer facing = render(w, false, false);
    CHECK(std::count(facing.Mask.begin(), facing.Mask.end(), 1) > 1000);
    CHECK(SameBits(render(w, true, false), facing));
    const FrameBuffer culled = render(w, false, true);
    CHECK(std::count(culled.Mask.begin(), culled.Mask.end(), 1) == 0);
    wall.Triangles = { { 0, 2, 1 }, { 0, 3, 2 } }; // now facing away
    const FrameBuffer away = render(w, false, false);
    CHECK(std::count(away.Mask.begin(), away.Mask.end(), 1) > 1000);
    CHECK(SameBits(render(w, false, true), away));
    const FrameBuffer awayCulled = render(w, true, false);
    CHECK(std::count(awayCulled.Mask.begin(), awayCulled.Mask.end(), 1) == 0);
    settings.BackfaceCulling = settings.FrontfaceCulling = false;
  }

  // The near plane: a floor reaching behind the camera is clipped in homogeneous coordinates;
  // no NaN or infinity anywhere, and the floor covers the lower part of the image.
  {
    TriangleMesh floor;
    floor.Points = { { -50, -50, 0 }, { 50, -50, 0 }, { 50, 50, 0 }, { -50, 50, 0 } };
    floor.Normals.assign(4, glm::vec3(0, 0, 1));
    floor.Triangles = { { 0, 1, 2 }, { 0, 2, 3 } };
    Scene s = scene;
    s.Mesh = &floor;
    s.View = LookAt({ 0, 0, 1 }, { 0, 10, 0 }, 60.0, 4.0 / 3.0, 0.1, 100.0);
    for (ShadingMode mode : { ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong })
    {
      settings.Mode = mode;
      FrameBuffer frame;
      RenderStats stats;
      renderer.Render(s, settings, frame, &stats);
      CHECK(AllFinite(frame));
      CHECK(stats.TrianglesClipped == 2);
      int bottomRow = 0, topRow = 0;
      for (int i = 0; i < settings.Width; ++i)
      {
        bottomRow += frame.Mask[i];
        topRow += frame.Mask[std::size_t(settings.Height - 1) * settings.Width + i];
      }
      CHECK(bottomRow == settings.Width);
      CHECK(topRow == 0);
    }
  }

  // Determinism: a frame's stages are shared out by claims, so which thread does which unit
  // changes from run to run. A mesh of three chunks (38,400 triangles) in an image of 22 bands,
  // rendered by one thread, by two threads starting together, by two of which one starts 0.2 ms
  // late (each way round), and by three, in every mode: bit-identical images.
  {
    const TriangleMesh big = coretest::UvSphere(120, 160);
    Scene large = scene;
    large.Mesh = &big;
    TriangleMesh reversed = big;
    std::reverse(reversed.Triangles.begin(), reversed.Triangles.end());
    Scene reversedLarge = scene;
    reversedLarge.Mesh = &reversed;
    RenderSettings tall = settings;
    tall.Width = 320;
    tall.Height = 700;
    auto threadsFor = [](std::size_t threadCount, int late)
    {
      return [threadCount, late](
               std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
      {
        std::vector<std::thread> threads;
        for (std::size_t t = 0; t < threadCount; ++t)
          threads.emplace_back(
            [&, t]()
            {
              if (int(t) == late)
                std::this_thread::sleep_for(std::chrono::microseconds(200));
              for (std::size_t k = t; k < count; k += threadCount)
                body(k, k + 1);
            });
        for (auto& thread : threads)
          thread.join();
      };
    };
    for (ShadingMode mode : { ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong })
    {
      tall.Mode = mode;
      FrameBuffer sequential;
      Renderer one;
      one.Render(large, tall, sequential);
      CHECK(AllFinite(sequential));
      for (const auto& [threadCount, late] :
        { std::pair<std::size_t, int>{ 2, -1 }, { 2, 0 }, { 2, 1 }, { 3, -1 } })
      {
        Renderer several;
        several.SetParallelFor(threadsFor(threadCount, late), int(threadCount));
        FrameBuffer threaded;
        RenderStats stats;
        several.Render(large, tall, threaded, &stats);
        CHECK(SameBits(sequential, threaded));
        CHECK(stats.HomeShift < threadCount);
        // The next frame sets up vertices and bins chunks where the bands that drew them ran.
        several.Render(large, tall, threaded);
        CHECK(SameBits(sequential, threaded));
      }
      // The shift follows the mesh: with the triangles in reverse order, each chunk segment's
      // triangles fall in the other task's bands, and the shift is the other one. Both frames
      // after the first then run shifted homes against unshifted ones.
      FrameBuffer reversedSequential;
      Renderer().Render(reversedLarge, tall, reversedSequential);
      std::size_t shifts[2] = {};
      const Scene* meshes[2] = { &large, &reversedLarge };
      for (int k = 0; k < 2; ++k)
      {
        Renderer two;
        two.SetParallelFor(threadsFor(2, -1), 2);
        FrameBuffer threaded;
        RenderStats stats;
        two.Render(*meshes[k], tall, threaded, &stats);
        shifts[k] = stats.HomeShift;
        two.Render(*meshes[k], tall, threaded);
        CHECK(SameBits(k == 0 ? sequential : reversedSequential, threaded));
      }
      CHECK(shifts[0] != shifts[1]);
    }

    // An exception in one task (here the progress callback, between stages on the calling
    // thread) reaches the caller once the other task is done, and the renderer renders the
    // next frame right.
    Renderer two;
    two.SetParallelFor(
      [](std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
      {
        std::thread other([&]() { body(1, count); });
        body(0, 1);
        other.join();
      },
      2);
    RenderSettings throwing = tall;
    throwing.Progress = [](double fraction)
    {
      if (fraction < 1.0)
        throw std::runtime_error("stop");
    };
    FrameBuffer frame;
    bool threw = false;
    try
    {
      two.Render(large, throwing, frame);
    }
    catch (const std::runtime_error&)
    {
      threw = true;
    }
    CHECK(threw);
    FrameBuffer expected;
    Renderer().Render(large, tall, expected);
    two.Render(large, tall, frame);
    CHECK(SameBits(expected, frame));
  }

  // The renderer's batched scan conversion covers exactly the pixels ScanTriangle covers:
  // single triangles from slivers to screen-sized, corners off screen, and a soup of triangles
  // that spans several batches. Identity projection: world x, y map to the image linearly.
  {
    const int width = 37, height = 29;
    auto toWindow = [&](const glm::dvec3& p)
    { return glm::dvec2((p.x * 1.0 * 0.5 + 0.5) * width, (p.y * 1.0 * 0.5 + 0.5) * height); };
    Scene flat;
    flat.View.WorldToClip = glm::dmat4(1.0);
    flat.View.Parallel = true;
    flat.View.Position = glm::dvec3(0.0, 0.0, 2.0);
    flat.Surface = Shiny();
    RenderSettings small;
    small.Width = width;
    small.Height = height;
    small.Mode = ShadingMode::Flat;
    std::mt19937 random(20261212);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_int_distribution<int> scale(0, 5);
    int mismatches = 0, covered = 0;
    for (int trial = 0; trial < 600; ++trial)
    {
      const int count = trial % 3 == 0 ? 150 : 1;
      TriangleMesh soup;
      std::vector<int> reference(std::size_t(width) * height, 0);
      for (int t = 0; t < count; ++t)
      {
        // Sizes from a hundredth of a pixel to several images, snapped at times to pixel
        // centres and edges, so that ties between edge and centre are exercised.
        const double size = std::pow(10.0, scale(random) - 3.0);
        const glm::dvec3 centre(unit(random), unit(random), 0.0);
        glm::dvec2 corners[3];
        for (int k = 0; k < 3; ++k)
        {
          glm::dvec3 p = centre + size * glm::dvec3(unit(random), unit(random), 0.0);
          if (trial % 2 == 1)
          {
            p.x = std::round(p.x * width * 2.0) / (width * 2.0);
            p.y = std::round(p.y * height * 2.0) / (height * 2.0);
          }
          p.z = 0.1 * unit(random);
          soup.Points.push_back(p);
          corners[k] = toWindow(p);
        }
        soup.Triangles.emplace_back(3 * t, 3 * t + 1, 3 * t + 2);
        ScanTriangle(corners, 0, height, width,
          [&](int row, int begin, int end)
          {
            for (int column = begin; column < end; ++column)
              reference[std::size_t(row) * width + column] = 1;
          });
      }
      flat.Mesh = &soup;
      FrameBuffer frame;
      renderer.Render(flat, small, frame);
      for (std::size_t i = 0; i < reference.size(); ++i)
      {
        mismatches += int(frame.Mask[i]) != reference[i];
        covered += reference[i];
      }
    }
    CHECK(covered > 10000);
    CHECK(mismatches == 0);
  }
  return coretest::Finish();
}

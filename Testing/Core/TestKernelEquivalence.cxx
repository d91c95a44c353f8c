// Every specialised kernel (one light of each kind, with and without specular, perspective,
// screen-space and parallel views) gives the same image as the general kernel with the same
// coefficients, bit for bit; and the scene's features choose the kernel that leaves out what
// it does not need. The AVX2 and SSE2 builds of the lighting and the SSE2 build of scan
// conversion give the same images as the widest builds the CPU has.
#include "CoreScenes.h"
#include "CoreTest.h"
#include "Renderer.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

using namespace scanshade;
using coretest::SameBits;

namespace
{

// mesh under a parallel view down -z of 2.6 by 2 units around the origin.
Scene ParallelView(const TriangleMesh& mesh)
{
  Scene scene;
  scene.Mesh = &mesh;
  scene.View.Position = glm::dvec3(0, 0, 3);
  scene.View.ViewDirection = glm::dvec3(0, 0, -1);
  scene.View.Parallel = true;
  scene.View.WorldToClip = glm::ortho(-1.3, 1.3, -1.0, 1.0, 1.0, 5.0) *
    glm::lookAt(glm::dvec3(0, 0, 3), glm::dvec3(0.0), glm::dvec3(0, 1, 0));
  return scene;
}

// Renders scene with the widest instructions the CPU has (into chosen) and with SSE2 only, each
// with a fresh renderer, and checks that the two agree: the same image bit for bit, the same
// triangles clipped, and the same back faces found hidden (the same back-face records, band by
// band). Returns the first render's figures.
RenderStats CompareWithPortable(const Scene& scene, RenderSettings settings, FrameBuffer& chosen)
{
  FrameBuffer portable;
  RenderStats chosenStats, portableStats;
  settings.Instructions = InstructionLimit::None;
  Renderer().Render(scene, settings, chosen, &chosenStats);
  settings.Instructions = InstructionLimit::SSE2;
  Renderer().Render(scene, settings, portable, &portableStats);
  CHECK(SameBits(chosen, portable));
  CHECK(chosenStats.TrianglesClipped == portableStats.TrianglesClipped);
  CHECK(chosenStats.BackFacesSkipped == portableStats.BackFacesSkipped);
  return chosenStats;
}

} // namespace

int main()
{
  const TriangleMesh sphere = coretest::UvSphere(24, 36);
  // A fresh renderer for every render: one kept across renders would hold the visibility
  // buffers of the last (a weight a build failed to store would be read from a render before).
  int compared = 0;
  for (bool parallel : { false, true })
  {
    for (Interpolation interpolation :
      { Interpolation::PerspectiveCorrect, Interpolation::ScreenSpace })
    {
      for (int lightKind = 0; lightKind < 4; ++lightKind) // directional, point, attenuated, spot
      {
        for (double ks : { 0.0, 0.4 })
        {
          for (ShadingMode mode : { ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong })
          {
            Scene scene;
            scene.Mesh = &sphere;
            const glm::dvec3 eye(0.4, -0.3, 2.5);
            const glm::dmat4 view = glm::lookAt(eye, glm::dvec3(0.0), glm::dvec3(0, 1, 0));
            scene.View.WorldToClip =
              (parallel ? glm::ortho(-0.8, 0.8, -0.6, 0.6, 0.5, 6.0)
                        : glm::perspective(glm::radians(35.0), 4.0 / 3.0, 0.5, 6.0)) *
              view;
            scene.View.Position = eye;
            scene.View.ViewDirection = glm::normalize(-eye);
            scene.View.Parallel = parallel;
            // With screen-space weights, the sphere turned and stretched by the actor: the
            // vertex stage's model and normal transforms in every build.
            if (interpolation == Interpolation::ScreenSpace)
            {
              scene.ModelMatrix =
                glm::scale(glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(0.05, -0.1, 0.2)),
                             glm::radians(35.0), glm::dvec3(1.0, 2.0, 0.5)),
                  glm::dvec3(1.1, 0.7, 0.9));
            }
            Light light;
            light.positional = lightKind > 0;
            light.position = glm::dvec3(1.5, 2.0, 2.5);
            light.direction = glm::dvec3(-1.0, -1.0, -2.0);
            if (lightKind == 2)
              light.attenuation = Attenuation::Lecture(0.5);
            if (lightKind == 3)
            {
              light.coneAngleDegrees = 40.0;
              light.direction = -light.position;
            }
            scene.Lights = { light };
            scene.Surface.ambient = 0.1;
            scene.Surface.diffuse = 0.7;
            scene.Surface.specular = ks;
            scene.Surface.shininess = 25.0;
            RenderSettings settings;
            settings.Width = 120;
            settings.Height = 90;
            settings.Mode = mode;
            settings.Interpolate = interpolation;
            FrameBuffer specialised, general;
            RenderStats chosen, fallback;
            Renderer().Render(scene, settings, specialised, &chosen);
            settings.GeneralKernel = true;
            Renderer().Render(scene, settings, general, &fallback);
            CHECK(SameBits(specialised, general));
            // The lighting's and scan conversion's narrower builds against the widest this CPU
            // has (AVX-512 and AVX2 where it has them).
            settings.GeneralKernel = false;
            for (InstructionLimit limit : { InstructionLimit::AVX2, InstructionLimit::SSE2 })
            {
              FrameBuffer narrower;
              settings.Instructions = limit;
              Renderer().Render(scene, settings, narrower);
              CHECK(SameBits(specialised, narrower));
            }
            settings.Instructions = InstructionLimit::None;
            ++compared;
            // What the kernel names must say the scene left out.
            const std::string& name = chosen.Kernel;
            if (mode == ShadingMode::Phong && lightKind < 3)
            {
              CHECK(name.find("-1light-") != std::string::npos);
              CHECK(name.find(ks > 0.0 ? "-specular" : "-diffuse") != std::string::npos);
              CHECK(name.find(lightKind == 0 ? "directional"
                        : lightKind == 1     ? "positional"
                                             : "attenuated") != std::string::npos);
            }
            if (mode == ShadingMode::Phong && lightKind == 3)
              CHECK(name.find("-general") != std::string::npos); // spot lights: the general kernel
            CHECK(name.find(parallel ? "-parallel"
                      : interpolation == Interpolation::ScreenSpace
                      ? "-screen"
                      : "-perspective") != std::string::npos);
            CHECK(fallback.Kernel.find("-1light-") == std::string::npos);
          }
        }
      }
    }
  }
  // Two lights: the general kernel, and the terms the scene uses.
  {
    Scene scene;
    scene.Mesh = &sphere;
    scene.View.WorldToClip = glm::perspective(glm::radians(35.0), 1.0, 0.5, 6.0) *
      glm::lookAt(glm::dvec3(0, 0, 2.5), glm::dvec3(0.0), glm::dvec3(0, 1, 0));
    scene.View.Position = glm::dvec3(0, 0, 2.5);
    Light a, b;
    b.positional = true;
    b.position = glm::dvec3(1, 1, 1);
    scene.Lights = { a, b };
    scene.Surface.specular = 0.0;
    RenderSettings settings;
    settings.Width = settings.Height = 32;
    FrameBuffer frame;
    RenderStats stats;
    Renderer().Render(scene, settings, frame, &stats);
    CHECK(stats.Kernel == "phong-perspective-general");
    CHECK(stats.Terms == (std::vector<std::string>{ "diffuse" }));
  }
  // Scan conversion's builds on triangle soups: slivers to several images (spans past sixteen
  // pixels, more than eight rows), corners at times snapped to pixel centres or behind the near
  // plane, perspective and parallel views, perspective and screen weights, flat, Gouraud, Phong
  // and bump-mapped Phong, two-sided lighting on and off, some triangles with zero normals (the
  // facet normal replaces them), and in some soups every triangle twice at the same corners,
  // with other normals and the other winding, listed before or after it: the copy that faces
  // away is drawn after the front faces, so exact ties of keys go to whichever comes first in
  // the input, and the winner shows in the image. For Phong without bumps the AVX-512 build
  // stores normals and positions as it scan-converts; the SSE2 build stores weights, from which
  // shading computes them.
  int soups = 0, tied = 0;
  std::size_t clipped = 0, skipped = 0;
  {
    std::mt19937 random(20261213);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_int_distribution<int> scale(0, 4);
    const int width = 61, height = 47;
    HeightMap bumps;
    bumps.Width = bumps.Height = 16;
    for (int k = 0; k < 16 * 16; ++k)
      bumps.Samples.push_back(float(unit(random)));
    Scene scene;
    scene.View.Position = glm::dvec3(0, 0, 3);
    scene.View.ViewDirection = glm::dvec3(0, 0, -1);
    Light light;
    light.positional = true;
    light.position = glm::dvec3(1.0, 2.0, 3.0);
    scene.Lights = { light };
    scene.Surface.specular = 0.5;
    scene.Surface.shininess = 20.0;
    scene.BumpScale = 0.05f;
    RenderSettings settings;
    settings.Width = width;
    settings.Height = height;
    const glm::dmat4 perspective =
      glm::perspective(glm::radians(40.0), double(width) / height, 1.0, 5.0);
    const glm::dmat4 parallel = glm::ortho(-1.3, 1.3, -1.0, 1.0, 1.0, 5.0);
    const glm::dmat4 view = glm::lookAt(glm::dvec3(0, 0, 3), glm::dvec3(0.0), glm::dvec3(0, 1, 0));
    for (int trial = 0; trial < 300; ++trial)
    {
      scene.View.Parallel = trial % 4 == 3;
      scene.View.WorldToClip = (scene.View.Parallel ? parallel : perspective) * view;
      settings.Interpolate =
        trial % 5 == 4 ? Interpolation::ScreenSpace : Interpolation::PerspectiveCorrect;
      settings.Mode = trial % 7 == 1 ? ShadingMode::Flat
        : trial % 7 == 2             ? ShadingMode::Gouraud
                                     : ShadingMode::Phong;
      scene.Bump = trial % 7 == 5 ? &bumps : nullptr;
      settings.TwoSidedLighting = trial % 11 != 6;
      // Binning's three ways with a face wound clockwise: deferred (the default), culled, or
      // drawn in input order; and the faces wound counter-clockwise culled instead.
      settings.BackfaceCulling = trial % 13 == 7;
      settings.FrontfaceCulling = trial % 19 == 8;
      settings.DrawHiddenBackFaces = trial % 17 == 3;
      // Every sixth soup turned, stretched and moved by the actor, every twelfth so far towards
      // the eye that some corners are in front of the near plane (clipped): the vertex stage's
      // transforms and outcodes in every build.
      scene.ModelMatrix = glm::dmat4(1.0);
      if (trial % 6 == 4)
      {
        const glm::dmat4 moved =
          glm::translate(glm::dmat4(1.0), glm::dvec3(0.1, -0.2, trial % 12 == 10 ? 1.8 : 0.3));
        scene.ModelMatrix =
          glm::scale(glm::rotate(moved, glm::radians(30.0), glm::dvec3(1.0, 1.0, 0.0)),
            glm::dvec3(1.2, 0.8, 1.0));
      }
      TriangleMesh soup;
      // Every tenth soup has 200 large triangles: the AVX-512 build lists more spans for a
      // batch than its list holds and draws them in several goes.
      const bool crowded = trial % 10 == 9;
      const int count = crowded ? 200 : 1 + trial % 60;
      const bool twice = trial % 3 == 0;
      for (int t = 0; t < count; ++t)
      {
        const double size = std::pow(10.0, (crowded ? 3 : scale(random)) - 2.5);
        const glm::dvec3 centre(unit(random), unit(random), 0.5 * unit(random));
        const auto first = static_cast<std::uint32_t>(soup.Points.size());
        for (int k = 0; k < 3; ++k)
        {
          glm::dvec3 p = centre + size * glm::dvec3(unit(random), unit(random), unit(random));
          if (trial % 2 == 1)
          {
            p.x = std::round(p.x * 40.0) / 40.0;
            p.y = std::round(p.y * 40.0) / 40.0;
          }
          soup.Points.push_back(p);
          soup.Normals.push_back(
            t % 7 == 3 ? glm::vec3(0.0f) : glm::vec3(unit(random), unit(random), 1.0));
          soup.TexCoords.emplace_back(unit(random), unit(random));
        }
        const glm::u32vec3 triangle(first, first + 1, first + 2);
        if (!twice)
        {
          soup.Triangles.push_back(triangle);
          continue;
        }
        for (int k = 0; k < 3; ++k)
        {
          soup.Points.push_back(soup.Points[first + k]);
          soup.Normals.emplace_back(unit(random), unit(random), -1.0);
          soup.TexCoords.push_back(soup.TexCoords[first + k]);
        }
        const glm::u32vec3 copy(first + 3, first + 5, first + 4); // the other winding
        soup.Triangles.push_back(t % 2 == 0 ? copy : triangle);
        soup.Triangles.push_back(t % 2 == 0 ? triangle : copy);
      }
      scene.Mesh = &soup;
      FrameBuffer chosen;
      const RenderStats stats = CompareWithPortable(scene, settings, chosen);
      clipped += stats.TrianglesClipped;
      skipped += stats.BackFacesSkipped;
      ++soups;
      tied += twice && std::count(chosen.Mask.begin(), chosen.Mask.end(), 1) > 0;
    }
  }
  CHECK(soups == 300 && tied > 50 && clipped > 0 && skipped > 0);
  // Tall strips side by side, front and back faces, every span visible, some normals zero: the
  // AVX-512 span list fills up in the middle of a triangle whose set-up is not yet made, and
  // the spans it then draws show (in the crowded soups they are drawn over).
  {
    TriangleMesh strips;
    const int columns = 30;
    for (int t = 0; t < columns; ++t)
    {
      const double xa = -1.3 + 2.6 * t / columns, xb = -1.3 + 2.6 * (t + 1) / columns;
      const auto first = static_cast<std::uint32_t>(strips.Points.size());
      for (const glm::dvec3& p : { glm::dvec3(xa, -1.0, 0.0), glm::dvec3(xb, -1.0, 0.1),
             glm::dvec3(xb, 1.0, 0.2), glm::dvec3(xa, 1.0, 0.1) })
      {
        strips.Points.push_back(p);
        strips.Normals.push_back(t % 5 == 2 ? glm::vec3(0.0f) : glm::vec3(0.3f, 0.2f, 1.0f));
      }
      if (t % 2 == 0)
      {
        strips.Triangles.emplace_back(first, first + 1, first + 2);
        strips.Triangles.emplace_back(first, first + 2, first + 3);
      }
      else // back faces
      {
        strips.Triangles.emplace_back(first, first + 2, first + 1);
        strips.Triangles.emplace_back(first, first + 3, first + 2);
      }
    }
    Scene scene = ParallelView(strips);
    Light light;
    scene.Lights = { light };
    RenderSettings settings;
    settings.Width = 61;
    settings.Height = 47;
    settings.TwoSidedLighting = true;
    FrameBuffer chosen;
    CompareWithPortable(scene, settings, chosen);
    CHECK(std::count(chosen.Mask.begin(), chosen.Mask.end(), 1) > 61 * 40);
  }
  // Back faces behind a front-facing quad, each with a pixel centre in its box (so binned as a
  // back-face record), most beyond one of the hidden test's guards: tiny (side under 1/16
  // pixel), slivers, a corner beyond 16384 pixels, keys of zero. Only the ordinary ones may be
  // taken for hidden, and both builds' records must find the same faces hidden.
  {
    TriangleMesh mesh;
    auto add = [&mesh](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
    {
      const auto first = static_cast<std::uint32_t>(mesh.Points.size());
      for (const glm::dvec3& p : { a, b, c })
      {
        mesh.Points.push_back(p);
        mesh.Normals.emplace_back(0.0f, 0.0f, 1.0f);
      }
      mesh.Triangles.emplace_back(first, first + 1, first + 2);
    };
    // The quad half a unit in front of the eye's plane, which the parallel view's near plane at
    // -1 keeps (the key, minus the depth, is 0.5 there): nearer than every face below.
    add({ -1.3, -1.0, 3.5 }, { 1.3, -1.0, 3.5 }, { 1.3, 1.0, 3.5 });
    add({ -1.3, -1.0, 3.5 }, { 1.3, 1.0, 3.5 }, { -1.3, 1.0, 3.5 });
    const int width = 61, height = 47; // 2.6 by 2 units under the view below
    const double pixelX = 2.6 / width, pixelY = 2.0 / height;
    int ordinary = 0;
    for (int t = 0; t < 189; ++t) // with the quad, 191: 23 octets and a tail of seven
    {
      // A pixel centre in the middle of the image, and corners wound clockwise (back faces).
      const glm::dvec3 c(
        (10 + t % 40 + 0.5) * pixelX - 1.3, (5 + t / 40 * 8 + 0.5) * pixelY - 1.0, -0.5);
      const glm::dvec3 dx(2.0 * pixelX, 0.0, 0.0), dy(0.0, 2.0 * pixelY, 0.0);
      switch (t % 5)
      {
        case 0: // tiny: sides of 0.04 pixel
          add(c - 0.01 * (dx + dy), c + 0.01 * dy, c + 0.01 * (dx - dy));
          break;
        case 1: // a sliver across four pixels: twice its area 5e-9 of its box's side squared
          add(c - dx - dy, c + dx + dy, c + dx * (1.0 + 1e-8) + dy);
          break;
        case 2: // ordinary, its corners at three depths
          add(c - dx - dy + glm::dvec3(0.0, 0.0, 0.2), c + dy, c + dx - dy - glm::dvec3(0, 0, 0.2));
          ++ordinary;
          break;
        case 3: // a corner at x = 800, about 18,800 pixels
          add(c, c + dy, glm::dvec3(800.0, c.y + 0.5 * dy.y, -0.5));
          break;
        default: // in the eye's plane: keys of zero (the guard asks for one of at least FLT_MIN)
          add(c - dx - dy + glm::dvec3(0, 0, 3.5), c + dy + glm::dvec3(0, 0, 3.5),
            c + dx - dy + glm::dvec3(0, 0, 3.5));
      }
    }
    Scene scene = ParallelView(mesh);
    scene.View.WorldToClip = glm::ortho(-1.3, 1.3, -1.0, 1.0, -1.0, 5.0) *
      glm::lookAt(glm::dvec3(0, 0, 3), glm::dvec3(0.0), glm::dvec3(0, 1, 0));
    scene.Lights = { Light() };
    RenderSettings settings;
    settings.Width = width;
    settings.Height = height;
    FrameBuffer chosen;
    const RenderStats stats = CompareWithPortable(scene, settings, chosen);
    CHECK(stats.TrianglesClipped == 0);
    // Each ordinary face lies within one band (rows 0-31 or 32-46), where it is hidden; no other
    // face is (the same count in both builds, compared above).
    CHECK(stats.BackFacesSkipped == std::size_t(ordinary));
  }
  // Vertices at the edges of the number line, eight at a time and in the scalar tail: NaN,
  // infinite and huge coordinates, corners on the eye plane (w = 0) and behind the eye, normals
  // of zero, NaN, tiny and huge length, among ordinary triangles that must still be drawn alike.
  {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<glm::dvec3> odd = { { nan, 0.0, 0.0 }, { 0.0, inf, 0.0 },
      { 1e300, 1e300, 0.0 }, { 0.2, 0.1, 3.0 }, { 0.0, 0.0, 4.0 }, { -1e-300, 1e-300, 0.0 },
      { 0.3, -0.2, -1e30 } };
    const std::vector<glm::vec3> oddNormals = { glm::vec3(0.0f), glm::vec3(float(nan)),
      glm::vec3(1e-30f, 0.0f, 0.0f), glm::vec3(3e38f, 3e38f, 3e38f), glm::vec3(0.0f, 0.0f, 1.0f) };
    for (int trial = 0; trial < 4; ++trial)
    {
      TriangleMesh mesh;
      for (int t = 0; t < 41; ++t) // 123 points: fifteen octets and a tail of three
      {
        const auto first = static_cast<std::uint32_t>(mesh.Points.size());
        for (int k = 0; k < 3; ++k)
        {
          const int i = 3 * t + k;
          const bool strange = (i * 7 + trial) % 5 == 0;
          mesh.Points.push_back(strange ? odd[std::size_t(i + trial) % odd.size()]
                                        : glm::dvec3(0.2 * (t % 9) - 0.9 + 0.25 * k,
                                            0.3 * (t / 9) - 0.7 + 0.25 * (k == 2), 0.1 * k));
          mesh.Normals.push_back(strange ? oddNormals[std::size_t(i) % oddNormals.size()]
                                         : glm::vec3(0.1f * float(k), 0.2f, 1.0f));
        }
        // Wound clockwise where front faces are culled (trial 2), so that they are drawn.
        if (trial == 2)
          mesh.Triangles.emplace_back(first, first + 2, first + 1);
        else
          mesh.Triangles.emplace_back(first, first + 1, first + 2);
      }
      Scene scene;
      scene.Mesh = &mesh;
      scene.View.Position = glm::dvec3(0, 0, 3);
      scene.View.ViewDirection = glm::dvec3(0, 0, -1);
      scene.View.Parallel = trial % 2 == 1;
      scene.View.WorldToClip =
        (scene.View.Parallel ? glm::ortho(-1.0, 1.0, -0.8, 0.8, 1.0, 5.0)
                             : glm::perspective(glm::radians(40.0), 1.25, 1.0, 5.0)) *
        glm::lookAt(glm::dvec3(0, 0, 3), glm::dvec3(0.0), glm::dvec3(0, 1, 0));
      if (trial >= 2)
      {
        scene.ModelMatrix = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, 2.0, 0.5));
      }
      Light light;
      light.positional = true;
      light.position = glm::dvec3(1.0, 1.0, 3.0);
      scene.Lights = { light };
      scene.Surface.specular = 0.3;
      RenderSettings settings;
      settings.Width = 50;
      settings.Height = 40;
      settings.Mode = trial == 3 ? ShadingMode::Gouraud : ShadingMode::Phong;
      settings.BackfaceCulling = trial == 1; // binning's culling on odd windows too
      settings.FrontfaceCulling = trial == 2;
      FrameBuffer chosen;
      CompareWithPortable(scene, settings, chosen);
      CHECK(std::count(chosen.Mask.begin(), chosen.Mask.end(), 1) > (trial == 1 ? 150 : 400));
    }
  }
  std::cout << compared << " scenes compared, specialised against general kernel, and lighting on "
            << Renderer::LightingInstructions() << " against AVX2 and SSE2; " << soups
            << " triangle soups binned and scan-converted on " << Renderer::ScanInstructions()
            << " against SSE2 (" << clipped << " triangles clipped, " << skipped
            << " back faces found hidden)\n";
  return coretest::Finish();
}

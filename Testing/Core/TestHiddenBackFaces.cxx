// Skipping back faces proved hidden behind the front faces changes no bit of any image: closed
// spheres from outside (where nearly every back face is skipped) and from inside (where none
// may be), an open bowl whose inside shows its back faces, exact ties between a triangle and
// its reversed copy (the copy earlier in the list must win, as when drawing in input order),
// a back face in an image of more rows than an int16 holds, and random soups of overlapping
// triangles from slivers to screen-sized.
#include "CoreScenes.h"
#include "CoreTest.h"
#include "Renderer.h"

#include <iostream>
#include <random>

using namespace scanshade;
using coretest::LookAt;
using coretest::SameBits;

namespace
{

struct Outcome
{
  bool Same = false;
  std::size_t Skipped = 0;
};

// Renders the scene both ways in every shading mode, with two-sided lighting on and off.
Outcome Compare(const Scene& scene, RenderSettings settings)
{
  Outcome outcome{ true, 0 };
  Renderer renderer;
  for (ShadingMode mode : { ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong })
  {
    for (bool twoSided : { true, false })
    {
      settings.Mode = mode;
      settings.TwoSidedLighting = twoSided;
      FrameBuffer skipping, drawing;
      RenderStats skipStats, drawStats;
      settings.DrawHiddenBackFaces = false;
      renderer.Render(scene, settings, skipping, &skipStats);
      settings.DrawHiddenBackFaces = true;
      renderer.Render(scene, settings, drawing, &drawStats);
      outcome.Same = outcome.Same && SameBits(skipping, drawing) && drawStats.BackFacesSkipped == 0;
      outcome.Skipped += skipStats.BackFacesSkipped;
    }
  }
  return outcome;
}

Scene MakeScene(const TriangleMesh& mesh, const Camera& camera)
{
  Scene scene;
  scene.Mesh = &mesh;
  scene.View = camera;
  scene.Lights = { coretest::Point({ 2.0, 3.0, 4.0 }) };
  scene.Surface = coretest::MakeMaterial(0.1, 0.6, 0.4, 20.0);
  return scene;
}

} // namespace

int main()
{
  RenderSettings settings;
  settings.Width = 160;
  settings.Height = 120;
  const double aspect = 160.0 / 120.0;
  const TriangleMesh sphere = coretest::UvSphere(40, 60);

  // A closed sphere from outside, perspective and parallel, and at a size whose last tiles and
  // band are partial: most back faces are skipped (six
  // renders each; half the triangles face away, most of them well inside the silhouette; the
  // tiny ones at the poles are always drawn).
  for (bool parallel : { false, true })
  {
    const Scene scene = MakeScene(
      sphere, LookAt({ 0.3, 0.4, 2.0 }, { 0.0, 0.0, 0.0 }, 40.0, aspect, 0.5, 10.0, parallel, 0.7));
    const Outcome outcome = Compare(scene, settings);
    CHECK(outcome.Same);
    RenderSettings odd = settings;
    odd.Width = 157;
    odd.Height = 101;
    CHECK(Compare(scene, odd).Same);
    // Tall enough for bands of 64 rows (Renderer::BandShift), the last one partial.
    RenderSettings tall = settings;
    tall.Width = 97;
    tall.Height = 1100;
    CHECK(Renderer::BandShift(tall.Height) == 6);
    CHECK(Compare(scene, tall).Same);
    std::cout << "sphere from outside: " << outcome.Skipped << " of 6 x " << sphere.Triangles.size()
              << " skipped\n";
    CHECK(outcome.Skipped > 6 * sphere.Triangles.size() / 4);
  }

  // From inside the sphere every visible triangle faces away and nothing is in front of it.
  {
    const Scene scene =
      MakeScene(sphere, LookAt({ 0.0, 0.0, 0.1 }, { 0.0, 0.0, -1.0 }, 90.0, aspect, 0.01, 10.0));
    const Outcome outcome = Compare(scene, settings);
    CHECK(outcome.Same);
    CHECK(outcome.Skipped == 0);
  }

  // An open bowl (the lower half of the sphere) seen from above: its inside is back-facing and
  // shows; its outside rim hides some of it.
  {
    TriangleMesh bowl = sphere;
    bowl.Triangles.resize(sphere.Triangles.size() / 2);
    for (const glm::dvec3& eye : { glm::dvec3(0.0, 0.0, 2.0), glm::dvec3(0.0, 1.2, 1.2) })
    {
      const Scene scene = MakeScene(bowl, LookAt(eye, { 0.0, 0.0, 0.0 }, 40.0, aspect, 0.5, 10.0));
      CHECK(Compare(scene, settings).Same);
    }
  }

  // Exact ties: a triangle parallel to the image has one key everywhere, and so has its copy
  // wound the other way. Listed first, the back-facing copy wins every tied pixel although it
  // is drawn last; listed second, it loses them all.
  {
    TriangleMesh pair;
    pair.Points = { { -0.5, -0.5, 0.0 }, { 0.6, -0.4, 0.0 }, { 0.0, 0.7, 0.0 } };
    pair.Normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
    for (bool backFirst : { true, false })
    {
      pair.Triangles = { { 0, 2, 1 }, { 0, 1, 2 } };
      if (!backFirst)
      {
        std::swap(pair.Triangles[0], pair.Triangles[1]);
      }
      for (bool parallel : { false, true })
      {
        const Scene scene = MakeScene(pair,
          LookAt({ 0.0, 0.0, 2.0 }, { 0.0, 0.0, 0.0 }, 50.0, aspect, 0.5, 10.0, parallel, 1.0));
        CHECK(Compare(scene, settings).Same);
      }
    }
  }

  // A small back face a little in front of a large front face shows, and is not skipped however
  // small the gap; a little behind it, it is skipped (in every render, once per band it touches).
  {
    TriangleMesh layers;
    layers.Points = { { -3.0, -3.0, 0.0 }, { 3.0, -3.0, 0.0 }, { 0.0, 3.0, 0.0 },
      { -0.2, -0.2, 0.0 }, { 0.0, 0.2, 0.0 }, { 0.2, -0.1, 0.0 } };
    layers.Normals.assign(6, glm::vec3(0.0f, 0.0f, 1.0f));
    layers.Triangles = { { 0, 1, 2 }, { 3, 4, 5 } }; // front, then back-facing
    for (double gap : { 1e-2, 1e-3, 1e-4, -1e-2 })
    {
      for (int k = 3; k < 6; ++k)
      {
        layers.Points[k].z = gap;
      }
      for (bool parallel : { false, true })
      {
        const Scene scene = MakeScene(layers,
          LookAt({ 0.0, 0.0, 2.0 }, { 0.0, 0.0, 0.0 }, 50.0, aspect, 0.5, 10.0, parallel, 1.0));
        const Outcome outcome = Compare(scene, settings);
        CHECK(outcome.Same);
        CHECK(gap < 0.0 ? outcome.Skipped >= 6 : outcome.Skipped == 0);
      }
    }
    // The same layers 1e-41 from a parallel camera: subnormal keys, whose roundings are fixed
    // steps the relative margin does not cover; nothing may be skipped there.
    for (double gap : { 1e-43, -1e-43 })
    {
      for (int k = 3; k < 6; ++k)
      {
        layers.Points[k].z = gap;
      }
      const Scene scene = MakeScene(layers,
        LookAt({ 0.0, 0.0, 1e-41 }, { 0.0, 0.0, 0.0 }, 50.0, aspect, 1e-45, 1.0, true, 1.0));
      const Outcome outcome = Compare(scene, settings);
      CHECK(outcome.Same);
      CHECK(outcome.Skipped == 0);
    }
  }

  // An image taller than an int16 counts rows: a back face filling it, its corners far outside
  // (so never tested, always drawn), shows in every band, the top ones included.
  {
    TriangleMesh wall;
    wall.Points = { { -3.0, -3.0, 0.0 }, { 0.0, 3.0, 0.0 }, { 3.0, -3.0, 0.0 } }; // clockwise
    wall.Normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
    wall.Triangles = { { 0, 1, 2 } };
    RenderSettings tall = settings;
    tall.Width = 4;
    tall.Height = 33000;
    const Scene scene = MakeScene(wall,
      LookAt({ 0.0, 0.0, 2.0 }, { 0.0, 0.0, 0.0 }, 50.0, 4.0 / 33000.0, 0.5, 10.0, true, 1.0));
    CHECK(Compare(scene, tall).Same);
  }

  // Random soups: triangles of random orientation and size crowd the view, so front and back
  // faces overlap at every depth order; some are snapped to pixel centres, some are slivers.
  {
    std::mt19937 random(12122026);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_int_distribution<int> scale(0, 3);
    std::size_t skipped = 0;
    for (int trial = 0; trial < 40; ++trial)
    {
      TriangleMesh soup;
      for (int t = 0; t < 400; ++t)
      {
        const double size = std::pow(10.0, scale(random) - 2.5);
        const glm::dvec3 centre(unit(random), unit(random), 0.5 * unit(random));
        for (int k = 0; k < 3; ++k)
        {
          glm::dvec3 p = centre + size * glm::dvec3(unit(random), unit(random), unit(random));
          if (trial % 4 == 3 && k == 2)
          {
            p = 0.5 * (soup.Points[soup.Points.size() - 1] + soup.Points[soup.Points.size() - 2]) +
              glm::dvec3(1e-9 * unit(random)); // a sliver
          }
          soup.Points.push_back(p);
          soup.Normals.emplace_back(glm::normalize(glm::dvec3(unit(random), unit(random), 1.0)));
        }
        soup.Triangles.emplace_back(3 * t, 3 * t + 1, 3 * t + 2);
      }
      const bool parallel = trial % 2 == 1;
      const Scene scene = MakeScene(
        soup, LookAt({ 0.0, 0.0, 3.0 }, { 0.0, 0.0, 0.0 }, 45.0, aspect, 0.5, 10.0, parallel, 1.1));
      const Outcome outcome = Compare(scene, settings);
      CHECK(outcome.Same);
      skipped += outcome.Skipped;
    }
    CHECK(skipped > 1000); // the soups do exercise skipping
    std::cout << "random soups: " << skipped << " back faces skipped\n";
  }
  return coretest::Finish();
}

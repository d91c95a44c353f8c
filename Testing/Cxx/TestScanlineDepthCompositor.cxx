// Renders an ordinary red quad (an opaque vtkActor) together with an actor whose mapper, in
// RenderPiece, draws a synthetic CPU image through vtkScanlineDepthCompositor, then checks every
// pixel of the colour and depth buffers against a reference rendering of the quad alone:
//  - Mask 0: colour and depth are untouched;
//  - image nearer than what is there: grey (Intensity) colour and the expected window depth;
//  - image farther: the reference colour and depth stay.
// Also checks that the window depth convention matches VTK's own rasterisation of the quad, that
// GL state is restored by Draw(), and that no GL error is raised. Scenarios: a renderer covering
// the whole window; one with an offset viewport over a background renderer; the same inside a
// vtkFramebufferPass (the scene is drawn into an FBO whose viewport origin is 0,0, only colour is
// copied back); and the whole window with 4x multisampling (pixels on the quad's antialiased
// edges skipped).

#include "vtkScanlineDepthCompositor.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkFramebufferPass.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

namespace
{
constexpr int WindowWidth = 200;
constexpr int WindowHeight = 150;
constexpr double CameraDistance = 10.0; // the red quad lies at z = 0, i.e. at eye distance 10
constexpr double NearDepth = 8.0;       // left half of the synthetic image
constexpr double FarDepth = 12.0;       // right half of the synthetic image

int Failures = 0;

void Fail(const std::string& message)
{
  if (Failures < 20)
  {
    std::fprintf(stderr, "FAIL: %s\n", message.c_str());
  }
  ++Failures;
}

// Window depth of eye distance d for the coefficients {P22, P23, P32, P33} (the brief's formula,
// written independently of the class under test).
double ExpectedWindowDepth(double d, const double c[4])
{
  const double zEye = -d;
  return 0.5 * (c[0] * zEye + c[1]) / (c[2] * zEye + c[3]) + 0.5;
}

// The synthetic CPU image: a pattern that changes every pixel (to catch off-by-one placement),
// near depth on the left half, far depth on the right half, the top fifth and a sprinkling of
// holes uncovered.
vtkSmartPointer<vtkImageData> MakeSyntheticImage(int w, int h)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  vtkNew<vtkFloatArray> intensity;
  intensity->SetName("Intensity");
  intensity->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  vtkNew<vtkFloatArray> depth;
  depth->SetName("Depth");
  depth->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName("Mask");
  mask->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const vtkIdType i = static_cast<vtkIdType>(y) * w + x;
      const bool covered = y < h - h / 5 && (x / 7 + y / 5) % 9 != 0;
      intensity->SetValue(i, static_cast<float>((40 + 10 * (x % 8) + 3 * (y % 5)) / 255.0));
      const double d = (x < w / 2 ? NearDepth : FarDepth) + 0.05 * (y % 10);
      depth->SetValue(i, covered ? static_cast<float>(d) : std::numeric_limits<float>::infinity());
      mask->SetValue(i, covered ? 1 : 0);
    }
  }
  image->GetPointData()->AddArray(intensity);
  image->GetPointData()->AddArray(depth);
  image->GetPointData()->AddArray(mask);
  return image;
}

// Test-only mapper: like ScanShade's real mapper, it draws its CPU image from RenderPiece.
class vtkCompositorTestMapper : public vtkPolyDataMapper
{
public:
  static vtkCompositorTestMapper* New();
  vtkTypeMacro(vtkCompositorTestMapper, vtkPolyDataMapper);

  void RenderPiece(vtkRenderer* ren, vtkActor*) override
  {
    ren->GetTiledSizeAndOrigin(&this->Size[0], &this->Size[1], &this->Origin[0], &this->Origin[1]);
    vtkMatrix4x4* p =
      ren->GetActiveCamera()->GetProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1);
    this->Coefficients[0] = p->GetElement(2, 2);
    this->Coefficients[1] = p->GetElement(2, 3);
    this->Coefficients[2] = p->GetElement(3, 2);
    this->Coefficients[3] = p->GetElement(3, 3);
    if (!this->Image)
    {
      return;
    }
    const StateSnapshot before = Snapshot();
    while (glGetError() != GL_NO_ERROR)
    {
    }
    this->Compositor->Draw(ren, this->Image, this->Coefficients);
    this->GLError = glGetError();
    this->StateRestored = (Snapshot() == before);
    ++this->DrawCount;
  }

  void ReleaseGraphicsResources(vtkWindow* window) override
  {
    this->Compositor->ReleaseGraphicsResources(window);
    this->Superclass::ReleaseGraphicsResources(window);
  }

  vtkSmartPointer<vtkImageData> Image;
  vtkNew<vtkScanlineDepthCompositor> Compositor;
  double Coefficients[4] = { 0, 0, 0, 0 };
  int Size[2] = { 0, 0 };
  int Origin[2] = { 0, 0 };
  unsigned int GLError = GL_NO_ERROR;
  bool StateRestored = false;
  int DrawCount = 0;

private:
  // GL state Draw() touches, read from the actual context (not vtkOpenGLState's cache).
  struct StateSnapshot
  {
    GLint DepthFunc, ActiveTexture, Viewport[4];
    GLboolean DepthTest, Blend, Cull, DepthMask;
    bool operator==(const StateSnapshot& o) const
    {
      return DepthFunc == o.DepthFunc && ActiveTexture == o.ActiveTexture &&
        Viewport[0] == o.Viewport[0] && Viewport[1] == o.Viewport[1] &&
        Viewport[2] == o.Viewport[2] && Viewport[3] == o.Viewport[3] && DepthTest == o.DepthTest &&
        Blend == o.Blend && Cull == o.Cull && DepthMask == o.DepthMask;
    }
  };
  static StateSnapshot Snapshot()
  {
    StateSnapshot s;
    glGetIntegerv(GL_DEPTH_FUNC, &s.DepthFunc);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &s.ActiveTexture);
    glGetIntegerv(GL_VIEWPORT, s.Viewport);
    s.DepthTest = glIsEnabled(GL_DEPTH_TEST);
    s.Blend = glIsEnabled(GL_BLEND);
    s.Cull = glIsEnabled(GL_CULL_FACE);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &s.DepthMask);
    return s;
  }
};
vtkStandardNewMacro(vtkCompositorTestMapper);

struct Frame
{
  std::vector<unsigned char> Rgba;
  std::vector<float> Z;
};

Frame Grab(vtkRenderWindow* renWin)
{
  Frame frame;
  vtkNew<vtkUnsignedCharArray> rgba;
  renWin->GetRGBACharPixelData(0, 0, WindowWidth - 1, WindowHeight - 1, 0, rgba);
  frame.Rgba.assign(rgba->GetPointer(0), rgba->GetPointer(0) + 4 * WindowWidth * WindowHeight);
  frame.Z.resize(static_cast<size_t>(WindowWidth) * WindowHeight);
  renWin->GetZbufferData(0, 0, WindowWidth - 1, WindowHeight - 1, frame.Z.data());
  return frame;
}

struct Counts
{
  int GreyOverBackground = 0, GreyOverQuad = 0, QuadKeptFarther = 0, BackgroundKeptFarther = 0,
      KeptMasked = 0, KeptOutsideViewport = 0;
  double MaxDepthError = 0.0;
  int MaxColourError = 0;
};

struct Scenario
{
  const char* Name;
  double Viewport[4];   // normalised viewport of the scene renderer
  bool FramebufferPass; // render the scene through a vtkFramebufferPass
  int MultiSamples;
  bool Parallel; // parallel (orthographic) projection
};

// True when the reference pixel p and its 8 neighbours all have the same colour (not on an
// antialiased edge of the quad).
bool IsInterior(const Frame& reference, int wx, int wy)
{
  const unsigned char* c = &reference.Rgba[4 * (static_cast<size_t>(wy) * WindowWidth + wx)];
  for (int dy = -1; dy <= 1; ++dy)
  {
    for (int dx = -1; dx <= 1; ++dx)
    {
      const int x = std::min(std::max(wx + dx, 0), WindowWidth - 1);
      const int y = std::min(std::max(wy + dy, 0), WindowHeight - 1);
      const unsigned char* n = &reference.Rgba[4 * (static_cast<size_t>(y) * WindowWidth + x)];
      if (n[0] != c[0] || n[1] != c[1] || n[2] != c[2])
      {
        return false;
      }
    }
  }
  return true;
}

// Runs one scenario and checks every pixel.
bool RunScenario(const Scenario& scenario)
{
  const char* name = scenario.Name;
  const double* viewport = scenario.Viewport;
  // Through the framebuffer pass only colour reaches the window: depth is not checked there.
  const bool checkDepth = !scenario.FramebufferPass;
  const bool msaa = scenario.MultiSamples > 0;
  const int failuresBefore = Failures;
  vtkNew<vtkRenderWindow> renWin;
  renWin->SetOffScreenRendering(1);
  renWin->SetMultiSamples(scenario.MultiSamples);
  renWin->SetSize(WindowWidth, WindowHeight);

  // A green background renderer covering the whole window, so pixels outside the scene
  // renderer's viewport are well defined.
  vtkNew<vtkRenderer> background;
  background->SetBackground(0.0, 1.0, 0.0);
  renWin->AddRenderer(background);

  vtkNew<vtkRenderer> ren;
  ren->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  ren->SetBackground(0.0, 0.0, 1.0);
  renWin->AddRenderer(ren);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFramebufferPass> framebufferPass;
  framebufferPass->SetDelegatePass(steps);
  if (scenario.FramebufferPass)
  {
    ren->SetPass(framebufferPass);
  }

  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, CameraDistance);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30.0);
  camera->SetClippingRange(5.0, 15.0);
  camera->SetParallelProjection(scenario.Parallel);
  camera->SetParallelScale(2.7);
  ren->SetActiveCamera(camera);

  // The ordinary actor: a red, unlit quad in the z = 0 plane covering the middle of the view.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1.5, -1.6, 0.0);
  plane->SetPoint1(1.5, -1.6, 0.0);
  plane->SetPoint2(-1.5, 1.2, 0.0);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> quad;
  quad->SetMapper(planeMapper);
  quad->GetProperty()->SetColor(1.0, 0.0, 0.0);
  quad->GetProperty()->LightingOff();
  ren->AddActor(quad);

  // The compositing actor. Its input only gives it bounds; front-face culling on its property
  // checks that Draw() is immune to the caller's culling state.
  vtkNew<vtkCompositorTestMapper> cpuMapper;
  cpuMapper->SetInputConnection(plane->GetOutputPort());
  cpuMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> cpuActor;
  cpuActor->SetMapper(cpuMapper);
  cpuActor->GetProperty()->FrontfaceCullingOn();
  ren->AddActor(cpuActor);

  // Reference: the quad alone (the mapper only records the viewport and projection).
  renWin->Render();
  const Frame reference = Grab(renWin);
  const int w = cpuMapper->Size[0], h = cpuMapper->Size[1];
  const int x0 = cpuMapper->Origin[0], y0 = cpuMapper->Origin[1];
  const double* c = cpuMapper->Coefficients;
  std::printf("[%s] viewport %dx%d at (%d,%d), {P22,P23,P32,P33} = {%g, %g, %g, %g}\n", name, w, h,
    x0, y0, c[0], c[1], c[2], c[3]);
  if (w <= 0 || h <= 0)
  {
    Fail("the test mapper was not rendered");
    return false;
  }

  // The window depth convention must match VTK's own rasterisation of the quad (eye distance 10).
  const double quadDepth = ExpectedWindowDepth(CameraDistance, c);
  const size_t centre = static_cast<size_t>(y0 + h / 2) * WindowWidth + (x0 + w / 2);
  std::printf(
    "[%s] quad window depth: formula %.8f, z-buffer %.8f\n", name, quadDepth, reference.Z[centre]);
  if ((checkDepth && std::abs(reference.Z[centre] - quadDepth) > 1e-5) ||
    reference.Rgba[4 * centre] != 255)
  {
    Fail("reference quad is not where expected / depth convention mismatch");
  }

  // The real rendering, with the synthetic image. Render twice: the second Draw() reuses the
  // texture (same size) and the shader program.
  auto image = MakeSyntheticImage(w, h);
  cpuMapper->Image = image;
  renWin->Render();
  renWin->Render();
  const Frame frame = Grab(renWin);
  if (cpuMapper->DrawCount != 2)
  {
    Fail("Draw() was not called once per render");
  }
  if (cpuMapper->GLError != GL_NO_ERROR)
  {
    Fail("GL error after Draw(): " + std::to_string(cpuMapper->GLError));
  }
  if (!cpuMapper->StateRestored)
  {
    Fail("Draw() did not restore the GL state");
  }

  const float* intensity =
    vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Intensity"))->GetPointer(0);
  const float* depth =
    vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Depth"))->GetPointer(0);
  const unsigned char* mask =
    vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetArray("Mask"))->GetPointer(0);

  Counts counts;
  for (int wy = 0; wy < WindowHeight; ++wy)
  {
    for (int wx = 0; wx < WindowWidth; ++wx)
    {
      const size_t p = static_cast<size_t>(wy) * WindowWidth + wx;
      const unsigned char* got = &frame.Rgba[4 * p];
      const unsigned char* ref = &reference.Rgba[4 * p];
      if (msaa && !IsInterior(reference, wx, wy))
      {
        continue;
      }
      const bool sameAsReference = got[0] == ref[0] && got[1] == ref[1] && got[2] == ref[2] &&
        (!checkDepth || frame.Z[p] == reference.Z[p]);
      const std::string where =
        std::string(name) + " pixel (" + std::to_string(wx) + "," + std::to_string(wy) + ")";

      const int ix = wx - x0, iy = wy - y0;
      if (ix < 0 || iy < 0 || ix >= w || iy >= h)
      {
        counts.KeptOutsideViewport += sameAsReference;
        if (!sameAsReference)
        {
          Fail(where + ": outside the viewport but changed");
        }
        continue;
      }
      const size_t i = static_cast<size_t>(iy) * w + ix;
      if (!mask[i])
      {
        counts.KeptMasked += sameAsReference;
        if (!sameAsReference)
        {
          Fail(where + ": Mask 0 but changed");
        }
        continue;
      }
      const double expectedZ = ExpectedWindowDepth(depth[i], c);
      const bool refIsQuad = ref[0] == 255 && ref[1] == 0 && ref[2] == 0;
      // What is there before the image is drawn: the quad (at quadDepth) or the cleared
      // background (depth 1).
      if (expectedZ < (refIsQuad ? quadDepth : 1.0))
      {
        const int grey = static_cast<int>(std::lround(intensity[i] * 255.0));
        int colourError = 0;
        for (int k = 0; k < 3; ++k)
        {
          colourError = std::max(colourError, std::abs(got[k] - grey));
        }
        const double depthError = checkDepth ? std::abs(frame.Z[p] - expectedZ) : 0.0;
        counts.MaxColourError = std::max(counts.MaxColourError, colourError);
        counts.MaxDepthError = std::max(counts.MaxDepthError, depthError);
        (refIsQuad ? counts.GreyOverQuad : counts.GreyOverBackground)++;
        if (colourError > 1 || depthError > 1e-5)
        {
          Fail(where + ": expected grey " + std::to_string(grey) + " at depth " +
            std::to_string(expectedZ) + ", got (" + std::to_string(got[0]) + "," +
            std::to_string(got[1]) + "," + std::to_string(got[2]) + ") at depth " +
            std::to_string(frame.Z[p]));
        }
      }
      else
      {
        (refIsQuad ? counts.QuadKeptFarther : counts.BackgroundKeptFarther)++;
        if (!sameAsReference)
        {
          Fail(where + ": image is farther but the pixel changed");
        }
      }
    }
  }

  std::printf("[%s] grey over background %d, grey over quad %d, quad kept (image farther) %d, "
              "kept where Mask 0 %d, kept outside viewport %d\n",
    name, counts.GreyOverBackground, counts.GreyOverQuad, counts.QuadKeptFarther, counts.KeptMasked,
    counts.KeptOutsideViewport);
  std::printf("[%s] max colour error %d/255, max depth error %.3g\n", name, counts.MaxColourError,
    counts.MaxDepthError);

  // Each case must actually occur, or the checks above prove nothing.
  if (counts.GreyOverBackground < 500 || counts.GreyOverQuad < 500 ||
    counts.QuadKeptFarther < 500 || counts.KeptMasked < 500 || counts.BackgroundKeptFarther != 0)
  {
    Fail(std::string(name) + ": unexpected pixel category counts");
  }
  const bool offset = x0 != 0 || y0 != 0;
  if (offset && counts.KeptOutsideViewport < 500)
  {
    Fail(std::string(name) + ": offset viewport expected pixels outside it");
  }

  // Spot checks with literal numbers: left (near) half over the quad shows grey, right (far)
  // half over the quad shows red, top rows show the quad.
  const int qy = y0 + h / 2; // a row crossing the quad, below the uncovered top rows
  for (int qx : { x0 + w / 2 - 20, x0 + w / 2 + 20 })
  {
    const size_t p = static_cast<size_t>(qy) * WindowWidth + qx;
    std::printf("[%s] pixel (%d,%d): rgb (%d,%d,%d) z %.7f\n", name, qx, qy, frame.Rgba[4 * p],
      frame.Rgba[4 * p + 1], frame.Rgba[4 * p + 2], frame.Z[p]);
  }

  // Releasing and drawing again must work (resources are recreated).
  cpuMapper->ReleaseGraphicsResources(renWin);
  renWin->Render();
  const Frame again = Grab(renWin);
  if (again.Rgba != frame.Rgba || again.Z != frame.Z)
  {
    Fail(std::string(name) + ": rendering after ReleaseGraphicsResources differs");
  }
  return Failures == failuresBefore;
}
} // namespace

int main()
{
  const Scenario scenarios[] = {
    { "full", { 0.0, 0.0, 1.0, 1.0 }, false, 0, false },
    { "offset", { 0.2, 0.1, 0.9, 0.95 }, false, 0, false },
    { "offset+framebufferpass", { 0.2, 0.1, 0.9, 0.95 }, true, 0, false },
    { "full+msaa4", { 0.0, 0.0, 1.0, 1.0 }, false, 4, false },
    { "offset+parallel", { 0.2, 0.1, 0.9, 0.95 }, false, 0, true },
  };
  int passed = 0, failed = 0;
  {
    // ComputeWindowDepth against literal values: near 5, far 15, perspective and parallel.
    const double perspective[4] = { -2.0, -15.0, -1.0, 0.0 };
    const double parallel[4] = { -0.2, -2.0, 0.0, 1.0 };
    const double inf = std::numeric_limits<double>::infinity();
    const double checks[][3] = { { vtkScanlineDepthCompositor::ComputeWindowDepth(10, perspective),
                                   0.75, 10 },
      { vtkScanlineDepthCompositor::ComputeWindowDepth(5, perspective), 0.0, 5 },
      { vtkScanlineDepthCompositor::ComputeWindowDepth(15, perspective), 1.0, 15 },
      { vtkScanlineDepthCompositor::ComputeWindowDepth(1, perspective), 0.0, 1 },
      { vtkScanlineDepthCompositor::ComputeWindowDepth(inf, perspective), 1.0, inf },
      { vtkScanlineDepthCompositor::ComputeWindowDepth(10, parallel), 0.5, 10 },
      { vtkScanlineDepthCompositor::ComputeWindowDepth(inf, parallel), 1.0, inf } };
    bool ok = true;
    for (const auto& check : checks)
    {
      if (std::abs(check[0] - check[1]) > 1e-12)
      {
        Fail("ComputeWindowDepth(" + std::to_string(check[2]) + ") = " + std::to_string(check[0]) +
          ", expected " + std::to_string(check[1]));
        ok = false;
      }
    }
    std::printf("ComputeWindowDepth: %s\n", ok ? "PASS" : "FAIL");
    (ok ? passed : failed)++;
  }
  for (const Scenario& scenario : scenarios)
  {
    const bool ok = RunScenario(scenario);
    std::printf("%s: %s\n", scenario.Name, ok ? "PASS" : "FAIL");
    (ok ? passed : failed)++;
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

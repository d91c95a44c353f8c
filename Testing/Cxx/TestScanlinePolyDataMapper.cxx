// vtkScanlinePolyDataMapper the way a VTK C++ pipeline uses a mapper: source, mapper, actor with
// a vtkProperty, renderer with a camera and lights. Without a window, RenderImage() gives the
// same image as vtkScanlineShade with the same parameters, bit for bit; the actor's matrix
// moves the object; composite input renders; a frame rendered over the last one, or over
// arrays modified since, equals a fresh one. In a live window (run under xvfb-run) the image
// appears in the frame buffer, depth-composited with an ordinary OpenGL actor.
#include "vtkScanlinePolyDataMapper.h"
#include "vtkScanlineShade.h"

#include "CoreTest.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCompositeDataDisplayAttributes.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <cstring>
#include <iostream>

namespace
{

bool SameArrays(vtkImageData* a, vtkImageData* b)
{
  for (const char* name : { "Intensity", "Depth", "Mask" })
  {
    vtkDataArray* x = a->GetPointData()->GetArray(name);
    vtkDataArray* y = b->GetPointData()->GetArray(name);
    if (!x || !y || x->GetDataSize() != y->GetDataSize() ||
      std::memcmp(
        x->GetVoidPointer(0), y->GetVoidPointer(0), x->GetDataSize() * x->GetDataTypeSize()) != 0)
      return false;
  }
  return true;
}

// Mean column of the covered pixels, and their count.
double MaskCentroidX(vtkImageData* image, int* count)
{
  auto* mask = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetArray("Mask"));
  const int width = image->GetDimensions()[0];
  double sum = 0.0;
  *count = 0;
  for (vtkIdType i = 0; mask && i < mask->GetNumberOfTuples(); ++i)
  {
    if (mask->GetValue(i))
    {
      sum += i % width;
      ++*count;
    }
  }
  return *count ? sum / *count : -1.0;
}
} // namespace

int main(int argc, char* argv[])
{
  const bool live = argc > 1 && std::strcmp(argv[1], "--live") == 0;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);

  vtkNew<vtkScanlinePolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  mapper->SetImageSize(200, 150);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetInterpolationToPhong();
  property->SetAmbient(0.2);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.3);
  property->SetSpecularPower(30.0);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetAmbient(0.5, 0.5, 0.5);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, 0.0, 3.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetClippingRange(1.0, 10.0);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->PositionalOn();
  light->SetConeAngle(180.0);
  light->SetPosition(1.0, 2.0, 3.0);
  light->SetAttenuationValues(0.5, 1.0, 0.0); // the lecture's 1/(K + d), K = 0.5
  renderer->AddLight(light);

  if (!live)
  {
    // The same scene through vtkScanlineShade: identical, bit for bit.
    vtkNew<vtkScanlineShade> shade;
    shade->SetInputConnection(sphere->GetOutputPort());
    shade->SetImageSize(200, 150);
    shade->SetCamera(camera);
    shade->AddLight(light);
    shade->SetAmbient(0.2 * 0.5); // ka * Ia
    shade->SetDiffuse(0.7);
    shade->SetSpecular(0.3);
    shade->SetSpecularPower(30.0);
    for (int interpolation : { VTK_FLAT, VTK_GOURAUD, VTK_PHONG })
    {
      property->SetInterpolation(interpolation);
      shade->SetShadingMode(interpolation);
      shade->Update();
      vtkImageData* image = mapper->RenderImage(renderer, actor);
      CHECK(SameArrays(image, shade->GetOutput()));
      CHECK(image->GetDimensions()[0] == 200 && image->GetDimensions()[1] == 150);
    }

    // The actor's matrix moves the sphere to the right in the image.
    int before, after;
    const double x0 = MaskCentroidX(mapper->RenderImage(renderer, actor), &before);
    actor->SetPosition(0.3, 0.0, 0.0);
    const double x1 = MaskCentroidX(mapper->RenderImage(renderer, actor), &after);
    actor->SetPosition(0.0, 0.0, 0.0);
    CHECK(before > 1000 && std::abs(after - before) < 0.02 * before);
    CHECK(x1 - x0 > 15.0);

    // Back where it was, into the arrays that hold the moved frame: the background that frame
    // left is trusted only while nobody has modified the arrays since.
    CHECK(SameArrays(mapper->RenderImage(renderer, actor), shade->GetOutput()));
    vtkImageData* image = mapper->GetOutputImage();
    auto* intensity = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Intensity"));
    CHECK(intensity && intensity->GetValue(0) == 0.0f);
    if (intensity)
    {
      intensity->SetValue(0, 0.5f); // the bottom-left corner, background in every frame
      intensity->Modified();
    }
    CHECK(SameArrays(mapper->RenderImage(renderer, actor), shade->GetOutput()));

    // No light switched on: a headlight, as vtkRenderer creates one, only while the renderer
    // creates lights automatically (ParaView's views do not, and draw unlit). The filter,
    // which has no renderer, lights a headlight with none switched on.
    {
      vtkNew<vtkScanlineShade> headlit;
      headlit->SetInputConnection(sphere->GetOutputPort());
      headlit->SetImageSize(200, 150);
      headlit->SetCamera(camera);
      headlit->SetAmbient(0.2 * 0.5);
      headlit->SetDiffuse(0.7);
      headlit->SetSpecular(0.3);
      headlit->SetSpecularPower(30.0);
      headlit->Update();
      vtkNew<vtkImageData> none;
      none->DeepCopy(headlit->GetOutput());
      vtkNew<vtkLight> off;
      off->SwitchOff();
      headlit->AddLight(off);
      headlit->Update();
      CHECK(SameArrays(headlit->GetOutput(), none)); // a switched-off light is no light
      light->SwitchOff();
      CHECK(SameArrays(mapper->RenderImage(renderer, actor), none));
      renderer->AutomaticLightCreationOff();
      renderer->RemoveAllLights(); // none at all, as in a ParaView view with its light kit off
      vtkImageData* unlit = mapper->RenderImage(renderer, actor);
      auto* values = vtkFloatArray::SafeDownCast(unlit->GetPointData()->GetArray("Intensity"));
      auto* covered = vtkUnsignedCharArray::SafeDownCast(unlit->GetPointData()->GetArray("Mask"));
      int ambientOnly = 0, coveredPixels = 0;
      for (vtkIdType i = 0; values && covered && i < unlit->GetNumberOfPoints(); ++i)
      {
        coveredPixels += covered->GetValue(i) ? 1 : 0;
        ambientOnly += covered->GetValue(i) && values->GetValue(i) == float(0.2 * 0.5) ? 1 : 0;
      }
      CHECK(coveredPixels > 1000 && ambientOnly == coveredPixels);
      renderer->AutomaticLightCreationOn();
      light->SwitchOn();
      renderer->AddLight(light);
    }

    // Composite input, as ParaView hands mappers.
    vtkNew<vtkMultiBlockDataSet> blocks;
    sphere->Update();
    blocks->SetBlock(0, sphere->GetOutput());
    vtkNew<vtkScanlinePolyDataMapper> compositeMapper;
    compositeMapper->SetInputDataObject(blocks);
    compositeMapper->SetImageSize(200, 150);
    actor->SetMapper(compositeMapper);
    int compositeCount;
    MaskCentroidX(compositeMapper->RenderImage(renderer, actor), &compositeCount);
    CHECK(compositeCount == before);
    const double* bounds = compositeMapper->GetBounds();
    const double* expected = sphere->GetOutput()->GetBounds();
    for (int k = 0; k < 6; ++k)
      CHECK(bounds[k] == expected[k]);

    // Block visibility, as vtkCompositePolyDataMapper2 takes it (ParaView's Blocks panel): a
    // sphere at the root level and one moved right inside a nested multiblock.
    vtkNew<vtkSphereSource> right;
    right->SetThetaResolution(48);
    right->SetPhiResolution(48);
    right->SetCenter(0.9, 0.0, 0.0);
    right->SetRadius(0.3);
    right->Update();
    vtkNew<vtkMultiBlockDataSet> nested;
    nested->SetBlock(0, right->GetOutput());
    blocks->SetBlock(1, nested);
    blocks->Modified();
    vtkNew<vtkImageData> onlyLeft, onlyRight;
    {
      // The references: each sphere alone.
      vtkNew<vtkScanlinePolyDataMapper> single;
      single->SetImageSize(200, 150);
      actor->SetMapper(single);
      single->SetInputDataObject(sphere->GetOutput());
      onlyLeft->DeepCopy(single->RenderImage(renderer, actor));
      single->SetInputDataObject(right->GetOutput());
      onlyRight->DeepCopy(single->RenderImage(renderer, actor));
      actor->SetMapper(compositeMapper);
    }
    int both, leftCount, rightCount;
    MaskCentroidX(compositeMapper->RenderImage(renderer, actor), &both);
    MaskCentroidX(onlyLeft, &leftCount);
    MaskCentroidX(onlyRight, &rightCount);
    CHECK(leftCount > 1000 && rightCount > 500 && both == leftCount + rightCount); // apart
    vtkNew<vtkCompositeDataDisplayAttributes> attributes;
    compositeMapper->SetCompositeDataDisplayAttributes(attributes);
    attributes->SetBlockVisibility(nested, false); // hides its subtree
    CHECK(SameArrays(compositeMapper->RenderImage(renderer, actor), onlyLeft));
    bounds = compositeMapper->GetBounds();
    for (int k = 0; k < 6; ++k)
      CHECK(bounds[k] == expected[k]);             // the hidden block is not bounded
    attributes->SetBlockVisibility(blocks, false); // the root hidden, one leaf shown again
    attributes->SetBlockVisibility(right->GetOutput(), true);
    CHECK(SameArrays(compositeMapper->RenderImage(renderer, actor), onlyRight));
    attributes->RemoveBlockVisibilities(); // a modified attributes object is read again
    int shownAgain;
    MaskCentroidX(compositeMapper->RenderImage(renderer, actor), &shownAgain);
    CHECK(shownAgain == both);
    actor->SetMapper(mapper);

    // The property's face culling: front faces culled show the sphere's far side, farther at
    // the image's centre; both on, back faces only, as vtkOpenGLProperty culls.
    auto centreDepth = [&]()
    {
      vtkImageData* culled = mapper->RenderImage(renderer, actor);
      vtkDataArray* depth = culled->GetPointData()->GetArray("Depth");
      return depth ? depth->GetComponent(75 * 200 + 100, 0) : -1.0;
    };
    const double nearDepth = centreDepth();
    property->FrontfaceCullingOn();
    const double farDepth = centreDepth();
    property->BackfaceCullingOn();
    const double bothDepth = centreDepth();
    property->FrontfaceCullingOff();
    property->BackfaceCullingOff();
    CHECK(nearDepth > 2.0 && nearDepth < 3.0 && farDepth > 3.0 && farDepth < 4.0);
    CHECK(bothDepth == nearDepth);
  }
  else
  {
    // A live window: the sphere's CPU image, and a red cube in front of its right half.
    property->SetInterpolationToPhong();
    vtkNew<vtkCubeSource> cube;
    cube->SetCenter(0.45, 0.0, 0.6);
    cube->SetXLength(0.5);
    cube->SetYLength(0.5);
    cube->SetZLength(0.2);
    vtkNew<vtkPolyDataMapper> cubeMapper;
    cubeMapper->SetInputConnection(cube->GetOutputPort());
    vtkNew<vtkActor> cubeActor;
    cubeActor->SetMapper(cubeMapper);
    cubeActor->GetProperty()->SetColor(1.0, 0.0, 0.0);
    cubeActor->GetProperty()->LightingOff();
    renderer->AddActor(cubeActor);
    vtkNew<vtkRenderWindow> window;
    window->SetSize(200, 150);
    window->SetMultiSamples(0);
    window->AddRenderer(renderer);
    window->Render();
    vtkNew<vtkUnsignedCharArray> pixels;
    window->GetPixelData(0, 0, 199, 149, 0, pixels);
    const unsigned char* rgb = pixels->GetPointer(0);
    vtkImageData* image = mapper->GetOutputImage();
    auto* intensity = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Intensity"));
    auto* mask = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetArray("Mask"));
    CHECK(intensity && mask && image->GetNumberOfPoints() == 200 * 150);
    int grey = 0, greyWrong = 0, red = 0;
    for (vtkIdType i = 0; intensity && mask && i < 200 * 150; ++i)
    {
      const unsigned char* p = &rgb[3 * i];
      if (p[0] > 200 && p[1] < 30 && p[2] < 30)
      {
        ++red;
      }
      else if (mask->GetValue(i))
      {
        ++grey;
        const double expected = 255.0 * intensity->GetValue(i);
        greyWrong += std::abs(p[0] - expected) > 1.0 || p[0] != p[1] || p[1] != p[2];
      }
    }
    std::cout << "live window: " << grey << " grey pixels from the CPU image, " << red
              << " red pixels of the cube in front, " << greyWrong << " wrong\n";
    CHECK(grey > 5000);
    CHECK(red > 1000);
    CHECK(greyWrong == 0);
  }
  return coretest::Finish();
}

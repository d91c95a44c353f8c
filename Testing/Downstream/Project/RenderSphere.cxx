// Renders a sphere with ScanShade from a downstream project and checks the image.
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkScanlineShade.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <iostream>

int main()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  vtkNew<vtkScanlineShade> shade;
  shade->SetInputConnection(sphere->GetOutputPort());
  shade->SetImageSize(100, 100);
  shade->Update();
  auto* mask =
    vtkUnsignedCharArray::SafeDownCast(shade->GetOutput()->GetPointData()->GetArray("Mask"));
  int covered = 0;
  for (vtkIdType i = 0; mask && i < mask->GetNumberOfTuples(); ++i)
    covered += mask->GetValue(i);
  // VTK's reset camera puts the eye at d = (0.5 sqrt(3)) / sin(15 deg) = 3.346 for the 30-degree
  // view, so the sphere of radius 0.5 shows as a disc of radius
  // 50 px * tan(asin(0.5 / d)) / tan(15 deg) = 28.2 px: pi * 28.2^2 = 2497 pixels.
  std::cout << covered << " pixels covered (2497 expected)\n";
  return std::abs(covered - 2497) < 0.02 * 2497 ? 0 : 1;
}

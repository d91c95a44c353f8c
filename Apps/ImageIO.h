// Image files for the command line: the renderer's output written as 8-bit grey PNG or as VTI
// (every array, float), never as a partial file; images read back for comparison.
#pragma once

#include <vtkSmartPointer.h>

#include <string>

class vtkImageData;

namespace scanshade::app
{

/// True when the path ends with the extension (case-insensitive, with the dot: ".png").
bool HasExtension(const std::string& path, const std::string& extension);

/// Writes a vtkScanlineShade output: .png (Intensity, clamped to [0,1], times 255, rounded)
/// or .vti (all arrays). Written to a temporary file beside the target and renamed, so a
/// failure leaves no partial file. Throws RunError.
void WriteImage(vtkImageData* frame, const std::string& path);

/// Intensity as an 8-bit single-component image, as WriteImage puts it in a PNG.
vtkSmartPointer<vtkImageData> ToGrey8(vtkImageData* frame);

/// Reads a .png or .vti image as it is (for bump maps). Throws RunError.
vtkSmartPointer<vtkImageData> ReadImage(const std::string& path);

/// Reads a .png, or a .vti holding an Intensity array (converted with ToGrey8). Throws RunError.
vtkSmartPointer<vtkImageData> ReadGrey8(const std::string& path);

} // namespace scanshade::app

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

/// Writes an image's scalars as a PNG, as WriteImage does (temporary file, rename). Throws
/// UsageError for a name not ending in .png, RunError when it cannot write.
void WritePng(vtkImageData* image, const std::string& path);

/// Intensity as an 8-bit single-component image, as WriteImage puts it in a PNG.
vtkSmartPointer<vtkImageData> ToGrey8(vtkImageData* frame);

/// Reads a .png or .vti image as it is (for bump maps); a PNG is decoded by libpng first, so
/// that a corrupt one is an error, not a crash. Throws RunError.
vtkSmartPointer<vtkImageData> ReadImage(const std::string& path);

/// For compare: an 8-bit PNG as grey or RGB (alpha left out), or a .vti's Intensity array
/// through ToGrey8. Throws RunError.
vtkSmartPointer<vtkImageData> ReadForComparison(const std::string& path);

/// For compare --exact on two .vti files: the file as it is, every array. Throws RunError.
vtkSmartPointer<vtkImageData> ReadVtiForComparison(const std::string& path);

} // namespace scanshade::app

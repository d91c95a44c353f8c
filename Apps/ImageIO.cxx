#include "ImageIO.h"

#include "CommandLine.h"
#include "VtkErrors.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageExtractComponents.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLWriter.h>

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>
#include <vector>

namespace scanshade::app
{
namespace
{

// A temporary name beside path, in the same directory so that the rename is atomic, with the
// extension kept (VTK's writers do not care, people looking do), and short enough for a file
// name (NAME_MAX, 255) however long path's own is.
std::string TemporaryBeside(const std::string& path, const char* extension)
{
  const std::size_t slash = path.rfind('/');
  const std::size_t nameStart = slash == std::string::npos ? 0 : slash + 1;
  return path.substr(0, nameStart) + path.substr(nameStart, 200) + ".partial-" +
    std::to_string(::getpid()) + extension;
}

bool Written(vtkImageWriter* writer)
{
  writer->Write();
  return writer->GetErrorCode() == 0;
}

bool Written(vtkXMLWriter* writer)
{
  return writer->Write() != 0 && writer->GetErrorCode() == 0;
}

// Writes image with a Writer to a temporary file beside path, then renames it to path: a
// failure leaves no file, partial or not.
template <class Writer>
void WriteAtomically(vtkImageData* image, const std::string& path, const char* extension)
{
  const std::string temporary = TemporaryBeside(path, extension);
  vtkNew<Writer> writer;
  writer->SetInputData(image);
  writer->SetFileName(temporary.c_str());
  if (!Written(writer) || std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    throw RunError("cannot write '" + path + "'");
  }
}

// vtkPNGReader crashes on some corrupt files (a bad IDAT checksum, a file cut short) and takes an
// empty file for an empty image. libpng's simplified reader decodes the whole file first, as
// grey (one byte a pixel, whatever the file holds), and says what is wrong.
void CheckPngDecodes(const std::string& path)
{
  // Frees libpng's state (and its open file) on every way out, a bad_alloc included.
  struct Image : png_image
  {
    Image()
      : png_image()
    {
      this->version = PNG_IMAGE_VERSION;
    }
    ~Image() { png_image_free(this); }
  } image;
  auto fail = [&](const std::string& what)
  { return RunError("cannot read '" + path + "' as PNG: " + what); };
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    throw fail(image.message);
  // The command line's own cap on an image's pixels (16384 x 16384, 256 MiB decoded here).
  if (std::uint64_t(image.width) * image.height > std::uint64_t(kMaxImagePixels))
    throw fail(std::to_string(image.width) + "x" + std::to_string(image.height) +
      " is more pixels than 16384x16384");
  image.format = PNG_FORMAT_GRAY;
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr))
    throw fail(image.message);
}

vtkSmartPointer<vtkImageData> ReadPng(const std::string& path)
{
  CheckPngDecodes(path);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  UpdateReader(reader, path);
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  if (!image->GetPointData()->GetScalars())
    throw RunError("cannot read '" + path + "' as PNG");
  return image;
}

vtkSmartPointer<vtkImageData> ReadVti(const std::string& path)
{
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.c_str());
  UpdateReader(reader, path);
  return reader->GetOutput();
}

void RequireReadable(const std::string& path)
{
  if (!std::ifstream(path).good())
    throw RunError("cannot open '" + path + "'");
}

} // namespace

bool HasExtension(const std::string& path, const std::string& extension)
{
  if (path.size() < extension.size())
  {
    return false;
  }
  return std::equal(extension.rbegin(), extension.rend(), path.rbegin(),
    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

vtkSmartPointer<vtkImageData> ToGrey8(vtkImageData* frame)
{
  vtkDataArray* intensity = frame->GetPointData()->GetArray("Intensity");
  if (!intensity)
  {
    throw RunError("the image has no Intensity array");
  }
  auto grey = vtkSmartPointer<vtkImageData>::New();
  grey->SetExtent(frame->GetExtent());
  vtkNew<vtkUnsignedCharArray> values;
  values->SetName("Intensity");
  values->SetNumberOfTuples(intensity->GetNumberOfTuples());
  for (vtkIdType i = 0; i < intensity->GetNumberOfTuples(); ++i)
  {
    // NaN (which lround may not take) as 0: the renderer never writes one, but a .vti may hold
    // anything.
    const double value = intensity->GetComponent(i, 0);
    const double v = std::isnan(value) ? 0.0 : std::min(std::max(value, 0.0), 1.0);
    values->SetValue(i, static_cast<unsigned char>(std::lround(v * 255.0)));
  }
  grey->GetPointData()->SetScalars(values);
  return grey;
}

void WritePng(vtkImageData* image, const std::string& path)
{
  if (!HasExtension(path, ".png"))
  {
    throw UsageError("a PNG file name must end in .png: '" + path + "'");
  }
  WriteAtomically<vtkPNGWriter>(image, path, ".png");
}

void WriteImage(vtkImageData* frame, const std::string& path)
{
  if (HasExtension(path, ".png"))
  {
    WritePng(ToGrey8(frame), path);
    return;
  }
  if (!HasExtension(path, ".vti"))
  {
    throw UsageError("the output must end in .png or .vti: '" + path + "'");
  }
  WriteAtomically<vtkXMLImageDataWriter>(frame, path, ".vti");
}

vtkSmartPointer<vtkImageData> ReadImage(const std::string& path)
{
  RequireReadable(path);
  vtkSmartPointer<vtkImageData> image;
  if (HasExtension(path, ".png"))
    image = ReadPng(path);
  else if (HasExtension(path, ".vti"))
    image = ReadVti(path);
  else
    throw UsageError("images must end in .png or .vti: '" + path + "'");
  if (!image->GetPointData()->GetScalars())
    throw RunError("'" + path + "' holds no scalars");
  return image;
}

vtkSmartPointer<vtkImageData> ReadForComparison(const std::string& path)
{
  if (HasExtension(path, ".vti"))
    return ToGrey8(ReadVtiForComparison(path));
  vtkSmartPointer<vtkImageData> image = ReadImage(path); // a PNG, or the extension's error
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (scalars->GetDataType() != VTK_UNSIGNED_CHAR)
    throw RunError("'" + path + "' is not an 8-bit PNG (compare's grey levels are 0..255)");
  const int components = scalars->GetNumberOfComponents();
  if (components != 2 && components != 4)
    return image;
  // Alpha is left out, as vtkTesting leaves it out of a render window's image.
  vtkNew<vtkImageExtractComponents> colour;
  colour->SetInputData(image);
  if (components == 2)
    colour->SetComponents(0);
  else
    colour->SetComponents(0, 1, 2);
  colour->Update();
  return colour->GetOutput();
}

vtkSmartPointer<vtkImageData> ReadVtiForComparison(const std::string& path)
{
  RequireReadable(path);
  return ReadVti(path);
}

} // namespace scanshade::app

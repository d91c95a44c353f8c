#include "ImageIO.h"

#include "CommandLine.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace scanshade::app
{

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
    const double v = std::min(std::max(intensity->GetComponent(i, 0), 0.0), 1.0);
    values->SetValue(i, static_cast<unsigned char>(std::lround(v * 255.0)));
  }
  grey->GetPointData()->SetScalars(values);
  return grey;
}

void WriteImage(vtkImageData* frame, const std::string& path)
{
  const bool png = HasExtension(path, ".png");
  if (!png && !HasExtension(path, ".vti"))
  {
    throw UsageError("the output must end in .png or .vti: '" + path + "'");
  }
  // The temporary name keeps the extension: VTK's writers do not care, people looking do.
  const std::string temporary =
    path + ".partial-" + std::to_string(::getpid()) + (png ? ".png" : ".vti");
  int errorCode = 0;
  if (png)
  {
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(ToGrey8(frame));
    writer->SetFileName(temporary.c_str());
    writer->Write();
    errorCode = static_cast<int>(writer->GetErrorCode());
  }
  else
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(frame);
    writer->SetFileName(temporary.c_str());
    errorCode = writer->Write() ? static_cast<int>(writer->GetErrorCode()) : 1;
  }
  if (errorCode != 0 || std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    throw RunError("cannot write '" + path + "'");
  }
}

vtkSmartPointer<vtkImageData> ReadImage(const std::string& path)
{
  if (!std::ifstream(path).good())
  {
    throw RunError("cannot open '" + path + "'");
  }
  vtkSmartPointer<vtkImageData> image;
  if (HasExtension(path, ".png"))
  {
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    if (reader->GetErrorCode() != 0)
      throw RunError("cannot read '" + path + "' as PNG");
    image = reader->GetOutput();
  }
  else if (HasExtension(path, ".vti"))
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    if (reader->GetErrorCode() != 0)
      throw RunError("cannot read '" + path + "' as VTI");
    image = reader->GetOutput();
  }
  else
  {
    throw UsageError("images must end in .png or .vti: '" + path + "'");
  }
  if (!image->GetPointData()->GetScalars())
    throw RunError("'" + path + "' holds no scalars");
  return image;
}

vtkSmartPointer<vtkImageData> ReadGrey8(const std::string& path)
{
  if (!std::ifstream(path).good())
  {
    throw RunError("cannot open '" + path + "'");
  }
  if (HasExtension(path, ".png"))
  {
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    if (reader->GetErrorCode() != 0 || !image->GetPointData()->GetScalars())
    {
      throw RunError("cannot read '" + path + "' as PNG");
    }
    return image;
  }
  if (HasExtension(path, ".vti"))
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    if (reader->GetErrorCode() != 0)
    {
      throw RunError("cannot read '" + path + "' as VTI");
    }
    return ToGrey8(reader->GetOutput());
  }
  throw UsageError("images must end in .png or .vti: '" + path + "'");
}

} // namespace scanshade::app

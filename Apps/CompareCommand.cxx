// scanshade compare: a test image against a baseline, as VTK's regression tests compare them.
#include "CommandLine.h"
#include "Commands.h"
#include "ImageIO.h"
#include "VtkErrors.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkImageExtractComponents.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace scanshade::app
{
namespace
{

struct Comparison
{
  bool Comparable = true; // same size
  double Error = 0.0;     // vtkImageDifference's thresholded error, or differing values (exact)
  vtkSmartPointer<vtkImageData> Difference;
};

bool SameExtent(vtkImageData* a, vtkImageData* b)
{
  int ea[6], eb[6];
  a->GetExtent(ea);
  b->GetExtent(eb);
  return (ea[1] - ea[0]) == (eb[1] - eb[0]) && (ea[3] - ea[2]) == (eb[3] - eb[2]) &&
    (ea[5] - ea[4]) == (eb[5] - eb[4]);
}

// Counts differing values of every array the two .vti files share by name, bit for bit.
Comparison CompareRawArrays(const std::string& testPath, const std::string& baselinePath)
{
  vtkNew<vtkXMLImageDataReader> test, baseline;
  test->SetFileName(testPath.c_str());
  baseline->SetFileName(baselinePath.c_str());
  test->Update();
  baseline->Update();
  Comparison result;
  result.Comparable = SameExtent(test->GetOutput(), baseline->GetOutput());
  if (!result.Comparable)
    return result;
  vtkPointData* a = test->GetOutput()->GetPointData();
  vtkPointData* b = baseline->GetOutput()->GetPointData();
  for (int k = 0; k < a->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = a->GetArray(k);
    vtkDataArray* y = x ? b->GetArray(x->GetName()) : nullptr;
    if (!y || x->GetDataType() != y->GetDataType() || x->GetDataSize() != y->GetDataSize())
    {
      result.Error += 1.0;
      continue;
    }
    const int bytes = x->GetDataTypeSize();
    const auto* p = static_cast<const unsigned char*>(x->GetVoidPointer(0));
    const auto* q = static_cast<const unsigned char*>(y->GetVoidPointer(0));
    for (vtkIdType i = 0; i < x->GetDataSize(); ++i)
      result.Error += std::memcmp(p + i * bytes, q + i * bytes, bytes) != 0 ? 1.0 : 0.0;
  }
  return result;
}

struct CompareOptions
{
  double Threshold = 10.0;  // on vtkImageDifference's thresholded error (vtkTesting's default)
  int PixelThreshold = 105; // vtkImageDifference's per-pixel Threshold
  bool AllowShift = true;
  bool Averaging = true;
  bool Exact = false;
};

// A grey image as three equal channels: vtkImageDifference before VTK 9.2 compares RGB images
// only (a grey one gives its failure value, 1000). The errors are those of the grey image in
// 9.2's per-component form: three channels' (d - T)+, summed and divided by 3 * 255, are one
// channel's (d - T)+ / 255, and the shifts and averages compared are chosen by the same sums.
vtkSmartPointer<vtkImageData> AsRgb(vtkImageData* grey)
{
  vtkNew<vtkImageExtractComponents> rgb;
  rgb->SetInputData(grey);
  rgb->SetComponents(0, 0, 0);
  rgb->Update();
  return rgb->GetOutput();
}

Comparison CompareImages(vtkImageData* test, vtkImageData* baseline, const CompareOptions& options)
{
  const bool exact = options.Exact;
  Comparison result;
  result.Comparable = SameExtent(test, baseline) &&
    test->GetNumberOfScalarComponents() == baseline->GetNumberOfScalarComponents();
  if (!result.Comparable)
    return result;
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(AsRgb(test));
  difference->SetImageData(AsRgb(baseline));
  difference->SetThreshold(exact ? 0 : options.PixelThreshold);
  difference->SetAllowShift(!exact && options.AllowShift);
  difference->SetAveraging(!exact && options.Averaging);
  difference->Update();
  result.Difference = difference->GetOutput();
  if (exact)
  {
    vtkDataArray* a = test->GetPointData()->GetScalars();
    vtkDataArray* b = baseline->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
      result.Error += a->GetVariantValue(i) != b->GetVariantValue(i) ? 1.0 : 0.0;
  }
  else
  {
    result.Error = difference->GetThresholdedError();
  }
  return result;
}

// NAME.png, then VTK's alternates NAME_1.png, NAME_2.png, ... while they exist.
std::vector<std::string> Baselines(const std::string& path)
{
  std::vector<std::string> paths{ path };
  const std::size_t dot = path.rfind('.');
  const std::string stem = path.substr(0, dot);
  const std::string extension = dot == std::string::npos ? "" : path.substr(dot);
  for (int k = 1; std::ifstream(stem + "_" + std::to_string(k) + extension).good(); ++k)
    paths.push_back(stem + "_" + std::to_string(k) + extension);
  return paths;
}

} // namespace

void PrintCompareHelp()
{
  std::cout
    << R"(usage: scanshade compare TEST.(png|vti) BASELINE.(png|vti) [--threshold T] [--exact] [--diff OUT.png]

Compares a test image with a baseline (and its alternates BASELINE_1, BASELINE_2, ... as VTK's
regression tests do). By default with vtkImageDifference's semantics: per-pixel threshold 105,
shifts of a pixel and 3x3 averaging allowed; passes when the thresholded error is at most T
(default 10, vtkTesting's). --exact passes only when every value is identical (two .vti files:
every array, bit for bit). Exit status 0 on a match, 1 otherwise, 2 on a usage error.

  --pixel-threshold P   vtkImageDifference's per-pixel threshold (default 105)
  --no-shift            do not allow a one-pixel shift
  --no-averaging        do not compare 3x3 averages
ScanShade's own baselines use --pixel-threshold 2 --no-shift --no-averaging --threshold 0: no
pixel may differ by more than 2 grey levels.
)";
}

int RunCompare(int argc, char** argv)
{
  std::vector<std::string> files;
  CompareOptions options;
  std::string diffPath;
  ArgumentCursor args(argc, argv, 2);
  while (!args.Done())
  {
    const std::string word = args.Next();
    if (word == "--threshold")
      options.Threshold = ParseNumber(args.Value(word), word);
    else if (word == "--pixel-threshold")
      options.PixelThreshold = ParseInteger(args.Value(word), word, 0, 1020);
    else if (word == "--no-shift")
      options.AllowShift = false;
    else if (word == "--no-averaging")
      options.Averaging = false;
    else if (word == "--exact")
      options.Exact = true;
    else if (word == "--diff")
      diffPath = args.Value(word);
    else if (!word.empty() && word[0] == '-')
      throw UsageError("unknown option '" + word + "' (see scanshade compare --help)");
    else
      files.push_back(word);
  }
  if (files.size() != 2)
    throw UsageError("compare needs a test image and a baseline");
  CapturingOutputWindow::Install();
  const bool rawArrays =
    options.Exact && HasExtension(files[0], ".vti") && HasExtension(files[1], ".vti");
  vtkSmartPointer<vtkImageData> test = rawArrays ? nullptr : ReadGrey8(files[0]);

  Comparison best;
  std::string bestPath;
  bool first = true;
  for (const std::string& baseline : Baselines(files[1]))
  {
    if (!std::ifstream(baseline).good())
      throw RunError("cannot open the baseline '" + baseline + "'");
    Comparison c = rawArrays ? CompareRawArrays(files[0], baseline)
                             : CompareImages(test, ReadGrey8(baseline), options);
    if (first || (c.Comparable && (!best.Comparable || c.Error < best.Error)))
    {
      best = c;
      bestPath = baseline;
      first = false;
    }
  }
  const bool pass =
    best.Comparable && (options.Exact ? best.Error == 0.0 : best.Error <= options.Threshold);
  std::ostringstream summary;
  summary << (pass ? "PASS " : "FAIL ") << files[0] << " vs " << bestPath << ": ";
  if (!best.Comparable)
    summary << "the images differ in size";
  else if (options.Exact)
    summary << best.Error << " values differ (exact)";
  else
    summary << "thresholded error " << std::setprecision(4) << best.Error << " (threshold "
            << options.Threshold << ", per pixel " << options.PixelThreshold << ")";
  if (!pass && !diffPath.empty() && best.Difference)
  {
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(best.Difference);
    writer->SetFileName(diffPath.c_str());
    writer->Write();
    summary << "; difference image " << diffPath;
  }
  std::cout << summary.str() << "\n";
  return pass ? 0 : 1;
}

} // namespace scanshade::app

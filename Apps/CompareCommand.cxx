// scanshade compare: a test image against a baseline, as VTK's regression tests compare them.
#include "CommandLine.h"
#include "Commands.h"
#include "ImageIO.h"
#include "VtkErrors.h"

#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkImageExtractComponents.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVariant.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <sys/stat.h>

namespace scanshade::app
{
namespace
{

struct Comparison
{
  std::string Incomparable; // why the two cannot be compared ("differ in size"), or empty
  double Error = 0.0;       // vtkImageDifference's thresholded error, or differing values (exact)
  vtkSmartPointer<vtkImageData> Difference;
  bool Comparable() const { return this->Incomparable.empty(); }
};

bool SameExtent(vtkImageData* a, vtkImageData* b)
{
  int ea[6], eb[6];
  a->GetExtent(ea);
  b->GetExtent(eb);
  return (ea[1] - ea[0]) == (eb[1] - eb[0]) && (ea[3] - ea[2]) == (eb[3] - eb[2]) &&
    (ea[5] - ea[4]) == (eb[5] - eb[4]);
}

// Counts differing values of every array of the two .vti files, bit for bit; an array only one
// of them has counts as one difference. The difference image is 255 where any array differs.
Comparison CompareRawArrays(vtkImageData* test, vtkImageData* baseline)
{
  Comparison result;
  if (!SameExtent(test, baseline))
  {
    result.Incomparable = "the images differ in size";
    return result;
  }
  vtkPointData* a = test->GetPointData();
  vtkPointData* b = baseline->GetPointData();
  const vtkIdType pixels = test->GetNumberOfPoints();
  vtkNew<vtkUnsignedCharArray> marks;
  marks->SetNumberOfTuples(pixels);
  marks->FillValue(0);
  auto differs = [&](vtkAbstractArray* x, vtkAbstractArray* y)
  {
    if (!x || !y || x->GetDataType() != y->GetDataType() ||
      x->GetNumberOfComponents() != y->GetNumberOfComponents() ||
      x->GetNumberOfTuples() != pixels || y->GetNumberOfTuples() != pixels)
    {
      result.Error += 1.0;
      marks->FillValue(255);
      return;
    }
    const int components = x->GetNumberOfComponents();
    // Numbers bit for bit; bits (a vtkBitArray's value size is 0, and its variants are empty)
    // by component, strings by value.
    vtkDataArray* xData = vtkDataArray::SafeDownCast(x);
    vtkDataArray* yData = vtkDataArray::SafeDownCast(y);
    const bool numbers = xData && x->GetDataTypeSize() > 0;
    const std::size_t bytes = std::size_t(x->GetDataTypeSize());
    const auto* p = numbers ? static_cast<const unsigned char*>(x->GetVoidPointer(0)) : nullptr;
    const auto* q = numbers ? static_cast<const unsigned char*>(y->GetVoidPointer(0)) : nullptr;
    for (vtkIdType i = 0; i < pixels * components; ++i)
    {
      const vtkIdType tuple = i / components;
      const int component = int(i % components);
      if (numbers ? std::memcmp(p + i * bytes, q + i * bytes, bytes) != 0
          : xData ? xData->GetComponent(tuple, component) != yData->GetComponent(tuple, component)
                  : x->GetVariantValue(i) != y->GetVariantValue(i))
      {
        result.Error += 1.0;
        marks->SetValue(tuple, 255);
      }
    }
  };
  for (int k = 0; k < a->GetNumberOfArrays(); ++k)
  {
    vtkAbstractArray* x = a->GetAbstractArray(k);
    differs(x, x && x->GetName() ? b->GetAbstractArray(x->GetName()) : nullptr);
  }
  for (int k = 0; k < b->GetNumberOfArrays(); ++k)
  {
    vtkAbstractArray* y = b->GetAbstractArray(k);
    if (!y || !y->GetName() || !a->GetAbstractArray(y->GetName()))
      differs(nullptr, y);
  }
  result.Difference = vtkSmartPointer<vtkImageData>::New();
  result.Difference->SetExtent(test->GetExtent());
  result.Difference->GetPointData()->SetScalars(marks);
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

// A grey image as three equal channels (an RGB one as it is): vtkImageDifference before VTK 9.2
// compares RGB images only (a grey one gives its failure value, 1000). The errors are those of the
// grey image in 9.2's per-component form: three channels' (d - T)+, summed and divided by 3 * 255,
// are one channel's (d - T)+ / 255, and the shifts and averages compared are chosen by the same
// sums.
vtkSmartPointer<vtkImageData> AsRgb(vtkImageData* grey)
{
  if (grey->GetNumberOfScalarComponents() == 3)
    return grey;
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
  if (!SameExtent(test, baseline))
    result.Incomparable = "the images differ in size";
  else if (test->GetNumberOfScalarComponents() != baseline->GetNumberOfScalarComponents())
    result.Incomparable = "one image is grey, the other colour";
  if (!result.Comparable())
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

// Whether two paths name one file (the same inode), or the same path when either does not exist.
bool SameFile(const std::string& a, const std::string& b)
{
  struct stat x, y;
  if (::stat(a.c_str(), &x) != 0 || ::stat(b.c_str(), &y) != 0)
    return a == b;
  return x.st_dev == y.st_dev && x.st_ino == y.st_ino;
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
every array of either file, bit for bit). PNGs are 8-bit grey or colour (alpha is left out).
Exit status 0 on a match, 1 otherwise, 2 on a usage error.

  --diff OUT.png        on a failure, the difference image (two .vti files under --exact: 255
                        where any array differs); never one of the images compared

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
  const std::vector<std::string> baselines = Baselines(files[1]);
  if (!diffPath.empty())
  {
    if (!HasExtension(diffPath, ".png"))
      throw UsageError("--diff must name a .png file: '" + diffPath + "'");
    // The difference image must never replace what is compared.
    if (SameFile(diffPath, files[0]) ||
      std::any_of(baselines.begin(), baselines.end(),
        [&](const std::string& baseline) { return SameFile(diffPath, baseline); }))
      throw UsageError("--diff '" + diffPath + "' would overwrite an image being compared");
  }
  CapturingOutputWindow::Install();
  const bool rawArrays =
    options.Exact && HasExtension(files[0], ".vti") && HasExtension(files[1], ".vti");
  vtkSmartPointer<vtkImageData> test =
    rawArrays ? ReadVtiForComparison(files[0]) : ReadForComparison(files[0]);

  Comparison best;
  std::string bestPath;
  for (const std::string& baseline : baselines)
  {
    Comparison c = rawArrays ? CompareRawArrays(test, ReadVtiForComparison(baseline))
                             : CompareImages(test, ReadForComparison(baseline), options);
    if (bestPath.empty() || (c.Comparable() && (!best.Comparable() || c.Error < best.Error)))
    {
      best = c;
      bestPath = baseline;
    }
  }
  const bool pass =
    best.Comparable() && (options.Exact ? best.Error == 0.0 : best.Error <= options.Threshold);
  std::ostringstream summary;
  summary << (pass ? "PASS " : "FAIL ") << files[0] << " vs " << bestPath << ": ";
  if (!best.Comparable())
    summary << best.Incomparable;
  else if (options.Exact)
    summary << best.Error << " values differ (exact)";
  else
    summary << "thresholded error " << std::setprecision(4) << best.Error << " (threshold "
            << options.Threshold << ", per pixel " << options.PixelThreshold << ")";
  const bool writeDifference = !pass && !diffPath.empty() && best.Difference;
  if (writeDifference)
    summary << "; difference image " << diffPath;
  std::cout << summary.str() << std::endl;
  if (writeDifference)
    WritePng(best.Difference, diffPath); // throws (stderr, status 1) if it cannot
  return pass ? 0 : 1;
}

} // namespace scanshade::app

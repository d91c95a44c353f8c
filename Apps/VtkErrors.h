// VTK reports problems through vtkOutputWindow. The command line installs this window so that
// such a message becomes its single stderr line instead of VTK's multi-line report.
#pragma once

#include <vtkOutputWindow.h>

class vtkAlgorithm;

#include <string>

namespace scanshade::app
{

class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override;
  /// The first error's own words since Clear() ("point 3 has a non-finite coordinate"), or
  /// empty: later errors are usually the executive's report of the same failure.
  const std::string& GetLastError() const { return this->LastError; }
  /// The first warning's own words since Clear() ("Error reading ascii data..."), or empty.
  const std::string& GetLastWarning() const { return this->LastWarning; }
  void Clear()
  {
    this->LastError.clear();
    this->LastWarning.clear();
  }

  /// Installs a capturing window as VTK's output window and returns it.
  static CapturingOutputWindow* Install();

protected:
  CapturingOutputWindow() = default;

private:
  std::string LastError;
  std::string LastWarning;
};

/// Updates a reader of path and throws RunError ("cannot read 'path': what the reader said")
/// if it failed, reported an error, or warned (some readers only warn while they pad what a
/// file lacks), through the installed capturing window.
void UpdateReader(vtkAlgorithm* reader, const std::string& path);

} // namespace scanshade::app

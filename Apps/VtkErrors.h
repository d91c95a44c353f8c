// VTK reports problems through vtkOutputWindow. The command line installs this window so that
// such a message becomes its single stderr line instead of VTK's multi-line report.
#pragma once

#include <vtkOutputWindow.h>

#include <string>

namespace scanshade::app
{

class CapturingOutputWindow : public vtkOutputWindow
{
public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override;
  /// The last error's own words ("point 3 has a non-finite coordinate"), or empty.
  const std::string& GetLastError() const { return this->LastError; }
  /// The last warning's own words ("Error reading ascii data..."), or empty.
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

} // namespace scanshade::app

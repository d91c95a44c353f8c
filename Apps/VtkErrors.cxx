#include "VtkErrors.h"

#include "CommandLine.h"

#include <vtkAlgorithm.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>

namespace scanshade::app
{

vtkStandardNewMacro(CapturingOutputWindow);

void CapturingOutputWindow::DisplayText(const char* text)
{
  const int type = this->GetCurrentMessageType();
  const bool warning = type == vtkOutputWindow::MESSAGE_TYPE_WARNING ||
    type == vtkOutputWindow::MESSAGE_TYPE_GENERIC_WARNING;
  if (!text || (type != vtkOutputWindow::MESSAGE_TYPE_ERROR && !warning))
  {
    return; // debug text is not the user's business here
  }
  // "ERROR: In file.cxx, line N\nvtkClass (0x...): what happened\n\n": keep "what happened",
  // the first line that names its object. The first message since Clear() is kept: what comes
  // after is the executive's "returned failure for request" and its dump of the request.
  std::string& kept = warning ? this->LastWarning : this->LastError;
  if (!kept.empty())
  {
    return;
  }
  const std::string message(text);
  const std::size_t origin = message.find("): ");
  std::size_t begin = origin == std::string::npos ? 0 : origin + 3;
  if (origin == std::string::npos)
  {
    // No object named ("Generic Warning: In file, line N\nwhat happened"): the last line.
    const std::size_t end = message.find_last_not_of("\n ");
    const std::size_t lineStart =
      end == std::string::npos ? std::string::npos : message.rfind('\n', end);
    begin = lineStart == std::string::npos ? 0 : lineStart + 1;
  }
  std::size_t end = message.find('\n', begin);
  kept = message.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  while (!kept.empty() && kept.back() == ' ')
  {
    kept.pop_back();
  }
  // The executive's own report, when the algorithm said nothing itself: its name is all of use.
  const std::size_t failure = kept.find(" returned failure for request");
  if (kept.rfind("Algorithm ", 0) == 0 && failure != std::string::npos)
  {
    const std::string algorithm = kept.substr(10, kept.find_first_of(" (", 10) - 10);
    kept = algorithm + " failed";
  }
}

CapturingOutputWindow* CapturingOutputWindow::Install()
{
  static vtkNew<CapturingOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  return window;
}

void UpdateReader(vtkAlgorithm* reader, const std::string& path)
{
  auto* window = CapturingOutputWindow::SafeDownCast(vtkOutputWindow::GetInstance());
  if (window)
    window->Clear();
  reader->Update();
  // The XML readers report a truncated file only through vtkErrorMacro, the legacy reader a
  // short NORMALS section only as a warning (and pads the array).
  if (window && !window->GetLastError().empty())
    throw RunError("cannot read '" + path + "': " + window->GetLastError());
  if (reader->GetErrorCode() != 0)
    throw RunError("cannot read '" + path + "'");
  if (window && !window->GetLastWarning().empty())
    throw RunError("cannot read '" + path + "': " + window->GetLastWarning());
}

} // namespace scanshade::app

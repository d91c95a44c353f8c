#include "VtkErrors.h"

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
  // "ERROR: In file.cxx, line N\nvtkClass (0x...): what happened\n\n": keep "what happened".
  std::string message(text);
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
  {
    message.pop_back();
  }
  const std::size_t lineStart = message.rfind('\n');
  std::string line = lineStart == std::string::npos ? message : message.substr(lineStart + 1);
  const std::size_t origin = line.find("): ");
  if (origin != std::string::npos)
  {
    line = line.substr(origin + 3);
  }
  (warning ? this->LastWarning : this->LastError) = line;
}

CapturingOutputWindow* CapturingOutputWindow::Install()
{
  static vtkNew<CapturingOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
  return window;
}

} // namespace scanshade::app

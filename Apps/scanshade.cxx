// scanshade: the lecture's flat, Gouraud and Phong shading on the CPU, from the command line.
#include "CommandLine.h"
#include "Commands.h"
#include "VtkErrors.h"

#include <vtkLogger.h>

#include <iostream>
#include <string>

namespace
{

void PrintHelp()
{
  std::cout << R"(usage: scanshade COMMAND [options]

Commands
  render    render a mesh or a built-in source to a PNG or VTI image
  demo      the lecture's comparison: flat, Gouraud and Phong on a coarse and a fine sphere
  compare   compare a test image with a baseline (vtkImageDifference semantics, or --exact)

scanshade COMMAND --help describes a command's options.
)";
}

bool WantsHelp(int argc, char** argv)
{
  for (int i = 2; i < argc; ++i)
  {
    const std::string word = argv[i];
    if (word == "--help" || word == "-h")
      return true;
  }
  return false;
}

} // namespace

int main(int argc, char** argv)
{
  using namespace scanshade::app;
  const std::string command = argc > 1 ? argv[1] : "";
  // VTK's errors reach the user as this program's one line, not as VTK's multi-line logs.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  CapturingOutputWindow::Install();
  try
  {
    if (command.empty())
      throw UsageError("no command: render, demo or compare (see scanshade --help)");
    if (command == "--help" || command == "-h" || command == "help")
      return PrintHelp(), 0;
    if (command == "render")
    {
      if (WantsHelp(argc, argv))
        return PrintRenderHelp(), 0;
      return RunRender(argc, argv);
    }
    if (command == "demo")
    {
      if (WantsHelp(argc, argv))
        return std::cout << "usage: scanshade demo [--output-dir DIR] [--size WxH]\n", 0;
      return RunDemo(argc, argv);
    }
    if (command == "compare")
    {
      if (WantsHelp(argc, argv))
        return PrintCompareHelp(), 0;
      return RunCompare(argc, argv);
    }
    throw UsageError("unknown command '" + command + "' (render, demo or compare)");
  }
  catch (const UsageError& e)
  {
    std::cerr << "scanshade: " << e.what() << "\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "scanshade: " << e.what() << "\n";
    return 1;
  }
}

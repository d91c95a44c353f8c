// The scanshade sub-commands. Each returns the process exit status and throws UsageError or
// RunError for main to report in one line.
#pragma once

namespace scanshade::app
{

int RunRender(int argc, char** argv);
int RunDemo(int argc, char** argv);
int RunCompare(int argc, char** argv);
void PrintRenderHelp();
void PrintCompareHelp();

} // namespace scanshade::app

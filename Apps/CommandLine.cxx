#include "CommandLine.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace scanshade::app
{

double ParseNumber(const std::string& text, const std::string& option)
{
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
  {
    throw UsageError(option + " expects a finite number, got '" + text + "'");
  }
  return value;
}

int ParseInteger(const std::string& text, const std::string& option, int lowest, int highest)
{
  errno = 0;
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || value < lowest ||
    value > highest)
  {
    std::ostringstream message;
    message << option << " expects a whole number from " << lowest << " to " << highest << ", got '"
            << text << "'";
    throw UsageError(message.str());
  }
  return static_cast<int>(value);
}

int ParseNumberList(const std::string& text, const std::string& option, bool allowFourth,
  std::array<double, 4>& values)
{
  std::vector<std::string> parts;
  std::string part;
  std::istringstream stream(text);
  while (std::getline(stream, part, ','))
  {
    parts.push_back(part);
  }
  if (!text.empty() && text.back() == ',')
  {
    parts.emplace_back();
  }
  if (parts.size() != 3 && !(allowFourth && parts.size() == 4))
  {
    throw UsageError(
      option + " expects " + (allowFourth ? "x,y,z or x,y,z,I" : "x,y,z") + ", got '" + text + "'");
  }
  for (std::size_t k = 0; k < parts.size(); ++k)
  {
    values[k] = ParseNumber(parts[k], option);
  }
  return static_cast<int>(parts.size());
}

std::array<int, 2> ParseImageSize(const std::string& text, const std::string& option)
{
  const std::size_t x = text.find('x');
  if (x == std::string::npos)
  {
    throw UsageError(option + " expects WIDTHxHEIGHT, got '" + text + "'");
  }
  const int width = ParseInteger(text.substr(0, x), option + " width", 1, 1 << 20);
  const int height = ParseInteger(text.substr(x + 1), option + " height", 1, 1 << 20);
  if (static_cast<long long>(width) * height > kMaxImagePixels)
  {
    throw UsageError(
      option + " " + text + " is beyond the memory cap of 16384x16384 pixels (25 bytes a pixel)");
  }
  return { width, height };
}

std::string ParseChoice(
  const std::string& text, const std::string& option, const std::vector<std::string>& choices)
{
  std::string list;
  for (const std::string& choice : choices)
  {
    if (text == choice)
    {
      return text;
    }
    list += (list.empty() ? "" : "|") + choice;
  }
  throw UsageError(option + " expects " + list + ", got '" + text + "'");
}

ArgumentCursor::ArgumentCursor(int argc, char** argv, int first)
{
  for (int i = first; i < argc; ++i)
  {
    this->Words.emplace_back(argv[i]);
  }
}

const std::string& ArgumentCursor::Value(const std::string& option)
{
  if (this->Done())
  {
    throw UsageError(option + " needs a value");
  }
  return this->Next();
}

} // namespace scanshade::app

// Argument parsing for the scanshade command line: strict numbers (the whole word, finite), one
// exception type whose message becomes the single line printed on stderr.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace scanshade::app
{

/// A problem with the command line or its input; main prints "scanshade: <what>" and exits 2.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Bad input data or a failure while rendering or writing; main prints it and exits 1.
struct RunError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// The cap on an image's pixels (--size, and images read): 16384 x 16384.
constexpr long long kMaxImagePixels = 16384LL * 16384LL;

double ParseNumber(const std::string& text, const std::string& option);
int ParseInteger(const std::string& text, const std::string& option, int lowest, int highest);
/// "a,b,c" or, when allowFourth, "a,b,c,d"; returns the count parsed (3 or 4).
int ParseNumberList(const std::string& text, const std::string& option, bool allowFourth,
  std::array<double, 4>& values);
/// "WxH", each at least 1, their product within the renderer's pixel cap.
std::array<int, 2> ParseImageSize(const std::string& text, const std::string& option);
/// One of the given words.
std::string ParseChoice(
  const std::string& text, const std::string& option, const std::vector<std::string>& choices);

/// Walks argv: Next() returns the next word, Value(option) the word after an option.
class ArgumentCursor
{
public:
  ArgumentCursor(int argc, char** argv, int first);
  bool Done() const { return this->Index >= this->Words.size(); }
  const std::string& Next() { return this->Words[this->Index++]; }
  const std::string& Value(const std::string& option);

private:
  std::vector<std::string> Words;
  std::size_t Index = 0;
};

} // namespace scanshade::app

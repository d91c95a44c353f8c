#include "MeshIO.h"

#include "CommandLine.h"
#include "ImageIO.h"
#include "VtkErrors.h"

#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtksys/SystemTools.hxx>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <string_view>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace scanshade::app
{
namespace
{

// A file mapped read-only: the PLY walk reads one list count at a time, where a stream's seeks
// would each discard its buffer.
class MappedFile
{
public:
  explicit MappedFile(const std::string& path)
  {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat info;
    if (fd < 0 || ::fstat(fd, &info) != 0)
    {
      if (fd >= 0)
        ::close(fd);
      throw RunError("cannot open '" + path + "'");
    }
    this->Size = std::size_t(info.st_size);
    if (this->Size > 0)
    {
      this->Data = ::mmap(nullptr, this->Size, PROT_READ, MAP_PRIVATE, fd, 0);
    }
    ::close(fd);
    if (this->Data == MAP_FAILED)
    {
      this->Data = nullptr;
      throw RunError("cannot read '" + path + "'");
    }
  }
  ~MappedFile()
  {
    if (this->Data)
      ::munmap(this->Data, this->Size);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view View() const
  {
    return this->Data ? std::string_view(static_cast<const char*>(this->Data), this->Size)
                      : std::string_view();
  }

private:
  void* Data = nullptr;
  std::size_t Size = 0;
};

// vtkPLY reads a line into a 4096-byte buffer, fails on a longer one, and rewrites
// "vertex_index" in it as "vertex_indices" in place: lines of at most 4092 characters keep
// that rewrite inside the buffer.
constexpr std::size_t kMaxPlyLine = 4092;

struct PlyType
{
  const char* Name;
  int Size;
  bool Integer;
  bool Signed;
};
constexpr PlyType kPlyTypes[] = { { "char", 1, true, true }, { "uchar", 1, true, false },
  { "short", 2, true, true }, { "ushort", 2, true, false }, { "int", 4, true, true },
  { "uint", 4, true, false }, { "float", 4, false, true }, { "double", 8, false, true },
  { "int8", 1, true, true }, { "uint8", 1, true, false }, { "int16", 2, true, true },
  { "uint16", 2, true, false }, { "int32", 4, true, true }, { "uint32", 4, true, false },
  { "float32", 4, false, true }, { "float64", 8, false, true } };

const PlyType* FindPlyType(std::string_view name)
{
  for (const PlyType& type : kPlyTypes)
  {
    if (name == type.Name)
      return &type;
  }
  return nullptr;
}

struct PlyProperty
{
  const PlyType* Count = nullptr; // a list's count; null for a scalar
  const PlyType* Item = nullptr;
};

struct PlyElement
{
  std::string Name;
  std::uint64_t Count = 0;
  std::vector<PlyProperty> Properties;
};

enum class PlyFormat
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

// The words of a line, between spaces, tabs and carriage returns (as vtkPLY's get_words and
// vtkOBJReader split them).
void SplitWords(std::string_view line, std::vector<std::string_view>& words)
{
  auto separator = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  words.clear();
  std::size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && separator(line[i]))
      ++i;
    const std::size_t begin = i;
    while (i < line.size() && !separator(line[i]))
      ++i;
    if (i > begin)
      words.push_back(line.substr(begin, i - begin));
  }
}

// Reads lines as vtkPLY's get_words splits them: words between spaces, tabs and carriage returns.
class PlyLines
{
public:
  PlyLines(std::string_view text, const std::string& path)
    : Text(text)
    , Path(path)
  {
  }
  // The next line's words; false at the end. A line counts only with its newline: vtkPLY's
  // getline reports the last line of a file without one as the end of the file.
  bool Next(std::vector<std::string_view>& words)
  {
    const std::size_t end = this->Text.find('\n', this->Offset);
    if (end == std::string_view::npos)
      return false;
    const std::string_view line = this->Text.substr(this->Offset, end - this->Offset);
    ++this->Line;
    if (line.size() > kMaxPlyLine)
      throw this->Error("line " + std::to_string(this->Line) + " is longer than " +
        std::to_string(kMaxPlyLine) + " characters");
    this->Offset = end + 1;
    SplitWords(line, words);
    return true;
  }
  std::size_t Offset = 0; // of the next line
  std::size_t Line = 0;   // of the last line read, from 1
  RunError Error(const std::string& what) const
  {
    return RunError("cannot read '" + this->Path + "' as PLY: " + what);
  }

private:
  std::string_view Text;
  const std::string& Path;
};

// A whole-word count: digits only, at most INT_MAX (vtkPLY keeps counts in an int).
bool ParseCount(std::string_view word, std::uint64_t& count)
{
  if (word.empty() || word.size() > 10)
    return false;
  count = 0;
  for (char c : word)
  {
    if (c < '0' || c > '9')
      return false;
    count = count * 10 + std::uint64_t(c - '0');
  }
  return count <= std::uint64_t(INT_MAX);
}

PlyFormat ReadPlyHeader(PlyLines& lines, std::vector<PlyElement>& elements)
{
  std::vector<std::string_view> words;
  if (!lines.Next(words) || words.size() != 1 || words[0] != "ply")
    throw lines.Error("it does not start with a 'ply' line");
  bool formatGiven = false;
  PlyFormat format = PlyFormat::Ascii;
  for (;;)
  {
    if (!lines.Next(words))
      throw lines.Error("the header has no end_header line");
    const std::string line = std::to_string(lines.Line);
    if (words.empty())
      throw lines.Error("header line " + line + " is empty");
    const std::string_view keyword = words[0];
    if (keyword == "end_header")
      break;
    if (keyword == "comment" || keyword == "obj_info")
      continue;
    if (keyword == "format")
    {
      if (words.size() != 3 ||
        (words[1] != "ascii" && words[1] != "binary_little_endian" &&
          words[1] != "binary_big_endian"))
        throw lines.Error("header line " + line + " is not a known format");
      format = words[1] == "ascii"        ? PlyFormat::Ascii
        : words[1] == "binary_big_endian" ? PlyFormat::BinaryBigEndian
                                          : PlyFormat::BinaryLittleEndian;
      formatGiven = true;
    }
    else if (keyword == "element")
    {
      PlyElement element;
      if (words.size() != 3 || !ParseCount(words[2], element.Count))
        throw lines.Error("header line " + line + " is not 'element NAME COUNT'");
      element.Name = std::string(words[1]);
      elements.push_back(std::move(element));
    }
    else if (keyword == "property")
    {
      if (elements.empty())
        throw lines.Error("header line " + line + " is a property before any element");
      PlyProperty property;
      if (words.size() == 5 && words[1] == "list")
      {
        property.Count = FindPlyType(words[2]);
        property.Item = FindPlyType(words[3]);
        if (!property.Count || !property.Count->Integer || !property.Item)
          throw lines.Error("header line " + line + " is not a list of known types");
      }
      else if (words.size() != 3 || !(property.Item = FindPlyType(words[1])))
        throw lines.Error("header line " + line + " is not a property of a known type");
      elements.back().Properties.push_back(property);
    }
    else
      throw lines.Error("header line " + line + " is not a PLY header line");
  }
  if (!formatGiven)
    throw lines.Error("the header gives no format");
  for (const PlyElement& element : elements)
  {
    // vtkPLY would loop COUNT times over nothing, allocating each time.
    if (element.Count > 0 && element.Properties.empty())
      throw lines.Error("element " + element.Name + " has no properties");
  }
  return format;
}

void CheckPlyAscii(PlyLines& lines, const std::vector<PlyElement>& elements)
{
  std::vector<std::string_view> words;
  for (const PlyElement& element : elements)
  {
    for (std::uint64_t k = 0; k < element.Count; ++k)
    {
      // Built only on a failure: the walk passes every element of the file.
      auto where = [&]()
      {
        return "element " + element.Name + " " + std::to_string(k) + " (line " +
          std::to_string(lines.Line) + ")";
      };
      if (!lines.Next(words))
        throw lines.Error("the file ends before element " + element.Name + " " + std::to_string(k) +
          " of " + std::to_string(element.Count));
      std::size_t word = 0;
      for (const PlyProperty& property : element.Properties)
      {
        std::uint64_t items = 1;
        if (property.Count)
        {
          // vtkPLY takes the count with atoi: only a plain non-negative count is safe.
          if (word >= words.size() || !ParseCount(words[word], items))
            throw lines.Error(where() + " has no list count where one belongs");
          ++word;
        }
        if (words.size() - word < items)
          throw lines.Error(where() + " has too few values");
        word += std::size_t(items);
      }
    }
  }
}

void CheckPlyBinary(std::string_view data, std::size_t offset, bool bigEndian,
  const std::vector<PlyElement>& elements, const std::string& path)
{
  auto error = [&](const std::string& what)
  { return RunError("cannot read '" + path + "' as PLY: " + what); };
  for (const PlyElement& element : elements)
  {
    for (std::uint64_t k = 0; k < element.Count; ++k)
    {
      for (const PlyProperty& property : element.Properties)
      {
        std::uint64_t items = 1;
        if (property.Count)
        {
          const std::size_t size = std::size_t(property.Count->Size);
          if (data.size() - offset < size)
            throw error("the file ends inside element " + element.Name + " " + std::to_string(k));
          unsigned char bytes[4];
          std::memcpy(bytes, data.data() + offset, size);
          offset += size;
          std::uint64_t value = 0;
          for (std::size_t b = 0; b < size; ++b)
            value |= std::uint64_t(bytes[bigEndian ? size - 1 - b : b]) << (8 * b);
          const bool negative = property.Count->Signed && (value >> (8 * size - 1)) != 0;
          // vtkPLY keeps the count in an int: negative or above INT_MAX, it allocates nonsense.
          if (negative || value > std::uint64_t(INT_MAX))
            throw error("element " + element.Name + " " + std::to_string(k) +
              " has a negative or huge list count");
          items = value;
        }
        const std::uint64_t bytes = items * std::uint64_t(property.Item->Size);
        if (data.size() - offset < bytes)
          throw error("the file ends inside element " + element.Name + " " + std::to_string(k));
        offset += std::size_t(bytes);
      }
    }
  }
}

// vtkOBJReader reads a vertex line's numbers with its own parser: "nan", a word or a missing
// coordinate silently become 0. Each v, vn and vt line must hold enough whole, finite numbers.
void CheckObjNumbers(const std::string& path)
{
  const MappedFile file(path);
  const std::string_view text = file.View();
  std::size_t lineNumber = 0;
  std::vector<std::string_view> words;
  for (std::size_t begin = 0; begin < text.size();)
  {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos)
      end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++lineNumber;
    SplitWords(line.substr(0, line.find('#')), words);
    // Only vertex lines: faces' ids are checked by the reader and the renderer.
    if (words.empty() || (words[0] != "v" && words[0] != "vn" && words[0] != "vt"))
      continue;
    const std::size_t needed = words[0] == "vt" ? 1 : 3;
    bool good = words.size() >= needed + 1;
    for (std::size_t w = 1; good && w < words.size(); ++w)
    {
      const std::string word(words[w]);
      char* stop = nullptr;
      const double value = std::strtod(word.c_str(), &stop);
      good = *stop == '\0' && std::isfinite(value);
    }
    if (!good)
      throw RunError("cannot read '" + path + "' as OBJ: line " + std::to_string(lineNumber) +
        " needs " + std::to_string(needed) + " or more finite numbers after '" +
        std::string(words[0]) + "'");
  }
}

template <class Reader>
vtkSmartPointer<vtkPolyData> ReadWith(const std::string& path)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  UpdateReader(reader, path);
  return reader->GetOutput();
}

} // namespace

void CheckPlyStructure(const std::string& path)
{
  const MappedFile file(path);
  const std::string_view data = file.View();
  PlyLines lines(data, path);
  std::vector<PlyElement> elements;
  const PlyFormat format = ReadPlyHeader(lines, elements);
  if (format == PlyFormat::Ascii)
    CheckPlyAscii(lines, elements);
  else
    CheckPlyBinary(data, lines.Offset, format == PlyFormat::BinaryBigEndian, elements, path);
}

void CheckBinaryStlLength(const std::string& path)
{
  if (vtksys::SystemTools::DetectFileType(path.c_str()) == vtksys::SystemTools::FileTypeText)
    return; // VTK reads it as ASCII STL, whose parser reports its own errors
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::uint64_t size = std::uint64_t(in.tellg());
  unsigned char count[4] = {};
  in.seekg(80);
  if (size < 84 || !in.read(reinterpret_cast<char*>(count), 4))
    throw RunError("cannot read '" + path + "' as binary STL: it is shorter than its header");
  const std::uint64_t declared = std::uint64_t(count[0]) | std::uint64_t(count[1]) << 8 |
    std::uint64_t(count[2]) << 16 | std::uint64_t(count[3]) << 24;
  // 80 header bytes, a 32-bit count, 50 bytes a facet. VTK ignores the count, which many
  // writers get wrong (0, 0xffffffff, or one short), and reads whole facets to the end: a file
  // holding fewer facets than it declares lost the rest unnoticed. Only that is refused; a
  // count below what the file holds, or bytes after the last whole facet, are read as VTK reads
  // them.
  const std::uint64_t held = (size - 84) / 50;
  if (declared > held && declared != 0xffffffffu)
    throw RunError("cannot read '" + path + "' as binary STL: it declares " +
      std::to_string(declared) + " facets and holds " + std::to_string(held) +
      ((size - 84) % 50 != 0 ? " and part of another" : ""));
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  struct stat info;
  if (::stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode) || !std::ifstream(path).good())
    throw RunError("cannot open '" + path + "'");
  if (HasExtension(path, ".vtp"))
    return ReadWith<vtkXMLPolyDataReader>(path);
  if (HasExtension(path, ".vtk"))
    return ReadWith<vtkPolyDataReader>(path);
  if (HasExtension(path, ".stl"))
  {
    CheckBinaryStlLength(path);
    return ReadWith<vtkSTLReader>(path);
  }
  if (HasExtension(path, ".ply"))
  {
    CheckPlyStructure(path);
    return ReadWith<vtkPLYReader>(path);
  }
  if (HasExtension(path, ".obj"))
  {
    CheckObjNumbers(path);
    return ReadWith<vtkOBJReader>(path);
  }
  throw UsageError("unknown mesh format '" + path + "' (vtp, vtk, stl, ply or obj)");
}

} // namespace scanshade::app

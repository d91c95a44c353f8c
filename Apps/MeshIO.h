// Mesh files for the command line: read with VTK's readers, after checks of what those readers
// take on trust (a PLY file's counts, a binary STL file's length), so that a truncated or corrupt
// file is one error line and never a crash or a silently shortened mesh.
#pragma once

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace scanshade::app
{

/// Reads a .vtp, .vtk, .stl, .ply or .obj mesh. Throws RunError (UsageError for an unknown
/// extension) with the reader's own words where it has any.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path);

/// Walks a PLY file's header and data as vtkPLY will read them, and throws RunError where it
/// would read past the end (an ASCII file's missing lines or words, a binary file's missing
/// bytes), meet a negative list count, or not understand the header.
void CheckPlyStructure(const std::string& path);

/// For a file VTK's STL reader reads as binary: throws RunError when it holds fewer facets than
/// its header declares (VTK reads the whole facets there are, silently), unless the count is
/// 0xffffffff, a known stand-in for "unknown".
void CheckBinaryStlLength(const std::string& path);

} // namespace scanshade::app

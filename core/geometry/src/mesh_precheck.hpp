#pragma once
// A structural check of a mesh file before assimp reads it. assimp 5.2 trusts the counts in
// OFF and PLY headers: a damaged file can make it abort (an assertion in its triangulation),
// read out of bounds or never finish (a PLY header without `end_header`). These formats are
// checked here against what the file holds; the others are left to assimp and to
// aiProcess_ValidateDataStructure.
#include <string>

namespace solvo::geometry::detail {

/// Throws Error("PATH: what is wrong") when the file cannot be a well-formed mesh of the
/// format its extension names (.off, .ply, .stl); returns quietly otherwise.
void precheck_mesh_file(const std::string& path);

}  // namespace solvo::geometry::detail

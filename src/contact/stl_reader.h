// STL files (binary and ASCII) in and out, as welded indexed meshes.
#pragma once

#include <filesystem>
#include <string>

#include "contact/indexed_mesh.h"

namespace wiresim {

// Reads a binary or ASCII STL. Binary is recognised by its size, 84 + 50 n bytes for the n
// facets its header declares, because binary files may begin with "solid" too; anything else
// beginning with "solid" is parsed as ASCII. Facet normals in the file are ignored (the vertex
// order defines the orientation). Corners are welded with weld_vertices(weld_tolerance).
// Throws std::runtime_error, with the path in the message, for an unreadable file, a truncated
// or oversized binary, a malformed ASCII token (with its line), a non-finite coordinate, an
// ASCII coordinate beyond the float range a binary STL holds, or a file with zero facets.
[[nodiscard]] IndexedMesh read_stl(const std::filesystem::path& path, double weld_tolerance = 0.0);

// Writes mesh as ASCII STL with round-trip exact (17 significant digits) coordinates.
// Throws std::runtime_error naming the path if the file cannot be written.
void write_stl_ascii(const std::filesystem::path& path, const IndexedMesh& mesh,
                     const std::string& solid_name = "wiresim");

// Writes mesh as little-endian binary STL; coordinates are rounded to float as the format
// demands. Throws std::runtime_error naming the path if the file cannot be written.
void write_stl_binary(const std::filesystem::path& path, const IndexedMesh& mesh);

}  // namespace wiresim

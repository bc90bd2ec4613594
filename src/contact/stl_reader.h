// STL files (binary and ASCII) in and out, as welded indexed meshes.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "contact/indexed_mesh.h"

namespace wiresim {

// What an STL file may be: a job names its meshes, and the job may come from someone else.
struct StlLimits {
  std::size_t max_bytes = std::size_t{256} << 20;  // 256 MiB: ~5.4 million binary facets
  std::size_t max_facets = 5'000'000;
};

struct StlFile {
  IndexedMesh mesh;
  std::size_t facets = 0;  // as read, before welding dropped the collapsed ones
};

// Reads a binary or ASCII STL. Only a regular file is read (contact/untrusted_file.h: a FIFO, a
// device or a directory is refused at once), and only within limits. Binary is recognised by its
// size, 84 + 50 n bytes for the n facets its header declares, because binary files may begin
// with "solid" too; anything else beginning with "solid" is parsed as ASCII. Facet normals in
// the file are ignored (the vertex order defines the orientation). Corners are welded with
// weld_vertices(weld_tolerance), which drops facets with two equal corners. Throws
// std::runtime_error, with the path in the message and at most a short excerpt of the file, for
// an unreadable or irregular file, one beyond the limits, a truncated or oversized binary, a
// malformed ASCII token (with its line), a non-finite coordinate or a file with zero facets.
[[nodiscard]] StlFile read_stl_file(const std::filesystem::path& path, double weld_tolerance = 0.0,
                                    const StlLimits& limits = {});

// read_stl_file(path, weld_tolerance).mesh.
[[nodiscard]] IndexedMesh read_stl(const std::filesystem::path& path, double weld_tolerance = 0.0);

// Writes mesh as ASCII STL with round-trip exact (17 significant digits) coordinates.
// Throws std::runtime_error naming the path if the file cannot be written.
void write_stl_ascii(const std::filesystem::path& path, const IndexedMesh& mesh,
                     const std::string& solid_name = "wiresim");

// Writes mesh as little-endian binary STL; coordinates are rounded to float as the format
// demands. Throws std::runtime_error naming the path if the file cannot be written.
void write_stl_binary(const std::filesystem::path& path, const IndexedMesh& mesh);

}  // namespace wiresim

// The layering of wiresim's rooms and a scanner that finds the #include lines breaking it.
// A room may include itself and the rooms before it in rooms(), never one after it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace wiresim::layering {

struct Room {
  std::string folder;  // relative to the source root: "src/beam", "reports"
  std::string name;    // the first component of its include paths: "beam", "reports"
};

// Lowest first: src/beam -> src/contact -> ... -> reports -> render -> src/cli.
const std::vector<Room>& rooms();

struct LayerViolation {
  std::string file;     // relative to the source root, '/' separated
  int line = 0;         // 1-based
  std::string include;  // the included path as written
  std::string room;     // the including file's room folder
  std::string included_room;
};

struct ScanResult {
  std::vector<LayerViolation> violations;  // in file and line order
  std::vector<int> files_per_room;         // .h and .cc files scanned, indexed like rooms()
  int room_includes = 0;                   // #include lines that name a room, allowed or not
};

// Scans every .h and .cc below each room's folder of `source_root` (missing folders count as
// empty). An include names a room when its path's first component is a room's name, in quotes
// or angle brackets; other includes (system, third-party) are ignored, as are lines whose first
// non-blank character is not '#'.
ScanResult scan_includes(const std::filesystem::path& source_root);

// "src/verify/case.cc:3: src/verify includes reports/documents.h (reports is above src/verify)"
std::string describe(const LayerViolation& violation);

}  // namespace wiresim::layering

#include "layering/include_layers.h"

#include <algorithm>
#include <fstream>

namespace wiresim::layering {
namespace {

int room_index(const std::string& name) {
  const std::vector<Room>& all = rooms();
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// The quoted or bracketed name of an `#include` line, or "" for any other line. Hand-parsed:
// GCC 12's <regex> trips -Wmaybe-uninitialized under AddressSanitizer.
std::string included_name(const std::string& line) {
  size_t at = line.find_first_not_of(" \t");
  if (at == std::string::npos || line[at] != '#') return "";
  at = line.find_first_not_of(" \t", at + 1);
  if (at == std::string::npos || line.compare(at, 7, "include") != 0) return "";
  at = line.find_first_not_of(" \t", at + 7);
  if (at == std::string::npos || (line[at] != '<' && line[at] != '"')) return "";
  const size_t end = line.find(line[at] == '<' ? '>' : '"', at + 1);
  if (end == std::string::npos || end == at + 1) return "";
  return line.substr(at + 1, end - at - 1);
}

std::vector<std::filesystem::path> sources_below(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(folder)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
    const std::string extension = entry.path().extension().string();
    if (entry.is_regular_file() && (extension == ".h" || extension == ".cc")) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());  // directory order is not deterministic
  return files;
}

}  // namespace

const std::vector<Room>& rooms() {
  static const std::vector<Room> all = {
      {"src/beam", "beam"},     {"src/contact", "contact"}, {"src/solver", "solver"},
      {"src/robot", "robot"},   {"src/job", "job"},         {"src/sim", "sim"},
      {"src/verify", "verify"}, {"src/sweep", "sweep"},     {"reports", "reports"},
      {"render", "render"},     {"src/cli", "cli"},
  };
  return all;
}

ScanResult scan_includes(const std::filesystem::path& source_root) {
  ScanResult result;
  const std::vector<Room>& all = rooms();
  result.files_per_room.assign(all.size(), 0);
  for (size_t room = 0; room < all.size(); ++room) {
    for (const std::filesystem::path& file : sources_below(source_root / all[room].folder)) {
      ++result.files_per_room[room];
      std::ifstream in(file);
      std::string text;
      int line_number = 0;
      while (std::getline(in, text)) {
        ++line_number;
        const std::string include = included_name(text);
        if (include.empty()) continue;
        const int included = room_index(include.substr(0, include.find('/')));
        if (included < 0 || include.find('/') == std::string::npos) continue;
        ++result.room_includes;
        if (included > static_cast<int>(room)) {
          result.violations.push_back(
              {std::filesystem::relative(file, source_root).generic_string(), line_number, include,
               all[room].folder, all[static_cast<size_t>(included)].folder});
        }
      }
    }
  }
  std::sort(result.violations.begin(), result.violations.end(),
            [](const LayerViolation& a, const LayerViolation& b) {
              return a.file != b.file ? a.file < b.file : a.line < b.line;
            });
  return result;
}

std::string describe(const LayerViolation& v) {
  return v.file + ":" + std::to_string(v.line) + ": " + v.room + " includes " + v.include + " (" +
         v.included_room + " is above " + v.room + ")";
}

}  // namespace wiresim::layering

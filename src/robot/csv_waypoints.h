// Joint waypoints from a CSV file, the plain-text interchange format robot programs export to.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "robot/trajectory.h"

namespace wiresim {

// What a waypoint file may be: a job names it, and the job may come from someone else.
struct CsvLimits {
  std::size_t max_bytes = std::size_t{64} << 20;  // 64 MiB: a million rows of seven joints
  std::size_t max_rows = 1'000'000;
  std::size_t max_columns = 65;  // time and 64 joints
};

struct WaypointTable {
  std::vector<std::string> joint_names;  // From the header; empty when the file has none.
  int header_line = 0;                   // the header's line (1-based), 0 without one ...
  std::vector<int> header_columns;       // ... and where each joint name starts in it
  std::vector<Waypoint> waypoints;
  // Where each value was written, for messages about a value the reader itself cannot judge
  // (units, bounds, the motion it makes): waypoint k's field i (0 = time, 1.. = joints) starts at
  // line lines[k], column columns[k * fields + i] (1-based), fields = 1 + joints.
  std::vector<int> lines;
  std::vector<int> columns;
  [[nodiscard]] int line_of(std::size_t waypoint) const { return lines[waypoint]; }
  [[nodiscard]] int column_of(std::size_t waypoint, std::size_t field) const;
};

// Format: one waypoint per line, "time,q1,...,qn", comma separated, whitespace around fields
// ignored. '#' starts a comment running to the end of the line; blank lines are skipped; CRLF
// line ends and a UTF-8 byte-order mark are accepted. The first data line may be a header whose
// first field is "time" and whose other fields name the joints (matching them to a robot's joints
// is the caller's business). Quoted fields are not supported.
// Numbers are returned exactly as written: no unit conversion (src/job converts once).
// Throws std::runtime_error "source:line:column: message" (1-based, column of the field's first
// character; a field is quoted in at most 40 characters) for a non-numeric or non-finite field
// (a number beyond the range of a double is named so), a header name that is not printable
// UTF-8, a row whose field count differs from the first row, times that do not increase
// strictly, fewer than two columns, more rows or columns than limits allow, or no data rows.
[[nodiscard]] WaypointTable parse_waypoints_csv(std::string_view text, std::string_view source,
                                                const CsvLimits& limits = {});

// Reads the file (a regular file only, at most limits.max_bytes: contact/untrusted_file.h) and
// parses it with the path as source; throws std::runtime_error if the file cannot be read.
[[nodiscard]] WaypointTable read_waypoints_csv(const std::filesystem::path& path,
                                               const CsvLimits& limits = {});

}  // namespace wiresim

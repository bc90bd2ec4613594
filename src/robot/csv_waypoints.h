// Joint waypoints from a CSV file, the plain-text interchange format robot programs export to.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "robot/trajectory.h"

namespace wiresim {

struct WaypointTable {
  std::vector<std::string> joint_names;  // From the header; empty when the file has none.
  std::vector<Waypoint> waypoints;
};

// Format: one waypoint per line, "time,q1,...,qn", comma separated, whitespace around fields
// ignored. '#' starts a comment running to the end of the line; blank lines are skipped; CRLF
// line ends and a UTF-8 byte-order mark are accepted. The first data line may be a header whose
// first field is "time" and whose other fields name the joints. Quoted fields are not supported.
// Numbers are returned exactly as written: no unit conversion (src/job converts once).
// Throws std::runtime_error "source:line:column: message" (1-based, column of the field's first
// character) for a non-numeric or non-finite field, a row whose field count differs from the
// first row, times that do not increase strictly, fewer than two columns, or no data rows.
[[nodiscard]] WaypointTable parse_waypoints_csv(std::string_view text, std::string_view source);

// Reads the file and parses it with the path as source; throws std::runtime_error if the file
// cannot be read.
[[nodiscard]] WaypointTable read_waypoints_csv(const std::filesystem::path& path);

}  // namespace wiresim

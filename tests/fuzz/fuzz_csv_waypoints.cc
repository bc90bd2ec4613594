// libFuzzer target: the bytes as a joint waypoint CSV (parse_waypoints_csv). It must either throw
// std::runtime_error "source:line:column: message" or return a table that keeps its contract:
// at least one row, every row time plus the same number (>= 1) of finite joint values, times
// increasing strictly, and joint names (if any) one per joint column.
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fuzz_support.h"
#include "robot/csv_waypoints.h"

namespace {

constexpr std::string_view kSource = "fuzz.csv";

// "fuzz.csv:LINE:COLUMN: message" with LINE, COLUMN >= 1.
bool names_a_place(std::string_view message) {
  if (message.substr(0, kSource.size()) != kSource) return false;
  std::size_t pos = kSource.size();
  for (int number = 0; number < 2; ++number) {
    if (pos >= message.size() || message[pos] != ':') return false;
    ++pos;
    const std::size_t digits = pos;
    while (pos < message.size() && std::isdigit(static_cast<unsigned char>(message[pos]))) ++pos;
    if (pos == digits || message[digits] == '0') return false;
  }
  return message.substr(pos, 2) == ": " && message.size() > pos + 2;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wiresim;
  WaypointTable table;
  try {
    table = parse_waypoints_csv(fuzz::as_text(data, size), kSource);
  } catch (const std::runtime_error& e) {
    if (!names_a_place(e.what()))
      fuzz::finding(std::string("message without its place: ") + e.what());
    return 0;
  } catch (const std::exception& e) {
    fuzz::finding(std::string("not a std::runtime_error: ") + e.what());
  }
  if (table.waypoints.empty()) fuzz::finding("accepted without a waypoint row");
  const Eigen::Index joints = table.waypoints.front().q.size();
  if (joints < 1) fuzz::finding("accepted a row without joint values");
  if (!table.joint_names.empty() && table.joint_names.size() != static_cast<std::size_t>(joints)) {
    fuzz::finding("joint names and joint columns differ in number");
  }
  for (std::size_t i = 0; i < table.waypoints.size(); ++i) {
    const Waypoint& w = table.waypoints[i];
    if (w.q.size() != joints) fuzz::finding("rows of different widths");
    if (!std::isfinite(w.time) || !w.q.allFinite()) fuzz::finding("a non-finite value accepted");
    if (i > 0 && !(w.time > table.waypoints[i - 1].time)) fuzz::finding("times do not increase");
  }
  return 0;
}

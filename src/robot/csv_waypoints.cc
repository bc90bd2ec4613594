#include "robot/csv_waypoints.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace wiresim {
namespace {

struct Field {
  std::string_view text;
  std::size_t column = 1;  // 1-based.
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::vector<Field> split(std::string_view line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    std::size_t b = start, e = end;
    while (b < e && is_space(line[b])) ++b;
    while (e > b && is_space(line[e - 1])) --e;
    fields.push_back({line.substr(b, e - b), b + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

[[noreturn]] void fail(std::string_view source, std::size_t line, std::size_t column,
                       const std::string& message) {
  std::ostringstream out;
  out << source << ':' << line << ':' << column << ": " << message;
  throw std::runtime_error(out.str());
}

// std::from_chars, which is locale-independent, but also accepting a leading '+'.
bool parse_number(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && ptr == text.data() + text.size() && std::isfinite(value);
}

}  // namespace

WaypointTable parse_waypoints_csv(std::string_view text, std::string_view source) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  WaypointTable table;
  std::size_t num_fields = 0;  // Set by the first non-empty line.
  std::size_t line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t newline = text.find('\n', pos);
    std::string_view line = text.substr(pos, newline == std::string_view::npos
                                                 ? std::string_view::npos
                                                 : newline - pos);
    pos = newline == std::string_view::npos ? text.size() + 1 : newline + 1;
    ++line_number;
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;

    const std::vector<Field> fields = split(line);
    if (num_fields == 0) {
      num_fields = fields.size();
      if (num_fields < 2) {
        fail(source, line_number, 1,
             "expected a time column and at least one joint column, found 1 field");
      }
      double ignored = 0.0;
      if (!parse_number(fields[0].text, ignored)) {
        if (fields[0].text != "time") {
          fail(source, line_number, fields[0].column,
               "header must start with 'time', found '" + std::string(fields[0].text) + "'");
        }
        for (std::size_t i = 1; i < fields.size(); ++i) {
          if (fields[i].text.empty()) fail(source, line_number, fields[i].column, "empty joint name");
          table.joint_names.emplace_back(fields[i].text);
        }
        continue;
      }
    }
    if (fields.size() != num_fields) {
      std::ostringstream out;
      out << "expected " << num_fields << " fields (time and " << num_fields - 1
          << " joints), found " << fields.size();
      fail(source, line_number, 1, out.str());
    }
    Waypoint w;
    w.q.resize(static_cast<Eigen::Index>(num_fields - 1));
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double value = 0.0;
      if (!parse_number(fields[i].text, value)) {
        std::string what = i == 0 ? std::string("time")
                                  : (table.joint_names.empty() ? "joint " + std::to_string(i)
                                                               : table.joint_names[i - 1]);
        fail(source, line_number, fields[i].column,
             "bad number '" + std::string(fields[i].text) + "' in column " +
                 std::to_string(i + 1) + " (" + what + ")");
      }
      if (i == 0) {
        w.time = value;
      } else {
        w.q[static_cast<Eigen::Index>(i - 1)] = value;
      }
    }
    if (!table.waypoints.empty() && !(w.time > table.waypoints.back().time)) {
      std::ostringstream out;
      out << "time " << w.time << " is not after the previous row's " << table.waypoints.back().time
          << " (times must increase strictly)";
      fail(source, line_number, fields[0].column, out.str());
    }
    table.waypoints.push_back(std::move(w));
  }
  if (table.waypoints.empty()) fail(source, line_number, 1, "no waypoint rows");
  return table;
}

WaypointTable read_waypoints_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open waypoint file '" + path.string() + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read waypoint file '" + path.string() + "'");
  return parse_waypoints_csv(buffer.str(), path.string());
}

}  // namespace wiresim

#include "robot/csv_waypoints.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "contact/untrusted_file.h"

namespace wiresim {
namespace {

struct Field {
  std::string_view text;
  std::size_t column = 1;  // 1-based.
};

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

// At most max_fields + 1 fields: a row with more is an error anyway, and a line of a million
// commas must not become a million fields.
std::vector<Field> split(std::string_view line, std::size_t max_fields) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (fields.size() <= max_fields) {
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

enum class Parsed { kOk, kNotANumber, kNotFinite, kOutOfRange };

// std::from_chars, which is locale-independent, but also accepting a leading '+'.
Parsed parse_number(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return Parsed::kNotANumber;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ptr != text.data() + text.size()) return Parsed::kNotANumber;
  if (ec == std::errc::result_out_of_range) return Parsed::kOutOfRange;
  if (ec != std::errc()) return Parsed::kNotANumber;
  return std::isfinite(value) ? Parsed::kOk : Parsed::kNotFinite;
}

}  // namespace

int WaypointTable::column_of(std::size_t waypoint, std::size_t field) const {
  const std::size_t fields =
      waypoints.empty() ? 1 : static_cast<std::size_t>(waypoints[0].q.size()) + 1;
  return columns[waypoint * fields + field];
}

WaypointTable parse_waypoints_csv(std::string_view text, std::string_view source,
                                  const CsvLimits& limits) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  WaypointTable table;
  std::size_t num_fields = 0;  // Set by the first non-empty line.
  std::size_t line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t newline = text.find('\n', pos);
    std::string_view line = text.substr(
        pos, newline == std::string_view::npos ? std::string_view::npos : newline - pos);
    pos = newline == std::string_view::npos ? text.size() + 1 : newline + 1;
    ++line_number;
    line = line.substr(0, line.find('#'));
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;

    const std::vector<Field> fields = split(line, limits.max_columns);
    if (num_fields == 0) {
      num_fields = fields.size();
      if (num_fields < 2) {
        fail(source, line_number, 1,
             "expected a time column and at least one joint column, found 1 field");
      }
      if (num_fields > limits.max_columns) {
        fail(source, line_number, fields[limits.max_columns].column,
             "more than " + std::to_string(limits.max_columns) +
                 " columns (time and the joints), the most a waypoint file may have");
      }
      double ignored = 0.0;
      if (parse_number(fields[0].text, ignored) == Parsed::kNotANumber) {
        if (fields[0].text != "time") {
          fail(source, line_number, fields[0].column,
               "header must start with 'time', found '" + excerpt(fields[0].text) + "'");
        }
        for (std::size_t i = 1; i < fields.size(); ++i) {
          if (fields[i].text.empty())
            fail(source, line_number, fields[i].column, "empty joint name");
          if (!is_printable_text(fields[i].text)) {
            fail(source, line_number, fields[i].column,
                 "joint name '" + excerpt(fields[i].text) +
                     "' is not printable UTF-8 text (control characters or invalid bytes)");
          }
          table.joint_names.emplace_back(fields[i].text);
          table.header_columns.push_back(static_cast<int>(fields[i].column));
        }
        table.header_line = static_cast<int>(line_number);
        continue;
      }
    }
    if (fields.size() != num_fields) {
      std::ostringstream out;
      out << "expected " << num_fields << " fields (time and " << num_fields - 1
          << " joints), found "
          << (fields.size() > limits.max_columns ? "more" : std::to_string(fields.size()));
      fail(source, line_number, 1, out.str());
    }
    if (table.waypoints.size() >= limits.max_rows) {
      fail(source, line_number, 1,
           "more than " + std::to_string(limits.max_rows) +
               " waypoint rows, the most a waypoint file may have");
    }
    Waypoint w;
    w.q.resize(static_cast<Eigen::Index>(num_fields - 1));
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double value = 0.0;
      const Parsed parsed = parse_number(fields[i].text, value);
      if (parsed != Parsed::kOk) {
        const std::string what =
            i == 0 ? std::string("time")
                   : (table.joint_names.empty() ? "joint " + std::to_string(i)
                                                : excerpt(table.joint_names[i - 1]));
        fail(source, line_number, fields[i].column,
             "bad number '" + excerpt(fields[i].text) + "' in column " + std::to_string(i + 1) +
                 " (" + what + ")" +
                 (parsed == Parsed::kOutOfRange ? ": beyond the range of a double" : ""));
      }
      if (i == 0) {
        w.time = value;
      } else {
        w.q[static_cast<Eigen::Index>(i - 1)] = value;
      }
      table.columns.push_back(static_cast<int>(fields[i].column));
    }
    if (!table.waypoints.empty() && !(w.time > table.waypoints.back().time)) {
      std::ostringstream out;
      out << "time " << excerpt(fields[0].text) << " is not after the previous row's "
          << table.waypoints.back().time << " (times must increase strictly)";
      fail(source, line_number, fields[0].column, out.str());
    }
    table.waypoints.push_back(std::move(w));
    table.lines.push_back(static_cast<int>(line_number));
  }
  if (table.waypoints.empty()) fail(source, line_number, 1, "no waypoint rows");
  return table;
}

WaypointTable read_waypoints_csv(const std::filesystem::path& path, const CsvLimits& limits) {
  std::string text;
  try {
    text = read_regular_file(path, limits.max_bytes);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("waypoint file '" + path.string() + "': " + e.what());
  }
  return parse_waypoints_csv(text, path.string(), limits);
}

}  // namespace wiresim

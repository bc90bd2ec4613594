#include "sim/json_writer.h"

#include <cmath>
#include <iterator>

namespace wiresim {

void JsonWriter::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!has_elements_.empty()) {
    if (has_elements_.back()) out_.push_back(',');
    has_elements_.back() = true;
  }
  if (break_pending_) {
    out_.push_back('\n');
    break_pending_ = false;
  }
}

JsonWriter& JsonWriter::open(char bracket) {
  before_value();
  out_.push_back(bracket);
  has_elements_.push_back(false);
  return *this;
}

JsonWriter& JsonWriter::close(char bracket) {
  has_elements_.pop_back();
  if (break_pending_) out_.push_back('\n');
  break_pending_ = false;
  out_.push_back(bracket);
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  value(name);
  out_.push_back(':');
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(double x) {
  if (!std::isfinite(x)) return null();
  before_value();
  fmt::format_to(std::back_inserter(out_), "{}", x);
  return *this;
}

JsonWriter& JsonWriter::value(int x) {
  before_value();
  fmt::format_to(std::back_inserter(out_), "{}", x);
  return *this;
}

JsonWriter& JsonWriter::value(bool x) {
  before_value();
  const std::string_view text = x ? "true" : "false";
  out_.append(text.data(), text.data() + text.size());
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view text) {
  before_value();
  out_.push_back('"');
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out_.push_back('\\');
      out_.push_back(c);
    } else if (byte < 0x20) {
      fmt::format_to(std::back_inserter(out_), "\\u{:04x}", static_cast<unsigned>(byte));
    } else {
      out_.push_back(c);  // UTF-8 passes through
    }
  }
  out_.push_back('"');
  return *this;
}

JsonWriter& JsonWriter::null() {
  before_value();
  const std::string_view text = "null";
  out_.append(text.data(), text.data() + text.size());
  return *this;
}

JsonWriter& JsonWriter::value(const Eigen::Vector3d& v) {
  begin_array();
  value(v.x()).value(v.y()).value(v.z());
  return end_array();
}

JsonWriter& JsonWriter::value(const std::vector<double>& xs) {
  begin_array();
  for (const double x : xs) value(x);
  return end_array();
}

JsonWriter& JsonWriter::line_break() {
  break_pending_ = true;
  return *this;
}

std::string JsonWriter::take() {
  return fmt::to_string(out_);
}

}  // namespace wiresim

#include "job/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include <fmt/format.h>

#include "contact/untrusted_file.h"
#include "job/suggest.h"

namespace wiresim::job_detail {
namespace {

// Plain scalars are untagged ("?"); quoted ones carry the non-specific tag "!". Explicit core
// tags (!!float, !!int) are accepted too.
bool may_be_number(const YAML::Node& node) {
  const std::string& tag = node.Tag();
  return tag == "?" || tag == "tag:yaml.org,2002:float" || tag == "tag:yaml.org,2002:int";
}

enum class NumberText { kNumber, kNotANumber, kTooLarge, kTooSmall, kNotFinite };

// Where the leading digit of a decimal number sits (10^e), from its text alone: how an
// out-of-range number is told apart into too large (1e400) and too small (1e-400).
long long decimal_exponent(std::string_view text) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  long long integer_digits = 0;
  long long leading_fraction_zeros = 0;
  bool nonzero = false;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
    if (text[i] != '0') nonzero = true;
    if (nonzero) ++integer_digits;
  }
  if (i < text.size() && text[i] == '.') {
    for (++i; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
      if (!nonzero && text[i] == '0') ++leading_fraction_zeros;
      if (text[i] != '0') nonzero = true;
    }
  }
  long long exponent = 0;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    std::string_view digits = text.substr(i + 1);
    const bool negative = !digits.empty() && digits.front() == '-';
    if (!digits.empty() && (digits.front() == '-' || digits.front() == '+'))
      digits.remove_prefix(1);
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), exponent);
    if (ec == std::errc::result_out_of_range) exponent = 1'000'000'000;
    if (negative) exponent = -exponent;
  }
  const long long lead = integer_digits > 0 ? integer_digits - 1 : -(leading_fraction_zeros + 1);
  return lead + exponent;
}

NumberText parse_double(std::string_view text, double& out) {
  std::string_view body = text;
  if (!body.empty() && body.front() == '+') body.remove_prefix(1);
  if (body.empty()) return NumberText::kNotANumber;
  // YAML 1.2 core schema spells infinity and not-a-number so; from_chars spells them inf, nan.
  std::string_view unsigned_body = body.front() == '-' ? body.substr(1) : body;
  for (std::string_view word : {".inf", ".Inf", ".INF", ".nan", ".NaN", ".NAN"}) {
    if (unsigned_body == word) return NumberText::kNotFinite;
  }
  const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), out);
  if (ptr != body.data() + body.size()) return NumberText::kNotANumber;
  if (ec == std::errc::result_out_of_range) {
    return decimal_exponent(body) > 0 ? NumberText::kTooLarge : NumberText::kTooSmall;
  }
  if (ec != std::errc()) return NumberText::kNotANumber;
  if (!std::isfinite(out)) return NumberText::kNotFinite;
  return NumberText::kNumber;
}

bool is_number_text(const YAML::Node& node) {
  double ignored = 0.0;
  return node.IsScalar() && may_be_number(node) &&
         parse_double(node.Scalar(), ignored) != NumberText::kNotANumber;
}

bool is_subnormal(double x) {
  return x != 0.0 && std::abs(x) < std::numeric_limits<double>::min();
}

std::string subnormal_message(std::string_view written) {
  return fmt::format(
      "{} is a subnormal number, too close to zero for a physical value (smallest "
      "normal {:g}); write 0 or a physical value",
      written, std::numeric_limits<double>::min());
}

// "1e+07 mm": a bound in the file's unit.
std::string in_unit(double si, const Quantity& q) {
  const double x = si / q.si_per_unit;
  return q.unit.empty() ? fmt::format("{:.6g}", x) : fmt::format("{:.6g} {}", x, q.unit);
}

}  // namespace

YAML::Mark Value::mark() const {
  if (!node.IsDefined() || node.IsNull()) return key_mark;
  const YAML::Mark m = node.Mark();
  return m.is_null() ? key_mark : m;
}

bool Value::is_word(std::string_view word) const {
  return node.IsScalar() && node.Tag() == "?" && node.Scalar() == word;
}

bool Value::is_number() const {
  return is_number_text(node);
}

Value Value::child(std::string_view key, const YAML::Node& child_node,
                   const YAML::Mark& child_key_mark) const {
  std::string child_path = path.empty() ? std::string(key) : path + "." + std::string(key);
  return Value{child_node, std::move(child_path), child_key_mark};
}

Value Value::item(std::size_t index, const YAML::Node& item_node) const {
  YAML::Mark m = item_node.Mark();
  if (m.is_null() || item_node.IsNull()) m = mark();
  return Value{item_node, fmt::format("{}[{}]", path, index), m};
}

Value member_or_self(const Value& v, std::string_view key) {
  if (!v.node.IsMap()) return v;
  const YAML::Node& map = v.node;
  for (const auto& kv : map) {
    if (kv.first.IsScalar() && kv.first.Scalar() == key)
      return v.child(key, kv.second, kv.first.Mark());
  }
  return v;
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Sequence:
      return fmt::format("a sequence of {} item{}", node.size(), node.size() == 1 ? "" : "s");
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar: {
      if (is_number_text(node)) return "the number " + excerpt(node.Scalar());
      if (node.Tag() == "?" && (node.Scalar() == "true" || node.Scalar() == "false")) {
        return "the boolean " + node.Scalar();
      }
      return "a string '" + excerpt(node.Scalar()) + "'";
    }
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

std::string as_written(const Value& value) {
  return value.node.IsScalar() ? excerpt(value.node.Scalar()) : describe(value.node);
}

void report(Diagnostics& diag, const Value& value, std::string message) {
  diag.error(value.mark(), value.path, std::move(message));
}

void report_expected(Diagnostics& diag, const Value& value, std::string_view expected) {
  report(diag, value, fmt::format("expected {}, got {}", expected, describe(value.node)));
}

MapReader::MapReader(Diagnostics& diag, const Value& map,
                     const std::vector<std::string_view>& known)
    : diag_(diag), self_(map) {
  if (!map.node.IsMap()) {
    report_expected(diag_, map, "a mapping");
    return;
  }
  is_map_ = true;
  collect(map.node, false, known, 0);
}

void MapReader::collect(const YAML::Node& node, bool merged,
                        const std::vector<std::string_view>& known, int merge_depth) {
  std::vector<YAML::Node> merges;
  for (const auto& kv : node) {
    const YAML::Node& key = kv.first;
    if (!key.IsScalar()) {
      diag_.error(key.Mark(), self_.path, "a key must be a plain word, got " + describe(key));
      continue;
    }
    const std::string& name = key.Scalar();
    if (!is_printable_text(name)) {
      diag_.error(key.Mark(), self_.path,
                  "key '" + excerpt(name) +
                      "' is not printable UTF-8 text (control characters "
                      "or invalid bytes)");
      continue;
    }
    if (name == "<<" && key.Tag() == "?") {
      merges.push_back(kv.second);
      continue;
    }
    const Value value = self_.child(name, kv.second, key.Mark());
    if (const Value* first = find(name)) {
      if (!merged) {
        diag_.error(key.Mark(), value.path,
                    fmt::format("key '{}' is given twice (first on line {})", excerpt(name),
                                first->key_mark.line + 1));
      }
      continue;
    }
    bool is_known = false;
    for (std::string_view k : known) {
      // "x-*" admits extension keys (a place for YAML anchors), ignored by the loader.
      if (k == name || (k == "x-*" && name.rfind("x-", 0) == 0)) is_known = true;
    }
    if (!is_known) {
      std::vector<std::string_view> words;
      for (std::string_view k : known) {
        if (k != "x-*") words.push_back(k);
      }
      const std::optional<std::string> guess = closest_match(name, words);
      if (guess) suggested_.push_back(*guess);
      diag_.error(
          key.Mark(), value.path,
          guess ? fmt::format("unknown key '{}' (did you mean '{}'?)", excerpt(name), *guess)
                : fmt::format("unknown key '{}'; expected {}", excerpt(name), quoted_list(words)));
      continue;
    }
    entries_.emplace_back(name, value);
  }
  // Merged keys come after the written ones so the written ones win (YAML merge-key rule).
  for (const YAML::Node& m : merges) {
    std::vector<YAML::Node> sources;
    if (m.IsMap()) sources.push_back(m);
    if (m.IsSequence()) {
      for (const YAML::Node& s : m) sources.push_back(s);
    }
    for (const YAML::Node& s : sources) {
      if (!s.IsMap() || merge_depth > 8) {
        diag_.error(m.Mark(), self_.path, "'<<' must merge a mapping or a sequence of mappings");
        continue;
      }
      collect(s, true, known, merge_depth + 1);
    }
  }
}

const Value* MapReader::find(std::string_view key) const {
  for (const auto& [name, value] : entries_) {
    if (name == key) return &value;
  }
  return nullptr;
}

std::optional<Value> MapReader::get(std::string_view key) const {
  if (const Value* v = find(key)) return *v;
  return std::nullopt;
}

std::optional<Value> MapReader::require(std::string_view key) const {
  if (const Value* v = find(key)) return *v;
  const bool typo = std::find(suggested_.begin(), suggested_.end(), key) != suggested_.end();
  if (is_map_ && !typo) {
    const Value missing = self_.child(key, YAML::Node(), self_.mark());
    diag_.error(self_.mark(), missing.path, fmt::format("missing required key '{}'", key));
  }
  return std::nullopt;
}

std::optional<std::string_view> MapReader::one_of(const std::vector<std::string_view>& keys,
                                                  bool required) const {
  std::optional<std::string_view> given;
  for (std::string_view k : keys) {
    const Value* v = find(k);
    if (v == nullptr) continue;
    if (given) {
      report(diag_, *v, fmt::format("give only one of {}", quoted_list(keys)));
      return std::nullopt;
    }
    given = k;
  }
  if (!given && required && is_map_ && !misspelt_any(keys)) {
    diag_.error(self_.mark(), self_.path,
                fmt::format("missing key: give one of {}", quoted_list(keys)));
  }
  return given;
}

bool MapReader::misspelt_any(const std::vector<std::string_view>& keys) const {
  return std::any_of(keys.begin(), keys.end(), [&](std::string_view k) {
    return std::find(suggested_.begin(), suggested_.end(), k) != suggested_.end();
  });
}

std::vector<Value> items(Diagnostics& diag, const Value& value) {
  std::vector<Value> out;
  if (!value.node.IsSequence()) {
    report_expected(diag, value, "a sequence");
    return out;
  }
  for (std::size_t i = 0; i < value.node.size(); ++i) out.push_back(value.item(i, value.node[i]));
  return out;
}

std::optional<double> read_number(Diagnostics& diag, const Value& value) {
  double x = 0.0;
  const NumberText kind = value.node.IsScalar() && may_be_number(value.node)
                              ? parse_double(value.node.Scalar(), x)
                              : NumberText::kNotANumber;
  switch (kind) {
    case NumberText::kNotANumber:
      report_expected(diag, value, "a number");
      return std::nullopt;
    case NumberText::kTooLarge:
      report(diag, value,
             fmt::format("{} is beyond the range of a double (largest {:g})", as_written(value),
                         std::numeric_limits<double>::max()));
      return std::nullopt;
    case NumberText::kTooSmall:
      report(diag, value,
             fmt::format("{} is too close to zero for a double (smallest normal {:g}); write 0 "
                         "or a physical value",
                         as_written(value), std::numeric_limits<double>::min()));
      return std::nullopt;
    case NumberText::kNotFinite:
      report(diag, value, "must be a finite number, got " + as_written(value));
      return std::nullopt;
    case NumberText::kNumber:
      break;
  }
  if (is_subnormal(x)) {
    report(diag, value, subnormal_message(as_written(value)));
    return std::nullopt;
  }
  return x;
}

std::optional<std::string> quantity_problem(double x, std::string_view written, const Quantity& q) {
  if (!std::isfinite(x)) return fmt::format("must be a finite number, got {}", written);
  if (is_subnormal(x)) return subnormal_message(written);
  const double si = x * q.si_per_unit;
  const double magnitude = std::abs(si);
  if (!(magnitude <= q.max_si)) {
    return x < 0.0 ? fmt::format("must be at least -{}, got {}", in_unit(q.max_si, q), written)
                   : fmt::format("must be at most {}, got {}", in_unit(q.max_si, q), written);
  }
  if (si != 0.0 && magnitude < q.min_si) {
    return x > 0.0 ? fmt::format("must be at least {}, got {}", in_unit(q.min_si, q), written)
                   : fmt::format("must be 0 or at least {} in size, got {}", in_unit(q.min_si, q),
                                 written);
  }
  if (is_subnormal(si)) {
    return fmt::format(
        "{} {} is too close to zero once converted to SI; write 0 or a physical "
        "value",
        written, q.unit);
  }
  return std::nullopt;
}

std::optional<double> read_quantity(Diagnostics& diag, const Value& value, const Quantity& q) {
  const auto x = read_number(diag, value);
  if (!x) return std::nullopt;
  if (const auto problem = quantity_problem(*x, as_written(value), q)) {
    report(diag, value, *problem);
    return std::nullopt;
  }
  return *x * q.si_per_unit;
}

std::optional<int> read_int(Diagnostics& diag, const Value& value) {
  if (value.node.IsScalar() && may_be_number(value.node)) {
    std::string_view text = value.node.Scalar();
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    int n = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (ec == std::errc() && ptr == text.data() + text.size()) return n;
    if (ec == std::errc::result_out_of_range) {
      report(diag, value, as_written(value) + " is beyond the range of an integer");
      return std::nullopt;
    }
  }
  report_expected(diag, value, "an integer");
  return std::nullopt;
}

std::optional<bool> read_bool(Diagnostics& diag, const Value& value) {
  // YAML 1.2 core schema: only true/false (yaml-cpp would also take yes/no/on/off; a schema
  // validator reading YAML 1.2 would not, so neither do we).
  if (value.is_word("true") || value.is_word("True") || value.is_word("TRUE")) return true;
  if (value.is_word("false") || value.is_word("False") || value.is_word("FALSE")) return false;
  report_expected(diag, value, "true or false");
  return std::nullopt;
}

std::optional<std::string> read_string(Diagnostics& diag, const Value& value, bool multiline) {
  if (!value.node.IsScalar() || value.node.Scalar().empty()) {
    report_expected(diag, value, "a non-empty string");
    return std::nullopt;
  }
  const std::string& text = value.node.Scalar();
  bool printable = true;
  if (multiline) {
    // Line breaks and tabs are text here; every other control character is not.
    std::string flat = text;
    for (char& c : flat) {
      if (c == '\n' || c == '\t' || c == '\r') c = ' ';
    }
    printable = is_printable_text(flat);
  } else {
    printable = is_printable_text(text);
  }
  if (!printable) {
    report(diag, value,
           fmt::format("'{}' is not printable UTF-8 text: it holds a control character or bytes "
                       "that are not UTF-8 (shown escaped)",
                       excerpt(text)));
    return std::nullopt;
  }
  return text;
}

std::optional<Eigen::VectorXd> read_numbers(Diagnostics& diag, const Value& value, int n,
                                            const Quantity& quantity) {
  if (!value.node.IsSequence() || value.node.size() != static_cast<std::size_t>(n)) {
    report_expected(diag, value, fmt::format("a sequence of {} numbers", n));
    return std::nullopt;
  }
  Eigen::VectorXd out(n);
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    const auto x =
        read_quantity(diag, value.item(static_cast<std::size_t>(i), value.node[i]), quantity);
    if (x) {
      out[i] = *x;
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return out;
}

std::optional<Eigen::Vector3d> read_vec3(Diagnostics& diag, const Value& value,
                                         const Quantity& quantity) {
  const auto v = read_numbers(diag, value, 3, quantity);
  if (!v) return std::nullopt;
  return Eigen::Vector3d(*v);
}

std::optional<std::string> read_choice(Diagnostics& diag, const Value& value,
                                       const std::vector<std::string_view>& choices) {
  if (!value.node.IsScalar()) {
    report_expected(diag, value, "one of " + quoted_list(choices));
    return std::nullopt;
  }
  const std::string& word = value.node.Scalar();
  for (std::string_view c : choices) {
    if (c == word) return word;
  }
  const std::optional<std::string> guess = closest_match(word, choices);
  report(diag, value,
         fmt::format("'{}' is not one of {}{}", excerpt(word), quoted_list(choices),
                     guess ? fmt::format(" (did you mean '{}'?)", *guess) : std::string()));
  return std::nullopt;
}

bool require_positive(Diagnostics& diag, const Value& value, double x) {
  if (x > 0.0) return true;
  report(diag, value, "must be positive, got " + as_written(value));
  return false;
}

bool require_non_negative(Diagnostics& diag, const Value& value, double x) {
  if (x >= 0.0) return true;
  report(diag, value, "must not be negative, got " + as_written(value));
  return false;
}

bool require_in_range(Diagnostics& diag, const Value& value, int x, int lo, int hi) {
  if (x >= lo && x <= hi) return true;
  report(diag, value,
         hi == std::numeric_limits<int>::max()
             ? fmt::format("must be at least {}, got {}", lo, x)
             : fmt::format("must be between {} and {}, got {}", lo, hi, x));
  return false;
}

std::optional<double> positive_number(Diagnostics& diag, const std::optional<Value>& v,
                                      const Quantity& quantity) {
  if (!v) return std::nullopt;
  const auto x = read_number(diag, *v);
  if (!x || !require_positive(diag, *v, *x)) return std::nullopt;
  return read_quantity(diag, *v, quantity);
}

std::optional<double> non_negative_number(Diagnostics& diag, const std::optional<Value>& v,
                                          const Quantity& quantity) {
  if (!v) return std::nullopt;
  const auto x = read_number(diag, *v);
  if (!x || !require_non_negative(diag, *v, *x)) return std::nullopt;
  return read_quantity(diag, *v, quantity);
}

std::optional<int> int_in_range(Diagnostics& diag, const std::optional<Value>& v, int lo, int hi) {
  if (!v) return std::nullopt;
  const auto x = read_int(diag, *v);
  if (!x || !require_in_range(diag, *v, *x, lo, hi)) return std::nullopt;
  return x;
}

}  // namespace wiresim::job_detail

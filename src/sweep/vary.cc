#include "sweep/vary.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace wiresim::sweep {
namespace {

std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find(separator, start);
    parts.emplace_back(text.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return parts;
}

std::string trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return std::string(s);
}

std::string ordinal(std::size_t i) {
  const std::size_t n = i + 1;
  const char* suffix = (n % 10 == 1 && n % 100 != 11)   ? "st"
                       : (n % 10 == 2 && n % 100 != 12) ? "nd"
                       : (n % 10 == 3 && n % 100 != 13) ? "rd"
                                                        : "th";
  return fmt::format("{}{}", n, suffix);
}

}  // namespace

std::string format_number(double x) {
  std::string s = fmt::format("{:.12g}", x);
  if (s == "-0") s = "0";
  return s;
}

VaryArgument parse_vary_argument(std::string_view argument) {
  // The first '=' outside brackets ends the path.
  int depth = 0;
  std::size_t eq = std::string_view::npos;
  for (std::size_t i = 0; i < argument.size(); ++i) {
    if (argument[i] == '[') ++depth;
    if (argument[i] == ']' && depth > 0) --depth;
    if (argument[i] == '=' && depth == 0) {
      eq = i;
      break;
    }
  }
  // An unclosed '[' hides the '=': the path's own message says what is wrong with it.
  if (eq == std::string_view::npos) eq = argument.find('=');
  if (eq == std::string_view::npos) {
    throw VaryError(
        fmt::format("--vary '{}': expected PATH=VALUES, e.g. "
                    "cables[0].length=3.8,4.0,4.2 or cables[0].length=3.6:4.4:9",
                    argument));
  }
  VaryArgument out;
  out.path = parse_key_path(argument.substr(0, eq));
  out.values_text = std::string(argument.substr(eq + 1));
  return out;
}

bool is_range(std::string_view values_text) {
  return std::count(values_text.begin(), values_text.end(), ':') == 2 &&
         values_text.find(',') == std::string_view::npos;
}

std::vector<std::string> parse_values(std::string_view values_text, const std::string& path_text) {
  if (trim(values_text).empty()) {
    throw VaryError(
        fmt::format("--vary {}: no values after '='; give a list (3.8,4.0,4.2) or a "
                    "range start:stop:count (3.6:4.4:9)",
                    path_text));
  }
  if (is_range(values_text)) {
    const std::vector<std::string> parts = split(values_text, ':');
    const auto start = parse_number(trim(parts[0]));
    const auto stop = parse_number(trim(parts[1]));
    const std::string count_text = trim(parts[2]);
    long long count = 0;
    const auto [ptr, ec] =
        std::from_chars(count_text.data(), count_text.data() + count_text.size(), count);
    const bool count_ok =
        !count_text.empty() && ec == std::errc() && ptr == count_text.data() + count_text.size();
    if (!start || !stop) {
      throw VaryError(fmt::format(
          "--vary {}: the range '{}' needs numbers start:stop:count, "
          "got {} '{}'",
          path_text, values_text, !start ? "start" : "stop", trim(!start ? parts[0] : parts[1])));
    }
    if (!count_ok || count < 1) {
      throw VaryError(
          fmt::format("--vary {}: the range '{}' is empty: its count '{}' must be a "
                      "whole number >= 1 (the number of values from {} to {}, both "
                      "included)",
                      path_text, values_text, count_text, parts[0], parts[1]));
    }
    if (count == 1 && *start != *stop) {
      throw VaryError(
          fmt::format("--vary {}: the range '{}' has one value but start {} and stop "
                      "{} differ; a range from start to stop needs a count >= 2",
                      path_text, values_text, trim(parts[0]), trim(parts[1])));
    }
    if (static_cast<unsigned long long>(count) > kMaxVariants) {
      throw VaryError(
          fmt::format("--vary {}: the range '{}' has {} values, more than a sweep "
                      "runs ({})",
                      path_text, values_text, count, kMaxVariants));
    }
    std::vector<std::string> values;
    for (long long i = 0; i < count; ++i) {
      const double x = i == count - 1
                           ? *stop
                           : *start + (*stop - *start) * static_cast<double>(i) /
                                          static_cast<double>(count == 1 ? 1 : count - 1);
      values.push_back(format_number(x));
    }
    return values;
  }
  std::vector<std::string> values = split(values_text, ',');
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = trim(values[i]);
    if (values[i].empty()) {
      throw VaryError(fmt::format("--vary {}: the {} value of '{}' is empty", path_text, ordinal(i),
                                  values_text));
    }
    for (char c : values[i]) {
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
        throw VaryError(fmt::format("--vary {}: the {} value contains a control character",
                                    path_text, ordinal(i)));
      }
    }
  }
  return values;
}

Vary check_vary(const YAML::Node& root, const VaryArgument& argument, const std::string& job_file) {
  const ResolvedKey key = resolve_key_path(root, argument.path, job_file);
  const std::string& path = argument.path.text;
  const auto fail = [&](const std::string& why) {
    const YAML::Mark m = key.node.Mark();
    SourceMark where{job_file, m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1,
                     key.indexed_path};
    throw KeyPathError(fmt::format("--vary {}: {}", path, why), where);
  };
  Vary vary;
  vary.path = path;
  vary.indexed_path = key.indexed_path;
  if (key.node.IsSequence()) {
    fail(fmt::format("{} is {}; --vary sets one value: vary an item, e.g. {}[0]", key.indexed_path,
                     describe_node(key.node), path));
  }
  if (key.node.IsMap()) {
    fail(fmt::format("{} is {}; --vary sets one value: vary one of its keys, e.g. {}.{}",
                     key.indexed_path, describe_node(key.node), path,
                     key.node.begin()->first.Scalar()));
  }
  if (!key.node.IsScalar()) {
    fail(fmt::format("{} is {}; --vary changes a value the job writes (write one first)",
                     key.indexed_path, describe_node(key.node)));
  }
  vary.type = scalar_type(key.node);
  vary.job_value = key.node.Scalar();
  const bool range = is_range(argument.values_text);
  if (range && vary.type != ScalarType::kNumber) {
    fail(fmt::format("a range needs a number, but {} is {}; give a list of values instead",
                     key.indexed_path, describe_node(key.node)));
  }
  try {
    vary.values = parse_values(argument.values_text, path);
  } catch (const VaryError& e) {
    fail(std::string(e.what()).substr(fmt::format("--vary {}: ", path).size()));
  }
  for (std::size_t i = 0; i < vary.values.size(); ++i) {
    const std::string& v = vary.values[i];
    if (vary.type == ScalarType::kNumber && !parse_number(v)) {
      fail(fmt::format("{} is {}, so its values must be numbers; '{}' is not a number",
                       key.indexed_path, describe_node(key.node), v));
    }
    if (vary.type == ScalarType::kBool && !is_bool_word(v)) {
      fail(fmt::format("{} is {}, so its values must be true or false; got '{}'", key.indexed_path,
                       describe_node(key.node), v));
    }
  }
  return vary;
}

std::vector<Variant> make_variants(const std::vector<Vary>& varies, bool zip) {
  for (std::size_t i = 0; i < varies.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (varies[i].indexed_path == varies[j].indexed_path) {
        throw VaryError(fmt::format("--vary {} and --vary {} both set {}; give each key once",
                                    varies[j].path, varies[i].path, varies[i].indexed_path));
      }
    }
  }
  std::vector<Variant> variants;
  if (varies.empty()) return variants;
  std::size_t count = 1;
  if (zip) {
    count = varies.front().values.size();
    for (const Vary& v : varies) {
      if (v.values.size() != count) {
        throw VaryError(
            fmt::format("--zip pairs the values, but --vary {} has {} and --vary {} "
                        "has {}; give every --vary as many values",
                        varies.front().path, count, v.path, v.values.size()));
      }
    }
  } else {
    for (const Vary& v : varies) {
      count *= v.values.size();
      if (count > kMaxVariants) {
        throw VaryError(
            fmt::format("the grid of the --vary arguments has more than {} variants; "
                        "vary fewer keys or values",
                        kMaxVariants));
      }
    }
  }
  const int width = count > 1000 ? 4 : 3;
  for (std::size_t k = 0; k < count; ++k) {
    Variant variant;
    variant.id = fmt::format("v{:0{}}", k, width);
    std::size_t rest = k;
    std::vector<std::string> values(varies.size());
    for (std::size_t i = varies.size(); i-- > 0;) {
      const std::size_t n = varies[i].values.size();
      values[i] = varies[i].values[zip ? k : rest % n];
      if (!zip) rest /= n;
    }
    variant.values = std::move(values);
    variants.push_back(std::move(variant));
  }
  return variants;
}

}  // namespace wiresim::sweep

// What a YAML scalar of a job is, as the job reader reads it: a number, a boolean or text.
#pragma once

#include <optional>
#include <string_view>

#include <yaml-cpp/yaml.h>

namespace wiresim::sweep {

enum class ScalarType { kNumber, kBool, kText };

// A plain (unquoted, untagged) scalar that reads as a finite number is a number, `true` and
// `false` (also True, TRUE, …) are booleans; anything else, quoted scalars included, is text.
[[nodiscard]] ScalarType scalar_type(const YAML::Node& scalar);

// The finite number the whole text spells (decimal, optional sign and exponent), else nullopt.
[[nodiscard]] std::optional<double> parse_number(std::string_view text);

// Whether the text is a YAML boolean the job reader accepts.
[[nodiscard]] bool is_bool_word(std::string_view text);

}  // namespace wiresim::sweep

#include "sweep/scalar_type.h"

#include <charconv>
#include <cmath>

namespace wiresim::sweep {

std::optional<double> parse_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return std::nullopt;
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(x)) {
    return std::nullopt;
  }
  // from_chars reads "inf" and "nan" as words; they are not finite and fail above.
  return x;
}

bool is_bool_word(std::string_view text) {
  for (std::string_view word : {"true", "True", "TRUE", "false", "False", "FALSE"}) {
    if (text == word) return true;
  }
  return false;
}

ScalarType scalar_type(const YAML::Node& scalar) {
  if (!scalar.IsScalar() || scalar.Tag() != "?") return ScalarType::kText;
  if (parse_number(scalar.Scalar())) return ScalarType::kNumber;
  if (is_bool_word(scalar.Scalar())) return ScalarType::kBool;
  return ScalarType::kText;
}

}  // namespace wiresim::sweep

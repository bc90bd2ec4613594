// The `--vary PATH=VALUES` arguments of `wiresim sweep`: the values (a list or a range), their
// check against the job's value at PATH, and the variants they make (a grid or, with `--zip`,
// the values taken pairwise). docs/sweeps.md.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "sweep/key_path.h"
#include "sweep/scalar_type.h"

namespace wiresim::sweep {

// A bad --vary argument (syntax, values, or values that do not fit the job): exit 2. what() names
// the argument's path.
class VaryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One --vary argument as written: the key path and the text after '='.
struct VaryArgument {
  KeyPath path;
  std::string values_text;
};

// Splits "PATH=VALUES" at its first '=' after the path (a selection `[name=x]` has '=' inside
// brackets) and parses the path. Throws VaryError or KeyPathError.
[[nodiscard]] VaryArgument parse_vary_argument(std::string_view argument);

// VALUES: a list "3.8,4.0,4.2" (items as written, not empty) or a range "start:stop:count"
// (count values from start to stop inclusive, evenly spaced, written with 12 significant
// digits; count >= 2, or 1 when start == stop). Throws VaryError naming path_text.
[[nodiscard]] std::vector<std::string> parse_values(std::string_view values_text,
                                                    const std::string& path_text);

// A number written with 12 significant digits, as range values are, so that 3.6 + 0.1 k reads
// 3.7, not 3.7000000000000002.
[[nodiscard]] std::string format_number(double x);

// Whether the text is a range (two ':' and no ',').
[[nodiscard]] bool is_range(std::string_view values_text);

// A varied key, checked against the job: where it is, what the job has there, the values.
struct Vary {
  std::string path;          // as the user wrote it
  std::string indexed_path;  // selections replaced by indexes (cables[0].attachments[1].s)
  ScalarType type = ScalarType::kText;  // of the job's value
  std::string job_value;                // the job's value, as written
  std::vector<std::string> values;
};

// Resolves the argument in the job's tree and checks its values: the node must be a scalar
// (a list or mapping is named with its items, e.g. "vary position[0]"); a number takes only
// numbers, a boolean only booleans, a range needs a number; text (`auto`, `10d`) takes anything.
// Throws KeyPathError (a path that is not there, with what is) or VaryError (values).
[[nodiscard]] Vary check_vary(const YAML::Node& root, const VaryArgument& argument,
                              const std::string& job_file);

// One variant: its id (v000, v001, … in grid order) and one value per Vary.
struct Variant {
  std::string id;
  std::vector<std::string> values;
};

// The most variants a sweep makes; more is a mistake in the arguments (exit 2).
inline constexpr std::size_t kMaxVariants = 10000;

// Every combination, the first --vary changing slowest (row-major), or with zip the i-th value of
// each (all lists of one length). Throws VaryError for two --vary of one key, lists of different
// lengths with zip, or more than kMaxVariants variants.
[[nodiscard]] std::vector<Variant> make_variants(const std::vector<Vary>& varies, bool zip);

}  // namespace wiresim::sweep

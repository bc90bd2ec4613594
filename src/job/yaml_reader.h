// Typed, position-aware access to a yaml-cpp node tree. Every reader reports what is wrong with
// a value (wrong type, out of range) to Diagnostics and returns nullopt, so parsing continues and
// collects all independent problems.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "job/bounds.h"
#include "job/diagnostics.h"

namespace wiresim::job_detail {

// A node with its key path ("cables[0].radius") and the mark of its key. yaml-cpp gives an
// empty value ("radius:") the mark of the next token, so messages about it use the key's mark.
struct Value {
  Value(const YAML::Node& node_in, std::string path_in, YAML::Mark key_mark_in)
      : node(node_in), path(std::move(path_in)), key_mark(key_mark_in) {}
  Value(const Value& other) = default;
  // YAML::Node's operator= writes into the node it refers to (it would edit the document);
  // a Value rebinds instead.
  Value& operator=(const Value& other) {
    node.reset(other.node);
    path = other.path;
    key_mark = other.key_mark;
    return *this;
  }
  ~Value() = default;

  YAML::Node node;
  std::string path;
  YAML::Mark key_mark;

  [[nodiscard]] YAML::Mark mark() const;
  [[nodiscard]] bool is_null() const { return node.IsNull(); }
  [[nodiscard]] bool is_scalar() const { return node.IsScalar(); }
  // A plain (unquoted, untagged) scalar equal to word: keywords such as `world`, `auto`.
  [[nodiscard]] bool is_word(std::string_view word) const;
  // A scalar written as a number (finite or not, in the range of a double or not): one that
  // read_number reports as a bad number rather than as "expected a number".
  [[nodiscard]] bool is_number() const;
  [[nodiscard]] Value child(std::string_view key, const YAML::Node& node,
                            const YAML::Mark& key_mark) const;
  [[nodiscard]] Value item(std::size_t index, const YAML::Node& node) const;
};

// The value under key in the mapping v when it is written there, else v itself: where to point
// a message about a key that may have been left to its default (e.g. a duplicate default name).
[[nodiscard]] Value member_or_self(const Value& v, std::string_view key);

// "a string 'abc'", "a sequence", "a mapping", "an empty value": for "expected X, got Y".
// Scalars are quoted in at most 40 characters with non-printables escaped (excerpt()).
[[nodiscard]] std::string describe(const YAML::Node& node);

// The scalar as written, for a message: at most 40 characters, non-printables escaped.
[[nodiscard]] std::string as_written(const Value& value);

void report(Diagnostics& diag, const Value& value, std::string message);
void report_expected(Diagnostics& diag, const Value& value, std::string_view expected);

// The keys of one mapping. The constructor reports a value that is not a mapping, keys that are
// not in `known` (suggesting the nearest known key), and keys given twice. A `<<` key merges
// the mapping (or sequence of mappings) it refers to; keys written here win.
class MapReader {
 public:
  MapReader(Diagnostics& diag, const Value& map, const std::vector<std::string_view>& known);

  [[nodiscard]] bool is_map() const { return is_map_; }
  [[nodiscard]] const Value& self() const { return self_; }
  [[nodiscard]] bool has(std::string_view key) const { return find(key) != nullptr; }
  [[nodiscard]] std::optional<Value> get(std::string_view key) const;
  // Reports "missing required key" at the mapping when absent, unless a misspelt key already
  // suggested it (one mistake, one message).
  [[nodiscard]] std::optional<Value> require(std::string_view key) const;
  // Reports when more than one of keys is given (at the second) and, if required, when none is.
  // Returns the key given, if exactly one is.
  [[nodiscard]] std::optional<std::string_view> one_of(const std::vector<std::string_view>& keys,
                                                       bool required) const;
  // Whether an unknown key here was reported as a typo of one of keys.
  [[nodiscard]] bool misspelt_any(const std::vector<std::string_view>& keys) const;

 private:
  [[nodiscard]] const Value* find(std::string_view key) const;
  void collect(const YAML::Node& node, bool merged, const std::vector<std::string_view>& known,
               int merge_depth);

  Diagnostics& diag_;
  Value self_;
  bool is_map_ = false;
  std::vector<std::pair<std::string, Value>> entries_;
  std::vector<std::string> suggested_;  // known keys offered for a typo
};

// The items of a sequence (empty, with a report, if the value is not one).
[[nodiscard]] std::vector<Value> items(Diagnostics& diag, const Value& value);

// A finite number that is zero or normal (a subnormal such as 4.9e-324 is never a physical value
// and would poison every product it enters). A number beyond the range of a double (1e400) is
// reported as such, not as text.
[[nodiscard]] std::optional<double> read_number(Diagnostics& diag, const Value& value);
// read_number converted to SI with quantity.si_per_unit and checked against its bounds
// (job/bounds.h): |x| <= max_si, a non-zero |x| >= min_si, and normal after the conversion.
[[nodiscard]] std::optional<double> read_quantity(Diagnostics& diag, const Value& value,
                                                  const Quantity& quantity);
// What is wrong with a number x (as written, spelt `written` for the message) as a quantity,
// or nullopt when it is fine: the checks of read_quantity, for numbers read elsewhere (CSV files).
[[nodiscard]] std::optional<std::string> quantity_problem(double x, std::string_view written,
                                                          const Quantity& quantity);
[[nodiscard]] std::optional<int> read_int(Diagnostics& diag, const Value& value);
[[nodiscard]] std::optional<bool> read_bool(Diagnostics& diag, const Value& value);
// A non-empty string of valid UTF-8 without control characters (a name, a file name); with
// multiline, tabs and line breaks are allowed too (free text such as a description).
[[nodiscard]] std::optional<std::string> read_string(Diagnostics& diag, const Value& value,
                                                     bool multiline = false);
// A sequence of exactly n quantities, in SI.
[[nodiscard]] std::optional<Eigen::VectorXd> read_numbers(Diagnostics& diag, const Value& value,
                                                          int n, const Quantity& quantity);
[[nodiscard]] std::optional<Eigen::Vector3d> read_vec3(Diagnostics& diag, const Value& value,
                                                       const Quantity& quantity);
// One of the words in choices; suggests the nearest for a typo.
[[nodiscard]] std::optional<std::string> read_choice(Diagnostics& diag, const Value& value,
                                                     const std::vector<std::string_view>& choices);

// Range checks on a value already read; report "must be ..., got <as written>" and return ok.
bool require_positive(Diagnostics& diag, const Value& value, double x);
bool require_non_negative(Diagnostics& diag, const Value& value, double x);
bool require_in_range(Diagnostics& diag, const Value& value, int x, int lo, int hi);

// A quantity read, sign-checked and bounds-checked in one go, in SI: nullopt if absent or bad.
[[nodiscard]] std::optional<double> positive_number(Diagnostics& diag,
                                                    const std::optional<Value>& v,
                                                    const Quantity& quantity);
[[nodiscard]] std::optional<double> non_negative_number(Diagnostics& diag,
                                                        const std::optional<Value>& v,
                                                        const Quantity& quantity);
[[nodiscard]] std::optional<int> int_in_range(Diagnostics& diag, const std::optional<Value>& v,
                                              int lo, int hi);

}  // namespace wiresim::job_detail

// Resource limits checked on the raw YAML event stream before any node tree is built, so a
// hostile or broken file (billion laughs, absurd nesting, a huge file) is rejected quickly and
// in bounded memory.
#pragma once

#include <cstddef>
#include <string_view>

#include "job/diagnostics.h"

namespace wiresim::job_detail {

struct YamlLimits {
  std::size_t max_bytes = 4u << 20;  // a job file is hand-written; long trajectories go to CSV
  int max_depth = 32;                // nesting of mappings and sequences
  int max_aliases = 256;             // uses of *name
  // Nodes that aliases add on top of the written ones, counting each alias as the size of the
  // subtree it stands for: the measure of what an expansion would cost.
  std::size_t max_alias_nodes = 100'000;
};

// Returns true if the text may be loaded. Otherwise adds one diagnostic (a YAML syntax error at
// the parser's position, or the limit that was hit at the offending token) and returns false.
// Also rejects more than one YAML document and aliases to a node that contains them.
[[nodiscard]] bool check_yaml_limits(std::string_view text, Diagnostics& diag,
                                     const YamlLimits& limits = {});

// Returns true if the text holds no raw NUL byte. Otherwise adds one diagnostic at the first
// NUL's line and column, naming it, with the key path of the value it stands in when the rest
// of the file parses (YAML forbids the byte, and yaml-cpp would misreport it), and returns false.
[[nodiscard]] bool check_no_nul(std::string_view text, Diagnostics& diag);

}  // namespace wiresim::job_detail

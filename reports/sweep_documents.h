// The documents of `wiresim sweep` (docs/sweeps.md): sweep.json (schema "wiresim.sweep/1"),
// sweep.csv (one row per variant), junit.xml (one test case per variant and limit, plus the
// variant's run) and index.html (the table of every variant and, for one or two varied keys, a
// plot or heat map of the worst margin as inline SVG; one self-contained file).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "sweep/sweep_result.h"

namespace wiresim::reports {

[[nodiscard]] nlohmann::json sweep_json(const sweep::SweepResult& result);
[[nodiscard]] std::string sweep_csv(const sweep::SweepResult& result);
[[nodiscard]] std::string sweep_junit_xml(const sweep::SweepResult& result);
[[nodiscard]] std::string sweep_index_html(const sweep::SweepResult& result);

// The plot index.html shows: an SVG heat map of the worst margin over two varied keys (a grid),
// a curve over one key, or "" (more keys, or no margin at all).
[[nodiscard]] std::string sweep_margin_svg(const sweep::SweepResult& result);

}  // namespace wiresim::reports

// Pieces of the HTML report shared by its sections: escaping, base64 and the plots as images.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wiresim::reports {

using Points = std::vector<std::pair<double, double>>;

[[nodiscard]] std::string xml_escape(const std::string& text);
[[nodiscard]] std::string base64(const std::string& bytes);

// One plot of the report: a series against time (or arc length) with the limit, via cairo, and
// the baseline run's curve beneath it when there is one. "" without any points.
[[nodiscard]] std::string svg_plot(const std::string& title, const std::string& unit,
                                   const Points& points, const std::optional<double>& limit,
                                   const std::string& x_label = "time [s]",
                                   const Points& baseline = {},
                                   const std::optional<double>& lower_limit = std::nullopt);

}  // namespace wiresim::reports

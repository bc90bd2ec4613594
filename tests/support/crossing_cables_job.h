// Two straight, weightless cables clamped at both ends that cross at right angles: 'lower' along
// x at z = 0 (radius 10 mm), 'upper' along y over x = 1.3 m (radius 20 mm), lowered by its clamps
// from z = 0.1 m at t = 0 to z = `final_height_m` at t = 1 s in four steps. Their clearance is
// z(t) - 0.03 m exactly, at s = 1.3 m on 'lower' and s = 0.5 m on 'upper'; below z = 0.03 m they
// overlap. `limits` is appended as the job's last lines.
#pragma once

#include <string>

#include <fmt/format.h>

namespace wiresim::test_support {

inline std::string crossing_cables_job(double final_height_m, const std::string& limits = "",
                                       const std::string& upper_limits = "") {
  return fmt::format(R"(name: crossing cables
cables:
  - name: lower
    length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    elements: 7
    attachments:
      - {{name: a0, position: [0, 0, 0], tangent: [1, 0, 0]}}
      - {{name: a1, position: [2, 0, 0], tangent: [1, 0, 0]}}
  - name: upper
    length: 2
    radius: 0.02
    youngs_modulus: 1.0e9
    elements: 6
    attachments:
      - {{name: b0, path: [{{time: 0, position: [1.3, -0.5, 0.1], tangent: [0, 1, 0]}},
                         {{time: 1, position: [1.3, -0.5, {0}], tangent: [0, 1, 0]}}]}}
      - {{name: b1, path: [{{time: 0, position: [1.3, 1.5, 0.1], tangent: [0, 1, 0]}},
                         {{time: 1, position: [1.3, 1.5, {0}], tangent: [0, 1, 0]}}]}}
{2}trajectory: {{steps: 4, duration: 1}}
solver: {{init_steps: 2, weight_steps: 2}}
render: {{enabled: false}}
{1})",
                     final_height_m, limits, upper_limits);
}

// The upper cable's height at motion time t (its clamps move linearly).
inline double crossing_height_m(double final_height_m, double time_s) {
  return 0.1 + (final_height_m - 0.1) * time_s;
}

}  // namespace wiresim::test_support

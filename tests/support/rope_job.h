// A rope of 1.2 m hung between two points 1 m apart: a run takes a fraction of a second, and the
// force on its clamps (more the shorter the rope: 8 N at about 1.13 m) is what a limit on it
// decides. The sweep, optimize and index tests vary its length and that limit.
#pragma once

#include <string>

namespace wiresim::test_support {

// The rope job with `max_clamp_force_N` as its only limit; `header` opens the file (its name,
// and for instance bodies it lies on).
inline std::string rope_job(int max_clamp_force_N, const std::string& header = "name: rope\n") {
  return header + R"(cables:
  - name: rope
    length: 1.2
    radius: 0.005
    axial_stiffness: 1.0e7
    bending_stiffness: 1.0e-4
    weight_per_length: 10
    elements: 16
    attachments:
      - {name: a, position: [0, 0, 0]}
      - {name: b, position: [1, 0, 0]}
solver: {init_steps: 10, weight_steps: 10}
limits: {max_clamp_force: )" +
         std::to_string(max_clamp_force_N) + "}\n";
}

}  // namespace wiresim::test_support

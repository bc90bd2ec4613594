// A small job whose results.json has every kind of entry the format knows: a robot (joint
// values), two cables (one with a clamp in the middle: three reactions), contact with a sphere
// from the mounting on, a pin and clamps. It runs in well under a second; the results tests
// corrupt its file one way at a time.
#pragma once

#include <stdexcept>
#include <string>

namespace wiresim::test_support {

inline const char* kTwoCableJob = R"(name: two cables on an arm
units: {angle: deg, length: mm}
robot:
  joints:
    - {name: J1, d: 500, limits: [-90, 90], max_speed: 90}
    - {name: J2, type: prismatic, a: 300, alpha: 90, limits: [0, 500]}
bodies:
  - {name: floor, plane: {normal: [0, 0, 1]}}
  - {name: arm, link: 1, capsule: {p0: [0, 0, -400], p1: [0, 0, 0], radius: 60}}
  - {name: ball, sphere: {center: [860, 260, 440], radius: 60}}
trajectory:
  waypoints:
    - {time: 0, joints: [0, 100]}
    - {time: 2, joints: [45, 200]}
  steps: 8
  max_joint_increment: 10
cables:
  - name: hose
    length: 2000
    radius: 10
    youngs_modulus: 1.0e9
    weight_per_length: 5
    elements: 8
    attachments:
      - {name: pin, link: 1, position: [0, -80, -200]}
      - {name: tool, link: 2, position: [0, 0, 100], tangent: [0, 0, 1]}
    contact: {bodies: [arm, floor]}
  - name: tether
    length: 1000
    radius: 5
    youngs_modulus: 1.0e9
    weight_per_length: 2
    elements: 10
    attachments:
      - {name: a, position: [1000, 0, 500]}
      - {name: b, s: 600, position: [1000, 500, 500]}
      - {name: c, s: 1000, position: [1400, 500, 500], tangent: [1, 0, 0]}
    contact: {bodies: [ball]}
solver: {init_steps: 4, weight_steps: 2}
render: {width: 64, height: 48, every: 4}
)";

// `text` with its only occurrence of `from` replaced by `to` (a variant of a job or a file);
// throws when `from` does not occur exactly once, so a variant cannot silently be the original.
inline std::string replaced(const std::string& text, const std::string& from,
                            const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
    throw std::logic_error("replaced: '" + from + "' does not occur exactly once");
  }
  return text.substr(0, at) + to + text.substr(at + from.size());
}

}  // namespace wiresim::test_support

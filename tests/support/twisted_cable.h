// A synthetic run of one twisted cable, built by hand (not solved) so the downstream code can be
// checked against numbers known in advance: a 2 m cable of 4 elements (nodes every 0.5 m) held
// by `base` (clamp, s = 0), `mid` (pin, s = 1) and `tool` (swivel, s = 2); three motion steps at
// t = 0, 0.5, 1 s.
//   twist rate   0.1 (k + 1) rad/m everywhere at step k, except -4 rad/m at step 1, s = 0.625 m
//                (between base and mid): the worst |twist rate|
//   torque       0.02 x the rate, except 0.5 N m at step 2, s = 1.5 m (between mid and tool)
//   twist angle  0.3 (k + 1) s rad: end to end 0.6 (k + 1) rad
//   shear stress 1e6 (k + 1) Pa, stress_max 2e6 Pa; straight (no bending), no contact
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include "job/job.h"
#include "sim/run.h"

namespace wiresim::test_support {

inline constexpr double kWorstTwistRate = 4.0;    // rad/m, step 1 (t = 0.5 s), s = 0.625 m
inline constexpr double kWorstTorque = 0.5;       // N m, step 2 (t = 1 s), s = 1.5 m
inline constexpr double kReactionTorque = 0.125;  // N m at base, every step

inline Job twisted_cable_job() {
  Job job;
  job.name = "twist";
  job.path = "twist.yaml";
  job.trajectory.step_count = 2;
  CableSpec c;
  c.name = "rope";
  c.length_m = 2.0;
  c.elements = 4;
  c.radius_m = 0.01;
  c.youngs_modulus_Pa = 1.0e8;
  const struct {
    const char* name;
    AttachmentKind kind;
    double s;
  } held[] = {{"base", AttachmentKind::kClamp, 0.0},
              {"mid", AttachmentKind::kPin, 1.0},
              {"tool", AttachmentKind::kSwivel, 2.0}};
  for (const auto& h : held) {
    AttachmentSpec a;
    a.name = h.name;
    a.kind = h.kind;
    a.s_m = h.s;
    a.p_L = Eigen::Vector3d(h.s, 0.0, 0.0);
    if (h.kind != AttachmentKind::kPin) a.tangent_L = Eigen::Vector3d::UnitX();
    c.attachments.push_back(a);
  }
  job.cables.push_back(c);
  return job;
}

inline RunResult twisted_cable_run() {
  RunResult run;
  for (int k = 0; k < 3; ++k) {
    StepResult step;
    step.index = k;
    step.time_s = 0.5 * k;
    step.phase = Phase::kMotion;
    step.phase_progress = 1.0;
    CableStepResult c;
    for (int i = 0; i <= 4; ++i) {
      c.nodes_W.emplace_back(0.5 * i, 0.0, 0.0);
      c.tangents_W.emplace_back(1.0, 0.0, 0.0);
    }
    for (const char* name : {"base", "mid", "tool"}) {
      ReactionResult r;
      r.attachment = name;
      r.force_N = Eigen::Vector3d(0.0, 0.0, 1.0 + k);
      if (std::string(name) == "base") {
        r.torque_Nm = kReactionTorque;
        r.moment_Nm = Eigen::Vector3d(kReactionTorque, 0.0, 0.0);
      }
      c.reactions.push_back(r);
    }
    for (int j = 0; j <= 16; ++j) {
      SectionSample s;
      s.s_m = 0.125 * j;
      s.bend_radius_m = std::numeric_limits<double>::infinity();
      s.twist_rate_radpm = (k == 1 && j == 5) ? -kWorstTwistRate : 0.1 * (k + 1);
      s.torque_Nm = (k == 2 && j == 12) ? kWorstTorque : 0.02 * s.twist_rate_radpm;
      s.twist_angle_rad = 0.3 * (k + 1) * s.s_m;
      s.stress_shear_Pa = 1.0e6 * (k + 1);
      s.stress_max_Pa = 2.0e6;
      c.sections.push_back(s);
    }
    c.iterations = 3;
    step.cables.push_back(c);
    step.iterations = 3;
    run.steps.push_back(step);
  }
  run.summary.ok = true;
  run.summary.steps = 3;
  run.summary.motion_steps = 2;
  return run;
}

}  // namespace wiresim::test_support

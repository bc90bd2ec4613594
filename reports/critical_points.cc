#include "reports/critical_points.h"

#include <cmath>

#include <fmt/format.h>

namespace wiresim::reports {
namespace {

// Where a path parameter of the step's phase lies, in the words of that phase.
std::string at(Phase phase, double tau) {
  switch (phase) {
    case Phase::kWeight:
      return fmt::format("load {:.1f} %", 100.0 * tau);
    case Phase::kMotion:
      return fmt::format("t = {:.4f} s", tau);
    case Phase::kInit:
      break;
  }
  return fmt::format("mounting {:.1f} %", 100.0 * tau);
}

std::string step_at(const CriticalPoint& p) {
  return p.phase == Phase::kMotion
             ? fmt::format("step {} ({}, t = {:.3f} s", p.step, phase_name(p.phase), p.time_s)
             : fmt::format("step {} ({}, {}", p.step, phase_name(p.phase), at(p.phase, p.progress));
}

std::string name(const Job& job, int cable) {
  return cable >= 0 && static_cast<size_t>(cable) < job.cables.size() ? job.cables[cable].name
                                                                      : "?";
}

}  // namespace

CriticalPoints critical_points(const RunResult& result) {
  CriticalPoints points;
  for (const StepResult& step : result.steps) {
    for (size_t c = 0; c < step.cables.size(); ++c) {
      const CableStepResult& cable = step.cables[c];
      CriticalPoint p;
      p.step = step.index;
      p.phase = step.phase;
      p.time_s = step.time_s;
      p.progress = step.phase_progress;
      p.cable = static_cast<int>(c);
      if (points.first_indefinite.step < 0 && cable.indefinite_iterations > 0) {
        p.from = p.to = std::nan("");
        points.first_indefinite = p;
      }
      if (cable.bifurcations > 0) {
        p.from = cable.bifurcation_from;
        p.to = cable.bifurcation_to;
        points.bifurcations.push_back(p);
      }
    }
  }
  return points;
}

std::string describe_critical_points(const RunResult& result, const Job& job) {
  const CriticalPoints points = critical_points(result);
  if (points.first_indefinite.step < 0 && points.bifurcations.empty()) return "";
  std::string text;
  if (points.first_indefinite.step >= 0) {
    const CriticalPoint& p = points.first_indefinite;
    // The mounting drags the straight cable into place: a construction, not an event on the
    // robot, which the sentence says.
    text = fmt::format("the tangent first had a negative eigenvalue at {}, cable '{}'){}",
                       step_at(p), name(job, p.cable),
                       p.phase == Phase::kInit ? " while the cable was being mounted" : "");
  }
  for (const CriticalPoint& b : points.bifurcations) {
    text += fmt::format(
        "{}cable '{}' passed a bifurcation between {} and {} ({}) and went on along the branch "
        "its loads lean to",
        text.empty() ? "" : "; ", name(job, b.cable), at(b.phase, b.from), at(b.phase, b.to),
        fmt::format("step {}", b.step));
  }
  return text;
}

}  // namespace wiresim::reports

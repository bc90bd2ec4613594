#include "reports/sliding_metrics.h"

#include <cmath>

#include <fmt/format.h>

#include "sim/results_json.h"

namespace wiresim::reports {
namespace {

// Keeps the first of equal values: a later step replaces it only when strictly beyond.
void update(SlidingExtreme& e, double value, bool minimum, int step, double time_s) {
  if (e.step < 0 || (minimum ? value < e.value : value > e.value)) e = {value, step, time_s};
}

// The end of the stroke a device is held at: the limit nearer its stroke. The solver's stop side
// is that of the arc length at the entrance, which runs against the stroke for a device at the
// cable's end; the bound nearer is right for either end.
int stroke_side(const SlidingMetrics& m, double stroke_m, int stop) {
  if (!(m.stroke_max_m > m.stroke_min_m)) return stop;  // limits unknown (an older file)
  return std::abs(stroke_m - m.stroke_min_m) <= std::abs(stroke_m - m.stroke_max_m) ? -1 : 1;
}

}  // namespace

std::vector<SlidingMetrics> compute_sliding_metrics(const Job& job, const RunResult& result) {
  std::vector<SlidingMetrics> out;
  for (size_t c = 0; c < job.cables.size(); ++c) {
    size_t k = 0;  // index among the cable's sliding records
    for (const AttachmentSpec& a : job.cables[c].attachments) {
      if (!is_sliding(a.kind)) continue;
      SlidingMetrics m;
      m.cable = job.cables[c].name;
      m.attachment = a.name;
      m.kind = a.kind;
      if (m.retraction()) {
        m.stroke_min_m = a.stroke_min_m;
        m.stroke_max_m = a.stroke_max_m;
      }
      for (const StepResult& step : result.steps) {
        if (step.phase != Phase::kMotion || c >= step.cables.size() ||
            k >= step.cables[c].sliding.size()) {
          continue;
        }
        const SlidingResult& x = step.cables[c].sliding[k];
        const double t = step.time_s;
        m.step.push_back(step.index);
        m.time_s.push_back(t);
        m.s_m.push_back(x.s_m);
        m.slip_m.push_back(x.slip_m);
        m.normal_force_N.push_back(x.normal_force_N);
        update(m.max_abs_slip, std::abs(x.slip_m), false, step.index, t);
        update(m.min_slip, x.slip_m, true, step.index, t);
        update(m.max_slip, x.slip_m, false, step.index, t);
        update(m.max_normal_force, x.normal_force_N, false, step.index, t);
        int side = x.stop;
        if (m.retraction()) {
          m.stroke_m.push_back(x.stroke_m);
          m.pull_N.push_back(x.pull_N);
          update(m.min_stroke, x.stroke_m, true, step.index, t);
          update(m.max_stroke, x.stroke_m, false, step.index, t);
          update(m.min_pull, x.pull_N, true, step.index, t);
          update(m.max_pull, x.pull_N, false, step.index, t);
          if (x.stop != 0) side = stroke_side(m, x.stroke_m, x.stop);
        }
        m.stop.push_back(side);
        // A stretch continues while the previous motion step was at the same stop.
        const bool continues = m.stop.size() >= 2 && m.stop[m.stop.size() - 2] == side &&
                               !m.stops.empty() && m.stops.back().side == side;
        if (side != 0 && continues) {
          m.stops.back().to_s = t;
        } else if (side != 0) {
          m.stops.push_back({side, step.index, t, t});
        }
      }
      out.push_back(std::move(m));
      ++k;
    }
  }
  return out;
}

const char* side_name(int side) {
  return side < 0 ? "min" : "max";
}

std::string describe_stop(const SlidingMetrics& m, const StopInterval& stop) {
  if (m.retraction()) {
    std::string bound;
    if (m.stroke_max_m > m.stroke_min_m) {
      bound = fmt::format(", {:.4g} m", stop.side < 0 ? m.stroke_min_m : m.stroke_max_m);
    }
    return fmt::format("device '{}' at the end of its stroke ({}{}) from t = {:.3f} s to {:.3f} s",
                       m.attachment, side_name(stop.side), bound, stop.from_s, stop.to_s);
  }
  return fmt::format("{} '{}' at the end of its travel ({}) from t = {:.3f} s to {:.3f} s",
                     attachment_kind_name(m.kind), m.attachment, side_name(stop.side), stop.from_s,
                     stop.to_s);
}

}  // namespace wiresim::reports

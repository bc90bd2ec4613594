// Metrics name where along the cable the worst value lies, in the job's own words.
#include "reports/metrics.h"

#include <limits>
#include <utility>

#include <gtest/gtest.h>

namespace wiresim::reports {
namespace {

// A 2 m cable of 4 elements (h = 0.5 m) held at s = 0, 1 and 2 m; one motion step whose only
// curved section sample sits at s_bent.
CableMetrics metrics_with_bend_at(double s_bent) {
  Job job;
  CableSpec cable;
  cable.name = "c";
  cable.length_m = 2.0;
  cable.elements = 4;
  for (const auto& [name, s] : {std::pair{"base", 0.0}, {"mid", 1.0}, {"tool", 2.0}}) {
    AttachmentSpec a;
    a.name = name;
    a.s_m = s;
    cable.attachments.push_back(a);
  }
  job.cables.push_back(cable);
  RunResult result;
  StepResult step;
  step.phase = Phase::kMotion;
  CableStepResult c;
  for (int i = 0; i <= 4; ++i) c.nodes_W.emplace_back(0.5 * i, 0.0, 0.0);
  for (int k = 0; k <= 16; ++k) {
    SectionSample s;
    s.s_m = 0.125 * k;
    s.bend_radius_m = std::numeric_limits<double>::infinity();
    if (s.s_m == s_bent) s.bend_radius_m = 0.1;
    c.sections.push_back(s);
  }
  step.cables.push_back(c);
  result.steps.push_back(step);
  return compute_metrics(job, result).front();
}

TEST(Metrics, WorstSectionIsPlacedAtAnAttachmentOrInASpan) {
  EXPECT_EQ(metrics_with_bend_at(1.125).steps[0].min_bend_radius_m.where, "mid");  // < h/2 away
  EXPECT_EQ(metrics_with_bend_at(0.25).steps[0].min_bend_radius_m.where, "base");  // = h/2 away
  EXPECT_EQ(metrics_with_bend_at(1.625).steps[0].min_bend_radius_m.where, "mid - tool");
  EXPECT_EQ(metrics_with_bend_at(1.625).steps[0].min_bend_radius_m.value, 0.1);
  EXPECT_EQ(metrics_with_bend_at(1.625).steps[0].min_bend_radius_m.s_m, 1.625);
}

}  // namespace
}  // namespace wiresim::reports

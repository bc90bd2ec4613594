// What the documents say about the run itself (beside the limit checks).
#include "reports/documents.h"

#include <string>

#include <gtest/gtest.h>

#include "job/load_job.h"
#include "sim/run.h"

namespace wiresim::reports {
namespace {

constexpr const char* kRopeJob = R"(name: rope
gravity: [0, 0, -9.81]
cables:
  - name: rope
    length: 1.2
    radius: 0.005
    axial_stiffness: 1.0e5
    bending_stiffness: 0.01
    weight_per_length: 10
    elements: 8
    attachments:
      - {name: a, position: [0, 0, 0], tangent: [1, 0, 0]}
      - {name: b, path: [{time: 0, position: [1, 0, 0]}, {time: 1, position: [0.9, 0.2, 0.1]}]}
trajectory: {steps: 4}
render: {enabled: false}
)";

// A snap-through in the motion is an event on the robot: the documents give its time.
TEST(Documents, NameTheTimesOfSnapThroughsInTheMotion) {
  const Job job = parse_job(kRopeJob, "rope.yaml");
  RunResult result = run_job(job);
  ASSERT_TRUE(result.summary.ok) << result.summary.failure;
  const std::string none = report_markdown(make_report(job, result));
  EXPECT_NE(none.find("0 snap-throughs,"), std::string::npos) << none;
  StepResult& step = result.steps.back();
  ASSERT_EQ(step.phase, Phase::kMotion);
  step.snap_throughs = 1;
  result.summary.snap_throughs = 2;
  result.summary.motion_snap_throughs = 1;
  const Report report = make_report(job, result);
  for (const std::string& text : {report_markdown(report), report_html(report, "")}) {
    EXPECT_NE(text.find("2 snap-throughs (motion: t = 1.000 s)"), std::string::npos) << text;
  }
  EXPECT_EQ(report_json(report)["summary"]["motion_snap_throughs"], 1);
}

}  // namespace
}  // namespace wiresim::reports

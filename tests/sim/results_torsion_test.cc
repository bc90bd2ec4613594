// The rod with torsion in results.json and steps.csv: the twist, torque and shear stress of every
// section, the reactions' torque and the attachments' type are written and read back exactly;
// files from before them still read; the per-step worsts find the known worst place.
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "job/cable_mesh.h"
#include "sim/results_json.h"
#include "sim/results_match.h"
#include "sim/step_finiteness.h"
#include "sim/step_metrics.h"
#include "support/twisted_cable.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test_support::twisted_cable_job;
using test_support::twisted_cable_run;

class TorsionResults : public testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::temp_directory_path() /
            ("wiresim_torsion_results_" + std::to_string(getpid()) + ".json");
  }
  void TearDown() override { fs::remove(path_); }
  ResultsFile read(const std::string& text) const {
    std::ofstream(path_, std::ios::binary) << text;
    return read_results(path_);
  }
  // The problem read_results() names for `text`, as "LOCATION: problem".
  std::string error_for(const std::string& text) const {
    try {
      (void)read(text);
    } catch (const ResultsError& e) {
      return e.location() + ": " + e.problem();
    }
    return "(accepted)";
  }
  const Job job_ = twisted_cable_job();
  const RunResult run_ = twisted_cable_run();
  fs::path path_;
};

TEST_F(TorsionResults, TwistTorqueShearAndAttachmentTypesReadBackExactly) {
  const ResultsFile file = read(results_json(job_, run_));
  ASSERT_EQ(file.cables.size(), 1u);
  const std::vector<ResultsAttachment>& a = file.cables[0].attachments;
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].kind, AttachmentKind::kClamp);
  EXPECT_EQ(a[1].kind, AttachmentKind::kPin);
  EXPECT_EQ(a[2].kind, AttachmentKind::kSwivel);
  EXPECT_TRUE(a[2].clamp);  // the old key: the tangent is held
  EXPECT_FALSE(a[1].clamp);
  ASSERT_EQ(file.run.steps.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    const CableStepResult& x = run_.steps[k].cables[0];
    const CableStepResult& y = file.run.steps[k].cables[0];
    ASSERT_EQ(y.sections.size(), x.sections.size());
    for (size_t i = 0; i < x.sections.size(); ++i) {
      EXPECT_EQ(y.sections[i].twist_angle_rad, x.sections[i].twist_angle_rad);
      EXPECT_EQ(y.sections[i].twist_rate_radpm, x.sections[i].twist_rate_radpm);
      EXPECT_EQ(y.sections[i].torque_Nm, x.sections[i].torque_Nm);
      EXPECT_EQ(y.sections[i].stress_shear_Pa, x.sections[i].stress_shear_Pa);
    }
    ASSERT_EQ(y.reactions.size(), 3u);
    EXPECT_EQ(y.reactions[0].torque_Nm, test_support::kReactionTorque);
    EXPECT_EQ(y.reactions[0].moment_Nm, x.reactions[0].moment_Nm);
  }
  EXPECT_EQ(file.run.steps[1].cables[0].sections[5].twist_rate_radpm, -4.0);
}

TEST_F(TorsionResults, TheKeysAreNamedAsDocumented) {
  const json j = json::parse(results_json(job_, run_));
  EXPECT_EQ(j["cables"][0]["attachments"][2]["type"], "swivel");
  EXPECT_EQ(j["cables"][0]["attachments"][2]["clamp"], true);
  EXPECT_EQ(j["cables"][0]["attachments"][1]["type"], "pin");
  const json& section = j["steps"][1]["cables"][0]["sections"][5];
  EXPECT_EQ(section["twist_rate"], -4.0);
  EXPECT_EQ(section["twist_angle"], 0.3 * 2 * 0.625);
  EXPECT_EQ(section["torque"], 0.02 * -4.0);
  EXPECT_EQ(section["stress_shear"], 2.0e6);
  EXPECT_EQ(j["steps"][0]["cables"][0]["reactions"][0]["torque"], test_support::kReactionTorque);
}

TEST_F(TorsionResults, FilesFromBeforeTorsionReadWithoutTwist) {
  json j = json::parse(results_json(job_, run_));
  for (json& a : j["cables"][0]["attachments"]) a.erase("type");
  for (json& step : j["steps"]) {
    for (json& r : step["cables"][0]["reactions"]) r.erase("torque");
    for (json& s : step["cables"][0]["sections"]) {
      for (const char* key : {"twist_angle", "twist_rate", "torque", "stress_shear"}) s.erase(key);
    }
  }
  const ResultsFile file = read(j.dump());
  // Without "type" a held tangent was a clamp: swivels did not exist.
  EXPECT_EQ(file.cables[0].attachments[2].kind, AttachmentKind::kClamp);
  EXPECT_EQ(file.cables[0].attachments[1].kind, AttachmentKind::kPin);
  const CableStepResult& c = file.run.steps[1].cables[0];
  EXPECT_EQ(c.sections[5].twist_rate_radpm, 0.0);
  EXPECT_EQ(c.sections[5].twist_angle_rad, 0.0);
  EXPECT_EQ(c.sections[5].stress_shear_Pa, 0.0);
  EXPECT_EQ(c.reactions[0].torque_Nm, 0.0);
  EXPECT_EQ(c.sections[5].stress_max_Pa, 2.0e6);
}

TEST_F(TorsionResults, TheTypeMustBeKnownAndAgreeWithClamp) {
  json j = json::parse(results_json(job_, run_));
  j["cables"][0]["attachments"][0]["type"] = "pin";  // "clamp": true
  EXPECT_EQ(error_for(j.dump()).rfind("cables[0].attachments[0].type: \"pin\" contradicts", 0), 0u)
      << error_for(j.dump());
  j["cables"][0]["attachments"][0]["type"] = "hinge";
  EXPECT_EQ(error_for(j.dump()),
            "cables[0].attachments[0].type: expected \"clamp\", \"pin\", \"swivel\", "
            "\"guide\", \"ring\" or \"retraction\", found \"hinge\"");
  j["cables"][0]["attachments"][0]["type"] = "clamp";
  j["steps"][2]["cables"][0]["sections"][3]["stress_shear"] = -1.0;
  EXPECT_EQ(error_for(j.dump()),
            "steps[2].cables[0].sections[3].stress_shear: expected a shear stress >= 0, found -1");
  j["steps"][2]["cables"][0]["sections"][3]["stress_shear"] = 1.0;
  j["steps"][2]["cables"][0]["sections"][3]["twist_rate"] = "fast";
  EXPECT_EQ(error_for(j.dump()),
            "steps[2].cables[0].sections[3].twist_rate: expected a number, found \"fast\"");
}

TEST_F(TorsionResults, ASwivelInTheResultsIsNotTheJobsClamp) {
  const ResultsFile file = read(results_json(job_, run_));
  Job edited = job_;
  edited.cables[0].attachments[2].kind = AttachmentKind::kClamp;  // tangent still held
  try {
    check_results_match_job(file, edited);
    ADD_FAILURE() << "accepted a clamp for the swivel";
  } catch (const ResultsError& e) {
    EXPECT_EQ(e.location(), "cables[0].attachments[2].type") << e.what();
    EXPECT_NE(e.problem().find("is a swivel in the results, a clamp in the job"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(check_results_match_job(file, job_));
}

TEST_F(TorsionResults, StepsCsvAppendsTheTwistColumnsAfterTheOldOnes) {
  const std::string csv = steps_csv(job_, run_);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header,
            "index,time_s,phase,iterations,cutbacks,rope.max_stress_Pa,rope.min_bend_radius_m,"
            "rope.max_axial_strain,rope.max_contact_line_force_N_m,rope.max_clamp_force_N,"
            "rope.max_twist_rate_radpm,rope.max_torque_Nm");
  const size_t row1 = csv.find('\n', csv.find('\n') + 1) + 1;  // step 1
  const std::string row = csv.substr(row1, csv.find('\n', row1) - row1);
  EXPECT_EQ(row.substr(row.size() - std::string(",4,0.08").size()), ",4,0.08") << row;
}

TEST_F(TorsionResults, StepMetricsFindTheWorstTwistAndTorqueAndTheEndToEndTwist) {
  const CableSpec& spec = job_.cables[0];
  const std::vector<double> node_s = cable_node_s(spec);
  ASSERT_EQ(node_s, (std::vector<double>{0.0, 0.5, 1.0, 1.5, 2.0}));
  const CableStepMetrics m1 =
      cable_step_metrics(spec, run_.steps[1], run_.steps[1].cables[0], node_s);
  EXPECT_EQ(m1.max_twist_rate_radpm.value, 4.0);  // |-4|
  EXPECT_EQ(m1.max_twist_rate_radpm.s_m, 0.625);
  EXPECT_EQ(m1.max_twist_rate_radpm.where, "base - mid");
  EXPECT_DOUBLE_EQ(m1.max_torque_Nm.value, 0.08);
  EXPECT_EQ(m1.max_shear_stress_Pa.value, 2.0e6);
  EXPECT_DOUBLE_EQ(m1.end_to_end_twist_rad, 0.3 * 2 * 2.0);
  const CableStepMetrics m2 =
      cable_step_metrics(spec, run_.steps[2], run_.steps[2].cables[0], node_s);
  EXPECT_EQ(m2.max_torque_Nm.value, 0.5);
  EXPECT_EQ(m2.max_torque_Nm.s_m, 1.5);
  EXPECT_EQ(m2.max_torque_Nm.where, "mid - tool");
  EXPECT_DOUBLE_EQ(m2.max_twist_rate_radpm.value, 0.3);
  // The clamp moment includes the torque the clamp holds.
  EXPECT_GE(m2.max_clamp_moment_Nm.value, test_support::kReactionTorque);
}

TEST_F(TorsionResults, ANonFiniteTwistOrTorqueIsNamedByItsKey) {
  StepResult step = run_.steps[1];
  EXPECT_FALSE(first_non_finite(step).has_value());
  step.cables[0].sections[7].twist_rate_radpm = std::nan("");
  std::optional<NonFiniteValue> found = first_non_finite(step);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->location, "sections[7].twist_rate");
  step = run_.steps[1];
  step.cables[0].reactions[2].torque_Nm = std::numeric_limits<double>::infinity();
  found = first_non_finite(step);
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->location, "reactions[2].torque");
}

}  // namespace
}  // namespace wiresim

// Sliding attachments in the results a user reads: the steps.csv columns, the limit checks
// (max_slip, the retraction device's stroke), report.json's extremes and report.md's table, all
// against the runs' own sliding records.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "job/load_job.h"
#include "reports/documents.h"
#include "reports/sliding_metrics.h"
#include "reports/sliding_summary.h"
#include "sim/results_json.h"
#include "sim/run.h"
#include "support/sliding_jobs.h"

namespace wiresim::reports {
namespace {

using test_support::retraction_job;
using test_support::ring_job;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << name;
  return static_cast<size_t>(it - header.begin());
}

TEST(SlidingStepsCsv, RetractionColumnsHoldTheStepsRecordsAfterTheOthers) {
  const Job job = parse_job(retraction_job(200, "[50, 350]"), "retraction.yaml");
  const RunResult run = run_job(job);
  ASSERT_TRUE(run.summary.ok) << run.summary.failure;
  const std::vector<std::string> rows = lines(steps_csv(job, run));
  ASSERT_EQ(rows.size(), run.steps.size() + 1);
  const std::vector<std::string> header = split(rows[0]);
  // The twist columns stay where they were: the new ones come last, in this order.
  const std::vector<std::string> tail(header.end() - 6, header.end());
  EXPECT_EQ(tail,
            (std::vector<std::string>{"c.device.s_m", "c.device.slip_m", "c.device.normal_force_N",
                                      "c.device.stop", "c.device.stroke_m", "c.device.pull_N"}));
  EXPECT_EQ(header[header.size() - 7], "c.max_torque_Nm");
  bool stopped = false;
  for (size_t i = 0; i < run.steps.size(); ++i) {
    const std::vector<std::string> cells = split(rows[i + 1]);
    ASSERT_EQ(cells.size(), header.size()) << rows[i + 1];
    const SlidingResult& x = run.steps[i].cables[0].sliding.at(0);
    EXPECT_EQ(cells[column(header, "c.device.s_m")], fmt::format("{:.9g}", x.s_m));
    EXPECT_EQ(cells[column(header, "c.device.slip_m")], fmt::format("{:.9g}", x.slip_m));
    EXPECT_EQ(cells[column(header, "c.device.normal_force_N")],
              fmt::format("{:.9g}", x.normal_force_N));
    EXPECT_EQ(cells[column(header, "c.device.stop")], std::to_string(x.stop));
    EXPECT_EQ(cells[column(header, "c.device.stroke_m")], fmt::format("{:.9g}", x.stroke_m));
    EXPECT_EQ(cells[column(header, "c.device.pull_N")], fmt::format("{:.9g}", x.pull_N));
    stopped |= x.stop != 0;
  }
  EXPECT_TRUE(stopped);  // the stop column is exercised with a non-zero value
}

TEST(SlidingStepsCsv, RingHasFourColumnsAndAJobWithoutSlidingNone) {
  const Job job = parse_job(ring_job(), "ring.yaml");
  const RunResult run = run_job(job);
  ASSERT_TRUE(run.summary.ok) << run.summary.failure;
  const std::vector<std::string> rows = lines(steps_csv(job, run));
  const std::vector<std::string> header = split(rows[0]);
  EXPECT_EQ(header.back(), "c.r.stop");
  EXPECT_EQ(header[header.size() - 4], "c.r.s_m");
  const std::vector<std::string> last = split(rows.back());
  EXPECT_EQ(last[column(header, "c.r.slip_m")],
            fmt::format("{:.9g}", run.steps.back().cables[0].sliding[0].slip_m));
  // The same cable without the ring: no sliding column at all.
  Job plain = job;
  plain.cables[0].attachments.erase(plain.cables[0].attachments.begin() + 1);
  const std::string text = steps_csv(plain, RunResult{});
  EXPECT_EQ(text.find(".s_m"), std::string::npos) << text;
  EXPECT_EQ(text.find("slip"), std::string::npos) << text;
}

// The largest |slip| over the motion steps, straight from the records.
double max_abs_slip(const RunResult& run, int* step = nullptr, double* time_s = nullptr) {
  double worst = -1.0;
  for (const StepResult& s : run.steps) {
    if (s.phase != Phase::kMotion) continue;
    const double slip = std::abs(s.cables[0].sliding[0].slip_m);
    if (slip > worst) {
      worst = slip;
      if (step != nullptr) *step = s.index;
      if (time_s != nullptr) *time_s = s.time_s;
    }
  }
  return worst;
}

const LimitCheck* find_check(const std::vector<LimitCheck>& checks, const std::string& limit) {
  for (const LimitCheck& c : checks) {
    if (c.limit == limit) return &c;
  }
  return nullptr;
}

TEST(SlidingLimits, MaxSlipFailsAboveTheRunsLargestSlipAndPassesBelow) {
  const Job loose = parse_job(ring_job("limits: {max_slip: 500}\n"), "ring.yaml");
  const RunResult run = run_job(loose);
  ASSERT_TRUE(run.summary.ok) << run.summary.failure;
  int step = -1;
  double time_s = 0.0;
  const double worst = max_abs_slip(run, &step, &time_s);
  ASSERT_GT(worst, 0.05);  // the ring really moves the cable
  const Report pass = make_report(loose, run);
  const LimitCheck* check = find_check(pass.checks, "max_slip");
  ASSERT_NE(check, nullptr);
  EXPECT_EQ(check->status, CheckStatus::kPassed);
  EXPECT_EQ(check->worst_value, worst);
  EXPECT_EQ(check->limit_value, 0.5);
  EXPECT_EQ(check->where, "r");
  EXPECT_EQ(check->step, step);
  EXPECT_DOUBLE_EQ(check->margin, (0.5 - worst) / 0.5);
  // A limit just under the largest slip: failed, at that step, naming the ring.
  Job tight = loose;
  tight.cables[0].limits.max_slip_m = 0.99 * worst;
  const Report fail = make_report(tight, run);
  check = find_check(fail.checks, "max_slip");
  ASSERT_NE(check, nullptr);
  EXPECT_EQ(check->status, CheckStatus::kFailed);
  EXPECT_EQ(check->step, step);
  EXPECT_EQ(check->time_s, time_s);
  const std::string line = describe(*check);
  EXPECT_EQ(line.rfind("FAIL cable 'c' max_slip: worst", 0), 0u) << line;
  EXPECT_NE(line.find(fmt::format("at step {}, t = {:.3f} s", step, time_s)), std::string::npos)
      << line;
  EXPECT_NE(line.find("(r)"), std::string::npos) << line;
}

TEST(SlidingLimits, StrokeEndInTheMotionFailsWithItsFirstTime) {
  const Job job = parse_job(retraction_job(200, "[50, 350]"), "retraction.yaml");
  const RunResult run = run_job(job);
  ASSERT_TRUE(run.summary.ok) << run.summary.failure;
  // The first and last motion step at the stop, from the records.
  const StepResult* first = nullptr;
  const StepResult* last = nullptr;
  for (const StepResult& s : run.steps) {
    if (s.phase != Phase::kMotion || s.cables[0].sliding[0].stop == 0) continue;
    if (first == nullptr) first = &s;
    last = &s;
  }
  ASSERT_NE(first, nullptr);
  EXPECT_LT(last->time_s, run.steps.back().time_s);  // it lets go before the end
  const Report report = make_report(job, run);
  const LimitCheck* check = find_check(report.checks, "stroke");
  ASSERT_NE(check, nullptr);
  EXPECT_EQ(check->status, CheckStatus::kFailed);
  EXPECT_EQ(check->where, "device");
  EXPECT_EQ(check->step, first->index);
  EXPECT_EQ(check->time_s, first->time_s);
  EXPECT_DOUBLE_EQ(check->limit_value,
                   0.35);  // drawn in to the most cable inside: the stroke's max
  EXPECT_EQ(check->worst_value, first->cables[0].sliding[0].stroke_m);
  const std::string line = describe(*check);
  EXPECT_EQ(line,
            fmt::format("FAIL cable 'c' stroke: device 'device' at the end of its stroke (max, "
                        "0.35 m) from t = {:.3f} s to {:.3f} s at step {}, t = {:.3f} s, s = "
                        "{:.3f} m (device), margin {:.1f} %",
                        first->time_s, last->time_s, first->index, first->time_s,
                        first->cables[0].sliding[0].s_m, 100.0 * check->margin));
  ASSERT_EQ(report.sliding.size(), 1u);
  ASSERT_EQ(report.sliding[0].stops.size(), 1u);
  EXPECT_EQ(report.sliding[0].stops[0].to_s, last->time_s);
}

TEST(SlidingLimits, StrokeWithinItsLimitsPassesWithTheDistanceToTheNearerEnd) {
  const Job job = parse_job(retraction_job(5, "[50, 600]"), "retraction.yaml");
  const RunResult run = run_job(job);
  ASSERT_TRUE(run.summary.ok) << run.summary.failure;
  double lo = 1e9;
  double hi = -1e9;
  for (const StepResult& s : run.steps) {
    if (s.phase != Phase::kMotion) continue;
    lo = std::min(lo, s.cables[0].sliding[0].stroke_m);
    hi = std::max(hi, s.cables[0].sliding[0].stroke_m);
  }
  const Report report = make_report(job, run);
  const LimitCheck* check = find_check(report.checks, "stroke");
  ASSERT_NE(check, nullptr);
  EXPECT_EQ(check->status, CheckStatus::kPassed);
  const double to_min = lo - 0.05;
  const double to_max = 0.6 - hi;
  EXPECT_DOUBLE_EQ(check->margin, std::min(to_min, to_max) / 0.55);
  EXPECT_EQ(check->worst_value, to_min <= to_max ? lo : hi);
  EXPECT_TRUE(report.sliding[0].stops.empty());
}

TEST(SlidingReport, ReportJsonHoldsTheExtremesOfTheRecords) {
  const Job job = parse_job(retraction_job(200, "[50, 350]"), "retraction.yaml");
  const RunResult run = run_job(job);
  ASSERT_TRUE(run.summary.ok) << run.summary.failure;
  double slip = 0.0, normal = 0.0, pull = -1e9, stroke_lo = 1e9, stroke_hi = -1e9;
  for (const StepResult& s : run.steps) {
    if (s.phase != Phase::kMotion) continue;
    const SlidingResult& x = s.cables[0].sliding[0];
    slip = std::max(slip, std::abs(x.slip_m));
    normal = std::max(normal, x.normal_force_N);
    pull = std::max(pull, x.pull_N);
    stroke_lo = std::min(stroke_lo, x.stroke_m);
    stroke_hi = std::max(stroke_hi, x.stroke_m);
  }
  const Report report = make_report(job, run);
  const nlohmann::json doc = report_json(report);
  ASSERT_EQ(doc["sliding"].size(), 1u);
  const nlohmann::json& d = doc["sliding"][0];
  EXPECT_EQ(d["cable"], "c");
  EXPECT_EQ(d["attachment"], "device");
  EXPECT_EQ(d["type"], "retraction");
  EXPECT_EQ(d["max_abs_slip"]["value"].get<double>(), slip);
  EXPECT_EQ(d["max_normal_force"]["value"].get<double>(), normal);
  EXPECT_EQ(d["max_pull"]["value"].get<double>(), pull);
  EXPECT_EQ(d["min_stroke"]["value"].get<double>(), stroke_lo);
  EXPECT_EQ(d["max_stroke"]["value"].get<double>(), stroke_hi);
  EXPECT_DOUBLE_EQ(d["stroke_limits"][0].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(d["stroke_limits"][1].get<double>(), 0.35);
  ASSERT_EQ(d["stops"].size(), 1u);
  EXPECT_EQ(d["stops"][0]["side"], "max");
  // The check carries the event; report.md tables the device and lists the event.
  EXPECT_NE(doc["checks"].back()["note"].get<std::string>().find("at the end of its stroke"),
            std::string::npos);
  const std::string md = report_markdown(report);
  EXPECT_NE(md.find("| retraction 'device' on 'c' | "), std::string::npos) << md;
  EXPECT_NE(md.find("- device 'device' at the end of its stroke (max, 0.35 m)"), std::string::npos)
      << md;
  // The HTML report plots the stroke.
  EXPECT_NE(report_html(report, "").find("alt='stroke'"), std::string::npos);
}

// A ring held at the end of its travel is an event of the summary and report.md, not a check.
TEST(SlidingReport, RingAtItsTravelEndIsAnEventNotAFailure) {
  const Job job = parse_job(ring_job("", 350, ", travel: [-50, 50]"), "ring.yaml");
  const RunResult run = run_job(job);
  ASSERT_TRUE(run.summary.ok) << run.summary.failure;
  const StepResult* first = nullptr;
  for (const StepResult& s : run.steps) {
    if (s.phase == Phase::kMotion && s.cables[0].sliding[0].stop != 0 && first == nullptr) {
      first = &s;
    }
  }
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->cables[0].sliding[0].stop, -1);  // slid towards the first clamp, to -50 mm
  const Report report = make_report(job, run);
  EXPECT_TRUE(report.checks.empty());
  ASSERT_EQ(report.sliding.at(0).stops.size(), 1u);
  EXPECT_EQ(report.sliding[0].stops[0].first_step, first->index);
  EXPECT_EQ(report.sliding[0].stops[0].to_s, run.steps.back().time_s);
  EXPECT_NE(sliding_summary(report).find(fmt::format(
                "  event              ring 'r' at the end of its travel (min) from t = {:.3f} s",
                first->time_s)),
            std::string::npos)
      << sliding_summary(report);
  EXPECT_NE(report_markdown(report).find("- ring 'r' at the end of its travel (min)"),
            std::string::npos);
}

// The results file keeps the stroke limits: what `wiresim render` and the viewer judge from the
// file alone gives the run's own stroke verdict.
TEST(SlidingReport, StrokeCheckFromTheResultsFileEqualsTheRunsCheck) {
  const Job job = parse_job(retraction_job(200, "[50, 350]"), "retraction.yaml");
  RunResult run = run_job(job);
  ASSERT_TRUE(run.summary.ok) << run.summary.failure;
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("wiresim_sliding_" + std::to_string(getpid()));
  std::filesystem::create_directories(path);
  std::ofstream(path / "results.json") << results_json(job, run);
  const ResultsFile file = read_results(path / "results.json");
  std::filesystem::remove_all(path);
  ASSERT_EQ(file.cables.at(0).attachments.size(), 2u);
  EXPECT_DOUBLE_EQ(file.cables[0].attachments[1].stroke_min_m, 0.05);
  EXPECT_DOUBLE_EQ(file.cables[0].attachments[1].stroke_max_m, 0.35);
  const Job from_file = results_job(file);
  const std::vector<LimitCheck> read =
      check_limits(from_file, compute_metrics(from_file, file.run), file.run);
  const std::vector<LimitCheck> own = check_limits(job, compute_metrics(job, run), run);
  const LimitCheck* a = find_check(read, "stroke");
  const LimitCheck* b = find_check(own, "stroke");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(a->status, CheckStatus::kFailed);
  EXPECT_EQ(describe(*a), describe(*b));
}

TEST(SlidingReport, AJobWithoutSlidingHasNoSlidingKeyOrCheck) {
  Job job = parse_job(ring_job(), "ring.yaml");
  job.cables[0].attachments.erase(job.cables[0].attachments.begin() + 1);
  const RunResult run = run_job(job);
  ASSERT_TRUE(run.summary.ok) << run.summary.failure;
  const Report report = make_report(job, run);
  EXPECT_TRUE(report.sliding.empty());
  EXPECT_FALSE(report_json(report).contains("sliding"));
  EXPECT_TRUE(report.checks.empty());
}

}  // namespace
}  // namespace wiresim::reports

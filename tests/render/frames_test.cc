// The image sequence of a run: which frames are written, and the real-time video.
#include "render/frames.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "job/load_job.h"
#include "render/video.h"
#include "sim/results_json.h"
#include "sim/run.h"
#include "support/run_command.h"

namespace wiresim::render {
namespace {

namespace fs = std::filesystem;

// A rope whose free end swings for 2 s; steps crowd where it moves fast (uneven spacing).
constexpr const char* kSwingJob = R"(name: swing
gravity: [0, 0, -9.81]
cables:
  - name: rope
    length: 1.2
    radius: 0.01
    axial_stiffness: 1.0e5
    bending_stiffness: 0.05
    weight_per_length: 10
    elements: 6
    attachments:
      - {name: a, position: [0, 0, 0], tangent: [1, 0, 0]}
      - name: b
        path:
          - {time: 0, position: [1, 0, 0]}
          - {time: 0.5, position: [0.9, 0.3, 0.1]}
          - {time: 2, position: [0.8, 0, 0.2]}
trajectory: {steps: 12}
render: {width: 96, height: 64, supersample: 1, every: 2, views: [iso]}
)";

class Frames : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_frames_" + std::to_string(getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Frames, EveryNthMotionStepAndTheLastOne) {
  const Job job = parse_job(kSwingJob, "swing.yaml");
  const RunResult result = run_job(job);
  ASSERT_TRUE(result.summary.ok) << result.summary.failure;
  const FramesSummary summary = render_frames(results_file(job, result), dir_);
  // 13 motion states (t0 and 12 steps): every 2nd gives 0, 2, ..., 12 = 7 frames.
  EXPECT_EQ(summary.frames, 7);
  std::vector<int> motion;
  for (const StepResult& s : result.steps) {
    if (s.phase == Phase::kMotion) motion.push_back(s.index);
  }
  ASSERT_EQ(motion.size(), 13u);
  for (size_t k = 0; k < motion.size(); k += 2) {
    EXPECT_TRUE(fs::exists(dir_ / "frames" / fmt::format("iso_{:05d}.png", motion[k])))
        << motion[k];
  }
  EXPECT_FALSE(fs::exists(dir_ / "frames" / fmt::format("iso_{:05d}.png", motion[1])));
  EXPECT_TRUE(fs::exists(dir_ / "contact_sheet.png"));
}

// ffmpeg is optional; where it is installed (scripts/setup --tests installs it) the video must
// last as long as the motion and run at 25 frames/s.
TEST_F(Frames, VideoPlaysTheMotionInRealTime) {
  if (!video_encoder_available()) GTEST_SKIP() << "ffmpeg is not installed";
  const Job job = parse_job(kSwingJob, "swing.yaml");
  const RunResult result = run_job(job);
  ASSERT_TRUE(result.summary.ok) << result.summary.failure;
  const FramesSummary summary = render_frames(results_file(job, result), dir_);
  EXPECT_TRUE(summary.warnings.empty()) << summary.warnings.front();
  ASSERT_NE(std::find(summary.files.begin(), summary.files.end(), "iso.mp4"), summary.files.end());
  const test_support::CommandRun probe = test_support::run_command(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,r_frame_rate -of default=nw=1:nk=1 '" +
      (dir_ / "iso.mp4").string() + "'");
  ASSERT_EQ(probe.exit_code, 0) << probe.out;
  int rate_num = 0;
  int rate_den = 0;
  int frames = 0;
  ASSERT_EQ(std::sscanf(probe.out.c_str(), "%d/%d %d", &rate_num, &rate_den, &frames), 3)
      << probe.out;
  EXPECT_EQ(rate_num, 25);
  EXPECT_EQ(rate_den, 1);
  // 2 s of motion at 25 frames/s, plus one video frame for the last state (51); ffmpeg rounds
  // each frame's start to the 40 ms grid, which may add one.
  EXPECT_GE(frames, 51);
  EXPECT_LE(frames, 52);
  EXPECT_FALSE(fs::exists(dir_ / "iso.ffconcat"));  // the list is removed
}

// A cable straight at every motion step has no finite bend radius: the contact sheet has no tile
// for it (its step index used to be -1, read as result.steps[-1]).
TEST_F(Frames, ACableStraightThroughoutHasNoBendRadiusTile) {
  const Job job = parse_job(R"(name: rod
cables:
  - name: rod
    length: 1.0
    radius: 0.005
    axial_stiffness: 1.0e7
    bending_stiffness: 1.0e-4
    weight_per_length: 0
    elements: 4
    attachments:
      - {name: a, position: [0, 0, 0]}
      - name: b
        path: [{time: 0, position: [1, 0, 0]}, {time: 1, position: [1.001, 0, 0]}]
    contact: {enabled: false}
trajectory: {steps: 2}
render: {width: 48, height: 32, supersample: 1}
)",
                            "rod.yaml");
  const RunResult result = run_job(job);
  ASSERT_TRUE(result.summary.ok) << result.summary.failure;
  const std::vector<std::pair<std::string, int>> keys =
      contact_sheet_steps(results_file(job, result));
  std::vector<std::string> labels;
  for (const auto& [label, step] : keys) {
    labels.push_back(label);
    EXPECT_GE(step, 0) << label;
    EXPECT_LT(step, static_cast<int>(result.steps.size())) << label;
  }
  EXPECT_EQ(labels,
            (std::vector<std::string>{"first step", "last step", "max stress", "max clamp force"}));
  EXPECT_EQ(render_frames(results_file(job, result), dir_).frames, 3);
  EXPECT_TRUE(fs::exists(dir_ / "contact_sheet.png"));
  // The swinging rope bends and has every tile but contact.
  const RunResult swing = run_job(parse_job(kSwingJob, "swing.yaml"));
  labels.clear();
  for (const auto& [label, step] :
       contact_sheet_steps(results_file(parse_job(kSwingJob, "swing.yaml"), swing)))
    labels.push_back(label);
  EXPECT_EQ(labels, (std::vector<std::string>{"first step", "last step", "max stress",
                                              "min bend radius", "max clamp force"}));
}

// Results that do not fit the job's meshes (another job's) are refused before anything is drawn.
TEST_F(Frames, ResultsOfAnotherMeshAreRefused) {
  const Job job = parse_job(kSwingJob, "swing.yaml");
  RunResult result = run_job(job);
  ASSERT_TRUE(result.summary.ok) << result.summary.failure;
  RunResult fewer_nodes = result;
  fewer_nodes.steps.back().cables[0].nodes_W.pop_back();
  EXPECT_THROW(render_frames(results_file(job, fewer_nodes), dir_), std::invalid_argument);
  RunResult far_contact = result;
  far_contact.steps.back().cables[0].contact.push_back(ContactResult{});
  far_contact.steps.back().cables[0].contact.back().element = 6;
  EXPECT_THROW(render_frames(results_file(job, far_contact), dir_), std::invalid_argument);
  RunResult two_cables = result;
  two_cables.steps.back().cables.push_back(two_cables.steps.back().cables[0]);
  try {
    render_frames(results_file(job, two_cables), dir_);
    ADD_FAILURE() << "rendered two cables of a one-cable job";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(
                  fmt::format("step {}: 2 cable(s), the job has 1", result.steps.back().index)),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_));
}

}  // namespace
}  // namespace wiresim::render

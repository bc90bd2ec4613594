// The world recorded with the results (sim/record_world.h): each body's pose per step is the
// motion's X_WL X_LB, written and read back bit for bit, the way read_results() refuses a world
// that does not fit, and a wiresim.results/1 file still read (without a world).
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "job/load_job.h"
#include "sim/motion.h"
#include "sim/record_world.h"
#include "sim/results_json.h"
#include "sim/run.h"
#include "support/two_cable_job.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test_support::kTwoCableJob;

class WorldRecordTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    job_ = new Job(parse_job(kTwoCableJob, "two.yaml"));
    run_ = new RunResult(run_job(*job_));
    record_world(*job_, *run_);
  }
  static void TearDownTestSuite() {
    delete run_;
    delete job_;
  }
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_world_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  [[nodiscard]] ResultsFile read(const json& j) const {
    std::ofstream(dir_ / "results.json", std::ios::binary) << j.dump();
    return read_results(dir_ / "results.json");
  }
  // The location and problem read_results() names for the document corrupted by `corrupt`.
  void expect_error(const std::function<void(json&)>& corrupt, const std::string& location,
                    const std::string& problem) const {
    json j = json::parse(results_json(*job_, *run_));
    corrupt(j);
    try {
      (void)read(j);
      ADD_FAILURE() << "accepted; expected " << location << ": " << problem;
    } catch (const ResultsError& e) {
      EXPECT_EQ(e.location(), location) << e.what();
      EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
    }
  }

  static Job* job_;
  static RunResult* run_;
  fs::path dir_;
};

Job* WorldRecordTest::job_ = nullptr;
RunResult* WorldRecordTest::run_ = nullptr;

TEST_F(WorldRecordTest, BodiesFollowTheirLinksAndTheWorldBodiesStayPut) {
  const WorldRecord& world = run_->world;
  // floor (a plane), arm (a capsule on link 1), ball (a sphere in the world); no URDF shapes.
  ASSERT_EQ(world.bodies.size(), 3u);
  EXPECT_EQ(world.bodies[0].shape, WorldShape::kPlane);
  EXPECT_EQ(world.bodies[1].shape, WorldShape::kCapsule);
  EXPECT_EQ(world.bodies[2].shape, WorldShape::kSphere);
  EXPECT_EQ(world.moving_bodies, 1);
  EXPECT_EQ(world.bodies[1].moving, 0);
  EXPECT_EQ(world.bodies[2].moving, -1);
  EXPECT_EQ(world.bodies[2].X_WB.p_W, Eigen::Vector3d(0.86, 0.26, 0.44));
  EXPECT_EQ(world.link_names.size(), 3u);  // base, link_1, link_2
  Motion motion(*job_);
  const BodySpec& arm = job_->bodies[1];
  for (const StepResult& step : run_->steps) {
    motion.evaluate(step.time_s);
    const Eigen::Isometry3d X_WB = motion.X_WL(arm.link) * arm.X_LB;
    const Eigen::Isometry3d recorded = body_pose(world.bodies[1], step);
    EXPECT_LT((recorded.matrix() - X_WB.matrix()).norm(), 1e-14) << "step " << step.index;
    ASSERT_EQ(step.link_poses.size(), 3u);
    EXPECT_LT((step.link_poses[2].isometry().matrix() - motion.X_WL(2).matrix()).norm(), 1e-14);
  }
}

TEST_F(WorldRecordTest, WrittenAndReadBackBitForBit) {
  const ResultsFile back = read(json::parse(results_json(*job_, *run_)));
  EXPECT_EQ(back.version, 2);
  const ResultsFile made = results_file(*job_, *run_);
  ASSERT_EQ(back.run.world.bodies.size(), made.run.world.bodies.size());
  for (size_t i = 0; i < back.run.world.bodies.size(); ++i) {
    const WorldBody& a = back.run.world.bodies[i];
    const WorldBody& b = made.run.world.bodies[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.radius_m, b.radius_m);
    EXPECT_EQ(a.length_m, b.length_m);
    EXPECT_EQ(a.colour, b.colour);
    EXPECT_EQ(a.X_WB.q_wxyz, b.X_WB.q_wxyz);
    EXPECT_EQ(a.X_WB.p_W, b.X_WB.p_W);
  }
  ASSERT_EQ(back.run.steps.size(), made.run.steps.size());
  for (size_t k = 0; k < back.run.steps.size(); ++k) {
    EXPECT_EQ(back.run.steps[k].body_poses[0].q_wxyz, made.run.steps[k].body_poses[0].q_wxyz);
    EXPECT_EQ(back.run.steps[k].body_poses[0].p_W, made.run.steps[k].body_poses[0].p_W);
  }
  EXPECT_EQ(back.render.width, job_->render.width);
  EXPECT_EQ(back.render.every, job_->render.every);
  EXPECT_EQ(back.cables[0].model, job_->cables[0].model);
}

TEST_F(WorldRecordTest, AWorldThatDoesNotFitIsRefused) {
  expect_error([](json& j) { j["steps"][3]["bodies"][0][0] = 0.5; }, "steps[3].bodies[0]",
               "the quaternion's length is");
  expect_error([](json& j) { j["steps"][3]["bodies"] = json::array(); }, "steps[3].bodies",
               "expected 1 entries (one per moving body of \"world\"), found 0");
  expect_error([](json& j) { j["world"]["bodies"][1]["moving"] = 1; }, "world.bodies[1].moving",
               "expected an integer from 0 to 0, found 1");
  expect_error([](json& j) { j["world"]["bodies"][2]["link"] = 7; }, "world.bodies[2].link",
               "expected an integer from -1 to 2, found 7");
  expect_error([](json& j) { j["world"]["bodies"][2]["shape"] = "torus"; }, "world.bodies[2].shape",
               "expected plane, sphere");
  expect_error(
      [](json& j) {
        j["world"]["meshes"] =
            json::array({{{"file", "../x.stl"}, {"vertices", 3}, {"triangles", 1}}});
      },
      "world.meshes[0].file", "expected a path inside the output directory");
  expect_error([](json& j) { j.erase("world"); }, "world", "is missing");
  expect_error([](json& j) { j["cables"][0]["limits"].erase("max_stress"); },
               "cables[0].limits.max_stress", "is missing");
}

TEST_F(WorldRecordTest, VersionOneFilesAreReadWithoutAWorld) {
  json j = json::parse(results_json(*job_, *run_));
  j["schema"] = "wiresim.results/1";
  j.erase("world");
  j.erase("render");
  for (json& step : j["steps"]) {
    step.erase("bodies");
    step.erase("links");
  }
  const ResultsFile old = read(j);
  EXPECT_EQ(old.version, 1);
  EXPECT_TRUE(old.run.world.bodies.empty());
  EXPECT_TRUE(old.run.steps.back().body_poses.empty());
  EXPECT_EQ(old.run.steps.size(), run_->steps.size());
}

}  // namespace
}  // namespace wiresim

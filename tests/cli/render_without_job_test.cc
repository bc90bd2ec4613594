// `wiresim render DIR` reads the results alone (wiresim.results/2): a run with a robot that moves
// and a mesh body on one of its links renders to the same frames, byte for byte, after its job
// file and its STL file are deleted. Results of before version 2 still need their job, and say so.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "support/run_command.h"
#include "support/two_cable_job.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using wiresim::test_support::CommandRun;
using wiresim::test_support::kTwoCableJob;
using wiresim::test_support::replaced;
using wiresim::test_support::wiresim;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A cube of side 2 h centred on the origin as ASCII STL, faces counter-clockwise from outside.
std::string cube_stl(double h) {
  std::string out = "solid cube\n";
  const auto corner = [h](int i) {
    return std::to_string((i & 1) ? h : -h) + " " + std::to_string((i & 2) ? h : -h) + " " +
           std::to_string((i & 4) ? h : -h);
  };
  // Each face as two triangles of corner indices (bit 0 x, bit 1 y, bit 2 z).
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) {
    out += "facet normal 0 0 0\nouter loop\n";
    for (int c : f) out += "vertex " + corner(c) + "\n";
    out += "endloop\nendfacet\n";
  }
  return out + "endsolid cube\n";
}

// Every PNG of the output (frames and contact sheet) by its path relative to dir.
std::map<std::string, std::string> pictures(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.path().extension() != ".png") continue;
    out[fs::relative(entry.path(), dir).string()] = read_text(entry.path());
  }
  return out;
}

class RenderWithoutJob : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_render_alone_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    job_ = dir_ / "arm.yaml";
    stl_ = dir_ / "block.stl";
    std::ofstream(stl_) << cube_stl(60.0);
    // A block on link 1, beside the capsule, where both views see it move with the arm.
    std::ofstream(job_) << replaced(
        replaced(kTwoCableJob, "  - {name: ball,",
                 "  - {name: block, link: 1, mesh: {file: block.stl, position: [0, 200, -150]}}\n"
                 "  - {name: ball,"),
        "render: {width: 64, height: 48, every: 4}",
        "render: {width: 96, height: 64, every: 3, views: [iso, front]}");
    out_ = dir_ / "out";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  fs::path job_;
  fs::path stl_;
  fs::path out_;
};

TEST_F(RenderWithoutJob, SameFramesAfterTheJobAndItsMeshAreGone) {
  const CommandRun run = wiresim("run -q " + job_.string() + " -o " + out_.string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const json results = json::parse(read_text(out_ / "results.json"));
  ASSERT_EQ(results["schema"], "wiresim.results/2");
  // The block is recorded once, its mesh copied into the output, its pose per step.
  const json& world = results["world"];
  ASSERT_EQ(world["meshes"].size(), 1u);
  EXPECT_EQ(world["meshes"][0]["file"], "meshes/0.stl");
  EXPECT_EQ(world["meshes"][0]["vertices"], 8);
  EXPECT_EQ(world["meshes"][0]["triangles"], 12);
  json block;
  for (const json& b : world["bodies"]) {
    if (b["name"] == "block") block = b;
  }
  ASSERT_TRUE(block.is_object()) << world.dump();
  EXPECT_EQ(block["shape"], "mesh");
  EXPECT_EQ(block["link"], 1);
  ASSERT_TRUE(block.contains("moving"));
  const int k = block["moving"];
  const json& steps = results["steps"];
  EXPECT_NE(steps.front()["bodies"][k], steps.back()["bodies"][k]);  // the arm turned 45 degrees
  // The world-fixed ball is posed once, at its centre (m), unturned.
  for (const json& b : world["bodies"]) {
    if (b["name"] != "ball") continue;
    EXPECT_EQ(b["pose"], json::array({1.0, 0.0, 0.0, 0.0, 0.86, 0.26, 0.44}));
    EXPECT_FALSE(b.contains("moving"));
  }

  const std::map<std::string, std::string> before = pictures(out_);
  // 2 views x 4 frames (every 3rd of the 9 motion states, t0 and 8 steps, and the last), the sheet.
  ASSERT_EQ(before.size(), 2u * 4u + 1u);
  fs::remove(job_);
  fs::remove(stl_);
  const CommandRun render = wiresim("render " + out_.string());
  ASSERT_EQ(render.exit_code, 0) << render.out;
  EXPECT_NE(render.out.find("rendered 8 frames"), std::string::npos) << render.out;
  const std::map<std::string, std::string> after = pictures(out_);
  ASSERT_EQ(after.size(), before.size());
  for (const auto& [name, png] : before) {
    ASSERT_TRUE(after.count(name)) << name;
    EXPECT_TRUE(after.at(name) == png) << name << " differs from the run's";
  }
}

TEST_F(RenderWithoutJob, AMeshCopyThatWasReplacedIsRefused) {
  ASSERT_EQ(wiresim("run -q --no-render " + job_.string() + " -o " + out_.string()).exit_code, 0);
  const std::string tetra =
      "solid t\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid t\n";
  std::ofstream(out_ / "meshes" / "0.stl") << tetra;
  const CommandRun r = wiresim("render " + out_.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("world.meshes[0]: " + (out_ / "meshes" / "0.stl").string() +
                       " holds 3 vertices and 1 triangles, the results say 8 and 12"),
            std::string::npos)
      << r.out;
}

TEST_F(RenderWithoutJob, OldResultsNeedTheirJobAndSaySo) {
  ASSERT_EQ(wiresim("run -q --no-render " + job_.string() + " -o " + out_.string()).exit_code, 0);
  json j = json::parse(read_text(out_ / "results.json"));
  j["schema"] = "wiresim.results/1";
  j.erase("world");
  j.erase("render");
  for (json& step : j["steps"]) {
    step.erase("bodies");
    step.erase("links");
  }
  std::ofstream(out_ / "results.json", std::ios::binary) << j.dump();
  // With the job (and its mesh) in place the old file renders, from the job's world.
  const CommandRun ok = wiresim("render " + out_.string());
  ASSERT_EQ(ok.exit_code, 0) << ok.out;
  EXPECT_NE(ok.out.find("rendered 8 frames"), std::string::npos) << ok.out;
  fs::remove(job_);
  const CommandRun r = wiresim("render " + out_.string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("is wiresim.results/1, which holds no body poses: rendering it needs its "
                       "job " +
                       job_.string() + ", which cannot be read"),
            std::string::npos)
      << r.out;
}

}  // namespace

// A variant's job file: the varied values set, every file name the job writes absolute, the rest
// of the job as it was, and the job's own tree untouched.
#include "sweep/variant_job.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace wiresim::sweep {
namespace {

const char* kJob = R"(name: arm
trajectory: {csv: motion/path.csv}
bodies:
  - {name: block, mesh: {file: meshes/block.stl, scale: 0.001}}
cables:
  - name: rope
    length: 1.2
    attachments:
      - {name: a, position: [0, 0, 0]}
      - {name: b, position: [1, 0, 0]}
)";

BaseJob base_job() {
  BaseJob base;
  base.path = "jobs/arm.yaml";
  base.folder = "/data/jobs";
  base.tree = YAML::Load(kJob);
  base.files = {{"trajectory.csv", "motion/path.csv", "/data/jobs/motion/path.csv"},
                {"bodies[0].mesh.file", "meshes/block.stl", "/data/jobs/meshes/block.stl"}};
  return base;
}

Vary vary(const std::string& path, const std::string& job_value) {
  Vary v;
  v.path = path;
  v.indexed_path = path;
  v.job_value = job_value;
  return v;
}

TEST(VariantJob, SetsTheValuesAndMakesFileNamesAbsolute) {
  const BaseJob base = base_job();
  const std::vector<Vary> varies = {vary("cables[0].length", "1.2"),
                                    vary("cables[0].attachments[1].position[0]", "1")};
  const std::string text = variant_yaml(base, varies, Variant{"v003", {"1.4", "0.9"}});
  const YAML::Node v = YAML::Load(text);
  EXPECT_EQ(v["cables"][0]["length"].Scalar(), "1.4");
  EXPECT_EQ(v["cables"][0]["attachments"][1]["position"][0].Scalar(), "0.9");
  EXPECT_EQ(v["cables"][0]["attachments"][1]["position"][1].Scalar(), "0");
  EXPECT_EQ(v["trajectory"]["csv"].Scalar(), "/data/jobs/motion/path.csv");
  EXPECT_EQ(v["bodies"][0]["mesh"]["file"].Scalar(), "/data/jobs/meshes/block.stl");
  EXPECT_EQ(v["bodies"][0]["mesh"]["scale"].Scalar(), "0.001");
  EXPECT_EQ(v["name"].Scalar(), "arm");
  EXPECT_EQ(text.rfind("# wiresim sweep: variant v003 of jobs/arm.yaml\n", 0), 0u) << text;
  EXPECT_NE(text.find("#   cables[0].length = 1.4 (job: 1.2)\n"), std::string::npos);
  // The job's own tree is unchanged: every variant starts from it.
  EXPECT_EQ(YAML::Dump(base.tree), YAML::Dump(YAML::Load(kJob)));
}

TEST(VariantJob, AVariedFileNameIsTakenFromTheJobsFolder) {
  const BaseJob base = base_job();
  ASSERT_TRUE(is_file_key(base, "bodies[0].mesh.file"));
  EXPECT_FALSE(is_file_key(base, "cables[0].length"));
  const std::vector<Vary> varies = {vary("bodies[0].mesh.file", "meshes/block.stl")};
  const YAML::Node v = YAML::Load(variant_yaml(base, varies, Variant{"v001", {"meshes/big.stl"}}));
  EXPECT_EQ(v["bodies"][0]["mesh"]["file"].Scalar(), "/data/jobs/meshes/big.stl");
  const YAML::Node w =
      YAML::Load(variant_yaml(base, varies, Variant{"v002", {"/elsewhere/b.stl"}}));
  EXPECT_EQ(w["bodies"][0]["mesh"]["file"].Scalar(), "/elsewhere/b.stl");
}

TEST(VariantJob, CommentLinesHoldNoLineBreak) {
  const BaseJob base = base_job();
  const std::vector<Vary> varies = {vary("name", "arm")};
  const std::string text = variant_yaml(base, varies, Variant{"v000", {"two\nlines"}});
  EXPECT_NE(text.find("#   name = two?lines (job: arm)\n"), std::string::npos) << text;
  EXPECT_EQ(YAML::Load(text)["name"].Scalar(), "two\nlines");
}

}  // namespace
}  // namespace wiresim::sweep

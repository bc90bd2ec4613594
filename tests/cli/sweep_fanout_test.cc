// `wiresim sweep --emit github|gitlab|slurm` and `wiresim sweep merge` as a user calls them: the
// emitted matrix, include and job array have the documented shapes, every task runs an existing
// variant, and the runs gathered from separate folders merge into the local sweep's index.
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include "support/rope_job.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;

using wiresim::test_support::CommandRun;
using wiresim::test_support::run_command;
using wiresim::test_support::wiresim;

// A rope between two points: a run takes a fraction of a second, and the limit on its clamp
// force passes or fails with the length and the limit.
const std::string kRope = wiresim::test_support::rope_job(10);

const char* kVary = "--vary 'cables[0].length=1.1,1.3' --vary 'limits.max_clamp_force=7,10'";

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// sweep.json without what depends on where and when the runs ran (docs/sweeps.md: the wall
// times, the parallelism, and the message a run's log gives, which a plain `wiresim run` of a
// variant does not keep).
nlohmann::json comparable(nlohmann::json s, bool drop_messages) {
  s.erase("wall_seconds");
  s.erase("parallel");
  for (nlohmann::json& v : s["variants"]) {
    v.erase("seconds");
    if (drop_messages) v.erase("message");
  }
  return s;
}

class SweepFanout : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_fanout_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "job");
    job_ = dir_ / "job" / "rope.yaml";
    std::ofstream(job_) << kRope;
  }
  void TearDown() override { fs::remove_all(dir_); }
  CommandRun sweep(const std::string& args, const fs::path& out) {
    return wiresim("sweep " + job_.string() + " " + args + " -q --no-render -j 2 -o " +
                   out.string());
  }
  fs::path dir_;
  fs::path job_;
};

// The shape GitHub documents for `strategy.matrix` ("Running variations of jobs in a
// workflow"): an object whose keys map to non-empty arrays, `include` to an array of objects;
// without other keys each include entry is one job; at most 256 jobs.
TEST_F(SweepFanout, GithubMatrixHasTheDocumentedShape) {
  const fs::path out = dir_ / "emit";
  const CommandRun r = sweep(std::string(kVary) + " --emit github", out);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("nothing run"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "runs" / "v000"));  // nothing was run here
  const std::string text = read_text(out / "github-matrix.json");
  EXPECT_EQ(text.find('\n'), text.size() - 1);  // one line, for $GITHUB_OUTPUT
  const nlohmann::json m = nlohmann::json::parse(text);
  ASSERT_TRUE(m.is_object());
  size_t jobs = 0;
  for (auto it = m.begin(); it != m.end(); ++it) {
    ASSERT_TRUE(it->is_array()) << it.key();
    ASSERT_FALSE(it->empty()) << it.key();
    if (it.key() == "include") {
      for (const nlohmann::json& entry : *it) {
        ASSERT_TRUE(entry.is_object());
        ASSERT_TRUE(entry["variant"].is_string());
        EXPECT_TRUE(fs::exists(out / "variants" / (entry["variant"].get<std::string>() + ".yaml")));
      }
      jobs = it->size();
    }
  }
  EXPECT_EQ(m.size(), 1u);  // only include: one job per entry
  EXPECT_EQ(jobs, 4u);
  EXPECT_LE(jobs, 256u);
  EXPECT_EQ(m["include"][3]["values"], "cables[0].length=1.3 limits.max_clamp_force=10");
  // The plan names every variant; run-variant.sh is there for the jobs.
  EXPECT_EQ(read_json(out / "plan.json")["variants"].size(), 4u);
  EXPECT_EQ(run_command("sh -n " + (out / "run-variant.sh").string()).exit_code, 0);
}

// GitLab: a child pipeline with `parallel: matrix:` of the variant ids (at most 200 jobs).
TEST_F(SweepFanout, GitlabIncludeIsAParallelMatrixOfTheVariants) {
  const fs::path out = dir_ / "emit";
  ASSERT_EQ(sweep(std::string(kVary) + " --emit gitlab", out).exit_code, 0);
  const YAML::Node ci = YAML::LoadFile((out / "gitlab-ci.yml").string());
  const YAML::Node job = ci["wiresim-variant"];
  ASSERT_TRUE(job.IsMap());
  const YAML::Node matrix = job["parallel"]["matrix"];
  ASSERT_TRUE(matrix.IsSequence());
  ASSERT_EQ(matrix.size(), 1u);
  const YAML::Node ids = matrix[0]["VARIANT"];
  ASSERT_EQ(ids.size(), 4u);
  for (const YAML::Node& id : ids) {
    EXPECT_TRUE(fs::exists(out / "variants" / (id.as<std::string>() + ".yaml")));
  }
  EXPECT_NE(job["script"][0].as<std::string>().find("$VARIANT"), std::string::npos);
  EXPECT_TRUE(ci["wiresim-merge"]["script"][0].as<std::string>().find("sweep merge") !=
              std::string::npos);
}

// Slurm: `bash -n` accepts the script, its array range is the variants' count, and each
// `K) variant=ID` line names an existing variant file; run task by task as Slurm would, into
// copies in separate folders, the merge gives the local sweep's index.
TEST_F(SweepFanout, SlurmArrayRunsEveryVariantAndTheMergeEqualsTheLocalSweep) {
  const fs::path out = dir_ / "emit";
  const CommandRun emitted = sweep(std::string(kVary) + " --emit slurm", out);
  ASSERT_EQ(emitted.exit_code, 0) << emitted.out;
  const fs::path script = out / "sweep.sbatch";
  EXPECT_EQ(run_command("bash -n " + script.string() + " 2>&1").exit_code, 0);
  const std::string text = read_text(script);
  EXPECT_EQ(text.rfind("#!/bin/bash\n", 0), 0u);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(\n#SBATCH --array=0-(\d+)\n)")));
  const int last = std::stoi(m[1]);
  EXPECT_EQ(last, 3);
  // sbatch reads #SBATCH lines only before the first command.
  EXPECT_LT(text.rfind("#SBATCH"), text.find("\nset -u"));
  std::vector<std::string> ids;
  const std::regex line(R"(\n  (\d+)\) variant=(v\d+) ;;)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator();
       ++it) {
    EXPECT_EQ(std::stoi((*it)[1]), static_cast<int>(ids.size()));
    ids.push_back((*it)[2]);
    EXPECT_TRUE(fs::exists(out / "variants" / (ids.back() + ".yaml"))) << ids.back();
  }
  ASSERT_EQ(ids.size(), static_cast<size_t>(last + 1));
  // Every task, as Slurm runs it, then its output copied to a folder of its own.
  for (int k = 0; k <= last; ++k) {
    const CommandRun task =
        run_command("SLURM_ARRAY_TASK_ID=" + std::to_string(k) + " WIRESIM=" + WIRESIM_EXE +
                    " bash " + script.string() + " 2>&1");
    EXPECT_EQ(task.exit_code, k % 2 == 0 ? 1 : 0) << task.out;  // the 7 N limit fails
    fs::create_directories(dir_ / ("node" + std::to_string(k)));
    fs::copy(out / "runs" / ids[k], dir_ / ("node" + std::to_string(k)) / "result",
             fs::copy_options::recursive);
  }
  EXPECT_NE(run_command("bash " + script.string() + " 2>&1").exit_code, 0);  // not a task
  std::string gathered;
  for (int k = last; k >= 0; --k)
    gathered += " " + (dir_ / ("node" + std::to_string(k)) / "result").string();
  const CommandRun merged =
      wiresim("sweep merge " + out.string() + gathered + " -o " + (dir_ / "merged").string());
  EXPECT_EQ(merged.exit_code, 1) << merged.out;
  const CommandRun local = sweep(kVary, dir_ / "local");
  EXPECT_EQ(local.exit_code, 1) << local.out;
  EXPECT_EQ(comparable(read_json(dir_ / "merged" / "sweep.json"), false),
            comparable(read_json(dir_ / "local" / "sweep.json"), false));
  EXPECT_EQ(read_text(dir_ / "merged" / "sweep.csv"), read_text(dir_ / "local" / "sweep.csv"));
  for (const char* file :
       {"index.html", "junit.xml", "runs/v002/report.html", "variants/v002.yaml", "plan.json"}) {
    EXPECT_TRUE(fs::exists(dir_ / "merged" / file)) << file;
  }
  // The same heat map and table (the documents differ only in the wall time they print).
  const std::string html = read_text(dir_ / "merged" / "index.html");
  EXPECT_NE(html.find("<svg "), std::string::npos);
  EXPECT_NE(html.find("<a href=\"runs/v000/report.html\">v000</a>"), std::string::npos);
}

// Plain `wiresim run` outputs of the variant files are known by their job.json; a folder that
// is no variant's run, or a second run of one, is rejected with exit 2 and nothing written.
TEST_F(SweepFanout, MergeKnowsPlainRunsAndRejectsForeignOnes) {
  const fs::path out = dir_ / "emit";
  ASSERT_EQ(sweep(std::string(kVary) + " --emit github", out).exit_code, 0);
  std::string runs;
  for (const char* id : {"v000", "v001", "v002", "v003"}) {
    const fs::path run = dir_ / "plain" / (std::string("x") + id);
    (void)wiresim("run -q --no-render --allow-outside " + (out / "variants" / id).string() +
                  ".yaml -o " + run.string());
    runs += " " + run.string();
  }
  const CommandRun merged = wiresim("sweep merge " + out.string() + runs);
  EXPECT_EQ(merged.exit_code, 1) << merged.out;  // merged into the emitted folder itself
  const CommandRun local = sweep(kVary, dir_ / "local");
  EXPECT_EQ(comparable(read_json(out / "sweep.json"), true),
            comparable(read_json(dir_ / "local" / "sweep.json"), true));

  // A run of the job itself (length 1.2, not a value of the sweep), a folder that is no run,
  // a run of another job with the varied values of v000, and v000 twice.
  (void)wiresim("run -q --no-render " + job_.string() + " -o " + (dir_ / "bad" / "job").string());
  fs::create_directories(dir_ / "bad" / "empty");
  std::string other = kRope;
  other.replace(other.find("radius: 0.005"), 13, "radius: 0.006");
  other.replace(other.find("length: 1.2"), 11, "length: 1.1");
  other.replace(other.find("max_clamp_force: 10"), 19, "max_clamp_force: 7");
  std::ofstream(dir_ / "job" / "other.yaml") << other;
  (void)wiresim("run -q --no-render " + (dir_ / "job" / "other.yaml").string() + " -o " +
                (dir_ / "bad" / "other").string());
  const std::string args =
      out.string() + " " + (dir_ / "bad" / "job").string() + " " +
      (dir_ / "bad" / "empty").string() + " " + (dir_ / "bad" / "other").string() + " " +
      (dir_ / "plain" / "xv000").string() + " " + (dir_ / "plain" / "xv000").string();
  const CommandRun bad = wiresim("sweep merge " + args + " -o " + (dir_ / "m").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  for (const char* piece :
       {"job: its job.json matches no variant of this sweep: it has cables[0].length = 1.2 (the "
        "sweep's values: 1.1, 1.3); limits.max_clamp_force = 10 (the sweep's values: 7, 10)",
        "empty: holds neither job.json nor variant.json",
        "its varied keys are those of v000, but the rest of its job is not that variant's (it "
        "differs at ",
        "cables[0].radius", "are both runs of variant v000",
        "the merge was rejected; nothing was written"}) {
    EXPECT_NE(bad.out.find(piece), std::string::npos) << piece << "\n" << bad.out;
  }
  EXPECT_FALSE(fs::exists(dir_ / "m"));
  // Not an emitted folder at all.
  const CommandRun no_plan = wiresim("sweep merge " + (dir_ / "local").string() + runs);
  EXPECT_EQ(no_plan.exit_code, 2);
  EXPECT_NE(no_plan.out.find("plan.json: cannot be read"), std::string::npos) << no_plan.out;
}

// Bad --emit input: exit 2, nothing written; bad --vary as without --emit.
TEST_F(SweepFanout, BadEmitInputExitsTwoAndWritesNothing) {
  const fs::path out = dir_ / "emit";
  CommandRun r = sweep(std::string(kVary) + " --emit jenkins", out);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("--emit jenkins: unknown; give github"), std::string::npos) << r.out;
  r = sweep("--vary 'cables[1].length=1,2' --emit slurm", out);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("cables has 1 item, cables[0] (named 'rope'); there is no cables[1]"),
            std::string::npos)
      << r.out;
  // More variants than a GitHub matrix may generate.
  r = sweep("--vary 'cables[0].length=1.1:1.3:257' --emit github", out);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("more than the 256 jobs a GitHub Actions matrix may generate"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(out));
  // An invalid variant is left out of the jobs and named; merge shows it as invalid.
  r = sweep("--vary 'cables[0].elements=0,16' --emit slurm", out);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("v000  cables[0].elements=0  INVALID"), std::string::npos) << r.out;
  EXPECT_NE(read_text(out / "sweep.sbatch").find("#SBATCH --array=0-0\n"), std::string::npos);
}

}  // namespace

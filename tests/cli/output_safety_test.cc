// What `wiresim run` and `wiresim render` may replace, and what a failure or a kill leaves there:
// the real executable against real folders.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/run_command.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

using wiresim::test_support::CommandRun;
using wiresim::test_support::run_command;
using wiresim::test_support::wiresim;

// A rope between two points, solved in a few milliseconds. Filled in: its name, radius,
// stiffness keys, steps per phase and more solver keys.
const char* kRope = R"(name: %s
cables:
  - name: rope
    length: 1.2
    radius: %s
    %s
    weight_per_length: 10
    elements: 16
    attachments:
      - {name: a, position: [0, 0, 0]}
      - {name: b, position: [1, 0, 0]}
    contact: {enabled: false}
solver: {init_steps: %d, weight_steps: %d%s}
render: {width: 64, height: 48, supersample: 1}
)";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every file below dir (dot files included) and its contents; links as "-> target".
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::exists(fs::symlink_status(dir))) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(entry.path(), dir).string();
    if (entry.is_symlink()) {
      files[name] = "-> " + fs::read_symlink(entry.path()).string();
    } else if (entry.is_regular_file()) {
      files[name] = read(entry.path());
    } else {
      files[name] = "<dir>";
    }
  }
  return files;
}

// The names of every file below dir: what a complete output of a job holds.
std::vector<std::string> file_names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& [name, contents] : snapshot(dir)) names.push_back(name);
  return names;
}

// The staging and moved-aside folders of outputs in dir: ".NAME.tmp-*" and ".NAME.old-*".
std::vector<std::string> temporaries_in(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".") &&
        (name.find(".tmp-") != std::string::npos || name.find(".old-") != std::string::npos)) {
      found.push_back(name);
    }
  }
  return found;
}

// Whether the run got as far as solving: without -q it logs its progress to stderr.
bool solved(const CommandRun& run) {
  return run.out.find("% step ") != std::string::npos;
}

// 'path', as messages quote paths.
std::string quoted(const fs::path& p) {
  std::string s = "'";
  s += p.string();
  s += "'";
  return s;
}

class OutputSafety : public testing::Test {
 protected:
  void SetUp() override {
    const auto* test = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("wiresim_output_" + std::string(test->name()) + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::permissions(dir_, fs::perms::all & ~(fs::perms::group_write | fs::perms::others_write));
  }
  void TearDown() override {
    std::error_code ignored;
    for (const auto& entry : fs::recursive_directory_iterator(dir_, ignored)) {
      if (entry.is_directory() && !entry.is_symlink()) {
        fs::permissions(entry.path(), fs::perms::owner_all, fs::perm_options::add, ignored);
      }
    }
    fs::remove_all(dir_);
  }
  // A job file dir_/<name>.yaml (or at `path`).
  fs::path write_job(const std::string& name, const std::string& solver_extra = "",
                     const std::string& radius = "0.005",
                     const std::string& stiffness = "youngs_modulus: 1.0e9", int steps = 10,
                     fs::path path = {}) {
    char text[2048];
    std::snprintf(text, sizeof text, kRope, name.c_str(), radius.c_str(), stiffness.c_str(), steps,
                  steps, solver_extra.c_str());
    if (path.empty()) path = dir_ / (name + ".yaml");
    std::ofstream(path) << text;
    return path;
  }
  // A rope so soft that not even the first step converges.
  fs::path write_failing_job(const std::string& name) {
    // E = 1 Pa: a clamped rope of 7.9e-5 N axial stiffness under 10 N/m cannot take its weight.
    const fs::path path =
        write_job(name, ", max_cutbacks: 0, snap_iterations: 0", "0.005", "youngs_modulus: 1");
    std::string text = read(path);
    const std::string pin = "{name: a, position: [0, 0, 0]}";
    text.replace(text.find(pin), pin.size(), "{name: a, position: [0, 0, 0], tangent: [1, 0, 0]}");
    std::ofstream(path) << text;
    return path;
  }
  CommandRun run(const fs::path& job, const fs::path& out, const std::string& flags = "-q") {
    return wiresim("run " + flags + " --no-render " + job.string() + " -o " + out.string());
  }
  fs::path dir_;
};

TEST_F(OutputSafety, AFolderWiresimDidNotWriteIsRefusedAndKept) {
  const fs::path out = dir_ / "photos";
  fs::create_directories(out / "2024");
  std::ofstream(out / "holiday.jpg") << "jpeg";
  const fs::path job = write_job("rope");
  const auto before = snapshot(dir_);
  const CommandRun r = run(job, out, "");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(quoted(out) + " is not a wiresim output"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("holds 2 entries (2024, holiday.jpg)"), std::string::npos) << r.out;
  EXPECT_FALSE(solved(r)) << r.out;
  EXPECT_EQ(snapshot(dir_), before);
}

TEST_F(OutputSafety, TheJobFolderTheWorkingDirectoryAndTheirParentsAreRefused) {
  // The folders are wiresim outputs (but for dir_): the marker check alone would let them go.
  const fs::path output = dir_ / "previous";
  const fs::path job = write_job("rope");
  ASSERT_EQ(run(job, output).exit_code, 0);
  fs::create_directories(output / "notes");
  const fs::path job_inside =
      write_job("inside", "", "0.005", "youngs_modulus: 1.0e9", 10, output / "job.yaml");
  const auto before = snapshot(dir_);
  const std::string exe = WIRESIM_EXE;
  const auto run_in = [&](const fs::path& cwd, const fs::path& job_file, const std::string& out) {
    return run_command("cd " + cwd.string() + " && " + exe + " run --no-render " +
                       job_file.string() + " -o " + out + " 2>&1");
  };
  struct Case {
    fs::path cwd;
    fs::path job;
    std::string out;
    std::string says;
  };
  const std::vector<Case> cases = {
      {dir_, job_inside, output.string(), "is the folder of the job file"},
      {dir_, job_inside, output.string() + "/", "is the folder of the job file"},
      {dir_, job_inside, dir_.string(), "contains the folder of the job file"},
      {output, job, ".", "'.' is the working directory"},
      {output, job, "\"$PWD\"", "is the working directory"},
      {output / "notes", job, "..", "'..' contains the working directory"},
      {output / "notes", job, output.string(), "contains the working directory"},
  };
  for (const Case& c : cases) {
    const CommandRun r = run_in(c.cwd, c.job, c.out);
    EXPECT_EQ(r.exit_code, 2) << c.out << ": " << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.out << ": " << r.out;
    EXPECT_NE(r.out.find("nothing was touched"), std::string::npos) << r.out;
    EXPECT_FALSE(solved(r)) << r.out;
    EXPECT_EQ(snapshot(dir_), before) << c.out;
  }
}

TEST_F(OutputSafety, FilesAndSymbolicLinksAreRefusedAndKept) {
  const fs::path output = dir_ / "previous";
  const fs::path job = write_job("rope");
  ASSERT_EQ(run(job, output).exit_code, 0);
  std::ofstream(dir_ / "data.csv") << "1,2,3\n";
  fs::create_directory_symlink(output, dir_ / "link");
  fs::create_directory_symlink(dir_ / "gone", dir_ / "dangling");
  const auto before = snapshot(dir_);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"data.csv", "is a regular file, not a folder"},
      {"link", "is a symbolic link (to " + quoted(output) + ")"},
      {"link/", "is a symbolic link"},
      {"dangling", "is a dangling symbolic link"},
  };
  for (const auto& [name, says] : cases) {
    const CommandRun r = run(job, dir_ / name, "");
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.out;
    EXPECT_NE(r.out.find(says), std::string::npos) << name << ": " << r.out;
    EXPECT_FALSE(solved(r)) << r.out;
    EXPECT_EQ(snapshot(dir_), before) << name;
  }
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "dangling"));
}

TEST_F(OutputSafety, APreviousOutputIsReplacedAsAWhole) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(write_job("first"), out).exit_code, 0);
  std::ofstream(out / "scratch.txt") << "inside an output: goes with it";
  const CommandRun r = run(write_job("second"), out);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(out / "results.json");
  EXPECT_EQ(nlohmann::json::parse(in)["job"]["name"], "second");
  EXPECT_FALSE(fs::exists(out / "scratch.txt"));
  EXPECT_EQ(read(out / ".wiresim-output").substr(0, 17), "wiresim-output/1\n");
  EXPECT_TRUE(temporaries_in(dir_).empty());
}

TEST_F(OutputSafety, AnUnwritableTargetExitsFourBeforeSolving) {
  const fs::path job = write_job("rope");
  ASSERT_TRUE(solved(run(job, dir_ / "ok", "")));  // without -q a solve shows in the output
  std::ofstream(dir_ / "file") << "data";
  const CommandRun below_file = run(job, dir_ / "file" / "sub", "");
  EXPECT_EQ(below_file.exit_code, 4) << below_file.out;
  EXPECT_NE(below_file.out.find("cannot create the folder " + quoted(dir_ / "file") +
                                ": Not a directory"),
            std::string::npos)
      << below_file.out;
  EXPECT_FALSE(solved(below_file)) << below_file.out;
  EXPECT_EQ(read(dir_ / "file"), "data");

  // A read-only folder. Root writes into it anyway, so as root the run is made by nobody.
  const fs::path read_only = dir_ / "ro";
  fs::create_directories(read_only);
  fs::permissions(read_only, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                 fs::perms::group_exec | fs::perms::others_read |
                                 fs::perms::others_exec);
  std::string as_user;
  if (geteuid() == 0) {
    as_user = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
    if (run_command(as_user + WIRESIM_EXE " --version 2>&1").exit_code != 0) {
      GTEST_SKIP() << "cannot run wiresim as user 65534 (setpriv or permissions)";
    }
  }
  const CommandRun r = run_command(as_user + WIRESIM_EXE " run --no-render " + job.string() +
                                   " -o " + (read_only / "out").string() + " 2>&1");
  EXPECT_EQ(r.exit_code, 4) << r.out;
  const std::string staging = quoted(read_only / ".out.tmp-");
  EXPECT_NE(r.out.find("cannot create the staging folder " + staging.substr(0, staging.size() - 1)),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("Permission denied"), std::string::npos) << r.out;
  EXPECT_FALSE(solved(r)) << r.out;
  EXPECT_TRUE(fs::is_empty(read_only));
}

TEST_F(OutputSafety, AFailureBeforeTheFirstConvergedStepKeepsThePreviousOutput) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(write_job("good"), out).exit_code, 0);
  const auto before = snapshot(out);
  const fs::path failing = write_failing_job("thin");
  const CommandRun r = run(failing, out);
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("did not converge"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the previous output in " + out.string() + " is kept unchanged"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(snapshot(out), before);  // byte for byte
  EXPECT_TRUE(temporaries_in(dir_).empty());

  // Without a previous output the failed one is written: it says why.
  const fs::path fresh = dir_ / "fresh";
  EXPECT_EQ(run(failing, fresh).exit_code, 3);
  std::ifstream in(fresh / "results.json");
  const nlohmann::json results = nlohmann::json::parse(in);
  EXPECT_EQ(results["summary"]["status"], "failed");
  EXPECT_EQ(results["steps"].size(), 0u);
  EXPECT_NE(results["summary"]["failure"].get<std::string>().find("step 0 "), std::string::npos);
}

TEST_F(OutputSafety, AFailureAfterConvergedStepsReplacesThePreviousOutput) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(write_job("good"), out).exit_code, 0);
  // Stiff in tension, slack in bending, and without cutbacks nor snap-throughs: the rope takes its
  // weight (10 steps), then fails in the mounting.
  const CommandRun r = run(write_job("late", ", max_cutbacks: 0, snap_iterations: 0", "0.005",
                                     "axial_stiffness: 1.0e7\n    bending_stiffness: 1.0e-4"),
                           out);
  EXPECT_EQ(r.exit_code, 3) << r.out;
  std::ifstream in(out / "results.json");
  const nlohmann::json results = nlohmann::json::parse(in);
  EXPECT_EQ(results["job"]["name"], "late");
  EXPECT_EQ(results["summary"]["status"], "failed");
  EXPECT_EQ(results["steps"].size(), 10u);
}

// Runs wiresim ARGS with its output discarded; returns its pid.
pid_t spawn_wiresim(const std::vector<std::string>& args) {
  std::vector<std::string> argv_storage = {WIRESIM_EXE};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

// kill -9 at many points of a run: on its way up, and 0, 1.5, 3, ... ms after each milestone of
// its output (the staging folder made, results.json, junit.xml and report.html written in it),
// which puts kills into the solve, the writing and the commit however fast the machine is.
// Afterwards the output is the previous one byte for byte or the new one complete, never
// anything else, and the next run leaves no temporary behind.
TEST_F(OutputSafety, KilledAnywhereARunLeavesThePreviousOrTheNewOutput) {
  const fs::path out = dir_ / "out";
  const fs::path job = write_job("killed", "", "0.005", "youngs_modulus: 1.0e9", 20);
  ASSERT_EQ(run(job, dir_ / "reference").exit_code, 0);
  const std::vector<std::string> complete = file_names(dir_ / "reference");
  ASSERT_EQ(run(write_job("previous"), out).exit_code, 0);

  const std::vector<std::string> milestones = {"", ".", "results.json", "junit.xml", "report.html"};
  int killed_while_staging = 0;
  for (int k = 0; k < 20; ++k) {
    const auto before = snapshot(out);
    const pid_t pid = spawn_wiresim({"run", "-q", "--no-render", job.string(), "-o", out.string()});
    ASSERT_GT(pid, 0);
    const std::string& milestone = milestones[k % milestones.size()];
    const fs::path staging = dir_ / (".out.tmp-" + std::to_string(pid) + "-0");
    int status = 0;
    bool exited = false;
    while (!milestone.empty() && !fs::exists(staging / milestone)) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    std::this_thread::sleep_for(std::chrono::microseconds(1500 * (k / milestones.size())));
    if (!exited) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
    }
    if (fs::exists(staging)) ++killed_while_staging;
    const auto after = snapshot(out);
    if (after == before) continue;  // killed before its commit
    SCOPED_TRACE("kill " + std::to_string(k) + " after '" + milestone + "'");
    EXPECT_EQ(file_names(out), complete);
    std::ifstream in(out / "results.json");
    const nlohmann::json results = nlohmann::json::parse(in, nullptr, false);
    ASSERT_FALSE(results.is_discarded());
    EXPECT_EQ(results["job"]["name"], "killed");
    EXPECT_EQ(results["summary"]["status"], "ok");
  }
  EXPECT_GT(killed_while_staging, 0);  // the kills did leave dead runs' folders
  EXPECT_EQ(run(job, out).exit_code, 0);
  EXPECT_EQ(file_names(out), complete);
  EXPECT_TRUE(temporaries_in(dir_).empty()) << temporaries_in(dir_).front();
}

TEST_F(OutputSafety, RenderReplacesTheOutputAsAWholeAndRemovesDeadTemporaries) {
  const fs::path out = dir_ / "out";
  const CommandRun first = wiresim("run -q " + write_job("rope").string() + " -o " + out.string());
  ASSERT_EQ(first.exit_code, 0) << first.out;
  ASSERT_TRUE(fs::exists(out / "contact_sheet.png")) << first.out;
  // What a render killed midway leaves: its staging folder, marked, with no live owner.
  const fs::path dead = dir_ / ".out.tmp-4194304-0";
  fs::create_directories(dead / "frames");
  fs::copy_file(out / ".wiresim-output", dead / ".wiresim-output");
  std::ofstream(dead / "frames" / "iso_00001.png") << "half a frame";
  auto before = snapshot(out);
  const CommandRun r = wiresim("render " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("rendered 1 frames"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(temporaries_in(dir_).empty());
  auto after = snapshot(out);
  EXPECT_EQ(file_names(out), std::vector<std::string>([&] {
              std::vector<std::string> names;
              for (const auto& [name, contents] : before) names.push_back(name);
              return names;
            }()));
  // Results and reports carried over byte for byte; the pictures are new files.
  for (const char* kept : {".wiresim-output", "results.json", "steps.csv", "report.json",
                           "report.md", "report.html", "junit.xml"}) {
    EXPECT_EQ(after[kept], before[kept]) << kept;
  }
  EXPECT_FALSE(after["contact_sheet.png"].empty());
}

TEST_F(OutputSafety, RenderRefusesWhatItMustNotReplace) {
  const fs::path out = dir_ / "out";
  const fs::path job = write_job("rope");
  ASSERT_EQ(run(job, out).exit_code, 0);
  fs::create_directory_symlink(out, dir_ / "link");
  const auto before = snapshot(dir_);
  const CommandRun link = wiresim("render " + (dir_ / "link").string());
  EXPECT_EQ(link.exit_code, 2) << link.out;
  EXPECT_NE(link.out.find("is a symbolic link"), std::string::npos) << link.out;
  const CommandRun cwd = run_command("cd " + out.string() + " && " WIRESIM_EXE " render . 2>&1");
  EXPECT_EQ(cwd.exit_code, 2) << cwd.out;
  EXPECT_NE(cwd.out.find("is the working directory"), std::string::npos) << cwd.out;
  EXPECT_EQ(snapshot(dir_), before);
  // Results without the marker: a copy someone made by hand, not wiresim's to replace.
  const fs::path copy = dir_ / "copy";
  fs::create_directories(copy);
  fs::copy_file(out / "results.json", copy / "results.json");
  const CommandRun foreign = wiresim("render " + copy.string());
  EXPECT_EQ(foreign.exit_code, 2) << foreign.out;
  EXPECT_NE(foreign.out.find("is not a wiresim output"), std::string::npos) << foreign.out;
  EXPECT_NE(foreign.out.find("holds 1 entry (results.json)"), std::string::npos) << foreign.out;
  EXPECT_EQ(fs::directory_iterator(copy)->path().filename(), "results.json");
  EXPECT_TRUE(temporaries_in(dir_).empty());
}

TEST_F(OutputSafety, RenderExitsFourWhenItCannotWrite) {
  const fs::path parent = dir_ / "ro";
  const fs::path out = parent / "out";
  ASSERT_EQ(run(write_job("rope"), out).exit_code, 0);
  fs::permissions(parent, fs::perms::owner_write | fs::perms::group_write,
                  fs::perm_options::remove);
  std::string as_user;
  if (geteuid() == 0) {
    as_user = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
    if (run_command(as_user + WIRESIM_EXE " --version 2>&1").exit_code != 0) {
      GTEST_SKIP() << "cannot run wiresim as user 65534 (setpriv or permissions)";
    }
  }
  const auto before = snapshot(parent);
  const CommandRun r = run_command(as_user + WIRESIM_EXE " render " + out.string() + " 2>&1");
  EXPECT_EQ(r.exit_code, 4) << r.out;
  EXPECT_NE(r.out.find("cannot create the staging folder"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Permission denied"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("rendered"), std::string::npos) << r.out;
  EXPECT_EQ(snapshot(parent), before);
}

}  // namespace

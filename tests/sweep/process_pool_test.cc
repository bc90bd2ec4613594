// The process pool: every task runs, N at a time, each with its own log; exit codes, signals and
// programs that cannot start are told apart, and one failing task never stops the others.
#include "sweep/process_pool.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

namespace wiresim::sweep {
namespace {

namespace fs = std::filesystem;

class ProcessPool : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wiresim_pool_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  ProcessTask shell(const std::string& script, const std::string& log) {
    return ProcessTask{{"/bin/sh", "-c", script}, dir_, dir_ / log};
  }
  std::string read(const std::string& name) {
    std::ifstream in(dir_ / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(ProcessPool, CollectsExitCodesSignalsAndLogs) {
  const std::vector<ProcessTask> tasks = {
      shell("echo out; echo err >&2; exit 0", "0.log"),
      shell("exit 3", "1.log"),
      shell("kill -9 $$", "2.log"),
      ProcessTask{{(dir_ / "no_such_program").string()}, dir_, dir_ / "3.log"},
      shell("pwd", "4.log"),
  };
  std::vector<std::size_t> order;
  const std::vector<ProcessOutcome> out =
      run_processes(tasks, 2, [&](std::size_t i, const ProcessOutcome&) { order.push_back(i); });
  ASSERT_EQ(out.size(), 5u);
  EXPECT_TRUE(out[0].started);
  EXPECT_EQ(out[0].exit_code, 0);
  EXPECT_EQ(read("0.log"), "out\nerr\n");
  EXPECT_EQ(out[1].exit_code, 3);
  EXPECT_EQ(out[2].signal, 9);
  EXPECT_FALSE(out[3].started);
  EXPECT_NE(out[3].error.find("cannot execute"), std::string::npos) << out[3].error;
  EXPECT_NE(out[3].error.find("no_such_program"), std::string::npos);
  EXPECT_EQ(out[4].exit_code, 0);
  EXPECT_EQ(fs::path(read("4.log").substr(0, read("4.log").size() - 1)), fs::canonical(dir_));
  EXPECT_EQ(order.size(), 5u);  // every task reported once
}

TEST_F(ProcessPool, RunsAtMostNAtATime) {
  // Each task notes when it starts and ends; with N = 2 never three at once.
  std::vector<ProcessTask> tasks;
  for (int i = 0; i < 6; ++i) {
    tasks.push_back(shell("echo start >> trace; sleep 0.05; echo end >> trace", std::to_string(i)));
  }
  const std::vector<ProcessOutcome> out = run_processes(tasks, 2);
  for (const ProcessOutcome& o : out) EXPECT_EQ(o.exit_code, 0);
  std::istringstream trace(read("trace"));
  int running = 0, most = 0;
  for (std::string line; std::getline(trace, line);) {
    running += line == "start" ? 1 : -1;
    most = std::max(most, running);
  }
  EXPECT_EQ(most, 2);
}

TEST_F(ProcessPool, AFolderOrLogThatCannotBeUsedIsNamed) {
  const std::vector<ProcessOutcome> out =
      run_processes({ProcessTask{{"/bin/true"}, dir_ / "missing", dir_ / "a.log"},
                     ProcessTask{{"/bin/true"}, dir_, dir_ / "missing" / "b.log"}},
                    1);
  EXPECT_FALSE(out[0].started);
  EXPECT_NE(out[0].error.find("cannot enter the folder"), std::string::npos) << out[0].error;
  EXPECT_FALSE(out[1].started);
  EXPECT_NE(out[1].error.find("cannot open the log"), std::string::npos) << out[1].error;
  EXPECT_GE(available_cores(), 1);
}

}  // namespace
}  // namespace wiresim::sweep

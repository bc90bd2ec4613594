// Runs programs as child processes, at most N at a time, each with its standard output and
// error in a log file of its own, and collects how each one ended.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace wiresim::sweep {

struct ProcessTask {
  std::vector<std::string> argv;  // argv[0] is the program's path (not searched in PATH)
  std::filesystem::path cwd;      // the child's working directory
  std::filesystem::path log;      // standard output and error, created or truncated
};

struct ProcessOutcome {
  bool started = false;  // false: fork, the log or exec failed (see error)
  int exit_code = -1;    // when it exited
  int signal = 0;        // when a signal ended it
  double seconds = 0.0;  // wall time
  std::string error;     // why it did not start
};

// The number of processors this process may use (at least 1).
[[nodiscard]] int available_cores();

// Runs every task, `parallel` at a time (>= 1), in order of the list; standard input is
// /dev/null, and a child gets SIGTERM should this process die before it. on_done(index, outcome) is
// called as each one ends, in the order they end. Returns the outcomes in the order of the tasks.
// One failing task never stops the others.
std::vector<ProcessOutcome> run_processes(
    const std::vector<ProcessTask>& tasks, int parallel,
    const std::function<void(std::size_t, const ProcessOutcome&)>& on_done = {});

}  // namespace wiresim::sweep

// Runs a shell command line the way a user's shell would and captures its standard output and
// exit code: how the CLI, report and compare tests drive the real `wiresim` executable.
#pragma once

#include <cstdio>
#include <string>

#include <sys/wait.h>

namespace wiresim::test_support {

struct CommandRun {
  int exit_code = -1;
  std::string out;  // standard output (redirect stderr in the command line to capture it too)
};

inline CommandRun run_command(const std::string& command_line) {
  FILE* pipe = popen(command_line.c_str(), "r");
  CommandRun result;
  if (pipe == nullptr) return result;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) result.out.append(buffer, n);
  result.exit_code = WEXITSTATUS(pclose(pipe));
  return result;
}

#ifdef WIRESIM_EXE
// `wiresim ARGS` with standard error folded into the captured output.
inline CommandRun wiresim(const std::string& args) {
  return run_command(std::string(WIRESIM_EXE) + " " + args + " 2>&1");
}
#endif

}  // namespace wiresim::test_support

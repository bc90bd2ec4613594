// The subcommands of the wiresim command line. Each returns the process exit code:
// 0 success, 1 a limit or acceptance bound violated, 2 bad input, 3 solver failure.
#pragma once

#include <string>

namespace wiresim {

struct VerifyOptions {
  std::string case_name = "all";
  bool json = false;
  bool list = false;
};

int run_verify(const VerifyOptions& options);

}  // namespace wiresim

#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "verify/verify_case.h"

namespace wiresim {

int run_verify(const VerifyOptions& options) {
  const auto& cases = verify_cases();
  if (options.list) {
    for (const VerifyCase& c : cases) std::printf("%-12s %s\n", c.name, c.description);
    return 0;
  }
  bool known = options.case_name == "all";
  for (const VerifyCase& c : cases) known = known || options.case_name == c.name;
  if (!known) {
    std::fprintf(stderr,
                 "wiresim verify: unknown case '%s'; known cases:", options.case_name.c_str());
    for (const VerifyCase& c : cases) std::fprintf(stderr, " %s", c.name);
    std::fprintf(stderr, " all\n");
    return 2;
  }
  bool all_passed = true;
  for (const VerifyCase& c : cases) {
    if (options.case_name != "all" && options.case_name != c.name) continue;
    const CaseResult result = c.run();
    all_passed = all_passed && result.passed;
    if (options.json) {
      std::printf(
          "%s\n",
          result.json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    } else {
      std::printf("%s%s: %s\n\n", result.text.c_str(), c.name, result.passed ? "PASS" : "FAIL");
    }
    std::fflush(stdout);
  }
  return all_passed ? 0 : 1;
}

}  // namespace wiresim

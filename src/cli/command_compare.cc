// `wiresim compare OLD_DIR NEW_DIR [--tolerance T] [--allow-missing]`: exit 0 when nothing got
// worse beyond the tolerance, 1 when something did (a pass became a fail, the run now fails, a
// result moved in its unsafe direction), 2 when the runs cannot be compared (a file missing,
// unreadable or corrupt, cables that do not match, a bad tolerance).
#include <exception>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "reports/compare.h"

namespace wiresim {

int run_compare(const CompareOptions& options) {
  reports::RunComparison comparison;
  try {
    comparison = reports::compare_runs(options.old_dir, options.new_dir,
                                       {options.tolerance, options.allow_missing});
  } catch (const std::exception& e) {
    fmt::print(stderr, "wiresim: error: {}\n", e.what());
    return kExitBadInput;
  }
  for (const std::string& line : reports::describe(comparison)) fmt::print("{}\n", line);
  return comparison.worse() ? kExitLimitViolated : kExitOk;
}

}  // namespace wiresim

// `wiresim compare OLD_DIR NEW_DIR [--tolerance T]`: exit 0 when nothing got worse beyond the
// tolerance, 1 when something did, 2 when a run's files cannot be read.
#include <fmt/format.h>

#include <exception>

#include "cli/commands.h"
#include "reports/compare.h"

namespace wiresim {

int run_compare(const CompareOptions& options) {
  std::vector<reports::Change> changes;
  try {
    changes = reports::compare_runs(options.old_dir, options.new_dir, options.tolerance);
  } catch (const std::exception& e) {
    fmt::print(stderr, "wiresim: error: {}\n", e.what());
    return 2;
  }
  bool worse = false;
  for (const reports::Change& c : changes) {
    fmt::print("{}\n", reports::describe(c));
    worse = worse || c.worse;
  }
  if (changes.empty()) {
    fmt::print("no change beyond a relative {:.3g}\n", options.tolerance);
  }
  return worse ? 1 : 0;
}

}  // namespace wiresim

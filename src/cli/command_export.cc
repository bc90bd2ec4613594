// `wiresim export DIR --vtk`: the ParaView files of a finished run (DIR/vtk/, render/vtk_export.h)
// from its results alone. DIR is replaced as a whole, atomically, like `wiresim render` replaces
// it. Exit 0 ok, 2 results unreadable, no format asked for, or DIR not a wiresim output, 4 the
// output cannot be written.
#include <filesystem>

#include <fmt/format.h>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/run_results.h"
#include "render/vtk_export.h"
#include "sim/output_dir.h"

namespace wiresim {

int run_export(const ExportOptions& options) {
  if (!options.vtk) {
    fmt::print(stderr, "wiresim: error: export: name a format to write (--vtk)\n");
    return kExitBadInput;
  }
  const std::filesystem::path dir = options.results_dir;
  ResultsFile results;
  if (const int code = read_run_results(dir, options.allow_outside, results); code != kExitOk) {
    return code;
  }
  StagedDirectory staged(dir, rewrite_staging(results));
  const render::VtkSummary vtk = render::write_vtk(results, staged.path());
  staged.carry_over_previous();
  staged.commit();
  fmt::print("exported {} steps to {}\n", vtk.steps, (dir / "vtk" / "wiresim.pvd").string());
  return kExitOk;
}

}  // namespace wiresim

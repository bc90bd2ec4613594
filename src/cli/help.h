// The footers of `wiresim --help` and of each command's `--help`: the command's exit codes (the
// constants of cli/exit_codes.h, so help and behaviour cannot drift apart) and an example that
// runs from the root of the source tree.
#pragma once

#include <string>

namespace wiresim {

std::string main_help_footer();
std::string run_help_footer();
std::string validate_help_footer();
std::string render_help_footer();
std::string export_help_footer();
std::string compare_help_footer();
std::string verify_help_footer();
std::string sweep_help_footer();
std::string sweep_merge_help_footer();
std::string optimize_help_footer();

}  // namespace wiresim

// The wiresim command line.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"wiresim: quasi-static simulation of cables and hoses on moving industrial robots"};
  app.set_version_flag("--version", std::string(WIRESIM_VERSION));
  app.require_subcommand(1);

  wiresim::VerifyOptions verify;
  CLI::App* verify_cmd = app.add_subcommand(
      "verify", "Run the verification suite (SPEC benchmarks with acceptance bounds)");
  verify_cmd->add_option("case", verify.case_name, "Case name or 'all' (see --list)")->default_val("all");
  verify_cmd->add_flag("--json", verify.json, "Print one JSON object per case instead of tables");
  verify_cmd->add_flag("--list", verify.list, "List the cases and exit");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (verify_cmd->parsed()) return wiresim::run_verify(verify);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wiresim: error: %s\n", e.what());
    return 3;
  }
  return 2;
}

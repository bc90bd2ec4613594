#include "sweep/sweep_input.h"

#include <filesystem>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "contact/untrusted_file.h"
#include "job/load_job.h"

namespace wiresim::sweep {

namespace fs = std::filesystem;

std::optional<SweepInput> load_sweep_input(const std::string& job_path,
                                           const std::vector<VaryArgument>& arguments,
                                           bool allow_outside, std::vector<std::string>& problems) {
  SweepInput in;
  // The job itself, with every check `run` makes: a job that is bad for every variant is bad
  // input, not a sweep of failures.
  try {
    in.job = load_job(job_path, LoadOptions{allow_outside});
  } catch (const JobError& e) {
    problems.push_back(e.what());
    return std::nullopt;
  }
  in.base.path = job_path;
  in.base.folder = fs::absolute(in.job.path).parent_path();
  in.base.files = in.job.files;
  try {
    // load_job read and guarded this file (size, depth, aliases) a moment ago.
    in.base.tree = YAML::Load(read_regular_file(job_path, std::size_t{64} << 20));
  } catch (const std::exception& e) {
    problems.push_back(fmt::format("{}: cannot read the job file again: {}", job_path, e.what()));
    return std::nullopt;
  }
  for (const VaryArgument& argument : arguments) {
    try {
      in.varies.push_back(check_vary(in.base.tree, argument, job_path));
    } catch (const KeyPathError& e) {
      problems.push_back(format_diagnostic(JobDiagnostic{e.where(), e.what()}));
    } catch (const VaryError& e) {
      problems.push_back(e.what());
    }
  }
  if (!problems.empty()) return std::nullopt;
  for (const Vary& v : in.varies) in.file_key_varied |= is_file_key(in.base, v.indexed_path);
  return in;
}

VariantCheck check_variant(const SweepInput& input, const std::string& yaml_text,
                           const std::string& variant_file, bool allow_outside) {
  VariantCheck out;
  try {
    out.job = parse_job(yaml_text, input.job.path, LoadOptions{allow_outside});
  } catch (const JobError& e) {
    // The lines and columns are the variant file's: name it.
    for (JobDiagnostic d : e.diagnostics()) {
      if (d.mark.file == input.job.path.string()) d.mark.file = variant_file;
      out.diagnostics += format_diagnostic(d) + "\n";
    }
  }
  return out;
}

}  // namespace wiresim::sweep

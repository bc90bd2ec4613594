#include "sweep/variant_job.h"

#include <fmt/format.h>

#include "sim/output_error.h"

namespace wiresim::sweep {
namespace {

YAML::Node node_at(const YAML::Node& tree, const std::string& indexed_path,
                   const std::string& file) {
  return resolve_key_path(tree, parse_key_path(indexed_path), file).node;
}

// A comment line holds no line break or other control character.
std::string comment_text(std::string text) {
  for (char& c : text) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return text;
}

// Sets the scalar the node refers to (yaml-cpp's assignment writes into the tree).
void set_scalar(YAML::Node node, const std::string& value) {
  node = value;
}

}  // namespace

bool is_file_key(const BaseJob& base, const std::string& indexed_path) {
  for (const JobFileReference& f : base.files) {
    if (f.key_path == indexed_path) return true;
  }
  return false;
}

std::string variant_yaml(const BaseJob& base, const std::vector<Vary>& varies,
                         const Variant& variant, const std::filesystem::path& relative_to) {
  const YAML::Node tree = YAML::Clone(base.tree);
  const std::string file = base.path.string();
  const auto written = [&](const std::filesystem::path& absolute) {
    return relative_to.empty() ? absolute.string()
                               : absolute.lexically_relative(relative_to).string();
  };
  for (const JobFileReference& f : base.files) {
    set_scalar(node_at(tree, f.key_path, file), written(f.resolved));
  }
  std::string header =
      fmt::format("# wiresim sweep: variant {} of {}\n", variant.id, comment_text(file));
  for (std::size_t i = 0; i < varies.size(); ++i) {
    std::string value = variant.values[i];
    if (is_file_key(base, varies[i].indexed_path)) {
      std::filesystem::path p(value);
      if (p.is_relative()) p = base.folder / p;
      value = written(p.lexically_normal());
    }
    set_scalar(node_at(tree, varies[i].indexed_path, file), value);
    header += fmt::format("#   {} = {} (job: {})\n", varies[i].indexed_path,
                          comment_text(variant.values[i]), comment_text(varies[i].job_value));
  }
  if (!base.files.empty() && relative_to.empty()) {
    header += fmt::format("# File names are absolute, resolved from the job's folder {}\n",
                          comment_text(base.folder.string()));
  } else if (!base.files.empty()) {
    header +=
        fmt::format("# File names are relative to this file's folder (the job's folder: {})\n",
                    comment_text(base.folder.string()));
  }
  YAML::Emitter out;
  out << tree;
  return header + out.c_str() + "\n";
}

ProcessTask variant_task(const std::filesystem::path& exe, const std::filesystem::path& folder,
                         const std::string& id, bool no_render, bool allow_outside) {
  ProcessTask task;
  task.argv = {exe.string(), "run", "variants/" + id + ".yaml", "-o", "runs/" + id, "-q"};
  if (no_render) task.argv.push_back("--no-render");
  if (allow_outside) task.argv.push_back("--allow-outside");
  task.cwd = std::filesystem::absolute(folder);
  task.log = task.cwd / "runs" / ("." + id + ".log");
  return task;
}

void keep_variant_log(const ProcessTask& task, const std::filesystem::path& run_dir) {
  std::error_code ec;
  std::filesystem::create_directories(run_dir, ec);
  if (ec) throw OutputError(run_dir, "create the folder", ec.message());
  std::filesystem::rename(task.log, run_dir / "log.txt", ec);
  if (ec && std::filesystem::exists(task.log)) {
    throw OutputError(run_dir / "log.txt", "write", ec.message());
  }
}

}  // namespace wiresim::sweep

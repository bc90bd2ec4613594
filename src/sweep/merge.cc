#include "sweep/merge.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "job/load_job.h"
#include "sim/job_json.h"
#include "sim/output_error.h"
#include "sweep/key_path.h"

namespace wiresim::sweep {
namespace {

namespace fs = std::filesystem;

std::optional<nlohmann::json> read_json(const fs::path& file, std::string& error) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    error = fmt::format("{} is unreadable: {}", file.string(), e.what());
    return std::nullopt;
  }
}

std::string brief(const nlohmann::json& j) {
  if (j.is_null()) return "nothing";
  if (j.is_string()) return j.get<std::string>();
  if (j.is_number()) return fmt::format("{:.12g}", j.get<double>());
  std::string text = j.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

bool same_value(const nlohmann::json& in_run, const Vary& vary, const std::string& value) {
  if (in_run.is_number()) {
    const std::optional<double> x = parse_number(value);
    return x && *x == in_run.get<double>();
  }
  if (in_run.is_boolean())
    return is_bool_word(value) && (value[0] == 't' || value[0] == 'T') == in_run.get<bool>();
  (void)vary;
  return in_run.is_string() && in_run.get<std::string>() == value;
}

// How the run ended, from its report.json: a run that stopped is a solver failure, a check not
// passed a violated limit (the exit codes of `wiresim run`).
ProcessOutcome outcome_from_report(const fs::path& dir) {
  ProcessOutcome p;
  p.started = true;
  std::string error;
  const std::optional<nlohmann::json> report = read_json(dir / "report.json", error);
  if (!report || !report->is_object()) {
    p.error = error.empty() ? fmt::format(
                                  "{} has no report.json and no variant.json: how its run "
                                  "ended is unknown",
                                  dir.string())
                            : error;
    return p;
  }
  if (report->value("status", std::string()) == "failed") {
    p.exit_code = 3;
    return p;
  }
  p.exit_code = 0;
  const auto checks = report->find("checks");
  if (checks != report->end() && checks->is_array()) {
    for (const nlohmann::json& c : *checks) {
      if (!c.is_object() || c.value("status", std::string()) != "passed") p.exit_code = 1;
    }
  }
  return p;
}

// Where the run's job differs from the variant's, as the variant file reads on this machine
// (only on the path of an error).
std::string difference_to_variant(const fs::path& plan_dir, const std::string& id,
                                  const nlohmann::json& run_job) {
  try {
    const Job variant_job = load_job(plan_dir / "variants" / (id + ".yaml"), LoadOptions{true});
    const std::vector<std::string> keys = differences(
        normalised_job_document(run_job), normalised_job_document(job_document(variant_job)), 4);
    std::string out;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      out += (i == 0 ? "" : ", ") + (i == 3 ? std::string("...") : keys[i]);
    }
    return out;
  } catch (const std::exception&) {
    return "a key the variant file, unreadable here, would show";
  }
}

}  // namespace

void copy_tree(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::create_directories(to, ec);
  if (ec) throw OutputError(to, "create the folder", ec.message());
  for (auto it = fs::recursive_directory_iterator(from); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::path target = to / fs::relative(it->path(), from);
    if (it->is_symlink()) {
      it.disable_recursion_pending();  // a run writes none; never follow one out of the tree
      continue;
    }
    if (it->is_directory()) {
      fs::create_directories(target, ec);
      if (ec) throw OutputError(target, "create the folder", ec.message());
      continue;
    }
    if (!it->is_regular_file()) continue;
    fs::create_hard_link(it->path(), target, ec);
    if (ec) {
      ec.clear();
      fs::copy_file(it->path(), target, fs::copy_options::overwrite_existing, ec);
      if (ec) throw OutputError(target, "copy " + it->path().string() + " to", ec.message());
    }
  }
}

nlohmann::json json_at(const nlohmann::json& document, const std::string& key_path) {
  KeyPath path;
  try {
    path = parse_key_path(key_path);
  } catch (const KeyPathError&) {
    return nullptr;
  }
  const nlohmann::json* node = &document;
  for (const KeySegment& s : path.segments) {
    if (s.kind == KeySegment::Kind::kKey && node->is_object() && node->contains(s.key)) {
      node = &(*node)[s.key];
    } else if (s.kind == KeySegment::Kind::kIndex && node->is_array() && s.index < node->size()) {
      node = &(*node)[s.index];
    } else {
      return nullptr;
    }
  }
  return *node;
}

namespace {

void collect_differences(const nlohmann::json& a, const nlohmann::json& b, const std::string& path,
                         std::size_t limit, std::vector<std::string>& out) {
  if (out.size() >= limit) return;
  const auto key = [&](const std::string& k) { return path.empty() ? k : path + "." + k; };
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key())) {
        if (out.size() < limit) out.push_back(key(it.key()));
      } else {
        collect_differences(it.value(), b[it.key()], key(it.key()), limit, out);
      }
    }
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (!a.contains(it.key()) && out.size() < limit) out.push_back(key(it.key()));
    }
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      collect_differences(a[i], b[i], fmt::format("{}[{}]", path, i), limit, out);
    }
    return;
  }
  if (a != b) out.push_back(path.empty() ? "(the whole document)" : path);
}

}  // namespace

std::vector<std::string> differences(const nlohmann::json& a, const nlohmann::json& b,
                                     std::size_t limit) {
  std::vector<std::string> out;
  collect_differences(a, b, "", limit, out);
  return out;
}

std::vector<MergedRun> identify_runs(const SweepPlan& plan, const fs::path& plan_dir,
                                     const std::vector<fs::path>& run_dirs,
                                     std::vector<std::string>& problems) {
  std::multimap<std::string, std::size_t> by_fingerprint;
  std::map<std::string, std::size_t> by_id;
  for (std::size_t i = 0; i < plan.variants.size(); ++i) {
    by_id[plan.variants[i].id] = i;
    if (plan.variants[i].valid) by_fingerprint.emplace(plan.variants[i].fingerprint, i);
  }
  std::map<std::size_t, fs::path> taken;
  std::vector<MergedRun> runs;
  for (const fs::path& dir : run_dirs) {
    const std::string name = dir.string();
    if (!fs::is_directory(dir)) {
      problems.push_back(
          fmt::format("{}: not a folder (give the run directories, e.g. "
                      "DIR/runs/v*)",
                      name));
      continue;
    }
    std::string error;
    const std::optional<nlohmann::json> record = read_json(dir / "variant.json", error);
    std::optional<nlohmann::json> job = read_json(dir / "job.json", error);
    if (!error.empty()) {
      problems.push_back(error);
      continue;
    }
    if (!record && !job) {
      problems.push_back(fmt::format(
          "{}: holds neither job.json nor variant.json, so it is not the output of `wiresim run` "
          "or of run-variant.sh; it matches no variant of this sweep",
          name));
      continue;
    }
    std::optional<std::size_t> found;
    MergedRun run;
    run.dir = dir;
    const std::string fingerprint = job ? job_fingerprint(*job) : "";
    if (record) {
      const std::string sweep = record->value("sweep", std::string());
      const std::string id = record->value("variant", std::string());
      if (record->value("schema", std::string()) != kRunRecordSchema) {
        problems.push_back(fmt::format("{}/variant.json: not a run record of a sweep (schema '{}')",
                                       name, record->value("schema", std::string())));
        continue;
      }
      if (sweep != plan.id) {
        problems.push_back(fmt::format(
            "{}: a run of variant {} of another sweep (plan {}); this sweep's plan is {} (emit "
            "the sweep again with the same job and --vary, or merge into the sweep it belongs to)",
            name, id, sweep, plan.id));
        continue;
      }
      const auto it = by_id.find(id);
      if (it == by_id.end()) {
        problems.push_back(
            fmt::format("{}: its variant.json names variant '{}', which this sweep "
                        "does not have",
                        name, id));
        continue;
      }
      if (job && fingerprint != plan.variants[it->second].fingerprint) {
        problems.push_back(fmt::format(
            "{}: its variant.json says variant {}, but its job.json is not variants/{}.yaml "
            "(the job differs at {})",
            name, id, id, difference_to_variant(plan_dir, id, *job)));
        continue;
      }
      found = it->second;
      const int code = record->value("exit_code", -1);
      run.process.started = true;
      run.process.exit_code = code;
      if (code > 128 && code <= 128 + 64) run.process.signal = code - 128;
      run.process.seconds = record->value("seconds", 0.0);
    } else {
      const auto [lo, hi] = by_fingerprint.equal_range(fingerprint);
      for (auto it = lo; it != hi && !found; ++it) {
        if (plan.variants[it->second].id == dir.filename().string()) found = it->second;
      }
      for (auto it = lo; it != hi && !found; ++it) {
        if (!taken.count(it->second)) found = it->second;
      }
      if (!found && lo != hi) found = lo->second;  // every one taken: reported as a second run
      if (!found) {
        // What it has at the varied keys, and whether some variant has those.
        std::string has;
        std::vector<std::string> same;
        const nlohmann::json in_run = normalised_job_document(*job);
        for (std::size_t k = 0; k < plan.varies.size(); ++k) {
          const nlohmann::json value = json_at(in_run, plan.varies[k].indexed_path);
          std::string values;
          for (const std::string& v : plan.varies[k].values) {
            values += (values.empty() ? "" : ", ") + v;
          }
          has += fmt::format("{}{} = {} (the sweep's values: {})", has.empty() ? "" : "; ",
                             plan.varies[k].indexed_path, brief(value), values);
        }
        for (const PlanVariant& v : plan.variants) {
          bool all = true;
          for (std::size_t k = 0; k < plan.varies.size(); ++k) {
            all = all && same_value(json_at(in_run, plan.varies[k].indexed_path), plan.varies[k],
                                    v.values[k]);
          }
          if (all) same.push_back(v.id);
        }
        std::string why;
        if (!same.empty()) {
          // The varied keys fit: the rest of the job is another one.
          const std::string where = difference_to_variant(plan_dir, same.front(), *job);
          why = fmt::format(
              "; its varied keys are those of {}, but the rest of its job is not that "
              "variant's (it differs at {}): a run of another job or of another version of it",
              same.front(), where);
        }
        problems.push_back(
            fmt::format("{}: its job.json matches no variant of this sweep: it has {}{}", name,
                        has.empty() ? "no varied key" : has, why));
        continue;
      }
      run.process = outcome_from_report(dir);
    }
    const auto [at, fresh] = taken.emplace(*found, dir);
    if (!fresh) {
      problems.push_back(
          fmt::format("{} and {} are both runs of variant {}; give each variant "
                      "once",
                      at->second.string(), name, plan.variants[*found].id));
      continue;
    }
    run.variant = *found;
    runs.push_back(std::move(run));
  }
  std::sort(runs.begin(), runs.end(),
            [](const MergedRun& a, const MergedRun& b) { return a.variant < b.variant; });
  return runs;
}

}  // namespace wiresim::sweep

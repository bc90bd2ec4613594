#include "sweep/fanout.h"

#include <cstdint>
#include <fstream>

#include <fmt/format.h>

namespace wiresim::sweep {
namespace {

namespace fs = std::filesystem;

std::string fnv1a64(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return fmt::format("fnv1a64:{:016x}", h);
}

const char* type_name(ScalarType t) {
  switch (t) {
    case ScalarType::kNumber:
      return "number";
    case ScalarType::kBool:
      return "bool";
    case ScalarType::kText:
      break;
  }
  return "text";
}

void normalise(nlohmann::json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if ((it.key() == "file" || it.key() == "urdf") && it.value().is_string()) {
        it.value() = fs::path(it.value().get<std::string>()).filename().string();
      } else {
        normalise(it.value());
      }
    }
  } else if (j.is_array()) {
    for (nlohmann::json& item : j) normalise(item);
  }
}

// The plan without its id, the text its id is the fingerprint of.
nlohmann::json plan_body(const SweepPlan& plan) {
  nlohmann::json varied = nlohmann::json::array();
  for (const Vary& v : plan.varies) {
    varied.push_back({{"path", v.path},
                      {"key", v.indexed_path},
                      {"type", type_name(v.type)},
                      {"job_value", v.job_value},
                      {"values", v.values}});
  }
  nlohmann::json variants = nlohmann::json::array();
  for (const PlanVariant& v : plan.variants) {
    variants.push_back({{"id", v.id},
                        {"values", v.values},
                        {"job_file", "variants/" + v.id + ".yaml"},
                        {"valid", v.valid},
                        {"diagnostics", v.diagnostics},
                        {"fingerprint", v.fingerprint}});
  }
  return {{"schema", kPlanSchema},       {"job", plan.job_name},
          {"job_file", plan.job_file},   {"mode", plan.zip ? "zip" : "grid"},
          {"no_render", plan.no_render}, {"varied", varied},
          {"variants", variants}};
}

// Single-quoted for a YAML flow or block scalar.
std::string yaml_quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

nlohmann::json normalised_job_document(nlohmann::json document) {
  normalise(document);
  return document;
}

std::string job_fingerprint(const nlohmann::json& document) {
  return fnv1a64(normalised_job_document(document).dump());
}

void seal_plan(SweepPlan& plan) {
  plan.id = fnv1a64(plan_body(plan).dump());
}

nlohmann::json plan_json(const SweepPlan& plan) {
  nlohmann::json j = plan_body(plan);
  j["id"] = plan.id;
  return j;
}

SweepPlan read_plan(const fs::path& plan_file) {
  std::ifstream in(plan_file);
  if (!in) {
    throw PlanError(fmt::format("{}: cannot be read; give the folder `wiresim sweep --emit` wrote",
                                plan_file.string()));
  }
  SweepPlan plan;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.value("schema", std::string()) != kPlanSchema) {
      throw PlanError(fmt::format("{}: not a sweep plan (schema '{}', expected '{}')",
                                  plan_file.string(), j.value("schema", std::string()),
                                  kPlanSchema));
    }
    plan.id = j.at("id").get<std::string>();
    plan.job_name = j.at("job").get<std::string>();
    plan.job_file = j.at("job_file").get<std::string>();
    plan.zip = j.at("mode").get<std::string>() == "zip";
    plan.no_render = j.at("no_render").get<bool>();
    for (const nlohmann::json& v : j.at("varied")) {
      Vary vary;
      vary.path = v.at("path").get<std::string>();
      vary.indexed_path = v.at("key").get<std::string>();
      const std::string type = v.at("type").get<std::string>();
      vary.type = type == "number" ? ScalarType::kNumber
                  : type == "bool" ? ScalarType::kBool
                                   : ScalarType::kText;
      vary.job_value = v.at("job_value").get<std::string>();
      vary.values = v.at("values").get<std::vector<std::string>>();
      plan.varies.push_back(std::move(vary));
    }
    for (const nlohmann::json& v : j.at("variants")) {
      PlanVariant variant;
      variant.id = v.at("id").get<std::string>();
      variant.values = v.at("values").get<std::vector<std::string>>();
      variant.valid = v.at("valid").get<bool>();
      variant.diagnostics = v.at("diagnostics").get<std::string>();
      variant.fingerprint = v.at("fingerprint").get<std::string>();
      if (variant.values.size() != plan.varies.size()) {
        throw PlanError(fmt::format("{}: variant {} has {} values for {} varied keys",
                                    plan_file.string(), variant.id, variant.values.size(),
                                    plan.varies.size()));
      }
      plan.variants.push_back(std::move(variant));
    }
  } catch (const nlohmann::json::exception& e) {
    throw PlanError(fmt::format("{}: unreadable sweep plan: {}", plan_file.string(), e.what()));
  }
  const std::string written = plan.id;
  seal_plan(plan);
  if (plan.id != written) {
    throw PlanError(
        fmt::format("{}: the plan was changed after `wiresim sweep --emit` wrote it "
                    "(its id {} does not match its contents, {})",
                    plan_file.string(), written, plan.id));
  }
  return plan;
}

std::vector<std::string> runnable_ids(const SweepPlan& plan) {
  std::vector<std::string> ids;
  for (const PlanVariant& v : plan.variants) {
    if (v.valid) ids.push_back(v.id);
  }
  return ids;
}

std::string values_label(const SweepPlan& plan, const PlanVariant& variant) {
  std::string out;
  for (std::size_t i = 0; i < plan.varies.size(); ++i) {
    out += fmt::format("{}{}={}", i == 0 ? "" : " ", plan.varies[i].path, variant.values[i]);
  }
  return out;
}

std::string shell_quote(const std::string& word) {
  bool safe = !word.empty();
  for (const char c : word) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '/' || c == '.' || c == '_' || c == '-' || c == '+' || c == ':' ||
                    c == '=';
    safe = safe && ok;
  }
  if (safe) return word;
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string run_variant_script(const SweepPlan& plan) {
  std::string options = "-q --allow-outside";
  if (plan.no_render) options += " --no-render";
  return fmt::format(
      R"SH(#!/bin/sh
# wiresim sweep --emit: runs one variant of the sweep of {job} where a CI job or a Slurm task
# runs it:
#   sh DIR/run-variant.sh ID          (WIRESIM: the wiresim executable, default: wiresim in PATH)
# The run's output goes to DIR/runs/ID/, with its log.txt and variant.json (which sweep and
# variant it is, how it ended), what `wiresim sweep merge DIR RUN_DIRS...` reads. The exit code
# is the run's.
set -u
here=$(CDPATH= cd -- "$(dirname -- "$0")" && pwd) || exit 2
id=${{1:-}}
case "$id" in
  ''|*[!a-z0-9]*) id_ok=no ;;
  *) id_ok=yes ;;
esac
if [ "$id_ok" != yes ] || [ ! -f "$here/variants/$id.yaml" ]; then
  echo "run-variant.sh: '$id' is not a variant of this sweep (its ids: $here/plan.json)" >&2
  exit 2
fi
run="$here/runs/$id"
mkdir -p "$here/runs" || exit 4
# What an earlier attempt left without a run's output (only its log and record) goes.
if [ -d "$run" ] && [ ! -e "$run/.wiresim-output" ]; then
  rm -f "$run/log.txt" "$run/variant.json"
  rmdir "$run" 2>/dev/null
fi
log="$here/runs/.$id.log"
start=$(date +%s)
"${{WIRESIM:-wiresim}}" run "$here/variants/$id.yaml" -o "$run" {options} >"$log" 2>&1
code=$?
end=$(date +%s)
mkdir -p "$run" && mv -f "$log" "$run/log.txt" || exit 4
printf '{{"schema": "{record}", "sweep": "{plan}", "variant": "%s", "exit_code": %d, "seconds": %d}}\n' \
  "$id" "$code" "$((end - start))" >"$run/variant.json" || exit 4
cat "$run/log.txt"
exit "$code"
)SH",
      fmt::arg("job", plan.job_file), fmt::arg("options", options),
      fmt::arg("record", kRunRecordSchema), fmt::arg("plan", plan.id));
}

std::string github_matrix(const SweepPlan& plan) {
  nlohmann::json include = nlohmann::json::array();
  for (const PlanVariant& v : plan.variants) {
    if (v.valid) include.push_back({{"variant", v.id}, {"values", values_label(plan, v)}});
  }
  if (include.size() > kGithubMatrixMax) {
    throw PlanError(fmt::format(
        "--emit github: {} variants to run, more than the {} jobs a GitHub Actions matrix may "
        "generate; vary fewer values, split the sweep, or use --emit slurm",
        include.size(), kGithubMatrixMax));
  }
  return nlohmann::json{{"include", include}}.dump() + "\n";
}

std::string gitlab_include(const SweepPlan& plan, const std::string& dir) {
  const std::vector<std::string> ids = runnable_ids(plan);
  if (ids.size() > kGitlabMatrixMax) {
    throw PlanError(fmt::format(
        "--emit gitlab: {} variants to run, more than the {} jobs a GitLab parallel:matrix may "
        "generate; vary fewer values, split the sweep, or use --emit slurm",
        ids.size(), kGitlabMatrixMax));
  }
  std::string list;
  for (const std::string& id : ids) list += (list.empty() ? "" : ", ") + yaml_quote(id);
  const std::string q = yaml_quote(dir);
  return fmt::format(
      R"SH(# wiresim sweep --emit gitlab: the variants of {job}, one job each ({n} jobs).
# A child pipeline: the parent's job `wiresim-emit` writes {dir}/ as its artifact, and a
# trigger job runs this file (docs/sweeps.md):
#   trigger: {{include: [{{artifact: {dir}/gitlab-ci.yml, job: wiresim-emit}}], strategy: depend}}
# with the variable PARENT_PIPELINE_ID: $CI_PIPELINE_ID. The jobs call $WIRESIM (default:
# wiresim in PATH): run them where the image has wiresim, or set WIRESIM among the trigger
# job's variables, which this pipeline inherits.
stages: [run, merge]

wiresim-variant:
  stage: run
  needs:
    - pipeline: $PARENT_PIPELINE_ID
      job: wiresim-emit
  parallel:
    matrix:
      - VARIANT: [{list}]
  script:
    - {script_line}
  allow_failure:
    exit_codes: [1]
  artifacts:
    when: always
    paths:
      - {qdir_runs}

wiresim-merge:
  stage: merge
  when: always
  needs:
    - pipeline: $PARENT_PIPELINE_ID
      job: wiresim-emit
    - job: wiresim-variant
  script:
    - {merge_line}
  artifacts:
    when: always
    paths:
      - {qdir}
)SH",
      fmt::arg("job", plan.job_file), fmt::arg("n", ids.size()), fmt::arg("dir", dir),
      fmt::arg("list", list), fmt::arg("qdir", q),
      fmt::arg("script_line",
               yaml_quote("sh " + shell_quote(dir + "/run-variant.sh") + " \"$VARIANT\"")),
      fmt::arg("qdir_runs", yaml_quote(dir + "/runs/$VARIANT/")),
      fmt::arg("merge_line", yaml_quote("${WIRESIM:-wiresim} sweep merge " + shell_quote(dir) +
                                        " " + shell_quote(dir) + "/runs/v*")));
}

std::string slurm_script(const SweepPlan& plan, const fs::path& abs_dir, const fs::path& exe) {
  const std::vector<std::string> ids = runnable_ids(plan);
  std::string cases;
  std::size_t k = 0;
  for (const PlanVariant& v : plan.variants) {
    if (!v.valid) continue;
    std::string label = values_label(plan, v);
    for (char& c : label) {
      if (static_cast<unsigned char>(c) < 0x20) c = '?';
    }
    cases += fmt::format("  {}) variant={} ;;  # {}\n", k++, v.id, label);
  }
  const std::string dir = abs_dir.string();
  return fmt::format(
      R"SH(#!/bin/bash
# wiresim sweep --emit slurm: the variants of {job}, one array task each ({n} tasks).
#   sbatch {qdir}/sweep.sbatch
# then, when every task has ended:
#   wiresim sweep merge {qdir} {qdir}/runs/v*
#SBATCH --job-name=wiresim-sweep
#SBATCH --array=0-{last}
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output={dir}/runs/slurm-%A_%a.out
set -u
case "${{SLURM_ARRAY_TASK_ID:?run this script with sbatch: it is a Slurm job array}}" in
{cases}  *) echo "sweep.sbatch: no variant for array task $SLURM_ARRAY_TASK_ID" >&2; exit 2 ;;
esac
export WIRESIM=${{WIRESIM:-{qexe}}}
exec sh {qscript} "$variant"
)SH",
      fmt::arg("job", plan.job_file), fmt::arg("n", ids.size()), fmt::arg("qdir", shell_quote(dir)),
      fmt::arg("last", ids.empty() ? 0 : ids.size() - 1), fmt::arg("dir", dir),
      fmt::arg("cases", cases), fmt::arg("qexe", shell_quote(exe.string())),
      fmt::arg("qscript", shell_quote(dir + "/run-variant.sh")));
}

}  // namespace wiresim::sweep

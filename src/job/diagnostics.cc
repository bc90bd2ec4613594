#include "job/diagnostics.h"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

namespace wiresim {

std::string format_diagnostic(const JobDiagnostic& d) {
  std::string out = d.mark.file;
  if (d.mark.line > 0) out += fmt::format(":{}:{}", d.mark.line, d.mark.column);
  if (!d.mark.key_path.empty()) out += ": " + d.mark.key_path;
  return out + ": " + d.message;
}

std::string format_warning(const JobDiagnostic& d) {
  return format_diagnostic(JobDiagnostic{d.mark, "warning: " + d.message});
}

namespace {
std::string join_lines(const std::vector<JobDiagnostic>& diagnostics) {
  std::string out;
  for (const JobDiagnostic& d : diagnostics) {
    if (!out.empty()) out += '\n';
    out += format_diagnostic(d);
  }
  return out;
}
}  // namespace

JobError::JobError(std::vector<JobDiagnostic> diagnostics)
    : std::runtime_error(join_lines(diagnostics)), diagnostics_(std::move(diagnostics)) {}

namespace job_detail {

SourceMark Diagnostics::mark(const YAML::Mark& mark, std::string key_path) const {
  SourceMark out;
  out.file = file_;
  if (!mark.is_null() && mark.line >= 0) {
    out.line = mark.line + 1;  // yaml-cpp counts from 0
    out.column = mark.column + 1;
  }
  out.key_path = std::move(key_path);
  return out;
}

void Diagnostics::error(const YAML::Mark& yaml_mark, std::string key_path, std::string message) {
  error(mark(yaml_mark, std::move(key_path)), std::move(message));
}

void Diagnostics::error(SourceMark where, std::string message) {
  if (list_.size() >= kMaxDiagnostics) {
    ++dropped_;
    return;
  }
  list_.push_back({std::move(where), std::move(message)});
}

namespace {

// Stable: problems found at the same place keep the order they were found in.
void sort_by_position(std::vector<JobDiagnostic>& list) {
  std::stable_sort(list.begin(), list.end(), [](const JobDiagnostic& a, const JobDiagnostic& b) {
    return std::pair(a.mark.line, a.mark.column) < std::pair(b.mark.line, b.mark.column);
  });
}

}  // namespace

void Diagnostics::warning(const YAML::Mark& yaml_mark, std::string key_path, std::string message) {
  warning(mark(yaml_mark, std::move(key_path)), std::move(message));
}

void Diagnostics::warning(SourceMark where, std::string message) {
  if (warnings_.size() < kMaxDiagnostics)
    warnings_.push_back({std::move(where), std::move(message)});
}

std::vector<JobDiagnostic> Diagnostics::warnings() const {
  std::vector<JobDiagnostic> sorted = warnings_;
  sort_by_position(sorted);
  return sorted;
}

void Diagnostics::throw_if_any() const {
  if (list_.empty()) return;
  std::vector<JobDiagnostic> sorted = list_;
  sort_by_position(sorted);
  if (dropped_ > 0) {
    SourceMark where;
    where.file = file_;
    sorted.push_back({where, fmt::format("{} more problems not shown", dropped_)});
  }
  throw JobError(std::move(sorted));
}

}  // namespace job_detail
}  // namespace wiresim

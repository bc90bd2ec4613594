// Collecting job-file problems while parsing goes on, so one run reports all of them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <yaml-cpp/mark.h>

#include "job/load_job.h"

namespace wiresim::job_detail {

class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}

  [[nodiscard]] const std::string& file() const { return file_; }

  // A SourceMark in this file from a yaml-cpp mark (0-based; null marks give line 0).
  [[nodiscard]] SourceMark mark(const YAML::Mark& mark, std::string key_path) const;

  void error(const YAML::Mark& mark, std::string key_path, std::string message);
  void error(SourceMark mark, std::string message);
  // Something doubtful that does not reject the job (Job::warnings).
  void warning(const YAML::Mark& mark, std::string key_path, std::string message);
  void warning(SourceMark mark, std::string message);
  // The warnings so far, sorted by position.
  [[nodiscard]] std::vector<JobDiagnostic> warnings() const;

  [[nodiscard]] bool empty() const { return list_.empty(); }
  [[nodiscard]] std::size_t count() const { return list_.size(); }

  // Throws JobError with every diagnostic, sorted by position, if there is any.
  void throw_if_any() const;

 private:
  // A file with hundreds of errors is one mistake repeated; the first ones are enough.
  static constexpr std::size_t kMaxDiagnostics = 100;

  std::string file_;
  std::vector<JobDiagnostic> list_;
  std::size_t dropped_ = 0;
  std::vector<JobDiagnostic> warnings_;
};

}  // namespace wiresim::job_detail

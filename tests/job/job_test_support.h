// Helpers for the job-loader tests: parse inline YAML and check the diagnostics it produces.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "job/load_job.h"

namespace wiresim::test {

inline std::filesystem::path source_dir() {
  return WIRESIM_SOURCE_DIR;
}

// A fresh, empty folder for one test's files (job files, CSVs, STLs), removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (std::string("wiresim_job_") + info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  // Writes text to name inside the folder and returns the file's path.
  std::filesystem::path write(const std::string& name, std::string_view text) const {
    const std::filesystem::path file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

 private:
  std::filesystem::path path_;
};

// Every diagnostic of a job that must be rejected; a job that loads fails the test.
inline std::vector<JobDiagnostic> job_errors(std::string_view yaml,
                                             const std::filesystem::path& path = "bad.yaml") {
  try {
    (void)parse_job(yaml, path);
  } catch (const JobError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "the job was accepted:\n" << yaml;
  return {};
}

// The job must be rejected with exactly one diagnostic, at line:column with this key path and
// a message containing fragment.
inline void expect_single_error(std::string_view yaml, int line, int column,
                                std::string_view key_path, std::string_view fragment) {
  const std::vector<JobDiagnostic> errors = job_errors(yaml);
  ASSERT_EQ(errors.size(), 1u) << [&] {
    std::string all;
    for (const auto& e : errors) all += format_diagnostic(e) + "\n";
    return all;
  }();
  const JobDiagnostic& d = errors.front();
  EXPECT_EQ(d.mark.file, "bad.yaml");
  EXPECT_EQ(d.mark.line, line) << format_diagnostic(d);
  EXPECT_EQ(d.mark.column, column) << format_diagnostic(d);
  EXPECT_EQ(d.mark.key_path, key_path) << format_diagnostic(d);
  EXPECT_NE(d.message.find(fragment), std::string::npos)
      << "message '" << d.message << "' lacks '" << fragment << "'";
}

// base with the one occurrence of from replaced by to (a test fails if it is not exactly one).
inline std::string with(std::string_view base, std::string_view from, std::string_view to) {
  std::string text(base);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return text;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// A minimal valid job without a robot: one cable between two world clamps 1 m apart. Tests
// append or replace pieces; the cable's keys start on line 3 (see the line numbers in tests).
inline constexpr std::string_view kWorldJob = R"(cables:
  - name: c
    length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {position: [0, 0, 0], tangent: [1, 0, 0]}
      - {position: [1, 0, 0], tangent: [1, 0, 0]}
)";

// A minimal valid two-joint robot job (revolute then prismatic); the robot starts on line 1.
inline constexpr std::string_view kRobotJob = R"(robot:
  joints:
    - {name: J1, a: 0, alpha: 0, d: 0.5, limits: [-90, 90]}
    - {name: J2, type: prismatic, a: 0.3, alpha: 90, limits: [0, 0.5]}
trajectory:
  waypoints:
    - {time: 0, joints: [0, 0.1]}
    - {time: 2, joints: [45, 0.2]}
  steps: 10
cables:
  - name: c
    length: 2
    radius: 0.01
    youngs_modulus: 1.0e9
    attachments:
      - {link: 1, position: [0, 0, 0]}
      - {link: 2, position: [0, 0, 0.1], tangent: [0, 0, 1]}
)";

}  // namespace wiresim::test

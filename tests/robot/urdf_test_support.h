// A scratch folder for URDF tests: URDF text and mesh files written to disk, removed afterwards.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "robot/urdf_error.h"

namespace wiresim::test {

class UrdfFolder : public testing::Test {
 protected:
  void SetUp() override {
    const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("wiresim_urdf_" + std::to_string(getpid()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Writes `text` to dir/name and returns the path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_ / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  std::filesystem::path dir_;
};

// The UrdfError that `action` throws; fails the test if it throws none.
template <typename Action>
UrdfError urdf_error(Action action) {
  try {
    action();
  } catch (const UrdfError& e) {
    return e;
  }
  ADD_FAILURE() << "no UrdfError thrown";
  return UrdfError("", {}, "", "");
}

}  // namespace wiresim::test

// Errors of URDF import. UrdfError: the file itself is bad (where in it, and what).
// UrdfOptionError: the file is fine but what the job asks of it is not (a joint or link it lacks, a
// tip that is not below the base); the job loader reports that at the job's own key.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "robot/urdf_model.h"

namespace wiresim {

// what() is "FILE:LINE:COLUMN: KEY.PATH: message", with LINE:COLUMN left out when unknown (a file
// that cannot be read) and KEY.PATH the element path, e.g. "joint[joint_a3].origin.xyz".
class UrdfError : public std::runtime_error {
 public:
  UrdfError(std::filesystem::path file, UrdfPosition where, std::string key_path,
            std::string message);

  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  [[nodiscard]] int line() const { return where_.line; }
  [[nodiscard]] int column() const { return where_.column; }
  [[nodiscard]] const std::string& key_path() const { return key_path_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::filesystem::path file_;
  UrdfPosition where_;
  std::string key_path_;
  std::string message_;
};

// option(): which request was wrong, as the job would spell it: "base_link", "tip_link",
// "joints[2]" or "hold.<joint name>". what() is "option: message".
class UrdfOptionError : public std::invalid_argument {
 public:
  UrdfOptionError(std::string option, std::string message);

  [[nodiscard]] const std::string& option() const { return option_; }
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  std::string option_;
  std::string message_;
};

}  // namespace wiresim

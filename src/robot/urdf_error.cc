#include "robot/urdf_error.h"

#include <utility>

namespace wiresim {
namespace {

std::string located(const std::filesystem::path& file, UrdfPosition where,
                    const std::string& key_path, const std::string& message) {
  std::string out = file.string();
  if (where.line > 0) {
    out.append(":").append(std::to_string(where.line));
    out.append(":").append(std::to_string(where.column > 0 ? where.column : 1));
  }
  out.append(": ");
  if (!key_path.empty()) out.append(key_path).append(": ");
  return out.append(message);
}

}  // namespace

UrdfError::UrdfError(std::filesystem::path file, UrdfPosition where, std::string key_path,
                     std::string message)
    : std::runtime_error(located(file, where, key_path, message)),
      file_(std::move(file)),
      where_(where),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

UrdfOptionError::UrdfOptionError(std::string option, std::string message)
    : std::invalid_argument(option + ": " + message),
      option_(std::move(option)),
      message_(std::move(message)) {}

}  // namespace wiresim

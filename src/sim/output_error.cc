#include "sim/output_error.h"

#include <cstring>
#include <string>

#include <fmt/format.h>

namespace wiresim {

OutputError::OutputError(const std::filesystem::path& path, std::string_view action,
                         std::string_view reason)
    : std::runtime_error(fmt::format("cannot {} '{}': {}", action, path.string(), reason)),
      path_(path) {}

OutputError::OutputError(const std::filesystem::path& path, std::string_view action,
                         int errno_value)
    : OutputError(path, action, std::string_view(std::strerror(errno_value))) {}

}  // namespace wiresim

// The two ways an output directory fails: wiresim must not replace what is there (bad input,
// exit 2), or the file system refuses the write (exit 4). Both name the path and why.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace wiresim {

// The output cannot be written: a read-only folder, a full disk, a file where a folder must be.
// what() is "cannot ACTION 'PATH': REASON".
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::filesystem::path& path, std::string_view action, std::string_view reason);
  // The reason is strerror(errno_value).
  OutputError(const std::filesystem::path& path, std::string_view action, int errno_value);

  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

// The output path names something wiresim must not replace: a folder it did not write, the
// working directory, a file, a symbolic link. Found before anything is touched; what() names the
// path and what is there.
class UnsafeOutput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wiresim

// What the fuzz targets share: reporting a finding, and handing the input to readers that take a
// path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include <unistd.h>

namespace wiresim::fuzz {

// The input as text (readers of text formats get every byte, NULs included).
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A broken contract: says which, then aborts, which libFuzzer and the replay both report as a
// crash with this input.
[[noreturn]] inline void finding(std::string_view what) {
  std::fprintf(stderr, "fuzz finding: %.*s\n", static_cast<int>(what.size()), what.data());
  std::fflush(stderr);
  std::abort();
}

// One file per process in the temporary folder that each input is written to before a reader
// that takes a path opens it (the readers' own file handling is then part of what is tested).
// Removed when the process ends normally.
class InputFile {
 public:
  explicit InputFile(std::string_view name)
      : path_(std::filesystem::temp_directory_path() /
              ("wiresim-fuzz-" + std::to_string(getpid()) + "-" + std::string(name))) {}
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }

  // Replaces the file's contents with the input; a failed write is the machine's fault, not a
  // finding, but fuzzing on would test nothing, so it aborts too.
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) finding("cannot write the input to " + path_.string());
    return path_;
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace wiresim::fuzz

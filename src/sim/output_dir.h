// Atomic output: a run's directory appears complete or not at all.
#pragma once

#include <filesystem>
#include <string_view>

namespace wiresim {

// Writes go into a fresh temporary sibling of the final directory; commit() renames it into
// place, replacing an existing directory only then. Without commit() (an exception, a bad
// input found late) the destructor removes the temporary, so nothing is left behind.
class StagedDirectory {
 public:
  // Creates the parent of final_dir if needed and the temporary sibling. Throws
  // std::filesystem::filesystem_error when that is impossible.
  explicit StagedDirectory(std::filesystem::path final_dir);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return staging_; }
  [[nodiscard]] const std::filesystem::path& final_path() const { return final_; }

  // Writes a whole file into the staging directory (relative name). Throws on I/O errors.
  void write_file(const std::filesystem::path& name, std::string_view contents) const;

  // Moves the staging directory to the final path (the old one, if any, is removed first).
  void commit();

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace wiresim

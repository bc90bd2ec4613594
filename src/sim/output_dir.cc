#include "sim/output_dir.h"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace wiresim {

namespace fs = std::filesystem;

StagedDirectory::StagedDirectory(fs::path final_dir) : final_(std::move(final_dir)) {
  if (final_.filename().empty()) final_ = final_.parent_path();  // "out/job/" -> "out/job"
  const fs::path parent = final_.has_parent_path() ? final_.parent_path() : fs::path(".");
  fs::create_directories(parent);
  // The pid keeps two concurrent runs of the same job apart; the counter a retry in one process.
  for (int attempt = 0;; ++attempt) {
    staging_ = parent / fmt::format(".{}.tmp-{}-{}", final_.filename().string(), getpid(), attempt);
    if (fs::create_directory(staging_)) break;
    if (attempt > 100) throw std::runtime_error("cannot create " + staging_.string());
  }
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedDirectory::write_file(const fs::path& name, std::string_view contents) const {
  const fs::path path = staging_ / name;
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void StagedDirectory::commit() {
  // rename() cannot replace a non-empty directory, so the old result is moved aside first and
  // removed only after the new one is in place.
  fs::path old;
  if (fs::exists(final_)) {
    old = staging_;
    old += ".old";
    fs::rename(final_, old);
  }
  fs::rename(staging_, final_);
  committed_ = true;
  if (!old.empty()) fs::remove_all(old);
}

}  // namespace wiresim

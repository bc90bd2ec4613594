#include "sim/output_marker.h"

#include <cerrno>
#include <string>
#include <utility>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sim/output_error.h"

namespace wiresim {

namespace fs = std::filesystem;

namespace {

// Deterministic, so that two runs of one job give the same files.
constexpr std::string_view kMarkerFirstLine = "wiresim-output/1\n";
constexpr std::string_view kMarkerContents =
    "wiresim-output/1\n"
    "This folder was written by wiresim. `wiresim run` and `wiresim render` replace it as a "
    "whole;\n"
    "they refuse to replace a folder without this file.\n";

fs::path marker_path(const fs::path& dir) {
  return dir / kOutputMarkerName;
}

// Whether the two descriptors of fstat/stat name the same file.
bool same_file(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

bool has_marker_file(const fs::path& dir) {
  struct stat st {};
  return lstat(marker_path(dir).c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool has_output_marker(const fs::path& dir) {
  const int fd = open(marker_path(dir).c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st {};
  std::string head(kMarkerFirstLine.size(), '\0');
  ssize_t got = 0;
  if (fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) got = read(fd, head.data(), head.size());
  close(fd);
  return got == static_cast<ssize_t>(head.size()) && head == kMarkerFirstLine;
}

MarkerLock::~MarkerLock() {
  release();
}

MarkerLock::MarkerLock(MarkerLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

MarkerLock& MarkerLock::operator=(MarkerLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

void MarkerLock::release() {
  if (fd_ >= 0) close(fd_);  // closing the only descriptor drops the flock
  fd_ = -1;
}

MarkerLock MarkerLock::create(const fs::path& dir) {
  const fs::path path = marker_path(dir);
  // O_CLOEXEC: a child (ffmpeg) must not inherit the lock and keep a dead run's folder alive.
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == ENOENT) return {};  // a cleanup took the still empty folder for a dead run's
    throw OutputError(path, "create", errno);
  }
  MarkerLock lock(fd);
  // Between open() and flock() a cleanup may take the marker for a dead run's and remove the
  // folder; then the lock is busy, or the file no longer the one at `path`: start afresh.
  if (flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK) return {};
  for (size_t done = 0; done < kMarkerContents.size();) {
    const ssize_t n = write(fd, kMarkerContents.data() + done, kMarkerContents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw OutputError(path, "write", errno);
    done += static_cast<size_t>(n);
  }
  struct stat held {};
  struct stat named {};
  if (fstat(fd, &held) != 0 || lstat(path.c_str(), &named) != 0 || !same_file(held, named)) {
    return {};
  }
  return lock;
}

MarkerLock MarkerLock::acquire(const fs::path& dir, bool wait) {
  const int fd = open(marker_path(dir).c_str(), O_RDWR | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return {};
  MarkerLock lock(fd);
  while (flock(fd, LOCK_EX | (wait ? 0 : LOCK_NB)) != 0) {
    if (errno != EINTR) return {};
  }
  return lock;
}

}  // namespace wiresim

// The marker every wiresim output carries (.wiresim-output), and the lock on it that tells the
// staging folder of a live run from the leftover of a killed one.
#pragma once

#include <filesystem>
#include <string_view>

namespace wiresim {

inline constexpr std::string_view kOutputMarkerName = ".wiresim-output";

// Whether dir holds a complete marker: a regular file (not a link) that begins with the marker's
// first line. A folder without one was not written by wiresim and is never replaced.
[[nodiscard]] bool has_output_marker(const std::filesystem::path& dir);

// Whether dir holds a file of the marker's name at all, complete or not (a run killed while
// writing it leaves it empty). Only a staging folder's cleanup settles for this.
[[nodiscard]] bool has_marker_file(const std::filesystem::path& dir);

// An exclusive flock on a folder's marker. The kernel drops it when the process dies however it
// dies, so a marker that can be locked belongs to no live run, whatever has become of its pid.
class MarkerLock {
 public:
  MarkerLock() = default;
  ~MarkerLock();
  MarkerLock(MarkerLock&& other) noexcept;
  MarkerLock& operator=(MarkerLock&& other) noexcept;
  MarkerLock(const MarkerLock&) = delete;
  MarkerLock& operator=(const MarkerLock&) = delete;

  // Writes the marker into the new, empty folder dir and locks it before any other run can take
  // it for a dead run's. Returns an unheld lock when a concurrent cleanup removed dir meanwhile
  // (the caller takes a fresh folder); throws OutputError when the marker cannot be written.
  static MarkerLock create(const std::filesystem::path& dir);

  // Locks dir's marker: waits for it with `wait`, otherwise returns an unheld lock when another
  // process holds it. Also unheld when dir has no marker that this process may open.
  static MarkerLock acquire(const std::filesystem::path& dir, bool wait);

  [[nodiscard]] bool held() const { return fd_ >= 0; }
  void release();

 private:
  explicit MarkerLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace wiresim

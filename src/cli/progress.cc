#include "cli/progress.h"

#include <fmt/format.h>
#include <unistd.h>

namespace wiresim {

Progress::Progress(std::FILE* out, bool enabled)
    : out_(out),
      enabled_(enabled),
      terminal_(isatty(fileno(out)) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void Progress::update(int done, int total, const std::string& label) {
  if (!enabled_ || total <= 0) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = std::min(1.0, double(done) / total);
  const int percent = static_cast<int>(100.0 * fraction);
  if (terminal_) {
    // Redraw at most 20 times a second: drawing must not cost more than solving.
    if (done < total && now - last_draw_ < std::chrono::milliseconds(50)) return;
    last_draw_ = now;
    const int width = 30;
    const int filled = static_cast<int>(width * fraction);
    const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    fmt::print(out_, "\r[{}{}] {:3d}% {}/{} {}  ETA {:.1f} s\x1b[K", std::string(filled, '#'),
               std::string(width - filled, '.'), percent, done, total, label, eta);
    std::fflush(out_);
  } else if (percent / 10 != last_logged_percent_ / 10 || done == total) {
    last_logged_percent_ = percent;
    fmt::print(out_, "wiresim: {:3d}% step {}/{} {} ({:.2f} s)\n", percent, done, total, label,
               elapsed);
  }
}

void Progress::finish() {
  if (enabled_ && terminal_) fmt::print(out_, "\n");
}

}  // namespace wiresim

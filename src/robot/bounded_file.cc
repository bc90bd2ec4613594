#include "robot/bounded_file.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace wiresim {
namespace {

// Closes the descriptor on every path out of read_bounded_regular_file.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what);
}

}  // namespace

std::string read_bounded_regular_file(const std::filesystem::path& path, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer.
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (fd.get() < 0) {
    const int error = errno;
    if (error == ENOENT) fail("no such file");
    fail(std::string("cannot open: ") + std::strerror(error));
  }
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) fail(std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) {
    fail(S_ISDIR(info.st_mode) ? "is a directory, not a file"
                               : "is not a regular file (a FIFO, device or socket)");
  }
  if (static_cast<std::size_t>(info.st_size) > max_bytes) {
    fail("is " + std::to_string(info.st_size) + " bytes, more than the limit of " +
         std::to_string(max_bytes));
  }
  // One byte more than the file has, so that growth while reading is noticed.
  std::string data(static_cast<std::size_t>(info.st_size) + 1, '\0');
  std::size_t filled = 0;
  while (true) {
    if (filled == data.size()) {
      if (filled > max_bytes) {
        fail("grew past the limit of " + std::to_string(max_bytes) + " bytes while being read");
      }
      data.resize(std::min(max_bytes + 1, 2 * data.size()));
    }
    const ssize_t got = ::read(fd.get(), data.data() + filled, data.size() - filled);
    if (got < 0) {
      if (errno == EINTR) continue;
      fail(std::string("read error: ") + std::strerror(errno));
    }
    if (got == 0) break;
    filled += static_cast<std::size_t>(got);
  }
  data.resize(filled);
  return data;
}

}  // namespace wiresim

#include "contact/untrusted_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace wiresim {
namespace {

// Closes the descriptor however the read ends.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

// Length of the valid UTF-8 sequence of a printable character starting at text[i], 0 if the
// bytes there are not one (invalid UTF-8, or a C0/C1 control character or DEL).
std::size_t printable_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  if (b < 0x20 || b == 0x7f) return 0;
  if (b < 0x80) return 1;
  std::size_t n = 0;
  unsigned int cp = 0;
  if (b >= 0xc2 && b <= 0xdf) {
    n = 2;
    cp = b & 0x1fu;
  } else if (b >= 0xe0 && b <= 0xef) {
    n = 3;
    cp = b & 0x0fu;
  } else if (b >= 0xf0 && b <= 0xf4) {
    n = 4;
    cp = b & 0x07u;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xc0u) != 0x80u) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3fu);
  }
  const bool overlong = (n == 3 && cp < 0x800) || (n == 4 && cp < 0x10000);
  const bool surrogate = cp >= 0xd800 && cp <= 0xdfff;
  const bool c1_control = cp >= 0x80 && cp <= 0x9f;
  if (overlong || surrogate || c1_control || cp > 0x10ffff) return 0;
  return n;
}

}  // namespace

std::string read_regular_file(const std::filesystem::path& path, std::size_t max_bytes) {
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0)
    throw std::runtime_error(std::string("cannot open it: ") + std::strerror(errno));
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) {
    throw std::runtime_error(std::string("cannot examine it: ") + std::strerror(errno));
  }
  if (!S_ISREG(info.st_mode)) {
    throw std::runtime_error("it is " + kind_of(info.st_mode) + ", not a regular file");
  }
  const auto size = static_cast<std::size_t>(info.st_size);
  if (size > max_bytes) {
    throw std::runtime_error("it is " + format_bytes(size) + ", more than the " +
                             format_bytes(max_bytes) + " such a file may have");
  }
  // Read to the end rather than trusting st_size: a file may grow while it is read, and files
  // such as those in /proc report a size of 0. Room for one byte past the limit detects both.
  constexpr std::size_t kChunk = 64 * 1024;
  std::string data(size, '\0');
  std::size_t done = 0;
  for (;;) {
    if (done == data.size()) {
      if (done > max_bytes) {
        throw std::runtime_error("it grew past the " + format_bytes(max_bytes) +
                                 " such a file may have while it was read");
      }
      data.resize(std::min(max_bytes + 1, done + kChunk));
    }
    const ssize_t got = ::read(fd.get(), data.data() + done, data.size() - done);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("cannot read it: ") + std::strerror(errno));
    }
    if (got == 0) break;
    done += static_cast<std::size_t>(got);
  }
  if (done > max_bytes) {
    throw std::runtime_error("it grew past the " + format_bytes(max_bytes) +
                             " such a file may have while it was read");
  }
  data.resize(done);
  return data;
}

std::string excerpt(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    if (chars >= max_chars) {
      out += "...";
      break;
    }
    const std::size_t n = printable_length(text, i);
    if (n > 0) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      const auto b = static_cast<unsigned char>(text[i]);
      char escaped[8];
      if (b == '\n') {
        std::snprintf(escaped, sizeof escaped, "\\n");
      } else if (b == '\t') {
        std::snprintf(escaped, sizeof escaped, "\\t");
      } else if (b == 0) {
        std::snprintf(escaped, sizeof escaped, "\\0");
      } else {
        std::snprintf(escaped, sizeof escaped, "\\x%02X", static_cast<unsigned int>(b));
      }
      out += escaped;
      ++i;
    }
    ++chars;
  }
  return out;
}

bool is_printable_text(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = printable_length(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string format_bytes(std::size_t bytes) {
  char text[48];
  constexpr double kMiB = 1024.0 * 1024.0;
  if (bytes >= 1024 * 1024) {
    std::snprintf(text, sizeof text, "%.4g MiB", static_cast<double>(bytes) / kMiB);
  } else {
    std::snprintf(text, sizeof text, "%zu bytes", bytes);
  }
  return text;
}

}  // namespace wiresim

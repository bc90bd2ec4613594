// PNG output: deterministic bytes (fixed zlib level, strategy and filter, no time chunk) so two
// runs of a job produce identical files, and a small encoder pool so the next frame renders
// while the previous ones compress.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"

namespace wiresim::render {

struct PngOptions {
  // zlib level 0-9. Rendered frames are mostly flat colour, so level 1 already finds the long
  // matches; higher levels cost several times the time for a few percent of size.
  int compression_level = 1;
};

// The PNG file (RGB, 8 bits per channel, no alpha) of image. Throws std::runtime_error if libpng
// fails or the image is empty or inconsistent.
[[nodiscard]] std::vector<std::uint8_t> encode_png(const Image& image,
                                                   const PngOptions& options = {});

// encode_png written to path (created or truncated). Throws OutputError (sim/output_error.h)
// naming the path and the reason when it cannot be written. Atomic replacement, if wanted, is the
// caller's business.
void write_png(const Image& image, const std::string& path, const PngOptions& options = {});

// Encodes and writes PNGs on `threads` workers. submit() blocks while `capacity` images are
// already waiting, which bounds memory when rendering outpaces encoding. Files are written in any
// order; their bytes do not depend on the order or the thread.
class PngEncoderPool {
 public:
  explicit PngEncoderPool(int threads = 2, std::size_t capacity = 4, PngOptions options = {});
  // Finishes every submitted image (errors are dropped here: call wait() to see them).
  ~PngEncoderPool();
  PngEncoderPool(const PngEncoderPool&) = delete;
  PngEncoderPool& operator=(const PngEncoderPool&) = delete;

  // Queues image for path; takes the image by value so the caller can move its frame in.
  void submit(Image image, std::string path);
  // Blocks until every submitted image is written, then rethrows the first error, if any (once).
  void wait();

 private:
  struct Job {
    Image image;
    std::string path;
  };
  void work();

  PngOptions options_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable queue_changed_;
  std::deque<Job> queue_;
  std::size_t busy_ = 0;
  bool stopping_ = false;
  std::exception_ptr first_error_;
  std::vector<std::thread> workers_;
};

}  // namespace wiresim::render

#include "render/png_writer.h"

#include <cerrno>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <png.h>
#include <zlib.h>

#include "sim/output_error.h"

namespace wiresim::render {
namespace {

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void no_flush(png_structp) {}

[[noreturn]] void throw_png_error(png_structp, png_const_charp message) {
  // libpng allows leaving its error handler by any non-returning means; an exception unwinds
  // through C frames that hold no resources of ours (png_struct is released by the guard).
  throw std::runtime_error(std::string("render: libpng: ") + message);
}

void ignore_png_warning(png_structp, png_const_charp) {}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() !=
          static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3) {
    throw std::runtime_error("render: encode_png needs a non-empty, consistent RGB image");
  }
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, throw_png_error, ignore_png_warning);
  if (png == nullptr) throw std::runtime_error("render: png_create_write_struct failed");
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp* png;
    png_infop* info;
    ~Guard() { png_destroy_write_struct(png, info); }
  } guard{&png, &info};
  if (info == nullptr) throw std::runtime_error("render: png_create_info_struct failed");

  std::vector<std::uint8_t> out;
  out.reserve(image.rgb.size() / 8);
  png_set_write_fn(png, &out, append_bytes, no_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Fixed choices instead of libpng's adaptive heuristics: identical bytes everywhere. Measured
  // on a 1280x720 frame (mostly flat background): no filter + zlib level 1 was both the fastest
  // (~10 ms) and the smallest (~145 kB); SUB/UP/Paeth filters and Z_RLE were slower or larger.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_level(png, options.compression_level);
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  png_set_compression_buffer_size(png, 1 << 16);  // fewer, larger IDAT chunks
  png_write_info(png, info);
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y) {
    // libpng's API takes a non-const row pointer but only reads it.
    png_write_row(
        png, const_cast<png_bytep>(image.rgb.data() + static_cast<std::size_t>(y) * row_bytes));
  }
  png_write_end(png, nullptr);
  return out;
}

void write_png(const Image& image, const std::string& path, const PngOptions& options) {
  const std::vector<std::uint8_t> bytes = encode_png(image, options);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"), std::fclose);
  // An I/O failure is the file system's (exit 4 with the path and the reason), not the render's.
  if (!file) throw OutputError(path, "create", errno);
  if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size()) {
    throw OutputError(path, "write", errno);
  }
  if (std::fclose(file.release()) != 0) throw OutputError(path, "write", errno);
}

PngEncoderPool::PngEncoderPool(int threads, std::size_t capacity, PngOptions options)
    : options_(options), capacity_(capacity > 0 ? capacity : 1) {
  const int n = threads > 0 ? threads : 1;
  workers_.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) workers_.emplace_back([this] { work(); });
}

PngEncoderPool::~PngEncoderPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  queue_changed_.notify_all();
  for (auto& w : workers_) w.join();
}

void PngEncoderPool::submit(Image image, std::string path) {
  std::unique_lock<std::mutex> lock(mutex_);
  queue_changed_.wait(lock, [this] { return queue_.size() < capacity_; });
  queue_.push_back({std::move(image), std::move(path)});
  lock.unlock();
  queue_changed_.notify_all();
}

void PngEncoderPool::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  queue_changed_.wait(lock, [this] { return queue_.empty() && busy_ == 0; });
  if (first_error_) {
    std::exception_ptr e = first_error_;
    first_error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void PngEncoderPool::work() {
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    queue_changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, and nothing left to finish
    Job job = std::move(queue_.front());
    queue_.pop_front();
    ++busy_;
    lock.unlock();
    queue_changed_.notify_all();  // a slot is free for submit()
    std::exception_ptr error;
    try {
      write_png(job.image, job.path, options_);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    --busy_;
    if (error && !first_error_) first_error_ = error;
    lock.unlock();
    queue_changed_.notify_all();
  }
}

}  // namespace wiresim::render

#include "render/png_writer.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "sim/output_error.h"

namespace wiresim::render {
namespace {

Image gradient(int w, int h, int seed) {
  Image img{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w * h * 3))};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &img.rgb[static_cast<std::size_t>((y * w + x) * 3)];
      p[0] = static_cast<std::uint8_t>(x + seed);
      p[1] = static_cast<std::uint8_t>(y);
      p[2] = static_cast<std::uint8_t>((x ^ y) + seed);
    }
  }
  return img;
}

std::vector<std::uint8_t> slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("wiresim_render_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(Png, HasSignatureAndHeader) {
  const std::vector<std::uint8_t> bytes = encode_png(gradient(33, 17, 0));
  ASSERT_GT(bytes.size(), 33u);
  const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature, signature + 8, bytes.begin()));
  // IHDR: width and height big-endian at bytes 16..23, then bit depth 8, colour type 2 (RGB).
  EXPECT_EQ(bytes[19], 33);
  EXPECT_EQ(bytes[23], 17);
  EXPECT_EQ(bytes[24], 8);
  EXPECT_EQ(bytes[25], 2);
}

TEST(Png, IsDeterministicAndRejectsBadImages) {
  EXPECT_EQ(encode_png(gradient(64, 48, 3)), encode_png(gradient(64, 48, 3)));
  EXPECT_NE(encode_png(gradient(64, 48, 3)), encode_png(gradient(64, 48, 4)));
  Image bad{4, 4, std::vector<std::uint8_t>(10)};
  EXPECT_THROW((void)encode_png(bad), std::runtime_error);
}

TEST(PngEncoderPool, WritesSameBytesAsDirectEncoding) {
  const auto dir = scratch_dir("pool");
  {
    PngEncoderPool pool(2, 2);
    for (int k = 0; k < 6; ++k) {
      pool.submit(gradient(40, 30, k), (dir / (std::to_string(k) + ".png")).string());
    }
    pool.wait();
  }
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(slurp(dir / (std::to_string(k) + ".png")), encode_png(gradient(40, 30, k))) << k;
  }
  std::filesystem::remove_all(dir);
}

TEST(PngEncoderPool, ReportsWriteErrorsOnWait) {
  PngEncoderPool pool(1, 1);
  pool.submit(gradient(8, 8, 0), "/nonexistent-dir/for/sure/frame.png");
  EXPECT_THROW(pool.wait(), OutputError);
  pool.wait();  // the error is reported once
}

// A file that cannot be written is an I/O error naming the path and the reason (exit 4), not a
// rendering failure; a regular file where the folder should be gives ENOTDIR even for root.
TEST(Png, WriteFailureIsAnOutputErrorNamingThePath) {
  const std::filesystem::path dir = scratch_dir("write_failure");
  std::ofstream(dir / "not_a_folder") << "x";
  const std::filesystem::path target = dir / "not_a_folder" / "frame.png";
  try {
    write_png(gradient(4, 4, 0), target.string());
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.path(), target);
    EXPECT_NE(std::string(e.what()).find("Not a directory"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wiresim::render

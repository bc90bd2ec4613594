// Reading files a job names: regular files only, within a size limit; quoting them safely.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "contact/untrusted_file.h"

namespace wiresim {
namespace {

namespace fs = std::filesystem;

class UntrustedFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("wiresim_untrusted_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The message read_regular_file throws for path, or "no error".
  static std::string error_of(const fs::path& path, std::size_t max_bytes = 1024) {
    try {
      (void)read_regular_file(path, max_bytes);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(UntrustedFile, ReadsARegularFileWhole) {
  const fs::path path = dir_ / "a.txt";
  std::ofstream(path, std::ios::binary) << std::string("ab\0cd", 5);
  EXPECT_EQ(read_regular_file(path, 5), std::string("ab\0cd", 5));
  EXPECT_EQ(read_regular_file(dir_ / "a.txt", 1 << 20).size(), 5u);
}

// A FIFO without a writer would block a plain open or read forever; it is refused at once.
TEST_F(UntrustedFile, FifoDirectoryAndDevicesAreRefused) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of(fifo), "it is a FIFO (named pipe), not a regular file");
  EXPECT_EQ(error_of(dir_), "it is a directory, not a regular file");
  EXPECT_EQ(error_of("/dev/zero"), "it is a character device, not a regular file");
  EXPECT_EQ(error_of("/dev/null"), "it is a character device, not a regular file");
  EXPECT_EQ(error_of(dir_ / "missing"), "cannot open it: No such file or directory");
}

TEST_F(UntrustedFile, SizeLimitIsCheckedBeforeReading) {
  const fs::path path = dir_ / "big.bin";
  std::ofstream(path, std::ios::binary) << std::string(2000, 'x');
  EXPECT_EQ(error_of(path, 1999),
            "it is 2000 bytes, more than the 1999 bytes such a file may have");
  EXPECT_EQ(read_regular_file(path, 2000).size(), 2000u);
}

TEST_F(UntrustedFile, SymlinkToARegularFileIsFollowed) {
  const fs::path target = dir_ / "t.txt";
  std::ofstream(target) << "hello";
  fs::create_symlink(target, dir_ / "link.txt");
  EXPECT_EQ(read_regular_file(dir_ / "link.txt", 100), "hello");
  fs::create_symlink("/dev/zero", dir_ / "zero.stl");
  EXPECT_EQ(error_of(dir_ / "zero.stl"), "it is a character device, not a regular file");
}

TEST(Excerpt, ShortAndEscaped) {
  EXPECT_EQ(excerpt("radius"), "radius");
  EXPECT_EQ(excerpt(std::string(5'000'000, '9')), std::string(40, '9') + "...");
  EXPECT_EQ(excerpt(std::string("a\0b", 3)), "a\\0b");
  EXPECT_EQ(excerpt("tab\there\nnext"), "tab\\there\\nnext");
  EXPECT_EQ(excerpt("ro\xFFpe"), "ro\\xFFpe");
  EXPECT_EQ(excerpt("bell\x07"), "bell\\x07");
  // Valid UTF-8 stays as it is and counts as one character per code point.
  EXPECT_EQ(excerpt("Kühlung µm"), "Kühlung µm");
  EXPECT_EQ(excerpt("äää", 2), "ää...");
  // A C1 control character (U+0085) and a lone continuation byte are escaped.
  EXPECT_EQ(excerpt("x\xC2\x85y"), "x\\xC2\\x85y");
  EXPECT_EQ(excerpt("\x80"), "\\x80");
  // Overlong encodings and UTF-16 surrogates are not UTF-8.
  EXPECT_EQ(excerpt("\xC0\xAF"), "\\xC0\\xAF");
  EXPECT_EQ(excerpt("\xED\xA0\x80"), "\\xED\\xA0\\x80");
}

TEST(Excerpt, PrintableText) {
  EXPECT_TRUE(is_printable_text("dress_pack µ 20 mm"));
  EXPECT_FALSE(is_printable_text("ro\xFFpe"));
  EXPECT_FALSE(is_printable_text(std::string("a\0b", 3)));
  EXPECT_FALSE(is_printable_text("line\nbreak"));
  EXPECT_FALSE(is_printable_text("del\x7F"));
  EXPECT_FALSE(is_printable_text("cut\xE2\x82"));  // a truncated three-byte sequence
}

TEST(FormatBytes, BytesAndMebibytes) {
  EXPECT_EQ(format_bytes(512), "512 bytes");
  EXPECT_EQ(format_bytes(std::size_t{256} << 20), "256 MiB");
  EXPECT_EQ(format_bytes(std::size_t{3} << 19), "1.5 MiB");
}

}  // namespace
}  // namespace wiresim

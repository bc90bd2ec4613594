#include "sim/output_dir.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace wiresim {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(StagedDirectory, AppearsOnlyOnCommitAndReplacesTheOldOne) {
  const fs::path root = fs::temp_directory_path() / "wiresim_staged_test";
  fs::remove_all(root);
  const fs::path final_dir = root / "job";
  {
    StagedDirectory staged(final_dir);
    staged.write_file("a.txt", "first");
    EXPECT_FALSE(fs::exists(final_dir));
    staged.commit();
  }
  EXPECT_EQ(read(final_dir / "a.txt"), "first");
  {
    StagedDirectory staged(final_dir);
    staged.write_file("sub/b.txt", "second");
    EXPECT_EQ(read(final_dir / "a.txt"), "first");  // untouched until commit
    staged.commit();
  }
  EXPECT_FALSE(fs::exists(final_dir / "a.txt"));
  EXPECT_EQ(read(final_dir / "sub/b.txt"), "second");
  // Only the committed directory is left: no temporaries, no ".old".
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(root)) {
    (void)entry;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
  fs::remove_all(root);
}

TEST(StagedDirectory, WithoutCommitNothingIsLeft) {
  const fs::path root = fs::temp_directory_path() / "wiresim_staged_abort";
  fs::remove_all(root);
  {
    StagedDirectory staged(root / "job");
    staged.write_file("a.txt", "partial");
  }
  EXPECT_FALSE(fs::exists(root / "job"));
  EXPECT_FALSE(fs::exists(root));  // the parent it created goes too
  fs::remove_all(root);
}

}  // namespace
}  // namespace wiresim

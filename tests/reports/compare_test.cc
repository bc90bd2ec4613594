// `wiresim compare`: quiet for identical runs, flags a changed cable length and what it moved.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;

std::string rope(const char* length) {
  return std::string(R"(name: rope
cables:
  - name: rope
    length: )") + length + R"(
    radius: 0.005
    axial_stiffness: 1.0e6
    bending_stiffness: 1.0e-3
    weight_per_length: 10
    elements: 12
    attachments:
      - {name: a, position: [0, 0, 0]}
      - {name: b, position: [1, 0, 0]}
    contact: {enabled: false}
solver: {init_steps: 10, weight_steps: 5}
render: {enabled: false}
)";
}

int wiresim(const std::string& args, std::string* out = nullptr) {
  const wiresim::test_support::CommandRun r = wiresim::test_support::wiresim(args);
  if (out) *out = r.out;
  return r.exit_code;
}

TEST(Compare, QuietForIdenticalRunsAndFlagsAChangedLength) {
  const fs::path dir = fs::temp_directory_path() / ("wiresim_compare_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "a.yaml") << rope("1.2");
  std::ofstream(dir / "b.yaml") << rope("1.3");
  ASSERT_EQ(wiresim("run -q " + (dir / "a.yaml").string() + " -o " + (dir / "a1").string()), 0);
  ASSERT_EQ(wiresim("run -q " + (dir / "a.yaml").string() + " -o " + (dir / "a2").string()), 0);
  ASSERT_EQ(wiresim("run -q " + (dir / "b.yaml").string() + " -o " + (dir / "b").string()), 0);
  std::string out;
  EXPECT_EQ(wiresim("compare " + (dir / "a1").string() + " " + (dir / "a2").string(), &out), 0);
  EXPECT_NE(out.find("no change"), std::string::npos) << out;
  EXPECT_EQ(out.find("length"), std::string::npos) << out;
  // A longer rope sags more: less tension, less clamp force; the length itself is flagged.
  wiresim("compare " + (dir / "a1").string() + " " + (dir / "b").string(), &out);
  EXPECT_NE(out.find("cable 'rope' length: 1.2 -> 1.3"), std::string::npos) << out;
  // The other way round the clamp force grows: worse, exit 1.
  EXPECT_EQ(wiresim("compare " + (dir / "b").string() + " " + (dir / "a1").string(), &out), 1);
  EXPECT_NE(out.find("WORSE"), std::string::npos) << out;
  EXPECT_EQ(wiresim("compare " + (dir / "a1").string() + " " + (dir / "nothing").string()), 2);
  fs::remove_all(dir);
}

}  // namespace

// The rooms' layering holds in the source tree: no file includes a room above its own. The
// scanner is checked on a tree with known violations first, and its order against the README.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "layering/include_layers.h"

namespace wiresim::layering {
namespace {

namespace fs = std::filesystem;

const fs::path kSourceRoot = WIRESIM_SOURCE_DIR;

class LayeringScanner : public testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("wiresim_layering_" + std::to_string(getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  void write(const std::string& file, const std::string& text) {
    fs::create_directories((root_ / file).parent_path());
    std::ofstream(root_ / file) << text;
  }
  fs::path root_;
};

TEST_F(LayeringScanner, FindsEveryUpwardIncludeWithItsLine) {
  write("src/verify/case.cc",
        "// verify\n#include <vector>\n#include \"reports/documents.h\"\n#include \"sim/run.h\"\n");
  write("reports/report.h", "#pragma once\n#include \"render/frames.h\"\n");
  write("render/frames.cc", "#include \"reports/metrics.h\"\n#include \"render/frames.h\"\n");
  write("src/beam/deep/element.h", "#pragma once\n\n  #  include <sim/run.h>\n");
  write("src/job/job.cc",
        "// #include \"cli/main.h\" in a comment is no include\n"
        "#include \"job/job.h\"\n#include \"clinic/x.h\"\n#include \"cli.h\"\n");
  write("src/beam/notes.txt", "#include \"cli/main.h\"\n");  // not a source file
  const ScanResult scan = scan_includes(root_);
  std::vector<std::string> found;
  for (const LayerViolation& v : scan.violations) found.push_back(describe(v));
  const std::vector<std::string> expected = {
      "reports/report.h:2: reports includes render/frames.h (render is above reports)",
      "src/beam/deep/element.h:3: src/beam includes sim/run.h (src/sim is above src/beam)",
      "src/verify/case.cc:3: src/verify includes reports/documents.h (reports is above "
      "src/verify)",
  };
  EXPECT_EQ(found, expected);
  // Room includes seen: reports/documents.h, sim/run.h, render/frames.h (twice),
  // reports/metrics.h, sim/run.h (beam), job/job.h.
  EXPECT_EQ(scan.room_includes, 7);
}

TEST(Layering, OrderIsTheReadmeGraph) {
  std::ifstream in(kSourceRoot / "README.md");
  std::string line, graph;
  while (std::getline(in, line)) {
    if (line.rfind("src/beam → ", 0) == 0) graph = line;
  }
  ASSERT_FALSE(graph.empty()) << "README.md has no line starting with the rooms' graph";
  std::vector<std::string> folders;
  const std::string arrow = " → ";
  for (size_t start = 0;;) {
    const size_t end = graph.find(arrow, start);
    std::string folder = graph.substr(start, end - start);
    if (!folder.empty() && folder.back() == '/') folder.pop_back();
    folders.push_back(folder);
    if (end == std::string::npos) break;
    start = end + arrow.size();
  }
  std::vector<std::string> expected;
  for (const Room& room : rooms()) expected.push_back(room.folder);
  EXPECT_EQ(folders, expected);
}

TEST(Layering, NoRoomIncludesAHigherRoom) {
  const ScanResult scan = scan_includes(kSourceRoot);
  // A scan that sees nothing cannot fail: every room has sources and they include rooms.
  for (size_t i = 0; i < rooms().size(); ++i) {
    EXPECT_GT(scan.files_per_room[i], 0) << rooms()[i].folder << " has no .h or .cc file";
  }
  EXPECT_GT(scan.room_includes, 100);
  std::ostringstream report;
  for (const LayerViolation& v : scan.violations) report << describe(v) << "\n";
  EXPECT_TRUE(scan.violations.empty())
      << scan.violations.size() << " include(s) against the layering "
      << "(src/beam -> src/contact -> src/solver -> src/robot -> src/job -> src/sim -> "
      << "src/verify -> src/sweep -> reports -> render -> src/cli):\n"
      << report.str();
}

}  // namespace
}  // namespace wiresim::layering

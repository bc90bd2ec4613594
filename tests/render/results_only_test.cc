// render/ draws a run from its results alone (results.json and the meshes stored with it): none
// of its files includes what reads a job, evaluates its motion or reads its STL files.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

TEST(RenderReadsResultsOnly, NoJobLoaderMotionOrStlReader) {
  const std::vector<std::string> forbidden = {
      "job/load_job.h", "job/yaml_reader.h", "sim/motion.h",         "sim/record_world.h",
      "sim/run.h",      "sim/bodies.h",      "contact/stl_reader.h", "robot/"};
  int files = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(WIRESIM_SOURCE_DIR) / "render")) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cc") continue;
    ++files;
    std::ifstream in(entry.path());
    int line_number = 0;
    for (std::string line; std::getline(in, line);) {
      ++line_number;
      if (line.rfind("#include", 0) != 0) continue;
      for (const std::string& f : forbidden) {
        EXPECT_EQ(line.find("\"" + f), std::string::npos)
            << entry.path().filename().string() << ":" << line_number << ": " << line;
      }
    }
  }
  EXPECT_GT(files, 20);  // the folder was found and read
}

}  // namespace

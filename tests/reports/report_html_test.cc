// report.html in a real browser: headless Chromium opens it without console errors and the
// screenshot shows a page (many colours), not a blank one.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;

std::string run(const std::string& command, int* exit_code) {
  const wiresim::test_support::CommandRun r = wiresim::test_support::run_command(command + " 2>&1");
  *exit_code = r.exit_code;
  return r.out;
}

// Distinct colours of a PNG (libpng's simplified API).
size_t distinct_colours(const fs::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return 0;
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return 0;
  std::set<unsigned> colours;
  for (size_t i = 0; i + 2 < pixels.size(); i += 3) {
    colours.insert(pixels[i] << 16 | pixels[i + 1] << 8 | pixels[i + 2]);
  }
  return colours.size();
}

TEST(ReportHtml, OpensInHeadlessChromiumWithoutConsoleErrors) {
  const fs::path dir = fs::temp_directory_path() / ("wiresim_html_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "job.yaml") << R"(name: html check
bodies:
  - {name: ball, sphere: {center: [0.5, 0, -0.15], radius: 0.1}}
cables:
  - name: rope
    length: 1.3
    radius: 0.005
    axial_stiffness: 1.0e5
    bending_stiffness: 0.01
    weight_per_length: 10
    elements: 12
    attachments:
      - {name: a, position: [0, 0, 0], tangent: [1, 0, 0]}
      - {name: b, path: [{time: 0, position: [1, 0, 0]}, {time: 1, position: [0.9, 0.2, 0.1]}]}
    contact: {penalty: 1.0e5}
trajectory: {steps: 6}
solver: {init_steps: 10, weight_steps: 10}
render: {width: 320, height: 180, supersample: 1}
limits: {min_bend_radius: 0.02, max_clamp_force: 1000}
)";
  int code = 0;
  run(std::string(WIRESIM_EXE) + " run -q " + (dir / "job.yaml").string() + " -o " +
          (dir / "out").string(),
      &code);
  ASSERT_EQ(code, 0);
  const fs::path shot = dir / "shot.png";
  const std::string log =
      run("chromium --headless=new --no-sandbox --disable-gpu --hide-scrollbars "
          "--enable-logging=stderr "
          "--v=0 --window-size=1000,1600 --screenshot=" +
              shot.string() + " file://" + (dir / "out" / "report.html").string(),
          &code);
  ASSERT_EQ(code, 0) << log;
  EXPECT_EQ(log.find("Uncaught"), std::string::npos) << log;
  EXPECT_EQ(log.find(":CONSOLE"), std::string::npos) << log;  // any console message at all
  ASSERT_TRUE(fs::exists(shot)) << log;
  EXPECT_GT(distinct_colours(shot), 50u);  // text, tables, plots and the key frames
  fs::remove_all(dir);
}

}  // namespace

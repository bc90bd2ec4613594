// report.html and a sweep's index.html in a real browser: headless Chromium opens them without
// console errors and the screenshot shows a page (many colours), not a blank one.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include "support/rope_job.h"
#include "support/run_command.h"

namespace {

namespace fs = std::filesystem;

std::string run(const std::string& command, int* exit_code) {
  const wiresim::test_support::CommandRun r = wiresim::test_support::run_command(command + " 2>&1");
  *exit_code = r.exit_code;
  return r.out;
}

// The RGB pixels of a PNG (libpng's simplified API); empty when unreadable.
std::vector<unsigned char> rgb_pixels(const fs::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return {};
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) return {};
  return pixels;
}

// Distinct colours of a PNG.
size_t distinct_colours(const fs::path& path) {
  const std::vector<unsigned char> pixels = rgb_pixels(path);
  std::set<unsigned> colours;
  for (size_t i = 0; i + 2 < pixels.size(); i += 3) {
    colours.insert(pixels[i] << 16 | pixels[i + 1] << 8 | pixels[i + 2]);
  }
  return colours.size();
}

// Headless Chromium's screenshot of a page; fails the test on console messages.
void screenshot(const fs::path& page, const fs::path& shot) {
  int code = 0;
  const std::string log =
      run("chromium --headless=new --no-sandbox --disable-gpu --hide-scrollbars "
          "--enable-logging=stderr "
          "--v=0 --window-size=1000,1600 --screenshot=" +
              shot.string() + " file://" + page.string(),
          &code);
  ASSERT_EQ(code, 0) << log;
  EXPECT_EQ(log.find("Uncaught"), std::string::npos) << log;
  EXPECT_EQ(log.find(":CONSOLE"), std::string::npos) << log;  // any console message at all
  ASSERT_TRUE(fs::exists(shot)) << log;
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
  // The key frames large (the first step and each limit's worst), each linked to a frame file
  // that was written and to the viewer at its step.
  std::ifstream in(dir / "out" / "report.html");
  const std::string html{std::istreambuf_iterator<char>(in), {}};
  size_t key_frames = 0;
  for (size_t at = html.find("<img class='key-frame'"); at != std::string::npos;
       at = html.find("<img class='key-frame'", at + 1)) {
    ++key_frames;
    const size_t href = html.rfind("<a href='", at);
    ASSERT_NE(href, std::string::npos);
    const std::string file = html.substr(href + 9, html.find('\'', href + 9) - href - 9);
    EXPECT_TRUE(file.starts_with("frames/iso_")) << file;
    EXPECT_TRUE(fs::exists(dir / "out" / file)) << file;
  }
  EXPECT_GE(key_frames, 2u);
  EXPECT_NE(html.find(": first step"), std::string::npos);
  ASSERT_TRUE(fs::exists(dir / "out" / "viewer.html"));
  size_t viewer_links = 0;
  for (size_t at = html.find("<a href='viewer.html?step="); at != std::string::npos;
       at = html.find("<a href='viewer.html?step=", at + 1)) {
    ++viewer_links;
  }
  EXPECT_EQ(viewer_links, key_frames);
  const fs::path shot = dir / "shot.png";
  screenshot(dir / "out" / "report.html", shot);
  EXPECT_GT(distinct_colours(shot), 50u);  // text, tables, plots and the key frames
  fs::remove_all(dir);
}

// The index of a sweep over two keys, with variants that pass and fail: the heat map is in the
// page (an inline SVG with one cell per variant) and on the screen (red and green cells).
TEST(SweepIndexHtml, OpensInHeadlessChromiumAndShowsTheHeatMap) {
  const fs::path dir = fs::temp_directory_path() / ("wiresim_index_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "job.yaml") << wiresim::test_support::rope_job(10);
  int code = 0;
  const std::string out =
      run(std::string(WIRESIM_EXE) + " sweep -q --no-render -j 2 " + (dir / "job.yaml").string() +
              " --vary 'cables[0].length=1.05:1.3:6' --vary 'limits.max_clamp_force=7,9,11' -o " +
              (dir / "sweep").string(),
          &code);
  ASSERT_EQ(code, 1) << out;  // the short ropes fail the low limits
  std::ifstream in(dir / "sweep" / "index.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t svg = html.find("<svg ");
  ASSERT_NE(svg, std::string::npos);
  const size_t end = html.find("</svg>", svg);
  ASSERT_NE(end, std::string::npos);
  const std::string map = html.substr(svg, end - svg);
  EXPECT_NE(map.find("worst margin of every limit check"), std::string::npos);
  size_t cells = 0;
  for (size_t at = map.find("<a href=\"#v0"); at != std::string::npos;
       at = map.find("<a href=\"#v0", at + 1)) {
    ++cells;
  }
  EXPECT_EQ(cells, 18u);  // 6 lengths x 3 limits
  const fs::path shot = dir / "shot.png";
  screenshot(dir / "sweep" / "index.html", shot);
  EXPECT_GT(distinct_colours(shot), 50u);
  // Red (violated) and green (a margin left) cells on the screen.
  const std::vector<unsigned char> px = rgb_pixels(shot);
  size_t red = 0, green = 0;
  for (size_t i = 0; i + 2 < px.size(); i += 3) {
    red += px[i] > px[i + 1] + 60 && px[i] > px[i + 2] + 60;
    green += px[i + 1] > px[i] + 40 && px[i + 1] > px[i + 2] + 20;
  }
  EXPECT_GT(red, 500u);
  EXPECT_GT(green, 500u);
  fs::remove_all(dir);
}

}  // namespace

// The report's key frames: each shown from its embedded PNG, linked to its frame files, and to
// the viewer at its step only when the run has a viewer.
#include "reports/key_frames.h"

#include <string>

#include <gtest/gtest.h>

#include "reports/html_parts.h"

namespace wiresim::reports {
namespace {

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(KeyFrames, EmbeddedLinkedToTheirFilesAndTheViewer) {
  const std::vector<KeyFrame> frames = {
      {"first step", 45, {"frames/iso_00045.png", "frames/front_00045.png"}, "PNG-one"},
      {"worst min_bend_radius (FAIL)", 555, {"frames/iso_00555.png"}, ""}};
  const std::string html = key_frames_html(frames, true);
  EXPECT_EQ(count(html, "<img"), 2u);
  // The first is embedded, the second (no bytes) linked.
  EXPECT_NE(html.find("src='data:image/png;base64," + base64("PNG-one") + "'"), std::string::npos);
  EXPECT_NE(html.find("src='frames/iso_00555.png'"), std::string::npos);
  // Each image links to its file, each view's file is linked by its name.
  EXPECT_EQ(count(html, "<a href='frames/iso_00045.png'>"), 2u);  // the image and "iso"
  EXPECT_NE(html.find("<a href='frames/front_00045.png'>front</a>"), std::string::npos);
  EXPECT_NE(html.find("Step 555: worst min_bend_radius (FAIL)"), std::string::npos);
  EXPECT_NE(html.find("<a href='viewer.html?step=45'>"), std::string::npos);
  EXPECT_NE(html.find("<a href='viewer.html?step=555'>"), std::string::npos);
  // No viewer: no link to one.
  EXPECT_EQ(key_frames_html(frames, false).find("viewer.html"), std::string::npos);
  EXPECT_EQ(key_frames_html({}, true), "");
}

}  // namespace
}  // namespace wiresim::reports

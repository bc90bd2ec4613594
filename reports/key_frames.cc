#include "reports/key_frames.h"

#include <fmt/format.h>

#include "reports/html_parts.h"

namespace wiresim::reports {
namespace {

// "frames/iso_00570.png" -> "iso": what a link to the file is called.
std::string view_of(const std::string& file) {
  const size_t slash = file.rfind('/');
  const std::string name = file.substr(slash == std::string::npos ? 0 : slash + 1);
  const size_t underscore = name.rfind('_');
  return underscore == std::string::npos ? name : name.substr(0, underscore);
}

}  // namespace

std::string key_frames_html(const std::vector<KeyFrame>& frames, bool viewer) {
  std::string html;
  for (const KeyFrame& k : frames) {
    if (k.files.empty()) continue;
    const std::string first = xml_escape(k.files.front());
    const std::string src = k.png.empty() ? first : "data:image/png;base64," + base64(k.png);
    html += fmt::format(
        "<h3>Step {}: {}</h3>\n<p><a href='{}'><img class='key-frame' alt='step {}' "
        "src='{}'></a><br>",
        k.step, xml_escape(k.label), first, k.step, src);
    for (size_t i = 0; i < k.files.size(); ++i) {
      html += fmt::format("{}<a href='{}'>{}</a>", i == 0 ? "" : " | ", xml_escape(k.files[i]),
                          xml_escape(view_of(k.files[i])));
    }
    if (viewer) html += fmt::format(" | <a href='viewer.html?step={}'>3-D viewer</a>", k.step);
    html += "</p>\n";
  }
  return html;
}

}  // namespace wiresim::reports

// Line and column of XML elements and attributes. tinyxml2 records only the line where each
// starts; the column is found in the text: the element's "<name" on its line (counting earlier
// elements that start on the same line), an attribute's "name=" after it.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "robot/urdf_model.h"

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace wiresim {

class XmlPositions {
 public:
  // `text` must outlive this object and be the text `document` was parsed from.
  XmlPositions(std::string_view text, const tinyxml2::XMLDocument& document);

  // Where the element's start tag begins (at its '<').
  [[nodiscard]] UrdfPosition of(const tinyxml2::XMLElement* element) const;
  // Where the attribute's name begins; the element's position if it has no such attribute.
  [[nodiscard]] UrdfPosition of(const tinyxml2::XMLElement* element,
                                std::string_view attribute) const;
  // For a parse error tinyxml2 reports at `line`: the column of "<element" on that line when
  // the element's name is known (non-empty) and found there, else of the line's first '<', else
  // of its first non-blank character.
  [[nodiscard]] UrdfPosition of_error(int line, std::string_view element) const;
  // The name of the tag that starts at `where` ("robot" for "<robot ..."), or "" if none does.
  [[nodiscard]] std::string tag_at(UrdfPosition where) const;

 private:
  [[nodiscard]] std::string_view line_text(int line) const;
  // 0-based byte offset of `<name` followed by a delimiter on `line`, at or after `from`, or
  // npos.
  [[nodiscard]] std::size_t find_tag(int line, std::string_view name, std::size_t from) const;
  void index(const tinyxml2::XMLElement* element, int& cursor_line, std::size_t& cursor_column);

  std::string_view text_;
  std::vector<std::size_t> line_starts_;  // byte offset of each line's first character
  std::unordered_map<const tinyxml2::XMLElement*, UrdfPosition> elements_;
};

}  // namespace wiresim

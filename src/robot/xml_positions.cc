#include "robot/xml_positions.h"

#include <tinyxml2.h>

namespace wiresim {
namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

std::size_t first_non_blank(std::string_view line) {
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (!is_blank(line[i])) return i;
  }
  return 0;
}

}  // namespace

XmlPositions::XmlPositions(std::string_view text, const tinyxml2::XMLDocument& document)
    : text_(text) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i) {
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  }
  int cursor_line = 0;
  std::size_t cursor_column = 0;
  for (const tinyxml2::XMLElement* e = document.FirstChildElement(); e != nullptr;
       e = e->NextSiblingElement()) {
    index(e, cursor_line, cursor_column);
  }
}

std::string_view XmlPositions::line_text(int line) const {
  if (line < 1 || static_cast<std::size_t>(line) > line_starts_.size()) return {};
  const std::size_t begin = line_starts_[static_cast<std::size_t>(line - 1)];
  const std::size_t end = static_cast<std::size_t>(line) < line_starts_.size()
                              ? line_starts_[static_cast<std::size_t>(line)]
                              : text_.size();
  return text_.substr(begin, end - begin);
}

std::size_t XmlPositions::find_tag(int line, std::string_view name, std::size_t from) const {
  const std::string_view text = line_text(line);
  std::string needle(1, '<');
  needle.append(name);
  for (std::size_t at = text.find(needle, from); at != std::string_view::npos;
       at = text.find(needle, at + 1)) {
    const std::size_t after = at + needle.size();
    if (after == text.size() || is_blank(text[after]) || text[after] == '/' || text[after] == '>') {
      return at;
    }
  }
  return std::string_view::npos;
}

// Elements come in document order, which is the order of their start tags in the text; the
// cursor keeps two elements on one line apart.
void XmlPositions::index(const tinyxml2::XMLElement* element, int& cursor_line,
                         std::size_t& cursor_column) {
  const int line = element->GetLineNum();
  const std::size_t from = line == cursor_line ? cursor_column : 0;
  std::size_t column = find_tag(line, element->Name(), from);
  if (column == std::string_view::npos) {
    column = first_non_blank(line_text(line));
  } else {
    cursor_line = line;
    cursor_column = column + 1;
  }
  elements_[element] = {line, static_cast<int>(column) + 1};
  for (const tinyxml2::XMLElement* child = element->FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    index(child, cursor_line, cursor_column);
  }
}

UrdfPosition XmlPositions::of(const tinyxml2::XMLElement* element) const {
  const auto found = elements_.find(element);
  return found == elements_.end() ? UrdfPosition{element->GetLineNum(), 1} : found->second;
}

UrdfPosition XmlPositions::of(const tinyxml2::XMLElement* element,
                              std::string_view attribute) const {
  const UrdfPosition start = of(element);
  const tinyxml2::XMLAttribute* a = element->FindAttribute(std::string(attribute).c_str());
  if (a == nullptr) return start;
  const int line = a->GetLineNum();
  const std::string_view text = line_text(line);
  std::size_t at = line == start.line ? static_cast<std::size_t>(start.column) : 0;
  for (at = text.find(attribute, at); at != std::string_view::npos;
       at = text.find(attribute, at + 1)) {
    if (at == 0 || !is_blank(text[at - 1])) continue;
    std::size_t after = at + attribute.size();
    while (after < text.size() && is_blank(text[after])) ++after;
    if (after < text.size() && text[after] == '=') return {line, static_cast<int>(at) + 1};
  }
  return {line, static_cast<int>(first_non_blank(text)) + 1};
}

UrdfPosition XmlPositions::of_error(int line, std::string_view element) const {
  if (line < 1) return {};
  const std::string_view text = line_text(line);
  std::size_t at = element.empty() ? text.find('<') : find_tag(line, element, 0);
  if (at == std::string_view::npos) at = first_non_blank(text);
  return {line, static_cast<int>(at) + 1};
}

std::string XmlPositions::tag_at(UrdfPosition where) const {
  const std::string_view text = line_text(where.line);
  std::size_t at = static_cast<std::size_t>(where.column);  // just after the '<'
  if (where.column < 1 || at > text.size() || text[at - 1] != '<') return {};
  const std::size_t begin = at;
  while (at < text.size() && !is_blank(text[at]) && text[at] != '>' && text[at] != '/') ++at;
  return std::string(text.substr(begin, at - begin));
}

}  // namespace wiresim

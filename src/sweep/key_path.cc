#include "sweep/key_path.h"

#include <cctype>
#include <charconv>
#include <optional>

#include <fmt/format.h>

#include "job/suggest.h"
#include "sweep/scalar_type.h"

namespace wiresim::sweep {
namespace {

bool is_key_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-';
}

[[noreturn]] void bad_syntax(std::string_view text, std::string_view why) {
  throw KeyPathError(fmt::format("'{}' is not a key path: {}; write it as wiresim's messages do, "
                                 "e.g. cables[0].attachments[1].position[0] or "
                                 "cables[0].attachments[name=forearm_clamp].s",
                                 text, why),
                     SourceMark{});
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

// At most `limit` names, then "… (N in all)".
std::string quoted_names(const std::vector<std::string>& names, std::size_t limit = 12) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < limit; ++i) {
    if (!out.empty()) out += ", ";
    out += quoted(names[i]);
  }
  if (names.size() > limit) out += fmt::format(", … ({} in all)", names.size());
  return out;
}

std::vector<std::string> map_keys(const YAML::Node& map) {
  std::vector<std::string> keys;
  for (const auto& kv : map) {
    if (kv.first.IsScalar()) keys.push_back(kv.first.Scalar());
  }
  return keys;
}

// The scalar value of key in a mapping node, if it has one.
std::optional<std::string> scalar_member(const YAML::Node& map, const std::string& key) {
  if (!map.IsMap()) return std::nullopt;
  for (const auto& kv : map) {
    if (kv.first.IsScalar() && kv.first.Scalar() == key && kv.second.IsScalar()) {
      return kv.second.Scalar();
    }
  }
  return std::nullopt;
}

SourceMark mark_of(const YAML::Node& node, const std::string& file, const std::string& path) {
  SourceMark m;
  m.file = file;
  m.key_path = path;
  const YAML::Mark ym = node.Mark();
  if (!path.empty() && !ym.is_null() && ym.line >= 0) {
    m.line = ym.line + 1;
    m.column = ym.column + 1;
  }
  return m;
}

// "cables[0]" or, for the root, "the job".
std::string name_of(const std::string& path) {
  return path.empty() ? "the job (top level)" : path;
}

[[noreturn]] void fail_at(const KeyPath& path, const YAML::Node& node, const std::string& file,
                          const std::string& at, const std::string& why) {
  throw KeyPathError(fmt::format("--vary {}: {}", path.text, why), mark_of(node, file, at));
}

}  // namespace

KeyPath parse_key_path(std::string_view text) {
  KeyPath path;
  path.text = std::string(text);
  std::size_t i = 0;
  const std::size_t n = text.size();
  const auto read_key = [&](std::string_view where) {
    const std::size_t start = i;
    while (i < n && is_key_char(text[i])) ++i;
    if (i == start) {
      bad_syntax(text, i < n ? fmt::format("expected a key {}, found '{}' at character {}", where,
                                           text[i], i + 1)
                             : fmt::format("expected a key {}, found the end", where));
    }
    return std::string(text.substr(start, i - start));
  };
  if (text.empty()) bad_syntax(text, "it is empty");
  path.segments.push_back(KeySegment{KeySegment::Kind::kKey, read_key("at the start"), 0, ""});
  while (i < n) {
    if (text[i] == '.') {
      ++i;
      path.segments.push_back(KeySegment{KeySegment::Kind::kKey, read_key("after '.'"), 0, ""});
    } else if (text[i] == '[') {
      const std::size_t close = text.find(']', i);
      if (close == std::string_view::npos) {
        bad_syntax(text, fmt::format("'[' at character {} has no closing ']'", i + 1));
      }
      const std::string_view inner = text.substr(i + 1, close - i - 1);
      const std::size_t eq = inner.find('=');
      KeySegment seg;
      if (eq != std::string_view::npos) {
        seg.kind = KeySegment::Kind::kSelect;
        seg.key = std::string(inner.substr(0, eq));
        seg.value = std::string(inner.substr(eq + 1));
        bool key_ok = !seg.key.empty();
        for (char c : seg.key) key_ok = key_ok && is_key_char(c);
        if (!key_ok || seg.value.empty()) {
          bad_syntax(text,
                     fmt::format("'[{}]' is neither an index nor a selection KEY=VALUE", inner));
        }
      } else {
        seg.kind = KeySegment::Kind::kIndex;
        const auto [ptr, ec] =
            std::from_chars(inner.data(), inner.data() + inner.size(), seg.index);
        if (inner.empty() || ec != std::errc() || ptr != inner.data() + inner.size()) {
          bad_syntax(text, fmt::format("'[{}]' is neither an index (0, 1, …) nor a selection "
                                       "KEY=VALUE",
                                       inner));
        }
      }
      path.segments.push_back(std::move(seg));
      i = close + 1;
    } else {
      bad_syntax(text, fmt::format("unexpected '{}' at character {}", text[i], i + 1));
    }
  }
  return path;
}

std::string describe_node(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "an empty value";
    case YAML::NodeType::Sequence: {
      std::string out =
          fmt::format("a list of {} item{}", node.size(), node.size() == 1 ? "" : "s");
      bool all_scalars = node.size() <= 8;
      for (const auto& item : node) all_scalars = all_scalars && item.IsScalar();
      if (all_scalars && node.size() > 0) {
        std::string items;
        for (const auto& item : node) items += (items.empty() ? "" : ", ") + item.Scalar();
        out += " [" + items + "]";
      }
      return out;
    }
    case YAML::NodeType::Map:
      return "a mapping with the keys " + quoted_names(map_keys(node));
    case YAML::NodeType::Scalar:
      switch (scalar_type(node)) {
        case ScalarType::kNumber:
          return "the number " + node.Scalar();
        case ScalarType::kBool:
          return "the boolean " + node.Scalar();
        case ScalarType::kText:
          break;
      }
      return "the text '" + node.Scalar() + "'";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

ResolvedKey resolve_key_path(const YAML::Node& root, const KeyPath& path, const std::string& file) {
  YAML::Node cur;
  cur.reset(root);  // YAML::Node's operator= would write into the tree; reset() rebinds
  std::string at;
  const auto fail = [&](const std::string& why) { fail_at(path, cur, file, at, why); };
  for (const KeySegment& seg : path.segments) {
    switch (seg.kind) {
      case KeySegment::Kind::kKey: {
        if (!cur.IsMap()) {
          fail(fmt::format("{} is {}, not a mapping: it has no key '{}'", name_of(at),
                           describe_node(cur), seg.key));
        }
        std::optional<YAML::Node> found;
        for (const auto& kv : cur) {
          if (kv.first.IsScalar() && kv.first.Scalar() == seg.key) {
            found.emplace(kv.second);
            break;
          }
        }
        if (!found) {
          const std::vector<std::string> keys = map_keys(cur);
          const std::vector<std::string_view> candidates(keys.begin(), keys.end());
          const auto near = job_detail::closest_match(seg.key, candidates);
          fail(fmt::format(
              "{} has no key '{}'{}; its keys are {} (a key the job leaves at its "
              "default must be written into the job before it can be varied)",
              name_of(at), seg.key, near ? fmt::format(" (did you mean '{}'?)", *near) : "",
              quoted_names(keys, 40)));
        }
        if (!found) break;  // not reached: fail() throws
        cur.reset(*found);
        at = at.empty() ? seg.key : at + "." + seg.key;
        break;
      }
      case KeySegment::Kind::kIndex: {
        if (!cur.IsSequence()) {
          fail(fmt::format("{} is {}, not a list: it has no item [{}]", name_of(at),
                           describe_node(cur), seg.index));
        }
        if (seg.index >= cur.size()) {
          std::vector<std::string> named;
          for (const auto& item : cur) {
            if (auto name = scalar_member(item, "name")) named.push_back(*name);
          }
          std::string items = cur.size() == 0   ? "no items"
                              : cur.size() == 1 ? fmt::format("1 item, {}[0]", at)
                                                : fmt::format("{} items, {}[0] to {}[{}]",
                                                              cur.size(), at, at, cur.size() - 1);
          if (named.size() == cur.size() && !named.empty()) {
            items += " (named " + quoted_names(named) + ")";
          }
          fail(fmt::format("{} has {}; there is no {}[{}]", at, items, at, seg.index));
        }
        const YAML::Node& list = cur;
        YAML::Node item;
        item.reset(list[seg.index]);
        cur.reset(item);
        at += fmt::format("[{}]", seg.index);
        break;
      }
      case KeySegment::Kind::kSelect: {
        if (!cur.IsSequence()) {
          fail(fmt::format("{} is {}, not a list: it has no item [{}={}]", name_of(at),
                           describe_node(cur), seg.key, seg.value));
        }
        std::vector<std::size_t> matches;
        std::vector<std::string> values;
        std::size_t index = 0;
        for (const auto& item : cur) {
          if (auto v = scalar_member(item, seg.key)) {
            values.push_back(*v);
            if (*v == seg.value) matches.push_back(index);
          }
          ++index;
        }
        if (matches.empty()) {
          const std::vector<std::string_view> candidates(values.begin(), values.end());
          const auto near = job_detail::closest_match(seg.value, candidates);
          fail(values.empty() ? fmt::format("no item of {} ({}) has a key '{}'", at,
                                            describe_node(cur), seg.key)
                              : fmt::format("{} has no item with {} '{}'{}; its items' {}s are {}",
                                            at, seg.key, seg.value,
                                            near ? fmt::format(" (did you mean '{}'?)", *near) : "",
                                            seg.key, quoted_names(values)));
        }
        if (matches.size() > 1) {
          fail(fmt::format("{} has {} items with {} '{}' ({}[{}] and {}[{}]); select by index", at,
                           matches.size(), seg.key, seg.value, at, matches[0], at, matches[1]));
        }
        const YAML::Node& list = cur;
        YAML::Node item;
        item.reset(list[matches.front()]);
        cur.reset(item);
        at += fmt::format("[{}]", matches.front());
        break;
      }
    }
  }
  return ResolvedKey{cur, at};
}

}  // namespace wiresim::sweep

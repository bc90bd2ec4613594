// Key paths as wiresim's messages write them (`cables[0].attachments[1].position[0]`), plus a
// selection of a list item by its name (`cables[0].attachments[name=forearm_clamp].s`), and
// their lookup in a job's YAML tree (`wiresim sweep --vary`, docs/sweeps.md).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "job/job.h"

namespace wiresim::sweep {

struct KeySegment {
  enum class Kind { kKey, kIndex, kSelect };
  Kind kind = Kind::kKey;
  std::string key;        // kKey: the map key; kSelect: the item's key compared (`name`)
  std::size_t index = 0;  // kIndex
  std::string value;      // kSelect: the value it must have
};

struct KeyPath {
  std::string text;  // as the user wrote it
  std::vector<KeySegment> segments;
};

// A key path that cannot be parsed or found. what() is one sentence naming the path, without
// the file; where() is the deepest node of the job that exists on the way (file, line, column
// and its key path), for a message in the form of the job's diagnostics.
class KeyPathError : public std::runtime_error {
 public:
  KeyPathError(const std::string& message, SourceMark where)
      : std::runtime_error(message), where_(std::move(where)) {}
  [[nodiscard]] const SourceMark& where() const noexcept { return where_; }

 private:
  SourceMark where_;
};

// Parses `a.b[2].c[name=x].d`: keys are letters, digits, '_' and '-'; an index is a decimal
// number; a selection `[KEY=VALUE]` matches the list item (a mapping) whose KEY is VALUE.
// Throws KeyPathError (without a position) when the text is not a key path.
[[nodiscard]] KeyPath parse_key_path(std::string_view text);

// The node a key path names in a YAML tree, and the path with every selection replaced by its
// index (`cables[0].attachments[1].s`), as the job's messages write it.
struct ResolvedKey {
  YAML::Node node;
  std::string indexed_path;
};

// Finds the node without changing the tree (yaml-cpp's operator[] would add missing keys).
// Throws KeyPathError naming the path, the part that does not exist and what is there instead
// (the keys of a mapping with a "did you mean", the length of a list, the names of its items);
// `file` names the job file in where().
[[nodiscard]] ResolvedKey resolve_key_path(const YAML::Node& root, const KeyPath& path,
                                           const std::string& file);

// "a mapping with keys 'name', 'length', …", "a list of 3 items", "the number 4000", …: what a
// node is, for messages.
[[nodiscard]] std::string describe_node(const YAML::Node& node);

}  // namespace wiresim::sweep

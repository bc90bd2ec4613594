#include "job/yaml_guard.h"

#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

namespace wiresim::job_detail {
namespace {

// Thrown out of the event handler to stop the parser at the first limit hit.
struct LimitHit {
  YAML::Mark mark;
  std::string message;
};

class LimitScanner final : public YAML::EventHandler {
 public:
  explicit LimitScanner(const YamlLimits& limits) : limits_(limits) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      throw LimitHit{mark, "a job file holds one YAML document; found a second one ('---')"};
    }
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& /*mark*/, YAML::anchor_t anchor) override { leaf(anchor); }
  void OnScalar(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t anchor,
                const std::string& /*value*/) override {
    leaf(anchor);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (++aliases_ > limits_.max_aliases) {
      throw LimitHit{mark, fmt::format("more than {} alias uses (*name)", limits_.max_aliases)};
    }
    const auto found = sizes_.find(anchor);
    if (found == sizes_.end()) {
      throw LimitHit{mark, "alias refers to a node that contains it (recursive alias)"};
    }
    alias_nodes_ += found->second;
    if (alias_nodes_ > limits_.max_alias_nodes) {
      throw LimitHit{mark, fmt::format("aliases expand to more than {} nodes (alias bomb?)",
                                       limits_.max_alias_nodes)};
    }
    add_to_parent(found->second);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value /*style*/) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value /*style*/) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    std::size_t nodes;  // expanded size so far, this node included
  };

  void leaf(YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) sizes_[anchor] = 1;
    add_to_parent(1);
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (static_cast<int>(stack_.size()) >= limits_.max_depth) {
      throw LimitHit{mark, fmt::format("nested deeper than {} levels", limits_.max_depth)};
    }
    stack_.push_back({anchor, 1});
  }
  void close() {
    const Open done = stack_.back();
    stack_.pop_back();
    // Registered only now: an alias met before this point is inside its own anchor.
    if (done.anchor != YAML::NullAnchor) sizes_[done.anchor] = done.nodes;
    add_to_parent(done.nodes);
  }
  void add_to_parent(std::size_t nodes) {
    if (!stack_.empty()) stack_.back().nodes += nodes;
  }

  const YamlLimits& limits_;
  int documents_ = 0;
  int aliases_ = 0;
  std::size_t alias_nodes_ = 0;
  std::vector<Open> stack_;
  std::unordered_map<YAML::anchor_t, std::size_t> sizes_;
};

// The key path of the last node (key or value) that starts at or before offset: the value a
// byte at offset belongs to, or the key it follows.
class PathAt {
 public:
  explicit PathAt(std::size_t offset) : offset_(offset) {}
  void visit(const YAML::Node& node, const std::string& path, int depth) {
    consider(node.Mark(), path);
    if (depth > 64) return;
    if (node.IsMap()) {
      for (const auto& kv : node) {
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
        const std::string child = path.empty() ? key : path + "." + key;
        consider(kv.first.Mark(), child);
        visit(kv.second, child, depth + 1);
      }
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) {
        visit(node[i], fmt::format("{}[{}]", path, i), depth + 1);
      }
    }
  }
  [[nodiscard]] const std::string& path() const { return best_path_; }

 private:
  void consider(const YAML::Mark& mark, const std::string& path) {
    if (mark.is_null() || mark.pos < 0) return;
    const auto pos = static_cast<std::size_t>(mark.pos);
    if (pos <= offset_ && (!found_ || pos >= best_pos_)) {
      found_ = true;
      best_pos_ = pos;
      best_path_ = path;
    }
  }
  std::size_t offset_;
  bool found_ = false;
  std::size_t best_pos_ = 0;
  std::string best_path_;
};

}  // namespace

bool check_no_nul(std::string_view text, Diagnostics& diag) {
  const std::size_t nul = text.find('\0');
  if (nul == std::string_view::npos) return true;
  YAML::Mark mark;
  mark.pos = static_cast<int>(nul);
  mark.line = 0;
  mark.column = 0;
  for (std::size_t i = 0; i < nul; ++i) {
    if (text[i] == '\n') {
      ++mark.line;
      mark.column = 0;
    } else {
      ++mark.column;
    }
  }
  // Which value it is in: parse the text with the NULs made spaces (only if that is safe to
  // parse at all; otherwise the position alone must do).
  std::string spaced(text);
  for (char& c : spaced) {
    if (c == '\0') c = ' ';
  }
  std::string key_path;
  Diagnostics scratch(diag.file());
  if (check_yaml_limits(spaced, scratch)) {
    try {
      PathAt finder(nul);
      finder.visit(YAML::Load(spaced), "", 0);
      key_path = finder.path();
    } catch (const YAML::Exception&) {
      key_path.clear();
    }
  }
  diag.error(mark, key_path,
             "a raw NUL byte (\\0) is in the file, which YAML does not allow: is it a binary "
             "file, or was text pasted with one?");
  return false;
}

bool check_yaml_limits(std::string_view text, Diagnostics& diag, const YamlLimits& limits) {
  if (text.size() > limits.max_bytes) {
    diag.error(SourceMark{diag.file(), 0, 0, ""},
               fmt::format("file is {} bytes, more than the {} a job file may have (put long "
                           "trajectories in a CSV file)",
                           text.size(), limits.max_bytes));
    return false;
  }
  std::istringstream in{std::string(text)};
  LimitScanner scanner(limits);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(scanner)) {
    }
  } catch (const LimitHit& hit) {
    diag.error(hit.mark, "", hit.message);
    return false;
  } catch (const YAML::Exception& e) {
    diag.error(e.mark, "", "YAML syntax error: " + e.msg);
    return false;
  }
  return true;
}

}  // namespace wiresim::job_detail

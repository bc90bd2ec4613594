#include "robot/urdf_tree.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "robot/closest_name.h"
#include "robot/urdf_error.h"

namespace wiresim {
namespace {

std::string joint_path(const UrdfJoint& joint) {
  return "joint[" + joint.name + "]";
}

std::string line_of(UrdfPosition where) {
  return "line " + std::to_string(where.line);
}

class TreeBuilder {
 public:
  explicit TreeBuilder(UrdfModel& model) : model_(model) {
    for (std::size_t i = 0; i < model_.links.size(); ++i) {
      link_index_.emplace(model_.links[i].name, static_cast<int>(i));
      link_names_.push_back(model_.links[i].name);
    }
    for (std::size_t i = 0; i < model_.joints.size(); ++i) {
      joint_index_.emplace(model_.joints[i].name, static_cast<int>(i));
      joint_names_.push_back(model_.joints[i].name);
    }
  }

  void build() {
    for (std::size_t j = 0; j < model_.joints.size(); ++j) connect(static_cast<int>(j));
    check_loops();
    find_root();
    for (UrdfJoint& joint : model_.joints) resolve_mimic(joint);
    check_mimic_loops();
  }

 private:
  [[noreturn]] void fail(UrdfPosition where, const std::string& key_path,
                         const std::string& message) const {
    throw UrdfError(model_.file, where, key_path, message);
  }

  int link_named(const UrdfJoint& joint, const std::string& name, const char* role,
                 UrdfPosition where) const {
    const auto found = link_index_.find(name);
    if (found == link_index_.end()) {
      fail(where, joint_path(joint) + "." + role + ".link",
           "no link '" + name + "' in this URDF" + did_you_mean(name, link_names_));
    }
    return found->second;
  }

  void connect(int j) {
    UrdfJoint& joint = model_.joints[static_cast<std::size_t>(j)];
    joint.parent_link = link_named(joint, joint.parent, "parent", joint.parent_where);
    joint.child_link = link_named(joint, joint.child, "child", joint.child_where);
    if (joint.parent_link == joint.child_link) {
      fail(joint.child_where, joint_path(joint) + ".child.link",
           "the joint connects link '" + joint.child + "' to itself (a loop)");
    }
    UrdfLink& child = model_.links[static_cast<std::size_t>(joint.child_link)];
    if (child.parent_joint >= 0) {
      const UrdfJoint& first = model_.joints[static_cast<std::size_t>(child.parent_joint)];
      fail(joint.child_where, joint_path(joint) + ".child.link",
           "link '" + child.name + "' already has the parent joint '" + first.name + "' (" +
               line_of(first.where) +
               "): a URDF is a tree, it cannot describe a closed loop (open the loop and let "
               "its joints be held or mimic others)");
    }
    child.parent_joint = j;
    model_.links[static_cast<std::size_t>(joint.parent_link)].child_joints.push_back(j);
  }

  // With one parent joint per link, a loop is a cycle of parent pointers.
  void check_loops() const {
    enum class State { kUnvisited, kOnWalk, kDone };
    std::vector<State> state(model_.links.size(), State::kUnvisited);
    for (std::size_t start = 0; start < model_.links.size(); ++start) {
      std::vector<int> walk;
      int link = static_cast<int>(start);
      while (link >= 0 && state[static_cast<std::size_t>(link)] == State::kUnvisited) {
        state[static_cast<std::size_t>(link)] = State::kOnWalk;
        walk.push_back(link);
        const int parent_joint = model_.links[static_cast<std::size_t>(link)].parent_joint;
        link = parent_joint < 0 ? -1
                                : model_.joints[static_cast<std::size_t>(parent_joint)].parent_link;
      }
      if (link >= 0 && state[static_cast<std::size_t>(link)] == State::kOnWalk) {
        report_loop(link);
      }
      for (const int l : walk) state[static_cast<std::size_t>(l)] = State::kDone;
    }
  }

  [[noreturn]] void report_loop(int on_loop) const {
    // Going up from a link on the loop returns to it; the chain child -> parent reversed reads
    // parent -> child, the joints' direction.
    std::vector<int> links{on_loop};
    for (int link = parent_of(on_loop); link != on_loop; link = parent_of(link)) {
      links.push_back(link);
    }
    std::string names;
    for (auto it = links.rbegin(); it != links.rend(); ++it) {
      names += model_.links[static_cast<std::size_t>(*it)].name + " -> ";
    }
    names += model_.links[static_cast<std::size_t>(links.back())].name;
    // Report the joint of the loop that comes last in the file: the one that closed it.
    int last = -1;
    for (const int link : links) {
      last = std::max(last, model_.links[static_cast<std::size_t>(link)].parent_joint);
    }
    const UrdfJoint& joint = model_.joints[static_cast<std::size_t>(last)];
    fail(joint.child_where, joint_path(joint) + ".child.link",
         "the joints form a loop (" + names + "): a URDF is a tree");
  }

  [[nodiscard]] int parent_of(int link) const {
    const int joint = model_.links[static_cast<std::size_t>(link)].parent_joint;
    return model_.joints[static_cast<std::size_t>(joint)].parent_link;
  }

  [[nodiscard]] int subtree_size(int root) const {
    int size = 0;
    std::vector<int> open{root};
    while (!open.empty()) {
      const int link = open.back();
      open.pop_back();
      ++size;
      for (const int j : model_.links[static_cast<std::size_t>(link)].child_joints) {
        open.push_back(model_.joints[static_cast<std::size_t>(j)].child_link);
      }
    }
    return size;
  }

  void find_root() {
    std::vector<int> roots;
    for (std::size_t i = 0; i < model_.links.size(); ++i) {
      if (model_.links[i].parent_joint < 0) roots.push_back(static_cast<int>(i));
    }
    // No loops and at least one link: at least one root. Of several, the largest tree is the
    // robot, the others the stray links to report.
    int root = roots.front();
    for (const int r : roots) {
      if (subtree_size(r) > subtree_size(root)) root = r;
    }
    for (const int r : roots) {
      if (r == root) continue;
      const UrdfLink& stray = model_.links[static_cast<std::size_t>(r)];
      fail(stray.where, "link[" + stray.name + "]",
           "link '" + stray.name + "' is not connected to the tree of '" +
               model_.links[static_cast<std::size_t>(root)].name +
               "' (no joint has it as child): a URDF is one tree");
    }
    model_.root_link = root;
  }

  void resolve_mimic(UrdfJoint& joint) const {
    if (!joint.mimic) return;
    UrdfMimic& mimic = *joint.mimic;
    const std::string path = joint_path(joint) + ".mimic.joint";
    const auto found = joint_index_.find(mimic.joint);
    if (found == joint_index_.end()) {
      fail(mimic.where, path,
           "no joint '" + mimic.joint + "' in this URDF" + did_you_mean(mimic.joint, joint_names_));
    }
    if (mimic.joint == joint.name) fail(mimic.where, path, "a joint cannot mimic itself");
    if (model_.joints[static_cast<std::size_t>(found->second)].type == UrdfJointType::kFixed) {
      fail(mimic.where, path, "joint '" + mimic.joint + "' is fixed: it has no value to mimic");
    }
    mimic.joint_index = found->second;
  }

  // Each joint mimics at most one other: a loop is a cycle of mimic pointers.
  void check_mimic_loops() const {
    enum class State { kUnvisited, kOnWalk, kDone };
    std::vector<State> state(model_.joints.size(), State::kUnvisited);
    for (std::size_t start = 0; start < model_.joints.size(); ++start) {
      std::vector<std::size_t> walk;
      std::size_t at = start;
      while (state[at] == State::kUnvisited) {
        state[at] = State::kOnWalk;
        walk.push_back(at);
        const UrdfJoint& joint = model_.joints[at];
        if (!joint.mimic) break;
        const auto next = static_cast<std::size_t>(joint.mimic->joint_index);
        if (state[next] == State::kOnWalk) {
          fail(joint.mimic->where, joint_path(joint) + ".mimic.joint",
               "the mimic joints follow each other in a loop (back to '" +
                   model_.joints[next].name + "')");
        }
        at = next;
      }
      for (const std::size_t j : walk) state[j] = State::kDone;
    }
  }

  UrdfModel& model_;
  std::map<std::string, int> link_index_;
  std::map<std::string, int> joint_index_;
  std::vector<std::string> link_names_;
  std::vector<std::string> joint_names_;
};

}  // namespace

void connect_urdf_tree(UrdfModel& model) {
  TreeBuilder(model).build();
}

std::optional<int> UrdfModel::find_link(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> UrdfModel::find_joint(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  return std::nullopt;
}

}  // namespace wiresim

#include "robot/urdf_chain.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "robot/closest_name.h"
#include "robot/urdf_error.h"

namespace wiresim {
namespace {

[[noreturn]] void fail(const std::string& option, const std::string& message) {
  throw UrdfOptionError(option, message);
}

bool movable(const UrdfJoint& joint) {
  return joint.type != UrdfJointType::kFixed;
}

std::vector<std::string> link_names_of(const UrdfModel& model) {
  std::vector<std::string> names;
  for (const UrdfLink& link : model.links) names.push_back(link.name);
  return names;
}

std::vector<std::string> joint_names_of(const UrdfModel& model, bool movable_only) {
  std::vector<std::string> names;
  for (const UrdfJoint& joint : model.joints) {
    if (!movable_only || movable(joint)) names.push_back(joint.name);
  }
  return names;
}

std::string in_file(const UrdfModel& model) {
  return " in " + model.file.string();
}

int find_link_or_fail(const UrdfModel& model, const std::string& name, const std::string& option) {
  const std::optional<int> link = model.find_link(name);
  if (!link) {
    fail(option,
         "no link '" + name + "'" + in_file(model) + did_you_mean(name, link_names_of(model)));
  }
  return *link;
}

// Model links from `top` down to `link` (both included), or empty if `link` is not below `top`.
std::vector<int> path_down(const UrdfModel& model, int top, int link) {
  std::vector<int> up{link};
  while (link != top) {
    const int joint = model.links[static_cast<std::size_t>(link)].parent_joint;
    if (joint < 0) return {};
    link = model.joints[static_cast<std::size_t>(joint)].parent_link;
    up.push_back(link);
  }
  return {up.rbegin(), up.rend()};
}

// The joints along a path of links (each link's parent joint, after the first).
std::vector<int> joints_on(const UrdfModel& model, const std::vector<int>& path) {
  std::vector<int> joints;
  for (std::size_t i = 1; i < path.size(); ++i) {
    joints.push_back(model.links[static_cast<std::size_t>(path[i])].parent_joint);
  }
  return joints;
}

std::string describe_path(const UrdfModel& model, const std::vector<int>& path) {
  std::string out;
  for (const int link : path) {
    if (!out.empty()) out += " -> ";
    out += model.links[static_cast<std::size_t>(link)].name;
  }
  return out;
}

// The tip when the options name none (UrdfChainOptions::tip_link).
int infer_tip(const UrdfModel& model, int base, const std::vector<int>& driven,
              const std::map<int, double>& held) {
  struct Leaf {
    std::vector<int> path;
    std::set<int> drivable;  // movable joints that neither mimic nor are held
  };
  std::vector<Leaf> best;
  std::size_t most = 0;
  std::vector<int> open{base};
  while (!open.empty()) {
    const int link = open.back();
    open.pop_back();
    const UrdfLink& l = model.links[static_cast<std::size_t>(link)];
    for (auto it = l.child_joints.rbegin(); it != l.child_joints.rend(); ++it) {
      open.push_back(model.joints[static_cast<std::size_t>(*it)].child_link);
    }
    if (!l.child_joints.empty()) continue;
    Leaf leaf{path_down(model, base, link), {}};
    for (const int j : joints_on(model, leaf.path)) {
      const UrdfJoint& joint = model.joints[static_cast<std::size_t>(j)];
      if (movable(joint) && !joint.mimic && !held.contains(j)) leaf.drivable.insert(j);
    }
    const std::vector<int> on_path = joints_on(model, leaf.path);
    const bool has_driven = std::all_of(driven.begin(), driven.end(), [&](int j) {
      return std::find(on_path.begin(), on_path.end(), j) != on_path.end();
    });
    if (!has_driven) continue;
    if (leaf.drivable.size() > most) {
      most = leaf.drivable.size();
      best.clear();
    }
    if (leaf.drivable.size() == most) best.push_back(std::move(leaf));
  }
  const std::string base_name = model.links[static_cast<std::size_t>(base)].name;
  if (best.empty()) {
    fail("tip_link", "cannot infer the tip: no path from '" + base_name +
                         "' to a leaf link passes every driven joint; name tip_link");
  }
  for (const Leaf& leaf : best) {
    if (leaf.drivable != best.front().drivable) {
      fail("tip_link", "cannot infer the tip: the leaves '" +
                           model.links[static_cast<std::size_t>(best.front().path.back())].name +
                           "' and '" +
                           model.links[static_cast<std::size_t>(leaf.path.back())].name +
                           "' are reached through different joints; name tip_link");
    }
  }
  // The longest path prefix the leaves share.
  std::size_t shared = best.front().path.size();
  for (const Leaf& leaf : best) {
    std::size_t n = 0;
    while (n < shared && n < leaf.path.size() && leaf.path[n] == best.front().path[n]) ++n;
    shared = n;
  }
  return best.front().path[shared - 1];
}

void require_rigid(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.linear();
  const bool rigid =
      X.matrix().allFinite() &&
      (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9 &&
      std::abs(R.determinant() - 1.0) < 1e-9;
  if (!rigid) fail("X_WB", "the base transform is not rigid (rotation not orthonormal)");
}

JointInfo info_of(const UrdfJoint& joint) {
  JointInfo info;
  info.name = joint.name;
  info.type =
      joint.type == UrdfJointType::kPrismatic ? JointType::kPrismatic : JointType::kRevolute;
  info.lower = joint.lower;
  info.upper = joint.upper;
  info.max_speed = joint.max_speed;
  return info;
}

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// The driven joints as `joints` names them (chain membership is checked once the chain is known).
std::vector<int> named_joints(const UrdfModel& model, const UrdfChainOptions& options) {
  std::vector<int> driven;
  for (std::size_t i = 0; i < options.joints.size(); ++i) {
    const std::string option = "joints[" + std::to_string(i) + "]";
    const std::string& name = options.joints[i];
    const std::optional<int> j = model.find_joint(name);
    if (!j) {
      fail(option, "no joint '" + name + "'" + in_file(model) +
                       did_you_mean(name, joint_names_of(model, true)));
    }
    if (!movable(model.joints[static_cast<std::size_t>(*j)])) {
      fail(option, "joint '" + name + "' is fixed: it has no value to drive");
    }
    if (std::find(driven.begin(), driven.end(), *j) != driven.end()) {
      fail(option, "joint '" + name + "' is named twice");
    }
    driven.push_back(*j);
  }
  return driven;
}

// Joint index -> held value, checked against the joint and its limits.
std::map<int, double> held_joints(const UrdfModel& model, const UrdfChainOptions& options,
                                  const std::vector<int>& driven) {
  std::map<int, double> held;
  for (const auto& [name, value] : options.hold) {
    const std::string option = "hold." + name;
    const std::optional<int> j = model.find_joint(name);
    if (!j) {
      fail(option, "no joint '" + name + "'" + in_file(model) +
                       did_you_mean(name, joint_names_of(model, true)));
    }
    const UrdfJoint& joint = model.joints[static_cast<std::size_t>(*j)];
    if (!movable(joint)) fail(option, "joint '" + name + "' is fixed: it has no value to hold");
    if (std::find(driven.begin(), driven.end(), *j) != driven.end()) {
      fail(option, "joint '" + name + "' is driven; it cannot be held as well");
    }
    if (!std::isfinite(value)) fail(option, "the value must be finite");
    if (value < joint.lower || value > joint.upper) {
      fail(option, "the value " + number_text(value) +
                       " (rad or m) lies outside the joint's "
                       "limits [" +
                       number_text(joint.lower) + ", " + number_text(joint.upper) + "]");
    }
    held.emplace(*j, value);
  }
  return held;
}

// The model links from the base to the tip (named or inferred).
std::vector<int> chain_to_tip(const UrdfModel& model, int base, const UrdfChainOptions& options,
                              const std::vector<int>& driven, const std::map<int, double>& held) {
  if (options.tip_link.empty()) return path_down(model, base, infer_tip(model, base, driven, held));
  const int tip = find_link_or_fail(model, options.tip_link, "tip_link");
  std::vector<int> chain = path_down(model, base, tip);
  if (chain.empty()) {
    const std::vector<int> to_tip = path_down(model, model.root_link, tip);
    const std::vector<int> to_base = path_down(model, model.root_link, base);
    std::size_t shared = 0;
    while (shared < to_tip.size() && shared < to_base.size() && to_tip[shared] == to_base[shared]) {
      ++shared;
    }
    fail("tip_link", "link '" + options.tip_link + "' is not below base_link '" +
                         model.links[static_cast<std::size_t>(base)].name +
                         "': the path between them goes up to '" +
                         model.links[static_cast<std::size_t>(to_tip[shared - 1])].name +
                         "' and down again, which is not a serial chain");
  }
  return chain;
}

// A joint's value as scale * q[source] + bias; source < 0: the constant bias.
struct JointValue {
  int source = -1;
  double scale = 0.0;
  double bias = 0.0;
};

// Every joint's value: driven, held, mimic (through its leader, which the reader checked to be
// loop-free), or 0. Fixed joints get 0 and never use it.
std::vector<JointValue> joint_values(const UrdfModel& model, const std::vector<int>& driven,
                                     const std::map<int, double>& held) {
  std::vector<std::optional<JointValue>> values(model.joints.size());
  for (std::size_t i = 0; i < driven.size(); ++i) {
    values[static_cast<std::size_t>(driven[i])] = JointValue{static_cast<int>(i), 1.0, 0.0};
  }
  for (const auto& [j, value] : held) {
    values[static_cast<std::size_t>(j)] = JointValue{-1, 0.0, value};
  }
  for (std::size_t start = 0; start < values.size(); ++start) {
    std::vector<std::size_t> followers;
    std::size_t j = start;
    while (!values[j]) {
      const UrdfJoint& joint = model.joints[j];
      if (!joint.mimic) {
        values[j] = JointValue{};
        break;
      }
      followers.push_back(j);
      j = static_cast<std::size_t>(joint.mimic->joint_index);
    }
    for (auto it = followers.rbegin(); it != followers.rend(); ++it) {
      const UrdfMimic& mimic = *model.joints[*it].mimic;
      const JointValue leader = *values[static_cast<std::size_t>(mimic.joint_index)];
      values[*it] = JointValue{leader.source, mimic.multiplier * leader.scale,
                               mimic.multiplier * leader.bias + mimic.offset};
    }
  }
  std::vector<JointValue> out;
  out.reserve(values.size());
  for (const std::optional<JointValue>& v : values) out.push_back(*v);
  return out;
}

}  // namespace

UrdfChain::Layout UrdfChain::plan(const UrdfModel& model, const UrdfChainOptions& options) {
  require_rigid(options.X_WB);
  const int base = options.base_link.empty()
                       ? model.root_link
                       : find_link_or_fail(model, options.base_link, "base_link");
  std::vector<int> driven = named_joints(model, options);
  const std::map<int, double> held = held_joints(model, options, driven);
  const std::vector<int> chain = chain_to_tip(model, base, options, driven, held);

  const std::vector<int> chain_joints = joints_on(model, chain);
  const std::string chain_text = describe_path(model, chain);
  for (std::size_t i = 0; i < driven.size(); ++i) {
    if (std::find(chain_joints.begin(), chain_joints.end(), driven[i]) == chain_joints.end()) {
      fail("joints[" + std::to_string(i) + "]",
           "joint '" + options.joints[i] + "' is not on the chain " + chain_text +
               " (joints off the chain are held, or follow their mimic)");
    }
  }
  if (options.joints.empty()) {
    for (const int j : chain_joints) {
      const UrdfJoint& joint = model.joints[static_cast<std::size_t>(j)];
      if (movable(joint) && !joint.mimic && !held.contains(j)) driven.push_back(j);
    }
  }
  if (driven.empty()) fail("joints", "the chain " + chain_text + " has no joint to drive");

  Layout layout;
  for (const int j : driven) {
    layout.joints.push_back(info_of(model.joints[static_cast<std::size_t>(j)]));
  }
  // Link frames: the chain, then the other links in file order.
  std::vector<int> frame_of(model.links.size(), -1);
  for (const int link : chain) {
    frame_of[static_cast<std::size_t>(link)] = static_cast<int>(layout.model_link.size());
    layout.model_link.push_back(link);
  }
  for (std::size_t link = 0; link < model.links.size(); ++link) {
    if (frame_of[link] >= 0) continue;
    frame_of[link] = static_cast<int>(layout.model_link.size());
    layout.model_link.push_back(static_cast<int>(link));
  }
  for (const int link : layout.model_link) {
    layout.link_names.push_back(model.links[static_cast<std::size_t>(link)].name);
  }
  layout.tip_link = static_cast<int>(chain.size()) - 1;

  // Walk the tree from the base link, down through child joints and up through parent joints,
  // so that every step starts from a link already placed.
  const std::vector<JointValue> values = joint_values(model, driven, held);
  std::vector<bool> placed(model.links.size(), false);
  placed[static_cast<std::size_t>(chain.front())] = true;
  std::vector<int> open{chain.front()};
  const auto add_step = [&](int from_link, int joint_index, bool up) {
    const UrdfJoint& joint = model.joints[static_cast<std::size_t>(joint_index)];
    const int to_link = up ? joint.parent_link : joint.child_link;
    if (placed[static_cast<std::size_t>(to_link)]) return;
    placed[static_cast<std::size_t>(to_link)] = true;
    open.push_back(to_link);
    Step step;
    step.link = frame_of[static_cast<std::size_t>(to_link)];
    step.from = frame_of[static_cast<std::size_t>(from_link)];
    step.up = up;
    step.type = joint.type;
    step.X_PJ = joint.X_PJ;
    step.axis = joint.axis;
    if (movable(joint)) {
      const JointValue& v = values[static_cast<std::size_t>(joint_index)];
      step.source = v.source;
      step.scale = v.scale;
      step.bias = v.bias;
    }
    if (step.source < 0 && step.type != UrdfJointType::kFixed) {
      // A constant value: fold the motion into X_PJ once.
      if (step.type == UrdfJointType::kPrismatic) {
        step.X_PJ.translate(step.bias * step.axis);
      } else {
        step.X_PJ.rotate(Eigen::AngleAxisd(step.bias, step.axis));
      }
      step.type = UrdfJointType::kFixed;
    }
    layout.steps.push_back(step);
  };
  while (!open.empty()) {
    const int link = open.back();
    open.pop_back();
    const UrdfLink& l = model.links[static_cast<std::size_t>(link)];
    if (l.parent_joint >= 0) add_step(link, l.parent_joint, true);
    for (const int j : l.child_joints) add_step(link, j, false);
  }
  return layout;
}

UrdfChain::UrdfChain(UrdfModel model, const UrdfChainOptions& options)
    : UrdfChain(plan(model, options), std::move(model), options.X_WB) {}

UrdfChain::UrdfChain(Layout layout, UrdfModel&& model, const Eigen::Isometry3d& X_WB)
    : Kinematics("UrdfChain", std::move(layout.joints), std::move(layout.link_names)),
      model_(std::move(model)),
      X_WB_(X_WB),
      tip_link_(layout.tip_link),
      model_link_(std::move(layout.model_link)),
      steps_(std::move(layout.steps)) {}

const UrdfLink& UrdfChain::link(int link) const {
  return model_.links[static_cast<std::size_t>(model_link_.at(link))];
}

void UrdfChain::link_poses(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const {
  check_size(q);
  out.resize(model_link_.size());
  out[0] = X_WB_;
  for (const Step& step : steps_) {
    Eigen::Isometry3d X_PC = step.X_PJ;
    if (step.type != UrdfJointType::kFixed) {
      const double value = step.scale * q[step.source] + step.bias;
      if (step.type == UrdfJointType::kPrismatic) {
        X_PC.translate(value * step.axis);
      } else {
        X_PC.rotate(Eigen::AngleAxisd(value, step.axis));
      }
    }
    const Eigen::Isometry3d& X_WF = out[static_cast<std::size_t>(step.from)];
    out[static_cast<std::size_t>(step.link)] =
        step.up ? X_WF * X_PC.inverse(Eigen::Isometry) : X_WF * X_PC;
  }
}

}  // namespace wiresim

// A URDF robot description as plain data: links with their visual and collision shapes, joints
// with origins, axes, limits and mimics, and where in the file each came from. Built by
// read_urdf() (robot/urdf_reader.h), which checks every cross-reference; UrdfChain
// (robot/urdf_chain.h) turns it into Kinematics.
#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wiresim {

// 1-based line and column in the URDF file (bytes within the line); 0 when unknown.
struct UrdfPosition {
  int line = 0;
  int column = 0;
};

enum class UrdfGeometryType { kMesh, kBox, kCylinder, kSphere };

// The <geometry> of a visual or collision element, in its own frame G:
//  - mesh: the file mesh_path (absolute; checked to be a regular file), vertices multiplied
//    component-wise by mesh_scale;
//  - box: centred at the origin, edge lengths box_size_m along the G axes;
//  - cylinder: axis z_G, centred, radius_m and length_m;
//  - sphere: centred, radius_m.
struct UrdfGeometry {
  UrdfGeometryType type = UrdfGeometryType::kSphere;
  std::string mesh_filename;  // as written in the file
  std::filesystem::path mesh_path;
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
  double length_m = 0.0;
};

// A <visual> or <collision> element of a link: the geometry placed in the link frame L by X_LG
// (its <origin>). Visuals may carry a colour: rgba from the element's <material> or from the
// robot-level <material> of that name.
struct UrdfShape {
  std::string name;  // the element's optional name attribute
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();
  UrdfGeometry geometry;
  std::string material;                 // visuals only; empty when none
  std::optional<Eigen::Vector4d> rgba;  // visuals only; components in [0, 1]
  UrdfPosition where;
};

struct UrdfLink {
  std::string name;
  std::vector<UrdfShape> visuals;
  std::vector<UrdfShape> collisions;
  int parent_joint = -1;          // index into UrdfModel::joints; -1 for the root
  std::vector<int> child_joints;  // in file order
  UrdfPosition where;
};

enum class UrdfJointType { kRevolute, kContinuous, kPrismatic, kFixed };

// <mimic joint="J" multiplier="m" offset="c">: this joint's value is m q_J + c.
struct UrdfMimic {
  std::string joint;
  int joint_index = -1;  // into UrdfModel::joints
  double multiplier = 1.0;
  double offset = 0.0;
  UrdfPosition where;
};

// X_PC(q) = X_PJ Motion(q): the child link frame C in the parent link frame P, with the joint
// frame J = the <origin> (xyz, then rpy as fixed-axis roll about x, pitch about y, yaw about z)
// and Motion a rotation by q about `axis` (revolute, continuous) or a translation by q along it
// (prismatic), the identity for a fixed joint. Limits: rad or m, and rad/s or m/s; infinite when
// the file gives none (continuous joints, a velocity of 0 or none).
struct UrdfJoint {
  std::string name;
  UrdfJointType type = UrdfJointType::kFixed;
  std::string parent;
  std::string child;
  int parent_link = -1;  // indices into UrdfModel::links
  int child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, in J
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double max_speed = std::numeric_limits<double>::infinity();
  std::optional<UrdfMimic> mimic;
  UrdfPosition where;
  UrdfPosition parent_where;  // of <parent link=...>'s attribute
  UrdfPosition child_where;   // of <child link=...>'s attribute
};

// The links form one tree: every link but the root has exactly one parent joint.
struct UrdfModel {
  std::filesystem::path file;     // as given to read_urdf
  std::string name;               // <robot name>
  std::vector<UrdfLink> links;    // in file order
  std::vector<UrdfJoint> joints;  // in file order
  int root_link = 0;

  // Index of the link / joint of that name; nullopt when there is none.
  [[nodiscard]] std::optional<int> find_link(const std::string& link_name) const;
  [[nodiscard]] std::optional<int> find_joint(const std::string& joint_name) const;
};

}  // namespace wiresim

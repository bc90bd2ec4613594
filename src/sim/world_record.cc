#include "sim/world_record.h"

namespace wiresim {

Eigen::Isometry3d RecordedPose::isometry() const {
  const Eigen::Quaterniond q(q_wxyz[0], q_wxyz[1], q_wxyz[2], q_wxyz[3]);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = p_W;
  return X;
}

RecordedPose RecordedPose::of(const Eigen::Isometry3d& X) {
  Eigen::Quaterniond q(X.linear());
  q.normalize();
  // q and -q are the same rotation: one sign, so equal poses are written alike.
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  RecordedPose pose;
  pose.q_wxyz = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  pose.p_W = X.translation();
  return pose;
}

const char* world_shape_name(WorldShape shape) {
  switch (shape) {
    case WorldShape::kPlane:
      return "plane";
    case WorldShape::kSphere:
      return "sphere";
    case WorldShape::kCylinder:
      return "cylinder";
    case WorldShape::kCapsule:
      return "capsule";
    case WorldShape::kBox:
      return "box";
    case WorldShape::kMesh:
      return "mesh";
  }
  return "sphere";
}

Eigen::Isometry3d body_pose(const WorldBody& b, const StepResult& step) {
  if (b.moving < 0 || static_cast<size_t>(b.moving) >= step.body_poses.size()) {
    return b.X_WB.isometry();
  }
  return step.body_poses[static_cast<size_t>(b.moving)].isometry();
}

}  // namespace wiresim

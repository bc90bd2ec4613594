// The constant offsets X_DU between the DH frames of the shipped jobs and the link frames of the
// shipped URDFs (configs/robots/, docs/robots.md section 4), derived by hand: tests of the
// robot room (URDF vs DH chains) and of the job room (URDF jobs vs DH jobs) both use them.
#pragma once

#include <numbers>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wiresim::test {

inline constexpr double kOffsetPi = std::numbers::pi;

inline Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}
inline const Eigen::Vector3d kX = Eigen::Vector3d::UnitX(), kY = Eigen::Vector3d::UnitY(),
                             kZ = Eigen::Vector3d::UnitZ();

// X_DU: the URDF link frame U in the DH frame D of the same body.
struct FrameOffset {
  const char* urdf_link;
  int dh_frame;
  Eigen::Isometry3d X_DU;
};

inline Eigen::Isometry3d offset(const Eigen::Matrix3d& R_DU,
                                const Eigen::Vector3d& p_DU = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_DU;
  X.translation() = p_DU;
  return X;
}

// KR QUANTEC: the URDF's link frames are all parallel to the base at zero and sit at the joint
// origins; the DH frames of docs/robots.md 1.3 turn with their axes. Read off at q = 0:
//  - link_2: z2 = A2 axis = -y_U, x2 = x_U: U = D2 RotX(-90);
//  - link_3, link_5: x = "up" = z_U, y = -x_U, z = -y_U: U = D RotZ(-90) RotX(-90);
//  - link_4: its origin is at A3's offset point, 1.2 m behind the wrist point where D4 sits,
//    z4 = forearm = x_U, y4 = -y_U: U = D4 Trans(0, 0, -1.2) RotY(90) RotZ(180);
//  - link_6: z6 points back into the wrist (-x_U), y6 = y_U: U = D6 RotY(90);
//  - tool0 (KUKA's $FLANGE, z out of the flange) = link_6 RotY(90) = D6 RotY(180).
inline std::vector<FrameOffset> kuka_offsets() {
  const Eigen::Matrix3d R35 = rot(kZ, -kOffsetPi / 2) * rot(kX, -kOffsetPi / 2);
  return {
      {"base_link", 0, offset(Eigen::Matrix3d::Identity())},
      {"base", 0, offset(Eigen::Matrix3d::Identity())},
      {"link_1", 1, offset(Eigen::Matrix3d::Identity())},
      {"link_2", 2, offset(rot(kX, -kOffsetPi / 2))},
      {"link_3", 3, offset(R35)},
      {"link_4", 4,
       offset(rot(kY, kOffsetPi / 2) * rot(kZ, kOffsetPi), Eigen::Vector3d(0, 0, -1.2))},
      {"link_5", 5, offset(R35)},
      {"link_6", 6, offset(rot(kY, kOffsetPi / 2))},
      {"tool0", 6, offset(rot(kY, kOffsetPi))},
  };
}

// UR10e: UR's URDF chain is its DH table written as joint origins, so each DH frame is a URDF
// link frame; only the frames around them differ. DH frame 0 is UR's Base frame, the URDF's
// `base` (= base_link_inertia), turned 180 deg about z from base_link (REP-103 x forward).
inline std::vector<FrameOffset> ur10e_offsets() {
  Eigen::Matrix3d R_flange;  // columns: x_flange = z6, y_flange = x6, z_flange = y6
  R_flange << 0, 1, 0,       //
      0, 0, 1,               //
      1, 0, 0;
  return {
      {"base_link", 0, offset(rot(kZ, kOffsetPi))},
      {"base_link_inertia", 0, offset(Eigen::Matrix3d::Identity())},
      {"base", 0, offset(Eigen::Matrix3d::Identity())},
      {"shoulder_link", 1, offset(Eigen::Matrix3d::Identity())},
      {"upper_arm_link", 2, offset(Eigen::Matrix3d::Identity())},
      {"forearm_link", 3, offset(Eigen::Matrix3d::Identity())},
      {"wrist_1_link", 4, offset(Eigen::Matrix3d::Identity())},
      {"wrist_2_link", 5, offset(Eigen::Matrix3d::Identity())},
      {"wrist_3_link", 6, offset(Eigen::Matrix3d::Identity())},
      {"tool0", 6, offset(Eigen::Matrix3d::Identity())},
      {"flange", 6, offset(R_flange)},
      {"ft_frame", 6, offset(rot(kX, kOffsetPi))},
  };
}

}  // namespace wiresim::test

// UR10e: modified-DH table against UR's official standard-DH table and the data document.
#include <random>

#include <gtest/gtest.h>

#include "robot_tables.h"

namespace wiresim {
namespace {

using test::deg;

// Classic (standard) DH, written independently of DhChain:
// X_{i-1,i} = RotZ(theta_i) TransZ(d_i) TransX(a_i) RotX(alpha_i), with UR's official parameters
// (docs/robots.md 3.1), in m and rad.
Eigen::Isometry3d ur10e_standard_dh(const Eigen::VectorXd& q) {
  const double a[6] = {0, -0.6127, -0.57155, 0, 0, 0};
  const double d[6] = {0.1807, 0, 0, 0.17415, 0.11985, 0.11655};
  const double alpha[6] = {deg(90), 0, 0, deg(90), deg(-90), 0};
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    X = X * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(a[i], 0, d[i]) * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
  }
  return X;
}

TEST(Ur10e, ArmStraightUpFromDataDocument) {
  // docs/robots.md 3.1: q = (0, -90, 0, -90, 0, 0) deg -> flange (0, -290.7, 1484.8) mm and
  // R = [[-1, 0, 0], [0, 0, -1], [0, -1, 0]].
  Eigen::VectorXd q(6);
  q << 0, deg(-90), 0, deg(-90), 0, 0;
  const Eigen::Isometry3d X_W6 = test::ur10e().flange_pose(q);
  EXPECT_NEAR((X_W6.translation() - Eigen::Vector3d(0, -0.2907, 1.4848)).norm(), 0.0, 1e-12);
  Eigen::Matrix3d R_expected;
  R_expected << -1, 0, 0,  //
      0, 0, -1,            //
      0, -1, 0;
  EXPECT_NEAR((X_W6.linear() - R_expected).norm(), 0.0, 1e-12);
}

TEST(Ur10e, ModifiedDhEqualsStandardDhForRandomJointVectors) {
  const DhChain robot = test::ur10e();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j) q[j] = angle(rng);
    const Eigen::Matrix4d expected = ur10e_standard_dh(q).matrix();
    const Eigen::Matrix4d actual = robot.flange_pose(q).matrix();
    EXPECT_NEAR((actual - expected).cwiseAbs().maxCoeff(), 0.0, 1e-12) << "trial " << trial;
  }
}

}  // namespace
}  // namespace wiresim

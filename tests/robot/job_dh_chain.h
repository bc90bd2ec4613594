// The DhChain of a job file's `robot:` block, read straight from the YAML (the job loader lives
// in a room above this one): joint rows a, alpha, d, sign, offset, limits, max_speed and the
// base pose, in the file's length and angle units. Any other key fails the test, so a change of
// the job format cannot slip past it.
#pragma once

#include <filesystem>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "robot/dh_chain.h"

namespace wiresim::test {

inline DhChain job_dh_chain(const std::filesystem::path& job_file) {
  const YAML::Node job = YAML::LoadFile(job_file.string());
  double length = 1.0, angle = 1.0;  // SI and radians unless `units` says otherwise
  if (const YAML::Node units = job["units"]) {
    if (units["length"] && units["length"].as<std::string>() == "mm") length = 1e-3;
    if (!units["angle"] || units["angle"].as<std::string>() == "deg")
      angle = std::numbers::pi / 180;
  } else {
    angle = std::numbers::pi / 180;  // the job format's default angle unit is degrees
  }
  const YAML::Node robot = job["robot"];
  EXPECT_TRUE(robot.IsMap()) << job_file;
  Eigen::Isometry3d X_W0 = Eigen::Isometry3d::Identity();
  for (const auto& entry : robot) {
    const std::string key = entry.first.as<std::string>();
    EXPECT_TRUE(key == "base" || key == "joints") << job_file << ": robot." << key;
  }
  if (const YAML::Node base = robot["base"]) {
    const auto p = base["position"].as<std::vector<double>>();
    const auto rpy = base["rpy"].as<std::vector<double>>();
    X_W0.translation() = Eigen::Vector3d(p[0], p[1], p[2]) * length;
    X_W0.linear() = (Eigen::AngleAxisd(rpy[2] * angle, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(rpy[1] * angle, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(rpy[0] * angle, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  }
  const std::set<std::string> known = {"name", "a",      "alpha",  "d",
                                       "sign", "offset", "limits", "max_speed"};
  std::vector<DhJoint> joints;
  for (const YAML::Node& row : robot["joints"]) {
    for (const auto& entry : row) {
      EXPECT_TRUE(known.contains(entry.first.as<std::string>()))
          << job_file << ": joint key " << entry.first.as<std::string>();
    }
    DhJoint j;
    j.name = row["name"].as<std::string>();
    j.a_prev = row["a"].as<double>(0.0) * length;
    j.alpha_prev = row["alpha"].as<double>(0.0) * angle;
    j.d = row["d"].as<double>(0.0) * length;
    j.sign = row["sign"].as<double>(1.0);
    j.offset = row["offset"].as<double>(0.0) * angle;
    const auto limits = row["limits"].as<std::vector<double>>();
    j.lower = limits[0] * angle;
    j.upper = limits[1] * angle;
    j.max_speed = row["max_speed"].as<double>() * angle;
    joints.push_back(j);
  }
  return DhChain(joints, X_W0);
}

}  // namespace wiresim::test

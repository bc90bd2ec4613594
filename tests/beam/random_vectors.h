// Random directions for the beam tests: reproducible from the caller's generator.
#pragma once

#include <random>

#include <Eigen/Core>

namespace wiresim {

// A unit vector, uniformly distributed on the sphere.
inline Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// A unit vector orthogonal to `unit` (itself a unit vector).
inline Eigen::Vector3d random_normal_to(std::mt19937& rng, const Eigen::Vector3d& unit) {
  const Eigen::Vector3d v = random_unit(rng);
  return (v - v.dot(unit) * unit).normalized();
}

}  // namespace wiresim

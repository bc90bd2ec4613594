#include "render/framing.h"

#include <algorithm>

#include "beam/hermite.h"

namespace wiresim::render {

bool touches(const WorldRecord& world, const WorldBody& b, const std::string& contact_body) {
  if (contact_body == b.name) return true;
  // A robot link's collision shape touches the link, whose drawn shapes are its visuals.
  const size_t slash = contact_body.find('/');
  if (slash == std::string::npos || b.link < 0 ||
      static_cast<size_t>(b.link) >= world.link_names.size()) {
    return false;
  }
  return contact_body.compare(0, slash, world.link_names[static_cast<size_t>(b.link)]) == 0;
}

std::vector<bool> touched_parts(const WorldRecord& world, const std::vector<WorldPart>& parts,
                                const StepResult& step) {
  std::vector<bool> out(parts.size(), false);
  for (const CableStepResult& cable : step.cables) {
    for (const ContactResult& k : cable.contact) {
      for (size_t i = 0; i < parts.size(); ++i) {
        if (!out[i] && touches(world, world.bodies[static_cast<size_t>(parts[i].body)], k.body)) {
          out[i] = true;
        }
      }
    }
  }
  return out;
}

Eigen::AlignedBox3d framing_box(const ResultsFile& results, const std::vector<WorldPart>& parts) {
  const WorldRecord& world = results.run.world;
  Eigen::AlignedBox3d box;
  std::vector<bool> ever(parts.size(), false);
  for (const StepResult& step : results.run.steps) {
    if (step.phase != Phase::kMotion) continue;
    for (const CableStepResult& cable : step.cables) {
      for (const Eigen::Vector3d& p : cable.nodes_W) box.extend(p);
      for (const ContactResult& k : cable.contact) box.extend(k.point_W);
    }
    const std::vector<bool> now = touched_parts(world, parts, step);
    for (size_t i = 0; i < parts.size(); ++i) ever[i] = ever[i] || now[i];
  }
  // The touched bodies count where they are near the cable: a whole robot arm would put the
  // cable back into a third of the picture.
  if (box.isEmpty()) return box;
  const double margin = std::max(0.1, 0.15 * box.diagonal().norm());
  const Eigen::AlignedBox3d near(box.min().array() - margin, box.max().array() + margin);
  for (const StepResult& step : results.run.steps) {
    if (step.phase != Phase::kMotion) continue;
    for (size_t i = 0; i < parts.size(); ++i) {
      if (!ever[i] || parts[i].bounds_B.isEmpty()) continue;
      const Eigen::Isometry3d X_WB =
          body_pose(world.bodies[static_cast<size_t>(parts[i].body)], step);
      Eigen::AlignedBox3d placed;
      for (int corner = 0; corner < 8; ++corner) {
        placed.extend(
            X_WB * parts[i].bounds_B.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
      }
      box.extend(placed.intersection(near));
    }
  }
  return box;
}

Eigen::Vector3d cable_point(const std::vector<double>& node_s, const CableStepResult& cable,
                            double s_m) {
  const int elements = static_cast<int>(node_s.size()) - 1;
  const double s = std::clamp(s_m, node_s.front(), node_s.back());
  const auto above = std::upper_bound(node_s.begin(), node_s.end(), s);
  const int e = std::clamp(static_cast<int>(above - node_s.begin()) - 1, 0, elements - 1);
  const double h = node_s[e + 1] - node_s[e];
  const double xi = std::clamp(2.0 * (s - node_s[e]) / h - 1.0, -1.0, 1.0);
  const HermiteBasis b = hermite_basis(xi, h);
  const Eigen::Vector3d* q[4] = {&cable.nodes_W[e], &cable.tangents_W[e], &cable.nodes_W[e + 1],
                                 &cable.tangents_W[e + 1]};
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int j = 0; j < 4; ++j) r += b.value[j] * *q[j];
  return r;
}

}  // namespace wiresim::render

#include "sim/step_finiteness.h"

#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

namespace wiresim {
namespace {

// Collects the first non-finite value; later checks are skipped once one is found.
class Finder {
 public:
  explicit Finder(int cable) : cable_(cable) {}

  // Built lazily: the location strings are made only for the value that fails.
  template <typename... Args>
  void number(double x, fmt::format_string<Args...> location, Args&&... args) {
    if (!found_ && !std::isfinite(x)) {
      found_ = NonFiniteValue{cable_, fmt::format(location, std::forward<Args>(args)...), x};
    }
  }
  template <typename... Args>
  void vector(const Eigen::Vector3d& v, fmt::format_string<Args...> location, Args&&... args) {
    for (int i = 0; i < 3; ++i) {
      if (!found_ && !std::isfinite(v[i])) {
        found_ = NonFiniteValue{
            cable_, fmt::format("{}[{}]", fmt::format(location, std::forward<Args>(args)...), i),
            v[i]};
      }
    }
  }
  [[nodiscard]] bool found() const { return found_.has_value(); }
  std::optional<NonFiniteValue> take() { return std::move(found_); }

 private:
  int cable_;
  std::optional<NonFiniteValue> found_;
};

std::optional<NonFiniteValue> first_in_cable(const CableStepResult& c, int cable) {
  Finder f(cable);
  for (size_t i = 0; i < c.nodes_W.size() && !f.found(); ++i) {
    f.vector(c.nodes_W[i], "nodes[{}]", i);
  }
  for (size_t i = 0; i < c.tangents_W.size() && !f.found(); ++i) {
    f.vector(c.tangents_W[i], "tangents[{}]", i);
  }
  for (size_t i = 0; i < c.reactions.size() && !f.found(); ++i) {
    f.vector(c.reactions[i].force_N, "reactions[{}].force", i);
    f.vector(c.reactions[i].moment_Nm, "reactions[{}].moment", i);
    f.number(c.reactions[i].torque_Nm, "reactions[{}].torque", i);
  }
  for (size_t i = 0; i < c.contact.size() && !f.found(); ++i) {
    const ContactResult& k = c.contact[i];
    f.number(k.s_m, "contact[{}].s", i);
    f.number(k.gap_m, "contact[{}].gap", i);
    f.number(k.line_force_N_m, "contact[{}].line_force", i);
    f.number(k.weight_m, "contact[{}].weight", i);
    if (!f.found()) f.vector(k.point_W, "contact[{}].point", i);
    if (!f.found()) f.vector(k.normal_W, "contact[{}].normal", i);
  }
  for (size_t i = 0; i < c.sections.size() && !f.found(); ++i) {
    const SectionSample& s = c.sections[i];
    f.number(s.s_m, "sections[{}].s", i);
    f.number(s.axial_strain, "sections[{}].axial_strain", i);
    f.number(s.curvature_1_m, "sections[{}].curvature", i);
    f.number(s.axial_force_N, "sections[{}].axial_force", i);
    f.number(s.bending_moment_Nm, "sections[{}].bending_moment", i);
    if (s.bend_radius_m != std::numeric_limits<double>::infinity()) {
      f.number(s.bend_radius_m, "sections[{}].bend_radius", i);
    }
    f.number(s.stress_axial_Pa, "sections[{}].stress_axial", i);
    f.number(s.stress_bending_Pa, "sections[{}].stress_bending", i);
    f.number(s.twist_angle_rad, "sections[{}].twist_angle", i);
    f.number(s.twist_rate_radpm, "sections[{}].twist_rate", i);
    f.number(s.torque_Nm, "sections[{}].torque", i);
    f.number(s.stress_shear_Pa, "sections[{}].stress_shear", i);
    f.number(s.stress_max_Pa, "sections[{}].stress_max", i);
  }
  return f.take();
}

}  // namespace

std::optional<NonFiniteValue> first_non_finite(const StepResult& step) {
  Finder f(-1);
  f.number(step.time_s, "time");
  f.number(step.phase_progress, "progress");
  for (size_t i = 0; i < step.joints.size() && !f.found(); ++i) {
    f.number(step.joints[i], "joints[{}]", i);
  }
  if (f.found()) return f.take();
  for (size_t c = 0; c < step.cables.size(); ++c) {
    if (auto found = first_in_cable(step.cables[c], static_cast<int>(c))) return found;
  }
  return std::nullopt;
}

}  // namespace wiresim

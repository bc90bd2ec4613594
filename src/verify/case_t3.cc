// t3, end moment on the rod with torsion: a cantilever (node 0 clamped along e1 with the roll
// held, tip free) under an end moment M at 40 degrees to the cable, so it both bends and twists.
//
// Closed form (docs/verification.md): with no force anywhere the internal moment is one spatial
// vector m along the rod, m = EI t_hat x t_hat' + GJ kappa_3 t_hat. Then the triad's angular
// velocity is omega = m / EI + c t_hat, c = (m . t_hat)(1/GJ - 1/EI), t_hat precesses about m at
// the rate k = |m| / EI (m . t_hat stays m . t_0) and
//   Lambda(s) = Rot(m_hat, k s) Lambda_c Rot(e1, c s),
//   r(s) = (m_hat . t_0) m_hat s + sin(k s) / k p + (1 - cos(k s)) / k m_hat x p,
//   p = t_0 - (m_hat . t_0) m_hat,
// Lambda_c the clamp's triad. The triad law (solver/triad_moment.h) applies at the tip the
// spatial moment m = |M| d psi / d phi (Lambda_tip): a function of the tip triad, not M itself.
// The reference is the solution of the three equations m = |M| d psi / d phi (Lambda(L; m)),
// solved by Newton (finite-difference Jacobian) from the moment the law gives at the FE tip.
#include <cmath>
#include <numbers>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "beam/dof_layout.h"
#include "beam/smallest_rotation.h"
#include "solver/newton.h"
#include "solver/step_control.h"
#include "solver/triad_moment.h"
#include "verify/torsion_cases.h"
#include "verify/verify_case.h"

namespace wiresim {

namespace {

constexpr double kLength = 1.0, kEI = 1.0, kGJ = 0.8, kEA = 1e6;
constexpr int kSteps = 8;

// The applied moment: |M| L / EI = 1.5 at 40 degrees to the clamp direction e1, in the e1-e3 plane.
Vec3 applied_moment() {
  const double angle = 40.0 * std::numbers::pi / 180.0;
  return 1.5 * kEI / kLength * Vec3(std::cos(angle), 0.0, std::sin(angle));
}

struct Helix {
  Vec3 tip;
  Mat3 tip_triad;
};

// The closed form at s = L for the internal moment m, clamp along e1 with the triad I.
Helix closed_form(const Vec3& m) {
  const double size = m.norm();
  const Vec3 axis = m / size;
  const Vec3 t0 = Vec3::UnitX();
  const double k = size / kEI;
  const double c = m.dot(t0) * (1.0 / kGJ - 1.0 / kEI);
  const double along = axis.dot(t0);
  const Vec3 p = t0 - along * axis;
  Helix h;
  h.tip = along * axis * kLength + std::sin(k * kLength) / k * p +
          (1.0 - std::cos(k * kLength)) / k * axis.cross(p);
  h.tip_triad = rotation_about(axis, k * kLength) * rotation_about(t0, c * kLength);
  return h;
}

// The spatial moment of the law at the tip triad (Lambda_0 = I, the straight start state).
Vec3 law_moment(const Mat3& tip_triad) {
  const Vec3 moment = applied_moment();
  return moment.norm() * triad_moment_direction(tip_triad, Mat3::Identity(), moment.normalized());
}

// Solves m = law_moment(closed_form(m).tip_triad) by Newton from start.
Vec3 consistent_moment(Vec3 m) {
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Vec3 residual = m - law_moment(closed_form(m).tip_triad);
    if (residual.norm() <= 1e-15 * applied_moment().norm()) break;
    Mat3 jacobian;
    const double h = 1e-7;
    for (int j = 0; j < 3; ++j) {
      Vec3 mp = m, mm = m;
      mp[j] += h;
      mm[j] -= h;
      jacobian.col(j) = (mp - law_moment(closed_form(mp).tip_triad) -
                         (mm - law_moment(closed_form(mm).tip_triad))) /
                        (2.0 * h);
    }
    m -= jacobian.partialPivLu().solve(residual);
  }
  return m;
}

// The rotation angle of a relative rotation, accurate for small angles.
double rotation_angle(const Mat3& rotation) {
  const Eigen::Quaterniond q(rotation);
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

}  // namespace

EndMomentRow run_t3(int elements) {
  const CableModel model(Section::from_stiffness(kEA, kEI, 0.01), kLength, elements, 6,
                         AxialStrain::kMinimallyConstrained, kGJ);
  CableSystem system(model);
  NewtonSettings settings;
  settings.residual_tolerance = 1e-12;
  settings.increment_tolerance = 1e-12;
  NewtonSolver newton(system, settings);
  StepController stepper(newton, model.dofs());
  Eigen::VectorXd u = model.straight_state(Vec3::Zero(), Vec3::UnitX());
  system.reset_references(u);
  Loads loads;
  loads.point_moments.push_back({elements, applied_moment()});
  Constraints constraints(model.nodes());
  constraints.clamp(0, Vec3::Zero(), Vec3::UnitX());
  constraints.hold_roll(0, Vec3::UnitY());
  const StepSetup setup = [&](double factor, Constraints&) { system.set_loads(loads, factor); };

  EndMomentRow row;
  row.elements = elements;
  row.steps = kSteps;
  row.converged = true;
  for (int k = 1; k <= kSteps && row.converged; ++k) {
    const StepOutcome step =
        stepper.advance(u, double(k - 1) / kSteps, double(k) / kSteps, setup, constraints);
    row.newton_iterations += step.iterations;
    row.cutbacks += step.cutbacks;
    row.converged = step.converged;
  }
  const Vec3 tip = u.segment<3>(position_dof(elements));
  const Mat3 tip_triad = system.nodal_triad(u, elements);
  const Vec3 m_fe = law_moment(tip_triad);
  const Vec3 m_ref = consistent_moment(m_fe);
  const Helix reference = closed_form(m_ref);
  for (int i = 0; i < 3; ++i) {
    row.tip[i] = tip[i];
    row.reference_tip[i] = reference.tip[i];
    row.moment[i] = m_ref[i];
  }
  row.tip_error = (tip - reference.tip).norm() / kLength;
  row.frame_error = rotation_angle(tip_triad * reference.tip_triad.transpose());
  row.moment_error = (m_fe - m_ref).norm() / applied_moment().norm();
  row.fixed_point_residual =
      (m_ref - law_moment(reference.tip_triad)).norm() / applied_moment().norm();
  row.along_cable = m_ref.dot(reference.tip_triad.col(0)) / m_ref.norm();
  return row;
}

CaseResult verify_t3() {
  CaseResult result{"t3", true, {}, {}};
  nlohmann::json rows = nlohmann::json::array();
  const Vec3 applied = applied_moment();
  std::string table = fmt::format(
      "t3 end moment on the rod with torsion: cantilever L = 1, EI = 1, GJ = 0.8, EA = 1e6, "
      "M = ({:.4f}, {:.4f}, {:.4f}) (|M| L/EI = 1.5, 40 deg to the cable), triad law\n",
      applied[0], applied[1], applied[2]);
  table += fmt::format("{:>9} {:>6} {:>7} {:>9} {:>12} {:>12} {:>9} {:>7} {:>12} {:>9}\n",
                       "elements", "steps", "iters", "cutbacks", "|tip err|/L", "frame rad",
                       "bound", "order", "|dm|/|M|", "m.t/|m|");
  double previous = 0.0, error_8 = 0.0, error_32 = 0.0;
  for (int elements = 8; elements <= 32; elements *= 2) {
    const EndMomentRow row = run_t3(elements);
    const bool bounded = elements == 32;
    const double error = std::max(row.tip_error, row.frame_error);
    const bool ok = row.converged && row.fixed_point_residual <= kT3FixedPointTolerance &&
                    (!bounded || error <= kT3Tolerance);
    result.passed = result.passed && ok;
    if (elements == 8) error_8 = error;
    if (elements == 32) error_32 = error;
    const std::string order =
        previous > 0.0 ? fmt::format("{:.2f}", std::log2(previous / error)) : "";
    previous = error;
    rows.push_back({{"elements", elements},
                    {"steps", row.steps},
                    {"newton_iterations", row.newton_iterations},
                    {"cutbacks", row.cutbacks},
                    {"converged", row.converged},
                    {"tip", row.tip},
                    {"reference_tip", row.reference_tip},
                    {"moment", row.moment},
                    {"tip_error", row.tip_error},
                    {"frame_error", row.frame_error},
                    {"moment_error", row.moment_error},
                    {"fixed_point_residual", row.fixed_point_residual},
                    {"along_cable", row.along_cable},
                    {"bounded", bounded},
                    {"bound", kT3Tolerance}});
    table += fmt::format(
        "{:>9} {:>6} {:>7} {:>9} {:>12.3e} {:>12.3e} {:>9} {:>7} {:>12.3e} {:>9.4f}{}\n", elements,
        row.steps, row.newton_iterations, row.cutbacks, row.tip_error, row.frame_error,
        bounded ? fmt::format("{:.0e}", kT3Tolerance) : "", order, row.moment_error,
        row.along_cable, ok ? "" : "  FAIL");
  }
  const double order = std::log(error_8 / error_32) / std::log(4.0);
  const bool order_ok = order >= kT3MinimumOrder;
  result.passed = result.passed && order_ok;
  table += fmt::format("observed order between 8 and 32 elements: {:.2f} (required >= {:.1f}){}\n",
                       order, kT3MinimumOrder, order_ok ? "" : "  FAIL");
  result.json = {{"case", "t3"},
                 {"rows", rows},
                 {"order", order},
                 {"minimum_order", kT3MinimumOrder},
                 {"tolerance", kT3Tolerance},
                 {"passed", result.passed}};
  result.text = table;
  return result;
}

}  // namespace wiresim

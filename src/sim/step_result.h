// What one converged solution step leaves behind: everything the renderer and the report read.
// Plain data in SI units and the world frame W; no solver types.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wiresim {

enum class Phase { kInit, kWeight, kMotion };
const char* phase_name(Phase phase);  // "init", "weight", "motion"

// A rigid pose X_WB as results.json stores it: the unit quaternion (w, x, y, z) of R_WB and the
// translation p_WoBo_W. Kept in this form, not as the matrix, so that a pose read back from the
// file gives bit for bit the matrix the run drew with (sim/world_record.h).
struct RecordedPose {
  Eigen::Vector4d q_wxyz = Eigen::Vector4d(1.0, 0.0, 0.0, 0.0);
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();

  // The isometry; the same bits for the same seven numbers.
  [[nodiscard]] Eigen::Isometry3d isometry() const;
  // X's rotation as a normalised quaternion with w >= 0, and its translation.
  [[nodiscard]] static RecordedPose of(const Eigen::Isometry3d& X);
};

struct ReactionResult {
  std::string attachment;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();  // support on cable
  // Support moment on the cable: bending part plus, for the rod with torsion, the torque about
  // the cable axis (torque_Nm times the unit tangent).
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();
  double torque_Nm = 0.0;  // component of moment_Nm along the unit nodal tangent
};

// Where a sliding attachment (guide, ring) holds its cable at one step.
struct SlidingResult {
  std::string attachment;
  double s_m = 0.0;     // arc length of the cable at the attachment
  double slip_m = 0.0;  // s_m minus the mounting arc length: cable drawn towards the end (> 0)
  // The support force on the cable normal to it (a frictionless guide or ring takes no other),
  // and the force a stop takes along the cable (at a travel bound; 0 while sliding), N.
  double normal_force_N = 0.0;
  double stop_force_N = 0.0;
  int stop = 0;  // -1: at the travel's minimum, +1: at its maximum, 0: sliding
  // Retraction devices: the carriage's depth along the rail from the entrance (the length of
  // cable inside, stretched), m, and the device's pull on the cable there, N.
  bool retraction = false;
  double stroke_m = 0.0;
  double pull_N = 0.0;
};

struct ContactResult {
  int element = 0;
  int gauss_point = 0;
  double s_m = 0.0;
  double gap_m = 0.0;           // < 0: penetration
  double line_force_N_m = 0.0;  // >= 0
  double weight_m = 0.0;        // arc-length weight: sum weight * line force = force, N
  std::string body;
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();
};

// How close the cable came to one of its contact bodies at one step: the smallest gap between
// the cable's surface and the body over the contact Gauss points of the elements that take part in
// contact (negative: the surface is inside the body).
struct BodyClearance {
  std::string body;
  double clearance_m = 0.0;
  double s_m = 0.0;  // where along the cable
};

// How close two cables' surfaces came at one step, or two parts of one cable that turns back to
// itself (contact/cable_proximity.h). wiresim solves each cable alone, so cables may pass through
// each other: this is detection, after the step converged, and changes nothing in the solve.
struct CableClearance {
  std::string cable_a;  // cable_a == cable_b: the cable with itself
  std::string cable_b;
  double clearance_m = 0.0;  // between the surfaces; negative: they overlap that deep
  double s_a_m = 0.0;        // where, along each (with itself: s_a_m < s_b_m)
  double s_b_m = 0.0;
};

// Section quantities at one point along the cable (thesis eq. 6.11, 6.12).
struct SectionSample {
  double s_m = 0.0;
  double axial_strain = 0.0;
  double curvature_1_m = 0.0;
  double axial_force_N = 0.0;
  double bending_moment_Nm = 0.0;
  double bend_radius_m = 0.0;  // +infinity where straight
  double stress_axial_Pa = 0.0;
  double stress_bending_Pa = 0.0;
  // Torsion (all 0 for the torsion-free model): twist angle of the cross-section relative to the
  // cable's start, integral of the twist rate kappa_3 from s = 0 (rad); kappa_3 (rad/m);
  // torsional moment GJ kappa_3 (N m); shear stress at the surface |T| r / J, J = pi r^4 / 2 (Pa,
  // >= 0).
  double twist_angle_rad = 0.0;
  double twist_rate_radpm = 0.0;
  double torque_Nm = 0.0;
  double stress_shear_Pa = 0.0;
  // Largest stress of the section: the von Mises combination sqrt(sigma^2 + 3 tau^2) of the
  // normal stress sigma = |sigma_axial| + sigma_bending and the shear stress tau (= sigma when
  // there is no torsion).
  double stress_max_Pa = 0.0;
};

struct CableStepResult {
  std::vector<Eigen::Vector3d> nodes_W;
  std::vector<Eigen::Vector3d> tangents_W;  // nodal tangents (length = local stretch)
  std::vector<ReactionResult> reactions;    // one per attachment, in the cable's order
  std::vector<SlidingResult> sliding;       // one per guide and ring, in the cable's order
  std::vector<ContactResult> contact;       // Gauss points in contact
  std::vector<BodyClearance> clearance;     // one per contact body of the cable, in job order
  std::vector<SectionSample> sections;      // see kSectionSamplesPerElement
  int iterations = 0;
  int cutbacks = 0;
  int augmentations = 0;         // Uzawa updates of the contact multipliers (in `iterations`)
  int snap_throughs = 0;         // sub-steps past a limit point (see StepControlSettings)
  int negative_eigenvalues = 0;  // of the free tangent; > 0: unstable equilibrium, -1 unknown
  // Critical points (solver/newton_path.cc): Newton iterations whose tangent had a negative
  // eigenvalue before any stabilising shift; sub-steps taken along the path by arc-length
  // continuation; bifurcations the path crossed, the first between the phase progress values
  // (the load factor in the weight phase; time in s in the motion) bifurcation_from and
  // bifurcation_to (NaN without one).
  int indefinite_iterations = 0;
  int followed_paths = 0;
  int bifurcations = 0;
  double bifurcation_from = std::numeric_limits<double>::quiet_NaN();
  double bifurcation_to = std::numeric_limits<double>::quiet_NaN();
};

// Section quantities are sampled at xi = -1, -0.5, 0, 0.5 of every element and once more at the
// cable's last node: 4 elements + 1 samples, equally spaced in arc length.
inline constexpr int kSectionSamplesPerElement = 4;

struct StepResult {
  int index = 0;        // 0-based, over all phases
  double time_s = 0.0;  // motion time; 0 during init and weight
  Phase phase = Phase::kInit;
  double phase_progress = 0.0;  // init: attachment path parameter, weight: load factor, motion: 1
  std::vector<double> joints;   // in the job's unit (deg or rad; m for prismatic)
  std::vector<CableStepResult> cables;
  // The world at this step (sim/world_record.h; empty in results of before wiresim.results/2):
  // X_WB of every body of RunResult::world that moves, in its order, and X_WL of every robot link.
  std::vector<RecordedPose> body_poses;
  std::vector<RecordedPose> link_poses;
  // Every pair of cables in job order (a before b), one entry each: their smallest clearance;
  // and a cable's approach to itself where it comes within a diameter of itself (or within its
  // min_cable_clearance limit, if that is larger), before its pairs with later cables. Sorted by
  // (a, b) in job order.
  std::vector<CableClearance> cable_clearances;
  int iterations = 0;  // over all cables
  int cutbacks = 0;
  int augmentations = 0;
  int snap_throughs = 0;
};

}  // namespace wiresim

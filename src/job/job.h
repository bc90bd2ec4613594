// A validated simulation job: what a YAML job file says, in SI units, with every default filled
// in and every cross-reference checked. Immutable once built by load_job() (job/load_job.h); the
// simulation (src/sim), the renderer and the report read it and never re-validate.
//
// Units: metres, newtons, pascals, seconds, radians. The file may use degrees for angles
// (`units: {angle: deg}`, the default) and millimetres for lengths (`units: {length: mm}`); the
// conversion happens once, in the loader.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "beam/section.h"
#include "robot/dh_chain.h"
#include "robot/kinematics.h"
#include "robot/trajectory.h"
#include "robot/urdf_chain.h"

namespace wiresim {

// Where a value came from in the job file, for messages that point the user at it.
struct SourceMark {
  std::string file;
  int line = 0;          // 1-based; 0 when unknown
  int column = 0;        // 1-based
  std::string key_path;  // e.g. "cables[0].attachments[1].link"
};

// One problem found in a job file: where (file, 1-based line and column of the offending value
// or key, key path) and what, as one readable sentence. An error rejects the job; a warning
// (Job::warnings) does not.
struct JobDiagnostic {
  SourceMark mark;
  std::string message;
};

// A file the job file names at a key of its own (`robot.urdf`, a mesh body's `file`, the
// trajectory's `csv`): the key path, the name as written and the canonical path it resolved to.
// Files that other files name (a URDF's meshes) are not listed.
struct JobFileReference {
  std::string key_path;
  std::string as_written;
  std::filesystem::path resolved;
};

// Link index of bodies and attachments fixed in the world rather than on a robot link.
inline constexpr int kWorldLink = -1;

enum class BodyShape { kPlane, kSphere, kCylinder, kCapsule, kBox, kMesh };

// A rigid contact body in the frame of link `link` (an index of RobotSpec::kinematics' link
// frames: for a DH robot 0 = base frame, 1..n = DH link frames; kWorldLink = world). Geometry in
// the body frame B, placed in the link frame by X_LB:
//  - plane: the plane z_B = 0, solid below (normal +z_B);
//  - sphere: centre at the origin, radius_m;
//  - cylinder (flat caps) and capsule (hemispherical caps): axis z_B from z = -length_m/2 to
//    +length_m/2, radius_m. (The file gives p0, p1, radius; the loader builds X_LB.)
//  - box: centred at the origin, half_extents_m along the B axes;
//  - mesh: the STL file mesh_path (canonical: absolute, symlinks resolved; relative names are
//    resolved against the job file's folder), vertices multiplied component-wise by
//    mesh_axis_scale (a URDF's <mesh scale="x y z">) and by mesh_scale, then placed by X_LB. The
//    loader has read it and found usable triangles in it.
// inflate_m grows the solid by that distance for contact (its surface offset outwards: the
// Minkowski sum with a ball), e.g. a margin around a link's collision mesh. Bodies made by a
// `bodies: [{from_robot: collision}]` entry point to it in from_robot (all bodies of one entry
// share it): they are the robot's own collision geometry, and the pictures draw the robot's
// visuals instead of them.
struct RobotBodiesSpec {
  double inflate_m = 0.0;
  std::vector<std::string> exclude;  // link names, as given
};

struct BodySpec {
  std::string name;  // unique in the job
  BodyShape shape = BodyShape::kSphere;
  int link = kWorldLink;
  Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();
  double radius_m = 0.0;
  double length_m = 0.0;
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
  std::filesystem::path mesh_path;
  double mesh_scale = 1.0;
  Eigen::Vector3d mesh_axis_scale = Eigen::Vector3d::Ones();
  double inflate_m = 0.0;
  std::shared_ptr<const RobotBodiesSpec> from_robot;  // null: a body the job lists itself
  SourceMark mark;
};

// A keyframe of a world-fixed attachment that moves (benchmark jobs without a robot).
struct AttachmentKey {
  double time_s = 0.0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> tangent_W;  // unit; present iff the attachment has a tangent
};

// How an attachment holds the cable (issue "Cables that twist"):
//  - clamp: position, tangent direction and the roll of the cross-section about the tangent, all
//    following the link (the tangent's length, the local stretch, stays free);
//  - pin: position only;
//  - swivel: position and tangent direction; free to turn about the cable axis (a rotating clamp:
//    no torque passes).
// Sliding attachments (issue "Sliding guides and retraction systems"; solver/sliding.h): the cable
// passes through them without friction, and the arc length at them is an unknown of the solve:
//  - guide: the cable passes through the point along the tangent (the guide's axis), free to turn
//    about its axis;
//  - ring: the cable passes through the point in any direction;
//  - retraction: a retraction device at a cable end: the cable passes through its entrance along
//    the tangent (a guide) into the device, where its end sits on a carriage that runs on a rail
//    along the tangent and pulls it in (`pull`, `spring_rate`, `stroke`).
enum class AttachmentKind { kClamp, kPin, kSwivel, kGuide, kRing, kRetraction };

// Whether the cable slides through attachments of this kind.
constexpr bool is_sliding(AttachmentKind kind) {
  return kind == AttachmentKind::kGuide || kind == AttachmentKind::kRing ||
         kind == AttachmentKind::kRetraction;
}

// Where and how the cable is held. `type:` in the file; without it an attachment with a tangent
// is a clamp and one without a pin. tangent_L is present iff kind is kClamp, kSwivel or kGuide.
struct AttachmentSpec {
  std::string name;
  AttachmentKind kind = AttachmentKind::kPin;
  // Clamps only: the cable's cross-section is turned by this angle about the tangent relative to
  // how it lies when mounted (a pre-twist), rad. 0 = gripped as it lies (twist-free mounting).
  double roll_rad = 0.0;
  int link = kWorldLink;
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  // in the link frame, m
  std::optional<Eigen::Vector3d> tangent_L;       // unit, in the link frame
  double s_m = 0.0;                               // arc length along the cable, m
  // Guides and rings: how far the cable may slide through, as the change of the arc length at the
  // attachment from s_m (the slip), m: within [travel_min_m, travel_max_m], travel_min_m <= 0 <=
  // travel_max_m. Unset: up to the neighbouring attachments' arc lengths and the cable's ends (the
  // cable cannot pass an attachment or leave the guide). At a bound the guide holds the cable (a
  // stop).
  std::optional<double> travel_min_m;
  std::optional<double> travel_max_m;
  // Retraction devices (the first or the last attachment): the length of cable inside the device
  // (from the entrance to the cable's end, the carriage's depth) stays within [stroke_min_m,
  // stroke_max_m]; at a bound the device holds the cable (a stop). The device pulls the cable in
  // with pull_N at mid-stroke, more by spring_rate_N_m per metre paid out (less per metre drawn
  // in). The mounted length inside is the cable's length beyond s (last) or before it (first).
  double stroke_min_m = 0.0;
  double stroke_max_m = 0.0;
  double pull_N = 0.0;
  double spring_rate_N_m = 0.0;
  // World attachments only: piecewise-linear motion (positions lerped, tangents slerped) over
  // time; empty = fixed at p_L / tangent_L. Times strictly increasing.
  std::vector<AttachmentKey> path;
  SourceMark mark;
};

// A distributed load along the whole cable in addition to its weight, N/m, world frame.
struct LineLoadSpec {
  Eigen::Vector3d force_per_length_N_m = Eigen::Vector3d::Zero();
};

// A point load at arc length s: a force and a moment, world frame (docs/job-format.md,
// loads.point). The mesh has a node at s (job/cable_mesh.h), so it acts exactly there.
struct PointLoadSpec {
  double s_m = 0.0;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();
};

// contact.tolerance "auto": this fraction of the cable radius.
inline constexpr double kDefaultContactTolerance = 0.01;

struct ContactSpec {
  bool enabled = true;
  double penalty_N_m2 = 1.0e6;      // epsilon_c: line force per unit penetration, N/m / m
  std::vector<std::string> bodies;  // names; empty = every body in the job
  bool curvature_term = true;       // the dn/dr term of the tangent (thesis: off)
  // Width of the smooth onset of the penalty force, m (ContactSettings::smoothing_m); 0 = the
  // thesis' law (force eps <g>). The loader resolves "auto" to a quarter of the cable radius.
  double smoothing_m = 0.0;
  // Augmented Lagrangian: the deepest penetration a converged step may keep, m
  // (ContactSettings::tolerance_m); 0 = `off`, pure penalty. The loader resolves "auto" (the
  // default) to 1 % of the cable radius.
  double tolerance_m = 0.0;
  int gauss_points = 0;  // 0 = the beam's rule
  // Gauss points within this arc length of a clamp or pin are ignored: a clamp sitting on a link
  // surface must not fight it (docs/robots.md 1.4). Unset ("auto"): the two elements that
  // meet at the attachment's node, whatever their length.
  std::optional<double> ignore_near_attachments_m;
};

// Pass/fail limits (reports/). Every field optional; unset = not checked.
struct LimitsSpec {
  std::optional<double> min_bend_radius_m;          // "10d" is converted with the cable diameter
  std::optional<double> min_bend_radius_diameters;  // the "10d" form, kept for messages
  std::optional<double> max_stress_Pa;
  std::optional<double> max_strain;
  std::optional<double> max_contact_force_N_m;  // line force, N/m
  std::optional<double> max_clamp_force_N;
  std::optional<double> max_tautness;          // chord length / cable length between attachments
  std::optional<double> max_twist_rate_radpm;  // |d(twist)/ds|, rad/m (the file: angle unit / m)
  std::optional<double> max_torque_Nm;         // |torsional moment|, N m
  // Smallest distance of the cable's surface to any of its contact bodies, m; may be negative
  // (a contact of up to that depth is allowed; 0 = touching is allowed, penetration is not).
  std::optional<double> min_clearance_m;
  std::optional<double> max_body_force_N;  // total contact force on one body, N
  // Smallest clearance between the cable's surface and another cable's, or a part of itself that
  // turns back to it, m; may be negative (an overlap that deep is allowed). A pair of cables is
  // judged by both cables' limits, so the stricter (larger) one decides.
  std::optional<double> min_cable_clearance_m;
  // Largest |slip| (the change of the arc length at the attachment since mounting) of any guide
  // or ring of the cable over the motion, m. A retraction device is judged by its stroke instead
  // (always: reports/limit_checks.h).
  std::optional<double> max_slip_m;
};

// The cable's rod model: the Kirchhoff rod with torsion (default), or the torsion-free rod of the
// source thesis (bit for bit its results; no twist, no torque).
enum class CableModelKind { kTorsion, kTorsionFree };

struct CableSpec {
  std::string name;
  double length_m = 0.0;
  int elements = 16;
  int gauss_points = 6;
  double radius_m = 0.0;                    // outer radius: contact gap and bending stress
  double youngs_modulus_Pa = 0.0;           // with radius_m gives EA, EI of a solid circle ...
  std::optional<double> axial_stiffness_N;  // ... unless EA and EI are given directly
  std::optional<double> bending_stiffness_Nm2;
  CableModelKind model = CableModelKind::kTorsion;
  // GJ: at most one of torsional_stiffness and shear_modulus (G, with J = pi r^4 / 2 of the solid
  // circle) is given; otherwise GJ = EI / (1 + poisson_ratio) (a solid circle, J = 2 I).
  std::optional<double> torsional_stiffness_Nm2;
  std::optional<double> shear_modulus_Pa;
  double poisson_ratio = 0.5;          // in (-1, 0.5]; 0.5 for elastomer-jacketed cables
  double weight_per_length_N_m = 0.0;  // along `gravity`
  // Sorted by s_m; at least one. One attachment leaves a free end (a hose hanging from the
  // tool); a lone one is a clamp (a lone pin or swivel would leave the cable free to turn).
  std::vector<AttachmentSpec> attachments;
  std::vector<LineLoadSpec> line_loads;
  std::vector<PointLoadSpec> point_loads;
  ContactSpec contact;
  LimitsSpec limits;  // the job's limits with this cable's overrides applied
  SourceMark mark;
};

// The cable's section: EA and EI as given, else from E and the radius; stresses on the solid
// circle of the cable's radius.
Section cable_section(const CableSpec& cable);
// The cable's torsional stiffness GJ, N m^2 (see CableSpec); > 0.
double cable_torsional_stiffness(const CableSpec& cable);

// A joint of a URDF robot that is not driven, held at a constant value (robot.hold).
struct HeldJoint {
  std::string name;
  JointType type = JointType::kRevolute;  // of the value's unit
  double value = 0.0;                     // rad / m
};

// A robot described by a URDF file (robot.urdf): what the loader read and resolved.
struct UrdfRobotSpec {
  std::filesystem::path file;       // canonical (absolute, symlinks resolved)
  std::string base_link;            // as given, else the tree's root link
  std::string tip_link;             // as given, else inferred (robot/urdf_chain.h)
  std::vector<std::string> joints;  // the driven joints, in the order of the waypoint values
  std::vector<HeldJoint> hold;      // as given, in file order
  // The same object as RobotSpec::kinematics: the URDF's links with their visual and collision
  // shapes (for `from_robot` bodies and the pictures). Never null in a loaded Job.
  std::shared_ptr<const UrdfChain> chain;
};

// The robot: one description (modified-DH rows or a URDF) and the forward kinematics built
// from it. Everything after the loader (simulation, renderer, reports) uses only `kinematics`.
struct RobotSpec {
  std::vector<DhJoint> dh_joints;     // DH robots (SI: rad, m, rad/s); empty for a URDF robot
  std::optional<UrdfRobotSpec> urdf;  // URDF robots
  Eigen::Isometry3d X_W0 = Eigen::Isometry3d::Identity();  // DH frame 0 / URDF base link in W
  Eigen::Isometry3d X_NT = Eigen::Isometry3d::Identity();  // DH robots: tool in last link frame
  // Never null in a loaded Job; immutable, so copies of the Job share it. Link frames: DH frame
  // i as link i (named base, link_1 .. link_n); URDF link frames as UrdfChain numbers them.
  std::shared_ptr<const Kinematics> kinematics;
};

struct TrajectorySpec {
  std::vector<Waypoint> waypoints;  // SI (rad / m); empty for a job without a robot
  Interpolation interpolation = Interpolation::kStop;
  int step_count = 0;  // exactly one of step_count and step_size_s is > 0
  double step_size_s = 0.0;
  double max_joint_increment_rad = 0.017453292519943295;  // refinement where the robot is fast
  double duration_s = 0.0;  // jobs without a robot: length of the motion (world paths)
  // A job without a robot and without attachment paths has no motion: step_count and
  // step_size_s are both 0 and only the initialisation and weight steps run.
};

struct SolverSpec {
  int init_steps = 20;      // straight cable -> mounted shape (displacement control)
  int weight_steps = 5;     // weight ramp (load control)
  int max_iterations = 30;  // per step, before a cutback
  int max_cutbacks = 10;    // bisection levels per step
  // Newton iterations for a sub-step that fails at the finest level (a snap-through); 0 = off.
  int snap_iterations = 1000;
  // Load steps that fail are followed along the equilibrium path by arc-length continuation,
  // through bifurcations (solver/newton_path.cc); false: cutbacks and snap-throughs only.
  bool follow_path = true;
  double residual_tolerance = 1.0e-8;   // relative to the force scale (see solver/newton.h)
  double increment_tolerance = 1.0e-6;  // relative to the cable length
  // Largest element-midpoint displacement per Newton iteration, m; +infinity = "off". Unset
  // ("auto"): the smallest feature size of the bodies in contact, per solve (solver/newton.h).
  std::optional<double> max_increment_m;
};

enum class ColourField { kStress, kBendUtilisation, kAxialStrain, kContactForce, kTwist };

struct CameraSpec {
  // iso, front, side, top, close_up (following the worst point), or "user" with eye/target
  std::string view = "iso";
  std::optional<Eigen::Vector3d> eye_W;
  std::optional<Eigen::Vector3d> target_W;
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();
  double fov_deg = 40.0;
};

struct RenderSpec {
  bool enabled = true;
  int width = 1280;
  int height = 720;
  int every = 1;        // render every N-th step
  int supersample = 2;  // anti-aliasing factor
  // Unset in the job: bend_utilisation when a cable has a min_bend_radius, else stress (the
  // loader decides).
  ColourField field = ColourField::kStress;
  std::vector<CameraSpec> cameras;  // default: one iso camera
  bool show_frames = false;
  bool translucent_links = false;  // draw the bodies see-through, the cable behind them shows
  bool vtk = false;                // also write the ParaView files (DIR/vtk/, render/vtk_export.h)
  bool viewer = true;  // with enabled: the interactive viewer DIR/viewer.html (render/viewer.h)
};

struct Job {
  std::filesystem::path path;  // the job file
  std::string name;            // `name:` or the file stem
  std::string description;     // `description:`, free text for reports; may be empty
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0.0, 0.0, -1.0);  // unit direction of weight
  bool angles_in_degrees = true;  // how joint values are written in results (job's unit)
  bool lengths_in_mm = false;     // the file's length unit (job.json is written in it)
  std::optional<RobotSpec> robot;
  TrajectorySpec trajectory;
  std::vector<BodySpec> bodies;
  std::vector<CableSpec> cables;
  SolverSpec solver;
  LimitsSpec limits;  // job-wide (each cable also carries its merged copy)
  RenderSpec render;
  // What the loader found doubtful without rejecting the job, in file order: values far from
  // practice (job/plausibility.h), spans stretched over the planned motion, dropped mesh
  // triangles. `wiresim validate` and `wiresim run` print them; they do not change exit codes.
  std::vector<JobDiagnostic> warnings;
  // Every file the job file names at one of its keys, in the order read (`wiresim sweep`
  // rewrites them to absolute paths in the variants it writes elsewhere).
  std::vector<JobFileReference> files;
};

}  // namespace wiresim

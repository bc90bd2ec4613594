// The parsers of the job file's top-level sections, called in dependency order by load_job.cc:
// units -> robot -> trajectory -> bodies -> limits -> cables -> solver, render -> motion checks.
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "job/job.h"
#include "job/units.h"
#include "job/yaml_reader.h"
#include "robot/dh_chain.h"
#include "robot/trajectory.h"

namespace wiresim::job_detail {

struct Context {
  Diagnostics& diag;
  Units units;
  // The job file's folder, canonical (absolute, symlinks resolved): relative file names start
  // here, and the files a job names must lie inside it ...
  std::filesystem::path root_dir;
  bool allow_outside = false;  // ... unless this is set (LoadOptions::allow_outside)
  // Where input_file records the files named at a key of their own (Job::files); may be null.
  std::vector<JobFileReference>* files = nullptr;

  // The canonical path (absolute, symlinks resolved) of the file a job names at value (`what`:
  // "mesh file", "waypoint file"), relative names taken from root_dir. nullopt, reported at
  // value, when the path cannot be resolved or lies outside root_dir (and outside is not
  // allowed); the file is then neither opened nor quoted.
  [[nodiscard]] std::optional<std::filesystem::path> input_file(const Value& value,
                                                                const std::string& file,
                                                                std::string_view what) const;
};

// What bodies and attachments may be fixed to.
struct LinkRange {
  bool has_robot = false;
  bool known = true;  // false when the robot block is broken: links cannot be checked
  // The robot's kinematics when has_robot and known: its link frames and their names.
  const Kinematics* kinematics = nullptr;
  bool dh = true;  // a DH robot (links 0 = base .. n), for messages
  // A URDF robot's chain (its links' collision shapes for `from_robot`); null otherwise.
  const UrdfChain* urdf = nullptr;
};

// `link: N` (a link frame number: 0 = base, 1..n for a DH robot), `link: NAME` (a link frame's
// name: base, link_1 .. link_n for a DH robot, the URDF's link names) or `link: world`; absent =
// world. Reports links that do not exist, names with a "did you mean".
[[nodiscard]] std::optional<int> parse_link(Context& ctx, const std::optional<Value>& value,
                                            const LinkRange& links);

// "'base', 'link_1', 'link_2'": link names for a message, the first dozen of a longer list then
// "… (N links)".
[[nodiscard]] std::string quoted_link_names(const std::vector<std::string>& names);

// The robot block; nullopt (with reports) when it is broken. The description is validated by
// constructing its Kinematics (a DhChain, or a UrdfChain for `urdf:`), which the spec keeps.
[[nodiscard]] std::optional<RobotSpec> parse_robot(Context& ctx, const Value& value);

// The robot block of a URDF robot (map has the key `urdf`, urdf_value is its value): the file
// (through input_file and the URDF reader's size and file-type checks), the chain from base_link
// to tip_link, the driven joints and held values. Problems in the file are reported at the
// `urdf` key with the file's own line and column; problems of the request at its key.
[[nodiscard]] std::optional<RobotSpec> parse_urdf_robot(Context& ctx, const MapReader& map,
                                                        const Value& urdf_value);

// Where a robot job's waypoints were written: inline (each waypoint's mapping) or in a CSV file
// (the `csv` key and the file's own positions), for messages about the motion they make.
struct WaypointOrigin {
  std::vector<Value> rows;       // inline: waypoints[k]
  std::optional<Value> csv;      // CSV: the `csv` key ...
  std::string csv_file;          // ... the file as the job names it ...
  std::vector<int> csv_lines;    // ... and where each waypoint's fields start in it
  std::vector<int> csv_columns;  // (WaypointTable::lines, columns)
};

struct ParsedTrajectory {
  TrajectorySpec spec;
  bool ok = false;
  bool given = false;              // a trajectory block exists
  std::optional<Value> block;      // for later reports
  std::optional<Value> duration;   // jobs without a robot: as written, checked later
  std::optional<Value> grid;       // `steps` or `step_size` as written
  std::optional<Value> increment;  // `max_joint_increment` as written
  WaypointOrigin origin;
};

// Reports message (an error, or a warning with as_warning) at where waypoint k's field was
// written: field 0 is its time, field 1 + j its value of joint j. For a CSV file the report is at
// the `csv` key and the message starts with the file's line and column.
void report_at_waypoint(Context& ctx, const WaypointOrigin& origin, std::size_t k, int field,
                        const std::string& message, bool as_warning = false);

// robot: the parsed robot, or nullptr when the job has none or it is broken (robot_present
// tells which). Waypoint values are converted per joint type.
[[nodiscard]] ParsedTrajectory parse_trajectory(Context& ctx, const std::optional<Value>& value,
                                                const RobotSpec* robot, bool robot_present);

// After the cables are known: jobs without a robot take their motion from attachment paths.
// cables_ok: the cables parsed without error (otherwise their paths are unknown and the checks
// that depend on them are skipped rather than reported as a second, misleading problem).
void finish_motion(Context& ctx, ParsedTrajectory& trajectory, bool robot_present,
                   const std::vector<CableSpec>& cables, bool cables_ok, const Value& root);

// The motion the job plans, checked before anything is solved (job/planned_motion.cc): the
// memory budget of the run's results, the step plan, every planned step's robot pose and
// attachment positions; reports errors at the keys that cause them and adds warnings for spans
// that would have to stretch. Called only for a job without errors so far.
void check_planned_motion(Context& ctx, Job& job, const ParsedTrajectory& trajectory,
                          const Value& root);

// Warnings (not errors) where the trajectory leaves a joint's limits or exceeds its max_speed
// (from the DH rows or the URDF), at the waypoint that ends the segment: one per joint and kind.
void warn_joint_limits(Context& ctx, const Job& job, const WaypointOrigin& origin,
                       const Trajectory& trajectory);

// Bodies; names_out receives every name read (also of broken bodies, so that contact.bodies
// is not reported again for a body that has an error of its own).
[[nodiscard]] std::optional<std::vector<BodySpec>> parse_bodies(Context& ctx, const Value& value,
                                                                const LinkRange& links,
                                                                std::set<std::string>& names_out);

// Reads the STL file of a mesh body (body.mesh_path, scaled as the body says) and checks that
// the contact code can use it: vertices within bounds and triangles of positive area (some of
// zero area among good ones is a warning). Problems are reported at value, the message starting
// with prefix and naming the file as `file`.
void check_mesh(Context& ctx, const Value& value, const std::string& file, const BodySpec& body,
                const std::string& prefix);

// A `from_robot` entry of the bodies list (job-format.md, "Bodies from the robot"): a contact
// body for every collision element of every URDF link not excluded, named
// "<link>/collision_<k>", appended to bodies (names into names_out). Reports at the entry's keys.
void parse_robot_bodies(Context& ctx, const Value& value, const LinkRange& links,
                        std::vector<BodySpec>& bodies, std::set<std::string>& names_out);

// A limits block. base: the limits it overrides (the job's, for a cable); null or `off` clears
// one. The "10d" form sets min_bend_radius_diameters and clears min_bend_radius_m.
[[nodiscard]] LimitsSpec parse_limits(Context& ctx, const Value& value, const LimitsSpec& base);

// Everything about the cables at the start of the motion that the cable parser checks
// against: link poses at the first waypoint (empty = unknown) and the job's limits.
struct CableContext {
  LinkRange links;
  std::vector<Eigen::Isometry3d> X_WL_start;          // index = link (0..n); empty = unknown
  const std::set<std::string>* body_names = nullptr;  // nullptr = bodies broken, do not check
  LimitsSpec job_limits;
};

// The attachments of one cable, in the order written (which must be increasing s), with s
// defaulted at the ends. length: the cable's length when it was read without error, and the
// value it was read from (where a "too short" message points when the last s is the default).
[[nodiscard]] std::optional<std::vector<AttachmentSpec>> parse_attachments(
    Context& ctx, const Value& value, const CableContext& cc, std::optional<double> length_m,
    const std::optional<Value>& length_value);

// A cable's `model` and the keys of its torsional stiffness (at most one of torsional_stiffness,
// shear_modulus, poisson_ratio), into cable. Called after its section (radius, E, EA, EI) is read:
// a derived GJ is checked against the bounds of a given one.
void parse_torsion(Context& ctx, const MapReader& map, CableSpec& cable);

[[nodiscard]] std::optional<std::vector<CableSpec>> parse_cables(Context& ctx, const Value& value,
                                                                 const CableContext& cc);

[[nodiscard]] SolverSpec parse_solver(Context& ctx, const Value& value);
[[nodiscard]] RenderSpec parse_render(Context& ctx, const Value& value);

}  // namespace wiresim::job_detail

#include "sim/results_json.h"

#include <optional>
#include <string>

#include <fmt/format.h>

#include "job/cable_mesh.h"
#include "sim/json_writer.h"
#include "sim/step_metrics.h"

namespace wiresim {
namespace {

void write_cable_step(JsonWriter& w, const CableStepResult& c) {
  w.begin_object();
  w.key("nodes").begin_array();
  for (const Eigen::Vector3d& p : c.nodes_W) w.value(p);
  w.end_array();
  w.key("tangents").begin_array();
  for (const Eigen::Vector3d& t : c.tangents_W) w.value(t);
  w.end_array();
  w.key("reactions").begin_array();
  for (const ReactionResult& r : c.reactions) {
    w.begin_object().key("attachment").value(r.attachment).key("force").value(r.force_N);
    w.key("moment").value(r.moment_Nm).key("torque").value(r.torque_Nm).end_object();
  }
  w.end_array();
  w.key("sliding").begin_array();
  for (const SlidingResult& x : c.sliding) {
    w.begin_object().key("attachment").value(x.attachment).key("s").value(x.s_m);
    w.key("slip").value(x.slip_m).key("normal_force").value(x.normal_force_N);
    w.key("stop_force").value(x.stop_force_N).key("stop").value(x.stop);
    if (x.retraction) w.key("stroke").value(x.stroke_m).key("pull").value(x.pull_N);
    w.end_object();
  }
  w.end_array();
  w.key("contact").begin_array();
  for (const ContactResult& k : c.contact) {
    w.begin_object().key("element").value(k.element).key("gauss_point").value(k.gauss_point);
    w.key("s").value(k.s_m).key("gap").value(k.gap_m).key("line_force").value(k.line_force_N_m);
    w.key("weight").value(k.weight_m).key("body").value(k.body).key("point").value(k.point_W);
    w.key("normal").value(k.normal_W).end_object();
  }
  w.end_array();
  w.key("clearance").begin_array();
  for (const BodyClearance& k : c.clearance) {
    w.begin_object().key("body").value(k.body).key("clearance").value(k.clearance_m);
    w.key("s").value(k.s_m).end_object();
  }
  w.end_array();
  w.key("sections").begin_array();
  for (const SectionSample& x : c.sections) {
    w.begin_object().key("s").value(x.s_m).key("axial_strain").value(x.axial_strain);
    w.key("curvature").value(x.curvature_1_m).key("axial_force").value(x.axial_force_N);
    w.key("bending_moment").value(x.bending_moment_Nm);
    w.key("bend_radius").value(x.bend_radius_m);  // null when straight (infinite)
    w.key("stress_axial").value(x.stress_axial_Pa).key("stress_bending").value(x.stress_bending_Pa);
    w.key("twist_angle").value(x.twist_angle_rad).key("twist_rate").value(x.twist_rate_radpm);
    w.key("torque").value(x.torque_Nm).key("stress_shear").value(x.stress_shear_Pa);
    w.key("stress_max").value(x.stress_max_Pa).end_object();
  }
  w.end_array();
  w.key("iterations").value(c.iterations).key("cutbacks").value(c.cutbacks);
  w.key("augmentations").value(c.augmentations);
  w.key("snap_throughs").value(c.snap_throughs);
  w.key("negative_eigenvalues").value(c.negative_eigenvalues);
  w.key("indefinite_iterations").value(c.indefinite_iterations);
  w.key("followed_paths").value(c.followed_paths).key("bifurcations").value(c.bifurcations);
  if (c.bifurcations > 0) {
    w.key("bifurcation").begin_array().value(c.bifurcation_from).value(c.bifurcation_to);
    w.end_array();
  }
  w.end_object();
}

void write_pose(JsonWriter& w, const RecordedPose& pose) {
  w.begin_array();
  for (int i = 0; i < 4; ++i) w.value(pose.q_wxyz[i]);
  for (int i = 0; i < 3; ++i) w.value(pose.p_W[i]);
  w.end_array();
}

void write_optional(JsonWriter& w, const char* key, const std::optional<double>& x) {
  w.key(key);
  if (x) {
    w.value(*x);
  } else {
    w.null();
  }
}

void write_limits(JsonWriter& w, const LimitsSpec& l) {
  w.begin_object();
  write_optional(w, "min_bend_radius", l.min_bend_radius_m);
  write_optional(w, "max_stress", l.max_stress_Pa);
  write_optional(w, "max_strain", l.max_strain);
  write_optional(w, "max_contact_force", l.max_contact_force_N_m);
  write_optional(w, "max_clamp_force", l.max_clamp_force_N);
  write_optional(w, "max_tautness", l.max_tautness);
  write_optional(w, "max_twist_rate", l.max_twist_rate_radpm);
  write_optional(w, "max_torque", l.max_torque_Nm);
  write_optional(w, "min_clearance", l.min_clearance_m);
  write_optional(w, "max_body_force", l.max_body_force_N);
  write_optional(w, "min_cable_clearance", l.min_cable_clearance_m);
  // Only when set: the file of a job without it stays as it was.
  if (l.max_slip_m) write_optional(w, "max_slip", l.max_slip_m);
  w.end_object();
}

void write_render(JsonWriter& w, const RenderSpec& r) {
  w.begin_object().key("width").value(r.width).key("height").value(r.height);
  w.key("every").value(r.every).key("supersample").value(r.supersample);
  w.key("field").value(colour_field_name(r.field)).key("show_frames").value(r.show_frames);
  w.key("translucent_links").value(r.translucent_links);
  w.key("vtk").value(r.vtk).key("viewer").value(r.viewer).key("cameras").begin_array();
  for (const CameraSpec& c : r.cameras) {
    w.begin_object().key("view").value(c.view).key("up").value(c.up_W).key("fov").value(c.fov_deg);
    if (c.eye_W) w.key("eye").value(*c.eye_W);
    if (c.target_W) w.key("target").value(*c.target_W);
    w.end_object();
  }
  w.end_array().end_object();
}

void write_world(JsonWriter& w, const WorldRecord& world) {
  w.begin_object().key("meshes").begin_array();
  for (const WorldMesh& m : world.meshes) {
    w.begin_object().key("file").value(m.file);
    w.key("vertices").value(static_cast<int>(m.mesh->vertices.size()));
    w.key("triangles").value(static_cast<int>(m.mesh->triangles.size())).end_object();
  }
  w.end_array().key("links").begin_array();
  for (const std::string& name : world.link_names) w.value(name);
  w.end_array().key("bodies").begin_array();
  for (const WorldBody& b : world.bodies) {
    w.line_break().begin_object().key("name").value(b.name);
    w.key("shape").value(world_shape_name(b.shape));
    switch (b.shape) {
      case WorldShape::kSphere:
        w.key("radius").value(b.radius_m);
        break;
      case WorldShape::kCylinder:
      case WorldShape::kCapsule:
        w.key("radius").value(b.radius_m).key("length").value(b.length_m);
        break;
      case WorldShape::kBox:
        w.key("half_extents").value(b.half_extents_m);
        break;
      case WorldShape::kMesh:
        w.key("mesh").value(b.mesh);
        break;
      case WorldShape::kPlane:
        break;
    }
    w.key("colour").begin_array();
    for (float c : b.colour) w.value(static_cast<double>(c));
    w.end_array().key("link").value(b.link);
    if (b.moving >= 0) {
      w.key("moving").value(b.moving);
    } else {
      w.key("pose");
      write_pose(w, b.X_WB);
    }
    w.end_object();
  }
  w.end_array().end_object();
}

}  // namespace

const char* colour_field_name(ColourField field) {
  switch (field) {
    case ColourField::kStress:
      return "stress";
    case ColourField::kBendUtilisation:
      return "bend_utilisation";
    case ColourField::kAxialStrain:
      return "axial_strain";
    case ColourField::kContactForce:
      return "contact_force";
    case ColourField::kTwist:
      return "twist";
  }
  return "stress";
}

const char* attachment_kind_name(AttachmentKind kind) {
  switch (kind) {
    case AttachmentKind::kClamp:
      return "clamp";
    case AttachmentKind::kPin:
      return "pin";
    case AttachmentKind::kSwivel:
      return "swivel";
    case AttachmentKind::kGuide:
      return "guide";
    case AttachmentKind::kRing:
      return "ring";
    case AttachmentKind::kRetraction:
      return "retraction";
  }
  return "pin";
}

std::string results_json(const Job& job, const RunResult& result) {
  std::string out;
  write_results_json(job, result, [&out](std::string_view piece) { out += piece; });
  return out;
}

void write_results_json(const Job& job, const RunResult& result, const JsonWriter::Sink& sink) {
  const RunSummary& s = result.summary;
  JsonWriter w(sink);
  w.begin_object().line_break();
  w.key("schema").value(kResultsSchema).line_break();
  w.key("job").begin_object().key("name").value(job.name).key("path").value(job.path.string());
  w.key("angle_unit").value(job.angles_in_degrees ? "deg" : "rad").end_object().line_break();
  w.key("summary").begin_object().key("status").value(s.ok ? "ok" : "failed");
  w.key("steps").value(s.steps).key("motion_steps").value(s.motion_steps);
  w.key("newton_iterations").value(s.newton_iterations);
  w.key("motion_newton_iterations").value(s.motion_newton_iterations);
  w.key("iterations_per_motion_step")
      .value(s.motion_steps > 0 ? double(s.motion_newton_iterations) / s.motion_steps : 0.0);
  w.key("cutbacks").value(s.cutbacks).key("unstable_steps").value(s.unstable_steps);
  w.key("augmentations").value(s.augmentations);
  w.key("motion_augmentations").value(s.motion_augmentations);
  w.key("snap_throughs").value(s.snap_throughs);
  w.key("motion_snap_throughs").value(s.motion_snap_throughs);
  w.key("critical_steps").value(s.critical_steps).key("bifurcations").value(s.bifurcations);
  w.key("solve_seconds").value(s.solve_seconds);
  if (!s.ok) w.key("failure").value(s.failure);
  w.end_object().line_break();
  w.key("cables").begin_array();
  for (const CableSpec& c : job.cables) {
    w.begin_object().key("name").value(c.name).key("radius").value(c.radius_m);
    w.key("length").value(c.length_m).key("elements").value(c.elements);
    w.key("node_s").value(cable_node_s(c));
    w.key("model").value(c.model == CableModelKind::kTorsion ? "torsion" : "torsion_free");
    w.key("limits");
    write_limits(w, c.limits);
    w.key("attachments").begin_array();
    for (const AttachmentSpec& a : c.attachments) {
      w.begin_object().key("name").value(a.name).key("s").value(a.s_m).key("link").value(a.link);
      // "clamp" (the tangent is held: clamp or swivel) is kept for readers from before "type".
      w.key("clamp").value(a.tangent_L.has_value());
      w.key("type").value(attachment_kind_name(a.kind));
      // The stroke limits the report draws and checks; only retraction devices have them.
      if (a.kind == AttachmentKind::kRetraction) {
        w.key("stroke").begin_array().value(a.stroke_min_m).value(a.stroke_max_m).end_array();
      }
      w.end_object();
    }
    w.end_array().end_object();
  }
  w.end_array().line_break();
  w.key("render");
  write_render(w, job.render);
  w.line_break();
  w.key("world");
  write_world(w, result.world);
  w.line_break();
  w.key("embedded_attachments").begin_array();
  for (const EmbeddedAttachment& e : result.embedded_attachments) {
    w.begin_object().key("cable").value(e.cable).key("attachment").value(e.attachment);
    w.key("body").value(e.body).key("clearance").value(e.clearance_m).key("time").value(e.time_s);
    w.end_object();
  }
  w.end_array().line_break();
  w.key("steps").begin_array();
  for (const StepResult& step : result.steps) {
    w.line_break().begin_object();
    w.key("index").value(step.index).key("time").value(step.time_s);
    w.key("phase").value(phase_name(step.phase)).key("progress").value(step.phase_progress);
    w.key("joints").value(step.joints).key("iterations").value(step.iterations);
    w.key("cutbacks").value(step.cutbacks).key("augmentations").value(step.augmentations);
    w.key("snap_throughs").value(step.snap_throughs);
    w.key("bodies").begin_array();
    for (const RecordedPose& pose : step.body_poses) write_pose(w, pose);
    w.end_array().key("links").begin_array();
    for (const RecordedPose& pose : step.link_poses) write_pose(w, pose);
    w.end_array();
    w.key("cables").begin_array();
    for (const CableStepResult& c : step.cables) write_cable_step(w, c);
    w.end_array();
    // Only when there is an entry: a one-cable job's file stays as it was.
    if (!step.cable_clearances.empty()) {
      w.key("cable_clearance").begin_array();
      for (const CableClearance& c : step.cable_clearances) {
        w.begin_object().key("cable_a").value(c.cable_a).key("cable_b").value(c.cable_b);
        w.key("clearance").value(c.clearance_m).key("s_a").value(c.s_a_m);
        w.key("s_b").value(c.s_b_m).end_object();
      }
      w.end_array();
    }
    w.end_object();
  }
  w.line_break().end_array().line_break();
  w.end_object();
  w.flush();
  sink("\n");
}

ResultsFile results_file(const Job& job, RunResult run) {
  ResultsFile out;
  out.job_name = job.name;
  out.job_path = job.path;
  out.angles_in_degrees = job.angles_in_degrees;
  out.render = job.render;
  for (const CableSpec& c : job.cables) {
    ResultsCable r;
    r.name = c.name;
    r.radius_m = c.radius_m;
    r.length_m = c.length_m;
    r.elements = c.elements;
    r.node_s_m = cable_node_s(c);
    for (const AttachmentSpec& a : c.attachments) {
      r.attachments.push_back(
          {a.name, a.s_m, a.link, a.tangent_L.has_value(), a.kind, a.stroke_min_m, a.stroke_max_m});
    }
    r.model = c.model;
    r.limits = c.limits;
    r.limits.min_bend_radius_diameters.reset();  // not in the file
    out.cables.push_back(std::move(r));
  }
  out.run = std::move(run);
  return out;
}

Job results_job(const ResultsFile& results) {
  Job job;
  job.path = results.job_path;
  job.name = results.job_name;
  job.angles_in_degrees = results.angles_in_degrees;
  job.render = results.render;
  for (const ResultsCable& r : results.cables) {
    CableSpec c;
    c.name = r.name;
    c.length_m = r.length_m;
    c.elements = r.elements;
    c.radius_m = r.radius_m;
    c.model = r.model;
    c.limits = r.limits;
    for (const ResultsAttachment& a : r.attachments) {
      AttachmentSpec spec;
      spec.name = a.name;
      spec.kind = a.kind;
      spec.link = a.link;
      spec.s_m = a.s_m;
      spec.stroke_min_m = a.stroke_min_m;
      spec.stroke_max_m = a.stroke_max_m;
      if (a.clamp) spec.tangent_L = Eigen::Vector3d::UnitX();  // held; its direction is not kept
      c.attachments.push_back(std::move(spec));
    }
    job.cables.push_back(std::move(c));
  }
  return job;
}

std::string steps_csv(const Job& job, const RunResult& result) {
  std::string out = "index,time_s,phase,iterations,cutbacks";
  for (const CableSpec& c : job.cables) {
    out += fmt::format(
        ",{0}.max_stress_Pa,{0}.min_bend_radius_m,{0}.max_axial_strain,"
        "{0}.max_contact_line_force_N_m,{0}.max_clamp_force_N",
        c.name);
  }
  // Appended after every cable's earlier columns: those keep their positions.
  for (const CableSpec& c : job.cables) {
    out += fmt::format(",{0}.max_twist_rate_radpm,{0}.max_torque_Nm", c.name);
  }
  // Last, for jobs that have pairs of cables or a cable that came back near itself: a one-cable
  // job's file keeps its columns.
  bool clearances = job.cables.size() > 1;
  for (const StepResult& step : result.steps) clearances |= !step.cable_clearances.empty();
  if (clearances) out += ",min_cable_clearance_m";
  // After everything else, per guide, ring and retraction device: a job without any keeps its
  // columns. The step's sliding records are in the cable's order of these attachments.
  for (const CableSpec& c : job.cables) {
    for (const AttachmentSpec& a : c.attachments) {
      if (!is_sliding(a.kind)) continue;
      out += fmt::format(",{0}.{1}.s_m,{0}.{1}.slip_m,{0}.{1}.normal_force_N,{0}.{1}.stop", c.name,
                         a.name);
      if (a.kind == AttachmentKind::kRetraction) {
        out += fmt::format(",{0}.{1}.stroke_m,{0}.{1}.pull_N", c.name, a.name);
      }
    }
  }
  out += "\n";
  std::vector<std::vector<double>> node_s;
  for (const CableSpec& c : job.cables) node_s.push_back(cable_node_s(c));
  for (const StepResult& step : result.steps) {
    out += fmt::format("{},{:.9g},{},{},{}", step.index, step.time_s, phase_name(step.phase),
                       step.iterations, step.cutbacks);
    std::string twist;
    for (size_t c = 0; c < step.cables.size() && c < job.cables.size(); ++c) {
      const CableStepMetrics m = cable_step_metrics(job.cables[c], step, step.cables[c], node_s[c]);
      out += fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", m.max_stress_Pa.value,
                         m.min_bend_radius_m.value, m.max_strain.value,
                         m.max_contact_force_N_m.value, m.max_clamp_force_N.value);
      twist += fmt::format(",{:.9g},{:.9g}", m.max_twist_rate_radpm.value, m.max_torque_Nm.value);
    }
    out += twist;
    if (clearances) {
      // The smallest of the step's entries; empty when it has none.
      const CableClearance* least = nullptr;
      for (const CableClearance& c : step.cable_clearances) {
        if (least == nullptr || c.clearance_m < least->clearance_m) least = &c;
      }
      out += least == nullptr ? "," : fmt::format(",{:.9g}", least->clearance_m);
    }
    for (size_t c = 0; c < job.cables.size(); ++c) {
      size_t k = 0;
      for (const AttachmentSpec& a : job.cables[c].attachments) {
        if (!is_sliding(a.kind)) continue;
        const bool retraction = a.kind == AttachmentKind::kRetraction;
        const std::vector<SlidingResult>* sliding =
            c < step.cables.size() ? &step.cables[c].sliding : nullptr;
        if (sliding == nullptr || k >= sliding->size()) {  // not recorded: empty cells
          out += retraction ? ",,,,,," : ",,,,";
        } else {
          const SlidingResult& x = (*sliding)[k];
          out += fmt::format(",{:.9g},{:.9g},{:.9g},{}", x.s_m, x.slip_m, x.normal_force_N, x.stop);
          if (retraction) out += fmt::format(",{:.9g},{:.9g}", x.stroke_m, x.pull_N);
        }
        ++k;
      }
    }
    out += "\n";
  }
  return out;
}

}  // namespace wiresim

#include "sim/bodies.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "contact/box.h"
#include "contact/capsule.h"
#include "contact/cylinder.h"
#include "contact/inflated_body.h"
#include "contact/plane.h"
#include "contact/sphere.h"
#include "contact/stl_reader.h"
#include "contact/triangle_mesh.h"

namespace wiresim {
namespace {

std::unique_ptr<ContactBody> make_shape(const BodySpec& spec) {
  const Eigen::Vector3d half_axis(0.0, 0.0, 0.5 * spec.length_m);
  switch (spec.shape) {
    case BodyShape::kPlane:
      return std::make_unique<Plane>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
    case BodyShape::kSphere:
      return std::make_unique<Sphere>(Eigen::Vector3d::Zero(), spec.radius_m);
    case BodyShape::kCylinder:
      return std::make_unique<Cylinder>(-half_axis, half_axis, spec.radius_m);
    case BodyShape::kCapsule:
      return std::make_unique<Capsule>(-half_axis, half_axis, spec.radius_m);
    case BodyShape::kBox:
      return std::make_unique<Box>(spec.half_extents_m);
    case BodyShape::kMesh: {
      IndexedMesh mesh = read_stl(spec.mesh_path);
      for (Eigen::Vector3d& v : mesh.vertices) {
        v = spec.mesh_scale * v.cwiseProduct(spec.mesh_axis_scale);
      }
      return std::make_unique<TriangleMesh>(mesh);
    }
  }
  throw std::logic_error("unknown body shape");
}

std::unique_ptr<ContactBody> make_body(const BodySpec& spec) {
  std::unique_ptr<ContactBody> shape = make_shape(spec);
  if (spec.inflate_m == 0.0) return shape;
  return std::make_unique<InflatedBody>(std::move(shape), spec.inflate_m);
}

}  // namespace

Bodies::Bodies(const Job& job) : job_(job) {
  for (const BodySpec& spec : job.bodies) {
    try {
      bodies_.push_back(make_body(spec));
    } catch (const std::exception& e) {
      throw std::runtime_error("body '" + spec.name + "': " + e.what());
    }
    bodies_.back()->set_name(spec.name);
  }
}

void Bodies::place(const Motion& motion) {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const BodySpec& spec = job_.bodies[i];
    bodies_[i]->set_pose(motion.X_WL(spec.link) * spec.X_LB);
  }
}

std::vector<const ContactBody*> Bodies::for_cable(const CableSpec& cable,
                                                  std::vector<int>& indices) const {
  std::vector<const ContactBody*> out;
  indices.clear();
  if (!cable.contact.enabled) return out;
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const std::vector<std::string>& names = cable.contact.bodies;
    if (!names.empty() && std::find(names.begin(), names.end(), job_.bodies[i].name) == names.end())
      continue;
    out.push_back(bodies_[i].get());
    indices.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace wiresim

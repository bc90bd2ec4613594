// A rigid solid that a cable can touch: the master side of Gauss-point-to-surface contact.
#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "contact/aabb.h"

namespace wiresim {

// Closest point of a body's surface to a query point, all in the world frame W.
//
// Invariants (every body guarantees them, for every finite query point):
//  - normal_W is a unit vector pointing OUT of the solid, also when the query point lies inside
//    (a deep penetration pushes out, never pulls through);
//  - signed_distance = (p_W - point_W) . normal_W; negative inside the solid;
//  - dnormal_dp_W = d(normal_W)/d(p_W), the Hessian of the signed distance: zero on flat faces,
//    (I - n n^T - a a^T)/rho on a cylinder of axis a at distance rho, (I - n n^T)/rho near a
//    sphere, edge or vertex. It is symmetric. Where the signed distance is not differentiable
//    (on the medial axis, e.g. the centre of a sphere) the body returns a finite, bounded value.
//  - every field is finite (never NaN), also for degenerate inputs.
struct SurfaceProjection {
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();
  double signed_distance = 0.0;
  Eigen::Matrix3d dnormal_dp_W = Eigen::Matrix3d::Zero();
};

// A body has its geometry in its own frame B and a world pose X_WB that may change every step
// (it moves with a robot link). Bodies are immutable between pose updates and project() is
// const and thread-safe.
class ContactBody {
 public:
  virtual ~ContactBody() = default;

  // Closest surface point to p_W, with the invariants of SurfaceProjection.
  [[nodiscard]] virtual SurfaceProjection project(const Eigen::Vector3d& p_W) const = 0;
  // project(p_W), warm-started: hint (in and out) is what the call for a nearby point returned
  // last (-1 for none; any value is safe). A body that searches features (a mesh's triangles)
  // starts from that one, which prunes most of the search when the point has moved little
  // between Newton iterations. The result equals project(p_W)'s up to the choice between
  // equally near features.
  [[nodiscard]] virtual SurfaceProjection project_near(const Eigen::Vector3d& p_W,
                                                       int& hint) const {
    (void)hint;
    return project(p_W);
  }

  // Axis-aligned bounds of the solid in the world frame at the current pose. Unbounded bodies
  // (a half-space) return a box that is infinite in the unbounded directions.
  [[nodiscard]] virtual Aabb bounds_W() const = 0;

  // The smallest radius of curvature of the body's convex features, m (a sphere's radius, a
  // capsule's radius, a box's half of its smallest side, a mesh's smallest bounding dimension).
  // Increment limiting uses it so a Newton step cannot carry the cable through the body.
  [[nodiscard]] virtual double feature_size() const = 0;

  // False only when no point of box_W lies within the solid or on its surface, so that every
  // query point whose ball of some radius fits in box_W is outside and farther than that radius
  // from the surface (a broad phase may then skip them). True when in doubt: the default.
  [[nodiscard]] virtual bool may_touch(const Aabb& box_W) const {
    (void)box_W;
    return true;
  }

  // Whether signed_distance is the signed distance of a closed solid, and so 1-Lipschitz in the
  // query point: a point that was d away and has moved by m (in the body's frame) is at least
  // d - m away. Contact then skips the projection of points that cannot have come near. False
  // when in doubt (an open mesh, whose sign can flip away from its surface): the default.
  [[nodiscard]] virtual bool distance_is_lipschitz() const { return false; }
  // "plane", "sphere", "cylinder", "capsule", "box", "mesh".
  [[nodiscard]] virtual std::string kind() const = 0;

  void set_pose(const Eigen::Isometry3d& X_WB) { X_WB_ = X_WB; }
  [[nodiscard]] const Eigen::Isometry3d& pose() const { return X_WB_; }

  void set_name(std::string name) { name_ = std::move(name); }
  [[nodiscard]] const std::string& name() const { return name_; }

 protected:
  ContactBody() = default;
  ContactBody(const ContactBody&) = default;
  ContactBody& operator=(const ContactBody&) = default;

 private:
  Eigen::Isometry3d X_WB_ = Eigen::Isometry3d::Identity();
  std::string name_;
};

}  // namespace wiresim

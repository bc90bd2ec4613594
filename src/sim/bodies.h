// The job's contact bodies as solver-side ContactBody objects, placed by the robot's link frames.
#pragma once

#include <memory>
#include <vector>

#include "contact/contact_body.h"
#include "job/job.h"
#include "sim/motion.h"

namespace wiresim {

class Bodies {
 public:
  // Builds every body of the job (meshes are read from their STL files here). Throws
  // std::runtime_error naming the body if a mesh cannot be read.
  explicit Bodies(const Job& job);

  // Poses every body from the current link frames of motion: X_WB = X_WL * X_LB.
  void place(const Motion& motion);

  [[nodiscard]] int size() const { return static_cast<int>(bodies_.size()); }
  [[nodiscard]] const ContactBody& body(int i) const { return *bodies_[i]; }
  // The bodies a cable touches (its contact.bodies names, or all), as pointers for
  // PenaltyContact, with their indices into this list in `indices`.
  [[nodiscard]] std::vector<const ContactBody*> for_cable(const CableSpec& cable,
                                                          std::vector<int>& indices) const;

 private:
  const Job& job_;
  std::vector<std::unique_ptr<ContactBody>> bodies_;
};

}  // namespace wiresim

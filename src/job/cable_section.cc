#include "job/job.h"

namespace wiresim {

Section cable_section(const CableSpec& cable) {
  const Section solid = Section::circular(cable.youngs_modulus_Pa, cable.radius_m);
  return Section::from_stiffness(cable.axial_stiffness_N.value_or(solid.axial_stiffness_N),
                                 cable.bending_stiffness_Nm2.value_or(solid.bending_stiffness_Nm2),
                                 cable.radius_m);
}

}  // namespace wiresim

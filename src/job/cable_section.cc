#include <numbers>

#include "beam/torsion_element.h"
#include "job/job.h"

namespace wiresim {

Section cable_section(const CableSpec& cable) {
  const Section solid = Section::circular(cable.youngs_modulus_Pa, cable.radius_m);
  return Section::from_stiffness(cable.axial_stiffness_N.value_or(solid.axial_stiffness_N),
                                 cable.bending_stiffness_Nm2.value_or(solid.bending_stiffness_Nm2),
                                 cable.radius_m);
}

double cable_torsional_stiffness(const CableSpec& cable) {
  if (cable.torsional_stiffness_Nm2) return *cable.torsional_stiffness_Nm2;
  if (cable.shear_modulus_Pa) {
    const double r = cable.radius_m;
    return *cable.shear_modulus_Pa * std::numbers::pi * r * r * r * r / 2.0;
  }
  return default_torsional_stiffness(cable_section(cable), cable.poisson_ratio);
}

}  // namespace wiresim

#include "verify/verify_case.h"

namespace wiresim {

const std::vector<VerifyCase>& verify_cases() {
  static const std::vector<VerifyCase> cases = {
      {"b1", "pure bending to a quarter circle, L2 error vs mesh and slenderness", &verify_b1},
      {"b2", "3D line load, Newton iterations and mesh convergence", &verify_b2},
      {"cantilever", "large-deflection cantilever under a tip force vs the elastica",
       &verify_cantilever},
      {"b3", "contact patch test: beam on a plane, exact gap", &verify_b3},
      {"b4", "beam twisted around a cylinder into a helix, L2 error and Newton iterations",
       &verify_b4},
      {"mesh", "cable draped over a tessellated vs an analytic cylinder; sphere balance",
       &verify_mesh},
      {"t1", "pure torsion: torque GJ phi / L and twist phi, turned past a full turn", &verify_t1},
      {"t2", "roll-up of the rod with torsion into a full circle: order, twist stays 0",
       &verify_t2},
      {"t3", "end moment at 40 deg to the rod with torsion: helix of the triad law vs closed form",
       &verify_t3},
      {"t4", "Greenhill twist buckling: first negative pivot vs tan(mu/2) = mu/2, buckled past it",
       &verify_t4},
      {"e1", "Euler column past its buckling load: bifurcation next to P_E, tip vs the elastica",
       &verify_e1},
      {"s1", "retraction device: the cable's force on the carriage is the pull, H along the cable",
       &verify_s1},
      {"s2", "cable through a frictionless ring: force normal to the cable, one tension",
       &verify_s2},
      {"s3", "guide stop: slides to the end of its travel, the stop takes the whole load",
       &verify_s3},
  };
  return cases;
}

}  // namespace wiresim

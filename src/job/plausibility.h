// Warnings for values inside the bounds (job/bounds.h) but far from robot cables and hoses in
// practice: most often a unit slip (a diameter in metres read as millimetres, a mass written as a
// weight). docs/job-format.md, "Plausibility", lists the ranges.
#pragma once

#include "job/job.h"
#include "job/sections.h"

namespace wiresim::job_detail {

namespace plausible {

inline constexpr double kMinDiameter_m = 0.5e-3;  // thin signal wires
inline constexpr double kMaxDiameter_m = 0.3;     // the thickest energy chains and hoses
// E and the moduli equivalent to a given EA (EA / (pi r^2)) or EI (EI / (pi r^4 / 4)):
// from soft elastomers (1e5 Pa, silicone foam) to steel (2.1e11 Pa) and a little beyond.
inline constexpr double kMinModulus_Pa = 1.0e5;
inline constexpr double kMaxModulus_Pa = 5.0e11;
// Density implied by the weight per length over the solid section: a hose is mostly air
// (300 kg/m^3), a copper cable ~4000, tungsten 19 300; an order of magnitude beyond either.
inline constexpr double kMinDensity_kg_m3 = 30.0;
inline constexpr double kMaxDensity_kg_m3 = 2.0e5;
// GJ / EI: 1 / (1 + nu) for a solid isotropic rod (2/3 for an elastomer); stranded cables and
// hoses are torsionally softer, down to about a tenth. Beyond 2 needs nu < -0.5 (auxetic).
inline constexpr double kMinTorsionRatio = 0.1;
inline constexpr double kMaxTorsionRatio = 2.0;

}  // namespace plausible

// Adds warnings (ctx.diag.warning) at the keys of a cable's section whose values are far from
// practice: diameter, E (or the moduli its EA and EI amount to), the weight per length against
// the section, and a given torsional stiffness (or G, or nu) against EI. cable is the parsed cable,
// map its mapping.
void warn_implausible_section(Context& ctx, const MapReader& map, const CableSpec& cable);

}  // namespace wiresim::job_detail

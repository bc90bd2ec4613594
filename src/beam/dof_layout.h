// The layout of a cable's DOF vector, shared by every room that reads a state.
#pragma once

namespace wiresim {

// Node-major: node i owns DOFs 6i..6i+2 (position x_i, m) and 6i+3..6i+5 (tangent t_i = dr/ds,
// unitless). Element e (nodes e, e+1) touches the 12 consecutive DOFs 6e..6e+11, so a cable's
// global tangent has half-bandwidth 11 whatever its length.
constexpr int kDofsPerNode = 6;
constexpr int kHalfBandwidth = 11;

}  // namespace wiresim

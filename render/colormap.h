// Viridis: perceptually uniform, readable in grey and by colour-blind viewers, so a stress peak
// looks like a peak. Also the tick values of the colour bar that explains it.
#pragma once

#include <vector>

#include "render/scene.h"

namespace wiresim::render {

// Viridis at t in [0, 1] (clamped; NaN maps to 0): dark purple at 0, yellow at 1.
[[nodiscard]] Colour viridis(double t);

// value mapped linearly from [lo, hi] onto viridis; hi <= lo gives the middle colour.
[[nodiscard]] Colour field_colour(double value, double lo, double hi);

// Everything over a limit: magenta, which neither viridis, the links' orange nor the red of the
// contacts comes near, so "over the limit" cannot be mistaken for "high".
inline constexpr Colour kOverLimitColour{1.0f, 0.0f, 1.0f};

// With a limit: viridis over [lo, min(hi, limit)] and kOverLimitColour for value > limit, so the
// top colour of the ramp means "at the limit", never merely "the worst". An infinite limit is
// field_colour(value, lo, hi).
[[nodiscard]] Colour field_colour(double value, double lo, double hi, double limit);

// Round tick values (1, 2 or 5 times a power of ten) inside [lo, hi], at most max_ticks of them
// and at least the two ends when the range is degenerate. Ascending.
[[nodiscard]] std::vector<double> nice_ticks(double lo, double hi, int max_ticks);

}  // namespace wiresim::render

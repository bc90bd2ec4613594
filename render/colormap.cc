#include "render/colormap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace wiresim::render {
namespace {

struct Knot {
  int index;  // position in matplotlib's 256-entry viridis table
  float r, g, b;
};

// Every 8th entry of matplotlib's _viridis_data (plus the last); linear interpolation between
// them stays within 0.002 of the full table, far below one 8-bit step.
constexpr std::array<Knot, 33> kViridis = {{
    {0, 0.267004f, 0.004874f, 0.329415f},   {8, 0.277018f, 0.050344f, 0.375715f},
    {16, 0.282327f, 0.094955f, 0.417331f},  {24, 0.282884f, 0.135920f, 0.453427f},
    {32, 0.278826f, 0.175490f, 0.483397f},  {40, 0.270595f, 0.214069f, 0.507052f},
    {48, 0.258965f, 0.251537f, 0.524736f},  {56, 0.244972f, 0.287675f, 0.537260f},
    {64, 0.229739f, 0.322361f, 0.545706f},  {72, 0.214298f, 0.355619f, 0.551184f},
    {80, 0.199430f, 0.387607f, 0.554642f},  {88, 0.185556f, 0.418570f, 0.556753f},
    {96, 0.172719f, 0.448791f, 0.557885f},  {104, 0.160665f, 0.478540f, 0.558115f},
    {112, 0.149039f, 0.508051f, 0.557250f}, {120, 0.137770f, 0.537492f, 0.554906f},
    {128, 0.127568f, 0.566949f, 0.550556f}, {136, 0.120565f, 0.596422f, 0.543611f},
    {144, 0.120638f, 0.625828f, 0.533488f}, {152, 0.132268f, 0.655014f, 0.519661f},
    {160, 0.157851f, 0.683765f, 0.501686f}, {168, 0.196571f, 0.711827f, 0.479221f},
    {176, 0.246070f, 0.738910f, 0.452024f}, {184, 0.304148f, 0.764704f, 0.419943f},
    {192, 0.369214f, 0.788888f, 0.382914f}, {200, 0.440137f, 0.811138f, 0.340967f},
    {208, 0.515992f, 0.831158f, 0.294279f}, {216, 0.595839f, 0.848717f, 0.243329f},
    {224, 0.678489f, 0.863742f, 0.189503f}, {232, 0.762373f, 0.876424f, 0.137064f},
    {240, 0.845561f, 0.887322f, 0.099702f}, {248, 0.926106f, 0.897330f, 0.104071f},
    {255, 0.993248f, 0.906157f, 0.143936f},
}};

}  // namespace

Colour viridis(double t) {
  if (!(t > 0.0)) t = 0.0;  // also catches NaN
  if (t > 1.0) t = 1.0;
  const double u = t * 255.0;
  std::size_t k = 1;
  while (k + 1 < kViridis.size() && kViridis[k].index < u) ++k;
  const Knot& a = kViridis[k - 1];
  const Knot& b = kViridis[k];
  const float w = static_cast<float>((u - a.index) / (b.index - a.index));
  return {a.r + w * (b.r - a.r), a.g + w * (b.g - a.g), a.b + w * (b.b - a.b)};
}

Colour field_colour(double value, double lo, double hi) {
  if (!(hi > lo)) return viridis(0.5);
  return viridis((value - lo) / (hi - lo));
}

Colour field_colour(double value, double lo, double hi, double limit) {
  if (value > limit) return kOverLimitColour;
  return field_colour(value, lo, std::min(hi, limit));
}

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
  if (!(hi > lo) || max_ticks < 2) return {lo, hi};
  const double raw = (hi - lo) / (max_ticks - 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * decade;
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw) {
      step = m * decade;
      break;
    }
  }
  std::vector<double> ticks;
  // A relative epsilon keeps the ends of ranges like [0, 1] despite rounding in step.
  const double eps = 1e-9 * step;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1.0) {
    const double v = k * step;
    ticks.push_back(std::abs(v) < eps ? 0.0 : v);
  }
  if (ticks.size() < 2) return {lo, hi};
  return ticks;
}

}  // namespace wiresim::render

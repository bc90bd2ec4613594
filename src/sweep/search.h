// Derivative-free searches for `wiresim optimize`, each evaluation a batch of points so that the
// caller may run the points of a batch at once. Deterministic: the same answers give the same
// points. Every function value is the caller's; these know nothing of jobs.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace wiresim::sweep {

using Point = std::vector<double>;
// The values of f at each point of the batch, in order.
using BatchFunction = std::function<std::vector<double>(const std::vector<Point>&)>;
// Whether each point of the batch passes.
using BatchTest = std::function<std::vector<bool>(const std::vector<double>&)>;

struct BisectionResult {
  bool found = false;  // some value passed
  double best = 0.0;   // the smallest value seen to pass
  double below = 0.0;  // the largest value seen to fail below best (== lo end when none)
  int evaluations = 0;
  bool converged = false;  // best - below <= tolerance (or lo itself passed)
};

// The smallest x in [lo, hi] that passes, for a test that fails below some threshold and passes
// above it: lo and hi first (one batch), then bisection of [failing, passing] until its width is
// at most `tolerance` or max_evaluations are spent. hi failing: nothing found; lo passing: lo.
[[nodiscard]] BisectionResult bisect_pass_fail(const BatchTest& passes, double lo, double hi,
                                               double tolerance, int max_evaluations);

struct MinimumResult {
  Point x;  // the best point evaluated
  double f = 0.0;
  int evaluations = 0;
  bool converged = false;  // the tolerance was met before max_evaluations
};

// Golden-section search for the minimum of f on [lo, hi] (unimodal for a guarantee; otherwise a
// local minimum): the two inner points first (one batch), then one point per step, until the
// bracket is at most `tolerance` wide. The result is the best point evaluated.
[[nodiscard]] MinimumResult golden_section(const BatchFunction& f, double lo, double hi,
                                           double tolerance, int max_evaluations);

struct NelderMeadOptions {
  double x_tolerance = 1e-6;  // stop when every vertex lies within this of the best (max norm)
  int max_evaluations = 200;
};

// Nelder–Mead (reflection 1, expansion 2, contraction 1/2, shrink 1/2; Lagarias et al. 1998) for
// the minimum of f from the simplex x0, x0 + step[i] e_i. The first simplex and a shrink are
// batches; the rest one point at a time. A point where f is +infinity (outside a box, say) is
// never the best and the simplex contracts away from it. Stops before a step that could take
// more than max_evaluations in all.
[[nodiscard]] MinimumResult nelder_mead(const BatchFunction& f, const Point& x0, const Point& step,
                                        const NelderMeadOptions& options);

}  // namespace wiresim::sweep

#include "sweep/search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace wiresim::sweep {

BisectionResult bisect_pass_fail(const BatchTest& passes, double lo, double hi, double tolerance,
                                 int max_evaluations) {
  BisectionResult r;
  const std::vector<bool> ends = passes({lo, hi});
  r.evaluations = 2;
  r.below = lo;
  if (ends[0]) {
    r.found = true;
    r.best = lo;
    r.converged = true;
    return r;
  }
  if (!ends[1]) return r;
  r.found = true;
  double fail = lo, pass = hi;
  while (pass - fail > tolerance && r.evaluations < max_evaluations) {
    const double mid = 0.5 * (fail + pass);
    if (mid <= fail || mid >= pass) break;  // no double between them
    ++r.evaluations;
    if (passes({mid})[0]) {
      pass = mid;
    } else {
      fail = mid;
    }
  }
  r.best = pass;
  r.below = fail;
  r.converged = pass - fail <= tolerance;
  return r;
}

MinimumResult golden_section(const BatchFunction& f, double lo, double hi, double tolerance,
                             int max_evaluations) {
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;  // 0.618…
  MinimumResult r;
  double a = lo, b = hi;
  double c = b - inv_phi * (b - a), d = a + inv_phi * (b - a);
  const std::vector<double> first = f({{c}, {d}});
  double fc = first[0], fd = first[1];
  r.evaluations = 2;
  const auto keep = [&](double x, double fx) {
    if (r.x.empty() || fx < r.f) {
      r.x = {x};
      r.f = fx;
    }
  };
  keep(c, fc);
  keep(d, fd);
  while (b - a > tolerance && r.evaluations < max_evaluations) {
    if (fc <= fd) {  // the minimum lies in [a, d]
      b = d;
      d = c;
      fd = fc;
      c = b - inv_phi * (b - a);
      fc = f({{c}})[0];
      keep(c, fc);
    } else {  // in [c, b]
      a = c;
      c = d;
      fc = fd;
      d = a + inv_phi * (b - a);
      fd = f({{d}})[0];
      keep(d, fd);
    }
    ++r.evaluations;
  }
  r.converged = b - a <= tolerance;
  return r;
}

MinimumResult nelder_mead(const BatchFunction& f, const Point& x0, const Point& step,
                          const NelderMeadOptions& options) {
  const std::size_t n = x0.size();
  std::vector<Point> simplex(n + 1, x0);
  for (std::size_t i = 0; i < n; ++i) simplex[i + 1][i] += step[i];
  std::vector<double> values = f(simplex);
  MinimumResult r;
  r.evaluations = static_cast<int>(n + 1);
  const auto combine = [&](const Point& a, const Point& b, double t) {  // a + t (b - a)
    Point p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = a[i] + t * (b[i] - a[i]);
    return p;
  };
  std::vector<std::size_t> order(n + 1);
  for (;;) {
    // Best first; ties keep the older vertex first (stable), so the search is deterministic.
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t i, std::size_t j) { return values[i] < values[j]; });
    std::vector<Point> sorted_x;
    std::vector<double> sorted_f;
    for (std::size_t i : order) {
      sorted_x.push_back(simplex[i]);
      sorted_f.push_back(values[i]);
    }
    simplex = std::move(sorted_x);
    values = std::move(sorted_f);
    double size = 0.0;
    for (std::size_t k = 1; k <= n; ++k) {
      for (std::size_t i = 0; i < n; ++i) {
        size = std::max(size, std::abs(simplex[k][i] - simplex[0][i]));
      }
    }
    if (size <= options.x_tolerance) {
      r.converged = true;
      break;
    }
    // The next step may take two evaluations (reflection, expansion) or n (a shrink).
    if (r.evaluations + static_cast<int>(std::max<std::size_t>(2, n)) > options.max_evaluations) {
      break;
    }
    Point centroid(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t i = 0; i < n; ++i) centroid[i] += simplex[k][i] / static_cast<double>(n);
    }
    const Point reflected = combine(centroid, simplex[n], -1.0);
    const double fr = f({reflected})[0];
    ++r.evaluations;
    if (fr < values[0]) {
      const Point expanded = combine(centroid, simplex[n], -2.0);
      const double fe = f({expanded})[0];
      ++r.evaluations;
      if (fe < fr) {
        simplex[n] = expanded;
        values[n] = fe;
      } else {
        simplex[n] = reflected;
        values[n] = fr;
      }
      continue;
    }
    if (fr < values[n - 1]) {
      simplex[n] = reflected;
      values[n] = fr;
      continue;
    }
    // Contraction: outside when the reflection beats the worst, else inside.
    const bool outside = fr < values[n];
    const Point contracted = combine(centroid, outside ? reflected : simplex[n], 0.5);
    const double fc = f({contracted})[0];
    ++r.evaluations;
    if (fc < (outside ? fr : values[n])) {
      simplex[n] = contracted;
      values[n] = fc;
      continue;
    }
    // Shrink towards the best.
    std::vector<Point> shrunk;
    for (std::size_t k = 1; k <= n; ++k) shrunk.push_back(combine(simplex[0], simplex[k], 0.5));
    const std::vector<double> fs = f(shrunk);
    r.evaluations += static_cast<int>(n);
    for (std::size_t k = 1; k <= n; ++k) {
      simplex[k] = shrunk[k - 1];
      values[k] = fs[k - 1];
    }
  }
  r.x = simplex[0];
  r.f = values[0];
  return r;
}

}  // namespace wiresim::sweep

// The searches of `wiresim optimize` on functions whose minimum is known in closed form.
#include "sweep/search.h"

#include <cmath>

#include <gtest/gtest.h>

namespace {

using wiresim::sweep::BatchFunction;
using wiresim::sweep::Point;

// A batch function from a plain one, counting the evaluations it made.
BatchFunction batch(double (*f)(const Point&), int* count) {
  return [f, count](const std::vector<Point>& points) {
    std::vector<double> out;
    for (const Point& p : points) {
      ++*count;
      out.push_back(f(p));
    }
    return out;
  };
}

// Rosenbrock's valley: minimum 0 at (1, 1) (its closed form), a curved floor that defeats
// coordinate searches.
double rosenbrock(const Point& x) {
  return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
}

TEST(NelderMead, FindsTheMinimumOfRosenbrocksFunction) {
  int count = 0;
  const auto r =
      wiresim::sweep::nelder_mead(batch(rosenbrock, &count), {-1.2, 1.0}, {0.5, 0.5}, {1e-9, 2000});
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], 1.0, 1e-6);
  EXPECT_NEAR(r.x[1], 1.0, 1e-6);
  EXPECT_LT(r.f, 1e-12);
  EXPECT_EQ(r.evaluations, count);  // every evaluation counted, none hidden
  EXPECT_LE(count, 2000);
}

// A quadratic bowl in four variables with its minimum at (0.1, -0.2, 0.3, 0.7): the largest
// number of variables `optimize` takes.
double bowl(const Point& x) {
  const double c[4] = {0.1, -0.2, 0.3, 0.7};
  double f = 0.0;
  for (int i = 0; i < 4; ++i) f += (i + 1) * (x[i] - c[i]) * (x[i] - c[i]);
  return f + 0.5 * (x[0] - c[0]) * (x[1] - c[1]);
}

TEST(NelderMead, FindsTheMinimumOfAQuadraticInFourVariables) {
  int count = 0;
  const auto r =
      wiresim::sweep::nelder_mead(batch(bowl, &count), Point(4, 0.5), Point(4, 0.25), {1e-7, 3000});
  EXPECT_TRUE(r.converged);
  const double c[4] = {0.1, -0.2, 0.3, 0.7};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.x[i], c[i], 1e-5) << i;
}

// The same answers, the same points: two searches agree exactly.
TEST(NelderMead, IsDeterministic) {
  int a = 0, b = 0;
  const auto r1 =
      wiresim::sweep::nelder_mead(batch(rosenbrock, &a), {0.0, 0.0}, {0.3, 0.3}, {1e-6, 300});
  const auto r2 =
      wiresim::sweep::nelder_mead(batch(rosenbrock, &b), {0.0, 0.0}, {0.3, 0.3}, {1e-6, 300});
  EXPECT_EQ(r1.x, r2.x);
  EXPECT_EQ(a, b);
}

// Points where f is +infinity (outside the box `optimize` searches) are left: the minimum of
// (x - 1.2)^2 + y^2 restricted to x <= 1 lies on the edge, at (1, 0).
double boxed(const Point& x) {
  if (x[0] > 1.0) return INFINITY;
  return std::pow(x[0] - 1.2, 2) + x[1] * x[1];
}

TEST(NelderMead, StaysInsideWhereOutsideIsInfinite) {
  int count = 0;
  const auto r =
      wiresim::sweep::nelder_mead(batch(boxed, &count), {0.5, 0.5}, {0.25, 0.25}, {1e-6, 1000});
  EXPECT_LE(r.x[0], 1.0);
  EXPECT_NEAR(r.x[0], 1.0, 1e-4);
  EXPECT_NEAR(r.x[1], 0.0, 1e-4);
}

double parabola(const Point& x) {
  return (x[0] - 0.3) * (x[0] - 0.3);
}

TEST(GoldenSection, BracketsTheMinimumOfAParabola) {
  int count = 0;
  const auto r = wiresim::sweep::golden_section(batch(parabola, &count), 0.0, 1.0, 1e-6, 100);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], 0.3, 1e-6);
  // The bracket shrinks by 0.618 per evaluation: 2 + ceil(ln(1e-6) / ln(0.618)) = 31.
  EXPECT_EQ(count, 31);
}

TEST(Bisection, FindsTheThresholdOfAPassFailTest) {
  int count = 0;
  const double threshold = 1.23456;
  const auto passes = [&](const std::vector<double>& xs) {
    std::vector<bool> out;
    for (double x : xs) {
      ++count;
      out.push_back(x >= threshold);
    }
    return out;
  };
  const auto r = wiresim::sweep::bisect_pass_fail(passes, 1.0, 2.0, 1e-3, 40);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.best, threshold);
  EXPECT_LT(r.below, threshold);
  EXPECT_LE(r.best - threshold, 1e-3);
  // The two ends, then ceil(log2(1 / 1e-3)) = 10 halvings.
  EXPECT_EQ(count, 12);
  EXPECT_EQ(r.evaluations, 12);
  // Nothing passes: found is false after the two ends; everything passes: lo.
  count = 0;
  EXPECT_FALSE(wiresim::sweep::bisect_pass_fail(passes, 0.0, 1.0, 1e-3, 40).found);
  EXPECT_EQ(count, 2);
  const auto all = wiresim::sweep::bisect_pass_fail(passes, 1.5, 2.0, 1e-3, 40);
  EXPECT_TRUE(all.found);
  EXPECT_EQ(all.best, 1.5);
}

}  // namespace

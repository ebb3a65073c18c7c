#pragma once
// Inverting a smooth rising function y(x) on a bracket (model.md §13: the twin-cylinder axle's
// hub angle from its coordinate, the steering wheel's map from the metered oil): a cubic Hermite
// table of the inverse gives the start, and Newton's method, kept inside a shrinking bracket by
// bisection, polishes it to round-off.
#include <cmath>
#include <limits>
#include <vector>

namespace dutycycle {

/// x with y(x) = target on [lo, hi], y rising; `evaluate(x, y, dy_dx)` gives y and its slope.
/// Stops when a step is below a few ulps of `scale` (the bracket's size).
template <class Evaluate>
double solve_rising(Evaluate&& evaluate, double target, double lo, double hi, double guess, double scale) {
  double x = guess < lo ? lo : (guess > hi ? hi : guess);
  for (int i = 0; i < 100; ++i) {
    double y = 0.0, slope = 0.0;
    evaluate(x, y, slope);
    const double f = y - target;
    if (f == 0.0) return x;
    (f < 0 ? lo : hi) = x;
    double next = x - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 4 * std::numeric_limits<double>::epsilon() * scale) return next;
    x = next;
  }
  return x;
}

/// A cubic Hermite interpolant through (x_k, y_k) with slopes s_k, x strictly rising; outside
/// [x_0, x_n] it continues the end segments' cubics.
class HermiteTable {
 public:
  HermiteTable() = default;
  HermiteTable(std::vector<double> x, std::vector<double> y, std::vector<double> slope);
  double operator()(double x) const;
  bool empty() const { return x_.empty(); }

 private:
  std::vector<double> x_, y_, slope_;
};

}  // namespace dutycycle

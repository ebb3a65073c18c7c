#pragma once
// The rigid tread's depth below the undisturbed surface (model.md §14): a cylinder of radius r
// whose lowest point is s deep reaches z_t(x) = s − (r − √(r² − x²)) at x along the heading.
#include <cmath>

namespace dutycycle {

/// r − √(r² − x²), the tread's rise above its lowest point at x (|x| ≤ r), written as
/// x²/(r + √(r² − x²)) so that it keeps its relative precision at small x.
inline double tread_rise_m(double radius_m, double x_m) {
  const double square = radius_m * radius_m - x_m * x_m;  // (a ternary: std::fmax is a call to libm)
  const double root = std::sqrt(square > 0.0 ? square : 0.0);
  return x_m * x_m / (radius_m + root);
}

/// z_t = s − rise: positive where the tread is below the undisturbed surface.
inline double tread_depth_m(double sinkage_m, double rise_m) { return sinkage_m - rise_m; }

/// Half the length along the heading over which a tread s deep is below the surface,
/// √(2rs − s²) (r sin θ for s = r(1 − cos θ)); r for s ≥ r.
inline double tread_half_length_m(double radius_m, double sinkage_m) {
  if (!(sinkage_m > 0.0)) return 0.0;
  if (sinkage_m >= radius_m) return radius_m;
  return std::sqrt(sinkage_m * (2.0 * radius_m - sinkage_m));
}

}  // namespace dutycycle

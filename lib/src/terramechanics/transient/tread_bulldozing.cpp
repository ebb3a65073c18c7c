#include "dutycycle/terramechanics/transient/tread_bulldozing.hpp"

#include <algorithm>
#include <cmath>

#include "dutycycle/terramechanics/transient/tread_depth.hpp"

namespace dutycycle {

TreadBulldozing make_tread_bulldozing(const Soil& soil, double radius_m) {
  return {hegedus_coefficients(soil.friction_angle_rad), soil.cohesion_Pa, soil.unit_weight_N_per_m3,
          radius_m};
}

void tread_bulldozing_columns(const TreadBulldozing& b, double s, const std::vector<double>& faces,
                              std::vector<double>& columns) {
  const double r = b.radius_m, a = s - r, edge = tread_half_length_m(r, s);
  // Antiderivatives of x·z_t and x·z_t² with z_t = a + √(r² − x²).
  const auto P = [&](double x) {
    const double w = r * r - x * x, w32 = w * std::sqrt(std::max(w, 0.0));
    return a * x * x / 2.0 - w32 / 3.0;
  };
  const auto Q = [&](double x) {
    const double w = r * r - x * x, w32 = w * std::sqrt(std::max(w, 0.0));
    return (a * a + r * r) * x * x / 2.0 - 2.0 * a * w32 / 3.0 - x * x * x * x / 4.0;
  };
  for (std::size_t i = 0; i + 1 < faces.size(); ++i) {
    const double lo = std::max(faces[i], -edge), hi = std::min(faces[i + 1], edge);
    if (!(hi > lo)) {
      columns[i] = 0.0;
      continue;
    }
    const double Z1 = P(hi) - P(lo), Z2 = Q(hi) - Q(lo);
    columns[i] = b.hegedus.D1 * (b.cohesion_Pa * Z1 + b.hegedus.D2 * b.unit_weight_N_per_m3 * Z2 / 2.0);
  }
}

}  // namespace dutycycle

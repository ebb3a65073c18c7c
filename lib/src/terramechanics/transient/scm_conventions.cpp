#include "dutycycle/terramechanics/transient/scm_conventions.hpp"

#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/rolling_arc.hpp"

namespace dutycycle {

double loaded_patch_effective_width(const TreadLattice& t, const std::vector<double>& stress) {
  const int intervals = t.nodes - 1;
  const auto loaded = [&](int row, int j) {
    return row >= 0 && row < t.rows && j >= 0 && j < intervals &&
           stress[std::size_t(row) * intervals + j] > 0.0;
  };
  double area = 0.0, perimeter = 0.0;
  for (int row = 0; row < t.rows; ++row)
    for (int j = 0; j < intervals; ++j) {
      if (!loaded(row, j)) continue;
      area += t.spacing_m * t.row_width_m;
      perimeter += t.row_width_m * ((loaded(row, j - 1) ? 0 : 1) + (loaded(row, j + 1) ? 0 : 1));
      perimeter += t.spacing_m * ((loaded(row - 1, j) ? 0 : 1) + (loaded(row + 1, j) ? 0 : 1));
    }
  return perimeter > 0.0 ? 2.0 * area / perimeter : 0.0;
}

ContactSolution scm_start_contact(const Soil& soil, const Tyre& tyre, double W, const std::string& where) {
  const double r = tyre.radius_m, b = tyre.width_m, n = soil.n;
  const auto modulus_C = [&](double theta) {
    const double L = 2.0 * r * std::sin(theta);
    return scm_modulus(soil.k_c, soil.k_phi, L * b / (L + b)) * std::pow(r, n);
  };
  // θs for a given C from the symmetric pit's Eq. 3.9.
  const auto theta_for = [&](double C) {
    const std::optional<double> theta = load_balance_angle(C, n, b, r, W, 2.0);
    if (!theta)
      throw_data(
          fmt::format("{}wheel load {} N: the soil \"{}\" cannot carry it at a contact angle of 90 "
                      "degrees with SCM's k_c/b_eff (scm conventions, model.md §14)",
                      message_prefix(where), W, soil.id));
    return *theta;
  };
  // The fixed point: a longer pit is wider in b_eff, k smaller, the pit deeper; a contraction.
  double theta = theta_for(scm_modulus(soil.k_c, soil.k_phi, b / 2.0) * std::pow(r, n));
  bool converged = false;
  for (int iteration = 0; iteration < 200 && !converged; ++iteration) {
    const double next = theta_for(modulus_C(theta));
    converged = std::abs(next - theta) <= 1e-13 * theta;
    theta = next;
  }
  if (!converged)
    throw_data(fmt::format("{}the scm conventions' start (k_c/b_eff of the pit) does not settle for \"{}\"",
                           message_prefix(where), soil.id));
  ContactSolution s;
  s.wheel_load_N = W;
  s.theta_s_rad = theta;
  s.exponent_n = n;
  s.pressure_coefficient_Pa = modulus_C(theta);
  const double h = std::sin(theta / 2.0);
  s.sinkage_m = 2.0 * r * h * h;
  s.contact_length_m = 2.0 * r * std::sin(theta);
  s.peak_pressure_Pa = s.pressure_coefficient_Pa * std::pow(s.sinkage_m / r, n);
  return s;
}

double vertical_stress_axle_moment(const TreadLattice& t, const std::vector<double>& stress) {
  const int intervals = t.nodes - 1;
  double moment = 0.0;
  for (int row = 0; row < t.rows; ++row) {
    const double* sigma = &stress[std::size_t(row) * intervals];
    // ∫σ̄ x dx over an interval = σ̄·δ·x_mid, exact for the interval's constant mean stress.
    for (int j = 0; j < intervals; ++j) moment += sigma[j] * 0.5 * (t.x[j] + t.x[j + 1]);
  }
  return moment * t.spacing_m * t.row_width_m;
}

}  // namespace dutycycle

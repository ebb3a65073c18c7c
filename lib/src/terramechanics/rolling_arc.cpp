#include "dutycycle/terramechanics/rolling_arc.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

#include <fmt/format.h>
#include <boost/math/tools/roots.hpp>

#include "dutycycle/core/error.hpp"

namespace dutycycle {

std::optional<double> load_balance_angle(double C, double n, double b, double r, double W, double sides) {
  const auto carried = [&](double theta) { return sides * b * r * C * load_integral(theta, n); };
  constexpr double half_pi = std::numbers::pi / 2.0;
  const double capacity = carried(half_pi);
  if (!(W <= capacity)) return std::nullopt;
  // carried() rises monotonically from 0 at θ = 0: TOMS 748 on (0, π/2].
  std::uintmax_t iterations = 200;
  const auto root = boost::math::tools::toms748_solve(
      [&](double theta) { return carried(theta) - W; }, 0.0, half_pi, -W, capacity - W,
      boost::math::tools::eps_tolerance<double>(52), iterations);
  return 0.5 * (root.first + root.second);
}

RollingArc solve_rolling_arc(const Soil& soil, const Tyre& tyre, double W, const std::string& where) {
  const std::string prefix = message_prefix(where);
  if (soil.rigid)
    throw_data(fmt::format("{}the rigid surface \"{}\" has no rolling arc: a tyre on it leaves no rut",
                           prefix, soil.id));
  if (!(std::isfinite(W) && W > 0))
    throw_data(fmt::format("{}wheel load {} N: expected a positive, finite load", prefix, W));
  const double b = tyre.width_m, r = tyre.radius_m, n = soil.n;
  const double C = (soil.k_c / b + soil.k_phi) * std::pow(r, n);  // Eq. 3.11
  const std::optional<double> theta_f = load_balance_angle(C, n, b, r, W, 1.0);
  if (!theta_f) {
    const double capacity = b * r * C * load_integral(std::numbers::pi / 2.0, n);
    throw_data(
        fmt::format("{}wheel load {} N exceeds the {:.1f} N that \"{}\" carries on a rolling arc of "
                    "90 degrees: a rolling wheel would sink past its axle (expected W <= {:.1f} N)",
                    prefix, W, capacity, soil.id, capacity));
  }
  RollingArc arc;
  arc.theta_f_rad = *theta_f;
  const double half = std::sin(arc.theta_f_rad / 2.0);
  arc.sinkage_m = 2.0 * r * half * half;  // r(1 − cos θ_f) without cancellation
  arc.arc_length_m = r * std::sin(arc.theta_f_rad);
  arc.pressure_coefficient_Pa = C;
  arc.exponent_n = n;
  return arc;
}

ContactSolution rolling_arc_pressure(const RollingArc& arc, double W) {
  ContactSolution s;
  s.wheel_load_N = W;
  s.theta_s_rad = arc.theta_f_rad;
  s.sinkage_m = arc.sinkage_m;
  s.contact_length_m = arc.arc_length_m;
  s.pressure_coefficient_Pa = arc.pressure_coefficient_Pa;
  s.exponent_n = arc.exponent_n;
  s.peak_pressure_Pa = contact_pressure_Pa(s, 0.0);
  return s;
}

}  // namespace dutycycle

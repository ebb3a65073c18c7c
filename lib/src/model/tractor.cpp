#include "dutycycle/model/tractor.hpp"

#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"

namespace dutycycle {

std::string tyre_pressure_problem(const std::string& key, double value) {
  const double max =
      key == "carcass_stiffness_pressure_Pa" ? max_carcass_stiffness_pressure_Pa : max_inflation_pressure_Pa;
  if (std::isfinite(value) && value > 0 && value <= max) return "";
  return fmt::format("expected a pressure in (0, {:g}] Pa, i.e. above 0 and at most {:g} bar", max,
                     units::Pa_to_bar(max));
}

void check_tyre_pressure(const std::string& key, double value, const std::string& where) {
  const std::string problem = tyre_pressure_problem(key, value);
  if (!problem.empty()) throw_data(fmt::format("{}: {} = {}: {}", where, key, value, problem));
}

void check_tractor(const Tractor& t, const std::string& where) {
  const double b = t.tyre.width_m, r = t.tyre.radius_m;
  if (!(b > 0 && r > 0 && b < 2 * r))
    throw_data(
        fmt::format("{}: /tyre: width_m = {} and radius_m = {}: expected 0 < b < 2r (the "
                    "minimal imprint asin(b/2r) needs a tyre narrower than its diameter)",
                    where, b, r));
  if (t.tyre.inflation_pressure_Pa)
    check_tyre_pressure("inflation_pressure_Pa", *t.tyre.inflation_pressure_Pa, where + ": /tyre");
  if (t.tyre.carcass_stiffness_pressure_Pa)
    check_tyre_pressure("carcass_stiffness_pressure_Pa", *t.tyre.carcass_stiffness_pressure_Pa,
                        where + ": /tyre");
  if (!(t.front_axle_load_N > 0 && std::isfinite(t.front_axle_load_N)))
    throw_data(fmt::format("{}: /front_axle_load_N = {}: expected a positive load in N", where,
                           t.front_axle_load_N));
  const double delta_deg = units::rad_to_deg(t.kingpin_angle_rad);
  if (!(delta_deg >= 0 && delta_deg < 30))
    throw_data(
        fmt::format("{}: /kingpin_angle_deg = {}: expected 0 <= delta < 30 degrees", where, delta_deg));
  // The vehicle of model.md §10: a track wider than the tyre (the two contacts cannot overlap).
  if (t.front_track_m && !(std::isfinite(*t.front_track_m) && *t.front_track_m > b && *t.front_track_m <= 10))
    throw_data(
        fmt::format("{}: /front_track_m = {}: expected a track in (b, 10] m, wider than the tyre "
                    "(b = {} m)",
                    where, *t.front_track_m, b));
  if (t.wheelbase_m && !(*t.wheelbase_m > 0 && std::isfinite(*t.wheelbase_m)))
    throw_data(fmt::format("{}: /wheelbase_m = {}: expected a positive length in m", where, *t.wheelbase_m));
  if (t.linkage_type == LinkageType::single_cylinder)
    return check_single_cylinder_linkage(*t.single_cylinder, where);
  if (t.linkage_type == LinkageType::twin_cylinder)
    return check_twin_cylinder_linkage(*t.twin_cylinder, where);
  // Straight ahead the tie rod must close the triangle OAB (Eq. 3.3): l > |h − a sin α0|,
  // strictly, or the linkage sits at its toggle point and cannot transmit force.
  const SteeringLinkage& k = t.linkage;
  const double reach =
      k.tie_rod_length_m -
      std::abs(k.cylinder_axis_offset_m - k.crank_length_m * std::sin(k.straight_ahead_crank_angle_rad));
  if (!(reach > 0))
    throw_data(fmt::format(
        "{}: /steering_linkage: tie_rod_length_m = {} cannot reach the cylinder axis straight "
        "ahead (needs l > |h - a sin(alpha0)| = {} m)",
        where, k.tie_rod_length_m,
        std::abs(k.cylinder_axis_offset_m - k.crank_length_m * std::sin(k.straight_ahead_crank_angle_rad))));
}

}  // namespace dutycycle

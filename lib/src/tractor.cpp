#include "dutycycle/tractor.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "dutycycle/error.hpp"

namespace dutycycle {
namespace {
constexpr double deg = std::numbers::pi / 180.0;
}

Tractor tractor_from_catalog(const JsonDocument& document) {
  validate_json(document.value, "tractor.schema.json", document.source);
  const nlohmann::json& v = document.value;
  Tractor t;
  t.id = v.at("id").get<std::string>();
  t.name = v.at("name").get<std::string>();
  t.front_axle_load_N = v.at("front_axle_load_N").get<double>();
  t.tyre.width_m = v.at("tyre").at("width_m").get<double>();
  t.tyre.radius_m = v.at("tyre").at("radius_m").get<double>();
  t.kingpin_offset_m = v.at("kingpin_offset_m").get<double>();
  t.kingpin_angle_rad = v.at("kingpin_angle_deg").get<double>() * deg;
  const nlohmann::json& linkage = v.at("steering_linkage");
  t.linkage.crank_length_m = linkage.at("crank_length_m").get<double>();
  t.linkage.tie_rod_length_m = linkage.at("tie_rod_length_m").get<double>();
  t.linkage.cylinder_axis_offset_m = linkage.at("cylinder_axis_offset_m").get<double>();
  t.linkage.straight_ahead_crank_angle_rad =
      linkage.at("straight_ahead_crank_angle_deg").get<double>() * deg;
  t.linkage.representative = linkage.at("representative").get<bool>();
  check_tractor(t, document.source);
  return t;
}

Tractor load_tractor(const std::string& path) {
  return tractor_from_catalog(read_json_document(path));
}

void check_tractor(const Tractor& t, const std::string& where) {
  const double b = t.tyre.width_m, r = t.tyre.radius_m;
  if (!(b > 0 && r > 0 && b < 2 * r))
    throw_data(fmt::format("{}: /tyre: width_m = {} and radius_m = {}: expected 0 < b < 2r (the "
                           "minimal imprint asin(b/2r) needs a tyre narrower than its diameter)",
                           where, b, r));
  if (!(t.front_axle_load_N > 0 && std::isfinite(t.front_axle_load_N)))
    throw_data(fmt::format("{}: /front_axle_load_N = {}: expected a positive load in N", where,
                           t.front_axle_load_N));
  const double delta_deg = t.kingpin_angle_rad / deg;
  if (!(delta_deg >= 0 && delta_deg < 30))
    throw_data(fmt::format("{}: /kingpin_angle_deg = {}: expected 0 <= delta < 30 degrees", where,
                           delta_deg));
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
        std::abs(k.cylinder_axis_offset_m -
                 k.crank_length_m * std::sin(k.straight_ahead_crank_angle_rad))));
}

}  // namespace dutycycle

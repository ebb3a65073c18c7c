#include "dutycycle/soil.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "dutycycle/error.hpp"

namespace dutycycle {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

bool is_soil_parameter(const std::string& key) {
  for (const char* k : soil_parameter_keys)
    if (key == k && key != "friction_coefficient") return true;
  return false;
}

/// A rigid surface given soil parameters, or a soil missing them, gets a message that says
/// which key and why, before the schema's more general if/then/else message.
void check_surface_keys(const nlohmann::json& value, const std::string& source) {
  if (!value.is_object() || !value.contains("surface") || !value["surface"].is_string()) return;
  const bool rigid = value["surface"] == "rigid";
  for (const char* key : soil_parameter_keys) {
    if (!is_soil_parameter(key)) continue;
    if (rigid && value.contains(key))
      throw_data(fmt::format(
          "{}: /{}: a rigid surface has no soil parameters (remove \"{}\"; a rigid surface uses "
          "friction_coefficient and rolling_resistance_coefficient only)",
          source, key, key));
    if (!rigid && !value.contains(key))
      throw_data(fmt::format("{}: /{}: missing; a deformable soil needs n, k_c, k_phi, "
                             "cohesion_Pa, friction_angle_deg and unit_weight_N_per_m3",
                             source, key));
  }
  if (!rigid && value.contains("rolling_resistance_coefficient"))
    throw_data(fmt::format("{}: /rolling_resistance_coefficient: only a rigid surface has one "
                           "(a soil's rolling resistance follows from its sinkage)",
                           source));
}

void require(bool ok, const std::string& where, const std::string& key, double value,
             const char* expected) {
  if (!ok) throw_data(fmt::format("{}: {} = {}: expected {}", where, key, value, expected));
}

}  // namespace

Soil soil_from_catalog(const JsonDocument& document) {
  check_surface_keys(document.value, document.source);
  validate_json(document.value, "soil.schema.json", document.source);
  const nlohmann::json& v = document.value;
  Soil soil;
  soil.id = v.at("id").get<std::string>();
  soil.name = v.at("name").get<std::string>();
  soil.rigid = v.at("surface") == "rigid";
  soil.friction_coefficient = v.at("friction_coefficient").get<double>();
  if (soil.rigid) {
    soil.rolling_resistance_coefficient = v.at("rolling_resistance_coefficient").get<double>();
  } else {
    soil.n = v.at("n").get<double>();
    soil.k_c = v.at("k_c").get<double>();
    soil.k_phi = v.at("k_phi").get<double>();
    soil.cohesion_Pa = v.at("cohesion_Pa").get<double>();
    soil.friction_angle_rad = v.at("friction_angle_deg").get<double>() * deg;
    soil.unit_weight_N_per_m3 = v.at("unit_weight_N_per_m3").get<double>();
  }
  check_soil(soil, document.source);
  return soil;
}

Soil load_soil(const std::string& path) { return soil_from_catalog(read_json_document(path)); }

void set_soil_parameter(Soil& soil, const std::string& key, double value) {
  if (key == "friction_coefficient") {
    soil.friction_coefficient = value;
    return;
  }
  if (soil.rigid && is_soil_parameter(key))
    throw_data(fmt::format("column {}: the rigid surface \"{}\" has no soil parameters", key,
                           soil.id));
  if (key == "n") soil.n = value;
  else if (key == "k_c") soil.k_c = value;
  else if (key == "k_phi") soil.k_phi = value;
  else if (key == "cohesion_Pa") soil.cohesion_Pa = value;
  else if (key == "friction_angle_deg") soil.friction_angle_rad = value * deg;
  else if (key == "unit_weight_N_per_m3") soil.unit_weight_N_per_m3 = value;
  else throw_data(fmt::format("unknown soil parameter \"{}\"", key));
}

void check_soil(const Soil& soil, const std::string& where) {
  const auto finite = [](double x) { return std::isfinite(x); };
  require(finite(soil.friction_coefficient) && soil.friction_coefficient >= 0 &&
              soil.friction_coefficient <= 2,
          where, "friction_coefficient", soil.friction_coefficient, "a number in [0, 2]");
  if (soil.rigid) {
    require(finite(soil.rolling_resistance_coefficient) &&
                soil.rolling_resistance_coefficient >= 0 &&
                soil.rolling_resistance_coefficient <= 0.5,
            where, "rolling_resistance_coefficient", soil.rolling_resistance_coefficient,
            "a number in [0, 0.5]");
    return;
  }
  require(finite(soil.n) && soil.n >= 0 && soil.n <= 2, where, "n", soil.n,
          "a sinkage exponent in [0, 2]");
  require(finite(soil.k_c) && soil.k_c >= 0, where, "k_c", soil.k_c, "k_c >= 0 (N/m^(n+1))");
  require(finite(soil.k_phi) && soil.k_phi >= 0, where, "k_phi", soil.k_phi,
          "k_phi >= 0 (N/m^(n+2))");
  if (soil.k_c == 0 && soil.k_phi == 0)
    throw_data(fmt::format("{}: k_c = k_phi = 0: such a soil carries no load (expected at least "
                           "one positive Bekker modulus)",
                           where));
  require(finite(soil.cohesion_Pa) && soil.cohesion_Pa >= 0, where, "cohesion_Pa",
          soil.cohesion_Pa, "cohesion >= 0 Pa");
  const double phi_deg = soil.friction_angle_rad / deg;
  require(finite(phi_deg) && phi_deg >= 0 && phi_deg < 60, where, "friction_angle_deg", phi_deg,
          "an internal friction angle in [0, 60) degrees");
  require(finite(soil.unit_weight_N_per_m3) && soil.unit_weight_N_per_m3 >= 0, where,
          "unit_weight_N_per_m3", soil.unit_weight_N_per_m3, "a unit weight >= 0 N/m^3");
}

}  // namespace dutycycle

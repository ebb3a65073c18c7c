#include "dutycycle/model/soil.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"

namespace dutycycle {
namespace {

void require(bool ok, const std::string& where, const std::string& key, double value, const char* expected) {
  if (!ok) throw_data(fmt::format("{}: {} = {}: expected {}", where, key, value, expected));
}

}  // namespace

bool is_deformable_soil_parameter(const std::string& key) {
  for (const char* k : soil_parameter_keys)
    if (key == k && key != "friction_coefficient") return true;
  return false;
}

void set_soil_parameter(Soil& soil, const std::string& key, double value) {
  if (key == "friction_coefficient") {
    soil.friction_coefficient = value;
    return;
  }
  if (soil.rigid && is_deformable_soil_parameter(key))
    throw_data(fmt::format("column {}: the rigid surface \"{}\" has no soil parameters", key, soil.id));
  if (key == "n")
    soil.n = value;
  else if (key == "k_c")
    soil.k_c = value;
  else if (key == "k_phi")
    soil.k_phi = value;
  else if (key == "cohesion_Pa")
    soil.cohesion_Pa = value;
  else if (key == "friction_angle_deg")
    soil.friction_angle_rad = units::deg_to_rad(value);
  else if (key == "unit_weight_N_per_m3")
    soil.unit_weight_N_per_m3 = value;
  else
    throw_data(fmt::format("unknown soil parameter \"{}\"", key));
}

void check_soil(const Soil& soil, const std::string& where) {
  const auto finite = [](double x) { return std::isfinite(x); };
  if (soil.shear_deformation_modulus_m) {
    const double K = *soil.shear_deformation_modulus_m;
    require(finite(K) && K > 0 && K <= max_shear_deformation_modulus_m, where, "shear_deformation_modulus_m",
            K, "a shear-deformation modulus K_s in (0, 1] m (millimetres to centimetres for real soils)");
  }
  if (soil.elastic_unloading_modulus_Pa_per_m) {
    const double K = *soil.elastic_unloading_modulus_Pa_per_m;
    // A rigid surface does not sink: there is nothing to unload (the reader names the key first).
    if (soil.rigid)
      throw_data(
          fmt::format("{}: elastic_unloading_modulus_Pa_per_m = {}: a rigid surface does not sink, so it "
                      "has no elastic unloading modulus (remove the key)",
                      where, K));
    require(finite(K) && K >= min_elastic_unloading_modulus_Pa_per_m &&
                K <= max_elastic_unloading_modulus_Pa_per_m,
            where, "elastic_unloading_modulus_Pa_per_m", K,
            "an elastic unloading modulus K_e in [1e5, 1e15] Pa/m (below, 100 kPa would rebound a metre; "
            "Chrono SCM's examples use 4e7 to 4e8)");
  }
  require(
      finite(soil.friction_coefficient) && soil.friction_coefficient >= 0 && soil.friction_coefficient <= 2,
      where, "friction_coefficient", soil.friction_coefficient, "a number in [0, 2]");
  if (soil.rigid) {
    require(finite(soil.rolling_resistance_coefficient) && soil.rolling_resistance_coefficient >= 0 &&
                soil.rolling_resistance_coefficient <= 0.5,
            where, "rolling_resistance_coefficient", soil.rolling_resistance_coefficient,
            "a number in [0, 0.5]");
    return;
  }
  require(finite(soil.n) && soil.n >= 0 && soil.n <= 2, where, "n", soil.n, "a sinkage exponent in [0, 2]");
  require(finite(soil.k_c) && soil.k_c >= 0, where, "k_c", soil.k_c, "k_c >= 0 (N/m^(n+1))");
  require(finite(soil.k_phi) && soil.k_phi >= 0, where, "k_phi", soil.k_phi, "k_phi >= 0 (N/m^(n+2))");
  if (soil.k_c == 0 && soil.k_phi == 0)
    throw_data(
        fmt::format("{}: k_c = k_phi = 0: such a soil carries no load (expected at least "
                    "one positive Bekker modulus)",
                    where));
  require(finite(soil.cohesion_Pa) && soil.cohesion_Pa >= 0, where, "cohesion_Pa", soil.cohesion_Pa,
          "cohesion >= 0 Pa");
  const double phi_deg = units::rad_to_deg(soil.friction_angle_rad);
  require(finite(phi_deg) && phi_deg >= 0 && phi_deg < 60, where, "friction_angle_deg", phi_deg,
          "an internal friction angle in [0, 60) degrees");
  require(finite(soil.unit_weight_N_per_m3) && soil.unit_weight_N_per_m3 >= 0, where, "unit_weight_N_per_m3",
          soil.unit_weight_N_per_m3, "a unit weight >= 0 N/m^3");
}

}  // namespace dutycycle

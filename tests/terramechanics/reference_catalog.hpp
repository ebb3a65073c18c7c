#pragma once
// The reference model's own catalog reader: the catalog JSON parsed with nlohmann::json straight
// from the file, and its own conversion to SI in long double (degrees → radians; the annulus
// π/4·(D² − d²) from bore and rod). Nothing of the library's loader, schema or units is used,
// so a slip in the library's reading (a key, a unit, a factor) shows up as a disagreement with
// the reference instead of being shared by it. The keys are those of schemas/*.schema.json;
// model.md §1 says which values a catalog stores in SI and which in degrees.
#include <cstdint>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "terramechanics/reference_model.hpp"

namespace dutycycle_ref {

/// A tractor's front axle as the reference needs it.
struct CatalogTractor {
  Wheel wheel;
  ld front_axle_load_N = 0;
};

/// The bench: the cylinders' annuli, the steering unit, the pressure limit.
struct CatalogBench {
  ld steering_annulus_m2 = 0, load_annulus_m2 = 0;
  ld stroke_m = 0;
  ld displacement_m3_per_rev = 0;
  ld pressure_limit_Pa = 0;
};

/// JSON whose numbers parse straight into long double (the catalog's decimals, not their
/// nearest doubles).
using Json = nlohmann::basic_json<std::map, std::vector, std::string, bool, std::int64_t, std::uint64_t, ld>;

inline Json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("reference: cannot open " + path);
  return Json::parse(in);
}

/// Degrees to radians in long double (the catalogs store angles in degrees, model.md §1).
inline ld radians(const Json& degrees) { return degrees.get<ld>() * pi / 180; }

inline Soil soil_from_json(const Json& j) {
  Soil s;
  s.rigid = j.at("surface").get<std::string>() == "rigid";
  s.mu = j.at("friction_coefficient").get<ld>();
  if (s.rigid) {
    s.f_r = j.at("rolling_resistance_coefficient").get<ld>();
    return s;
  }
  s.n = j.at("n").get<ld>();
  s.k_c = j.at("k_c").get<ld>();      // N/m^(n+1), stored in SI
  s.k_phi = j.at("k_phi").get<ld>();  // N/m^(n+2)
  s.c = j.at("cohesion_Pa").get<ld>();
  s.phi = radians(j.at("friction_angle_deg"));
  s.rho = j.at("unit_weight_N_per_m3").get<ld>();  // a unit weight, used without g
  return s;
}

inline CatalogTractor tractor_from_json(const Json& j) {
  CatalogTractor t;
  t.wheel.b = j.at("tyre").at("width_m").get<ld>();
  t.wheel.r = j.at("tyre").at("radius_m").get<ld>();
  t.wheel.e = j.at("kingpin_offset_m").get<ld>();
  t.wheel.delta = radians(j.at("kingpin_angle_deg"));
  t.front_axle_load_N = j.at("front_axle_load_N").get<ld>();
  return t;
}

inline ld annulus_m2(const Json& cylinder) {
  const ld D = cylinder.at("bore_m").get<ld>(), d = cylinder.at("rod_m").get<ld>();
  return pi / 4 * (D * D - d * d);
}

inline CatalogBench bench_from_json(const Json& j) {
  CatalogBench b;
  b.steering_annulus_m2 = annulus_m2(j.at("steering_cylinder"));
  b.load_annulus_m2 = annulus_m2(j.at("load_cylinder"));
  b.stroke_m = j.at("steering_cylinder").at("stroke_m").get<ld>();
  b.displacement_m3_per_rev = j.at("steering_unit").at("displacement_m3_per_rev").get<ld>();
  b.pressure_limit_Pa = j.at("pressure_limit_Pa").get<ld>();
  return b;
}

inline Soil read_soil(const std::string& path) { return soil_from_json(read_json_file(path)); }
inline CatalogTractor read_tractor(const std::string& path) {
  return tractor_from_json(read_json_file(path));
}
inline CatalogBench read_bench(const std::string& path) { return bench_from_json(read_json_file(path)); }

}  // namespace dutycycle_ref

#include "dutycycle/bench.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "dutycycle/error.hpp"

namespace dutycycle {
namespace {

HydraulicCylinder cylinder_from_json(const nlohmann::json& v) {
  HydraulicCylinder c;
  c.model = v.at("model").get<std::string>();
  c.bore_m = v.at("bore_m").get<double>();
  c.rod_m = v.at("rod_m").get<double>();
  c.stroke_m = v.at("stroke_m").get<double>();
  c.through_rod = v.at("through_rod").get<bool>();
  return c;
}

void check_cylinder(const HydraulicCylinder& c, const std::string& where, const char* key) {
  if (!(c.rod_m < c.bore_m))
    throw_data(fmt::format("{}: /{}: rod_m = {} and bore_m = {}: expected a rod thinner than the "
                           "bore",
                           where, key, c.rod_m, c.bore_m));
}

}  // namespace

double HydraulicCylinder::annulus_area_m2() const {
  return std::numbers::pi / 4.0 * (bore_m * bore_m - rod_m * rod_m);
}

Bench bench_from_catalog(const JsonDocument& document) {
  validate_json(document.value, "bench.schema.json", document.source);
  const nlohmann::json& v = document.value;
  Bench b;
  b.id = v.at("id").get<std::string>();
  b.name = v.at("name").get<std::string>();
  b.steering_unit_model = v.at("steering_unit").at("model").get<std::string>();
  b.steering_unit_displacement_m3_per_rev =
      v.at("steering_unit").at("displacement_m3_per_rev").get<double>();
  b.steering_cylinder = cylinder_from_json(v.at("steering_cylinder"));
  b.load_cylinder = cylinder_from_json(v.at("load_cylinder"));
  b.valve_A = {v.at("valves").at("A").at("model").get<std::string>(), "+u"};
  b.valve_B = {v.at("valves").at("B").at("model").get<std::string>(), "-u"};
  b.pressure_limit_Pa = v.at("pressure_limit_Pa").get<double>();
  check_bench(b, document.source);
  return b;
}

Bench load_bench(const std::string& path) {
  return bench_from_catalog(read_json_document(path));
}

void check_bench(const Bench& b, const std::string& where) {
  check_cylinder(b.steering_cylinder, where, "steering_cylinder");
  check_cylinder(b.load_cylinder, where, "load_cylinder");
}

}  // namespace dutycycle

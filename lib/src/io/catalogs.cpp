#include "dutycycle/io/catalogs.hpp"

#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"

namespace dutycycle {
namespace {

/// A rigid surface given soil parameters, or a soil missing them, gets a message that says
/// which key and why, before the schema's more general if/then/else message.
void check_surface_keys(const nlohmann::json& value, const std::string& source) {
  if (!value.is_object() || !value.contains("surface") || !value["surface"].is_string()) return;
  const bool rigid = value["surface"] == "rigid";
  for (const char* key : soil_parameter_keys) {
    if (!is_deformable_soil_parameter(key)) continue;
    if (rigid && value.contains(key))
      throw_data(
          fmt::format("{}: /{}: a rigid surface has no soil parameters (remove \"{}\"; a rigid surface uses "
                      "friction_coefficient and rolling_resistance_coefficient only)",
                      source, key, key));
    if (!rigid && !value.contains(key))
      throw_data(
          fmt::format("{}: /{}: missing; a deformable soil needs n, k_c, k_phi, "
                      "cohesion_Pa, friction_angle_deg and unit_weight_N_per_m3",
                      source, key));
  }
  // K_e is a soil's: a surface that does not sink has nothing to unload (model.md §14).
  for (const char* key :
       {"elastic_unloading_modulus_Pa_per_m", "elastic_unloading_representative", "elastic_unloading_source"})
    if (rigid && value.contains(key))
      throw_data(
          fmt::format("{}: /{}: a rigid surface does not sink, so it has no elastic unloading modulus K_e "
                      "(remove \"{}\"; share/doc/model.md section 14)",
                      source, key, key));
  if (!rigid && value.contains("rolling_resistance_coefficient"))
    throw_data(
        fmt::format("{}: /rolling_resistance_coefficient: only a rigid surface has one "
                    "(a soil's rolling resistance follows from its sinkage)",
                    source));
}

HydraulicCylinder cylinder_from_json(const nlohmann::json& v) {
  HydraulicCylinder c;
  c.model = v.at("model").get<std::string>();
  c.bore_m = v.at("bore_m").get<double>();
  c.rod_m = v.at("rod_m").get<double>();
  c.stroke_m = v.at("stroke_m").get<double>();
  c.through_rod = v.at("through_rod").get<bool>();
  return c;
}

PlanPoint point_from_json(const nlohmann::json& v) { return {v.at(0).get<double>(), v.at(1).get<double>()}; }

SteeringTrapezoid trapezoid_from_json(const nlohmann::json& v) {
  SteeringTrapezoid t;
  t.kingpin_R = point_from_json(v.at("kingpin_R_m"));
  t.kingpin_L = point_from_json(v.at("kingpin_L_m"));
  t.arm_R = point_from_json(v.at("arm_R_m"));
  t.arm_L = point_from_json(v.at("arm_L_m"));
  t.track_rod_length_m = v.at("track_rod_length_m").get<double>();
  t.inner_lock_angle_rad = units::deg_to_rad(v.at("inner_lock_angle_deg").get<double>());
  return t;
}

KnuckleCylinderGeometry knuckle_cylinder_from_json(const nlohmann::json& v) {
  KnuckleCylinderGeometry c;
  c.cylinder.model = v.at("model").get<std::string>();
  c.cylinder.bore_m = v.at("bore_m").get<double>();
  c.cylinder.rod_m = v.at("rod_m").get<double>();
  c.cylinder.stroke_m = v.at("stroke_m").get<double>();
  c.cylinder.through_rod = false;
  c.retracted_length_m = v.at("retracted_length_m").get<double>();
  c.base = point_from_json(v.at("base_m"));
  c.rod_end = point_from_json(v.at("rod_end_m"));
  return c;
}

/// The steering linkage of the catalog's type (model.md §3, §13; the schema has checked it).
void linkage_from_json(const nlohmann::json& v, Tractor& t) {
  const std::string type = v.value("type", "through-rod");
  const bool representative = v.at("representative").get<bool>();
  if (type == "single-cylinder") {
    t.linkage_type = LinkageType::single_cylinder;
    const nlohmann::json& c = v.at("cylinder");
    t.single_cylinder =
        SingleCylinderLinkage{trapezoid_from_json(v), c.at("side") == "left" ? Side::left : Side::right,
                              knuckle_cylinder_from_json(c), representative};
    return;
  }
  if (type == "twin-cylinder") {
    t.linkage_type = LinkageType::twin_cylinder;
    const nlohmann::json& c = v.at("cylinders");
    t.twin_cylinder = TwinCylinderLinkage{trapezoid_from_json(v), knuckle_cylinder_from_json(c.at("right")),
                                          knuckle_cylinder_from_json(c.at("left")), representative};
    return;
  }
  t.linkage_type = LinkageType::through_rod;
  t.linkage.crank_length_m = v.at("crank_length_m").get<double>();
  t.linkage.tie_rod_length_m = v.at("tie_rod_length_m").get<double>();
  t.linkage.cylinder_axis_offset_m = v.at("cylinder_axis_offset_m").get<double>();
  t.linkage.straight_ahead_crank_angle_rad =
      units::deg_to_rad(v.at("straight_ahead_crank_angle_deg").get<double>());
  t.linkage.representative = representative;
}

/// An unknown linkage type gets a message naming the types before the schema's oneOf message.
void check_linkage_type(const nlohmann::json& value, const std::string& source) {
  if (!value.is_object() || !value.contains("steering_linkage") || !value["steering_linkage"].is_object())
    return;
  const nlohmann::json& linkage = value["steering_linkage"];
  if (!linkage.contains("type")) return;
  const nlohmann::json& type = linkage["type"];
  if (!type.is_string() || (type != "through-rod" && type != "single-cylinder" && type != "twin-cylinder"))
    throw_data(
        fmt::format("{}: /steering_linkage/type = {}: expected \"through-rod\" (the default), "
                    "\"single-cylinder\" or \"twin-cylinder\"",
                    source, type.dump()));
}

CalibrationBranch branch_from_json(const nlohmann::json& points, const std::string& where) {
  CalibrationBranch b;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double c = points[i].at("command").get<double>(), p = points[i].at("pressure_Pa").get<double>();
    if (i > 0 && !(c > b.command.back() && p > b.pressure_Pa.back()))
      throw_data(
          fmt::format("{}/{}: command {} and pressure {} Pa do not both increase over the "
                      "previous point (a branch must be invertible)",
                      where, i, c, p));
    b.command.push_back(c);
    b.pressure_Pa.push_back(p);
  }
  return b;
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
    soil.friction_angle_rad = units::deg_to_rad(v.at("friction_angle_deg").get<double>());
    soil.unit_weight_N_per_m3 = v.at("unit_weight_N_per_m3").get<double>();
  }
  if (v.contains("shear_deformation_modulus_m"))
    soil.shear_deformation_modulus_m = v.at("shear_deformation_modulus_m").get<double>();
  if (v.contains("elastic_unloading_modulus_Pa_per_m"))
    soil.elastic_unloading_modulus_Pa_per_m = v.at("elastic_unloading_modulus_Pa_per_m").get<double>();
  check_soil(soil, document.source);
  return soil;
}

Soil load_soil(const std::string& path) { return soil_from_catalog(read_json_document(path)); }

Tractor tractor_from_catalog(const JsonDocument& document) {
  check_linkage_type(document.value, document.source);
  validate_json(document.value, "tractor.schema.json", document.source);
  const nlohmann::json& v = document.value;
  Tractor t;
  t.id = v.at("id").get<std::string>();
  t.name = v.at("name").get<std::string>();
  t.front_axle_load_N = v.at("front_axle_load_N").get<double>();
  t.tyre.width_m = v.at("tyre").at("width_m").get<double>();
  t.tyre.radius_m = v.at("tyre").at("radius_m").get<double>();
  for (const auto& [key, target] :
       {std::pair{"inflation_pressure_Pa", &t.tyre.inflation_pressure_Pa},
        std::pair{"carcass_stiffness_pressure_Pa", &t.tyre.carcass_stiffness_pressure_Pa}})
    if (v.at("tyre").contains(key)) *target = v.at("tyre").at(key).get<double>();
  t.kingpin_offset_m = v.at("kingpin_offset_m").get<double>();
  t.kingpin_angle_rad = units::deg_to_rad(v.at("kingpin_angle_deg").get<double>());
  if (v.contains("wheelbase_m")) t.wheelbase_m = v.at("wheelbase_m").get<double>();
  linkage_from_json(v.at("steering_linkage"), t);
  if (v.contains("front_track_m")) t.front_track_m = v.at("front_track_m").get<double>();
  check_tractor(t, document.source);
  return t;
}

Tractor load_tractor(const std::string& path) { return tractor_from_catalog(read_json_document(path)); }

Bench bench_from_catalog(const JsonDocument& document) {
  validate_json(document.value, "bench.schema.json", document.source);
  const nlohmann::json& v = document.value;
  Bench b;
  b.id = v.at("id").get<std::string>();
  b.name = v.at("name").get<std::string>();
  b.steering_unit_model = v.at("steering_unit").at("model").get<std::string>();
  b.steering_unit_displacement_m3_per_rev = v.at("steering_unit").at("displacement_m3_per_rev").get<double>();
  b.steering_cylinder = cylinder_from_json(v.at("steering_cylinder"));
  b.load_cylinder = cylinder_from_json(v.at("load_cylinder"));
  if (v.at("load_cylinder").contains("valve_A_chamber"))
    b.valve_A_chamber =
        v.at("load_cylinder").at("valve_A_chamber") == "bore" ? Chamber::bore : Chamber::annulus;
  b.valve_A = {v.at("valves").at("A").at("model").get<std::string>(), "+u"};
  b.valve_B = {v.at("valves").at("B").at("model").get<std::string>(), "-u"};
  b.pressure_limit_Pa = v.at("pressure_limit_Pa").get<double>();
  check_bench(b, document.source);
  return b;
}

Bench load_bench(const std::string& path) { return bench_from_catalog(read_json_document(path)); }

ValveCalibration valve_calibration_from_document(const JsonDocument& d) {
  validate_json(d.value, "valve-calibration.schema.json", d.source);
  ValveCalibration c;
  c.id = d.value.at("id").get<std::string>();
  c.command_unit = d.value.at("command_unit").get<std::string>();
  const auto where = [&](const char* valve, const char* branch) {
    return fmt::format("{}: /{}/{}", d.source, valve, branch);
  };
  c.A_rising = branch_from_json(d.value["A"]["rising"], where("A", "rising"));
  c.A_falling = branch_from_json(d.value["A"]["falling"], where("A", "falling"));
  c.B_rising = branch_from_json(d.value["B"]["rising"], where("B", "rising"));
  c.B_falling = branch_from_json(d.value["B"]["falling"], where("B", "falling"));
  return c;
}

}  // namespace dutycycle

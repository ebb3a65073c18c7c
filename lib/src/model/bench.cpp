#include "dutycycle/model/bench.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"

namespace dutycycle {
namespace {

void check_cylinder(const HydraulicCylinder& c, const std::string& where, const char* key) {
  if (!(c.rod_m < c.bore_m))
    throw_data(
        fmt::format("{}: /{}: rod_m = {} and bore_m = {}: expected a rod thinner than the "
                    "bore",
                    where, key, c.rod_m, c.bore_m));
}

}  // namespace

double HydraulicCylinder::annulus_area_m2() const {
  return std::numbers::pi / 4.0 * (bore_m * bore_m - rod_m * rod_m);
}

double HydraulicCylinder::bore_area_m2() const { return std::numbers::pi / 4.0 * bore_m * bore_m; }

const char* to_string(Chamber chamber) { return chamber == Chamber::bore ? "bore" : "annulus"; }

const char* Bench::load_chamber(int direction) const {
  if (load_cylinder.through_rod) return "annulus";
  const bool valve_A = direction > 0;
  return to_string(valve_A == (valve_A_chamber == Chamber::bore) ? Chamber::bore : Chamber::annulus);
}

double Bench::load_area_m2(int direction) const {
  if (load_cylinder.through_rod) return load_cylinder.annulus_area_m2();
  return std::string(load_chamber(direction)) == "bore" ? load_cylinder.bore_area_m2()
                                                        : load_cylinder.annulus_area_m2();
}

void check_bench(const Bench& b, const std::string& where) {
  check_cylinder(b.steering_cylinder, where, "steering_cylinder");
  check_cylinder(b.load_cylinder, where, "load_cylinder");
}

}  // namespace dutycycle

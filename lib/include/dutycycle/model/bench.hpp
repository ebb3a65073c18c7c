#pragma once
// The test bench (paper §2; model.md §2, §7): steering unit, cylinders, valves, pressure limit.
#include <string>

namespace dutycycle {

struct HydraulicCylinder {
  std::string model;
  double bore_m = 0.0;
  double rod_m = 0.0;
  double stroke_m = 0.0;
  bool through_rod = true;
  /// Annulus area π/4·(D² − d²), the same on both sides of a through-rod cylinder.
  double annulus_area_m2() const;
  /// Bore (piston) area π/4·D²: the head side of a differential cylinder, which fills as it extends.
  double bore_area_m2() const;
};

struct ReliefValve {
  std::string model;
  std::string direction;  ///< "+u" (valve A) or "-u" (valve B), model.md §7
};

struct Bench {
  std::string id;
  std::string name;
  std::string steering_unit_model;
  double steering_unit_displacement_m3_per_rev = 0.0;  ///< V
  HydraulicCylinder steering_cylinder;
  HydraulicCylinder load_cylinder;
  ReliefValve valve_A;
  ReliefValve valve_B;
  double pressure_limit_Pa = 0.0;
};

/// Physical-sense checks beyond the schema; `where` prefixes messages (the catalog file).
void check_bench(const Bench& bench, const std::string& where);

}  // namespace dutycycle

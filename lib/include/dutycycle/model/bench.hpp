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

/// A differential cylinder's two chambers (model.md §13): the bore (head side, π/4·D²) and the
/// annulus (rod side, π/4·(D² − d²)).
enum class Chamber { bore, annulus };
const char* to_string(Chamber chamber);  ///< "bore" or "annulus"

struct Bench {
  std::string id;
  std::string name;
  std::string steering_unit_model;
  double steering_unit_displacement_m3_per_rev = 0.0;  ///< V
  HydraulicCylinder steering_cylinder;
  HydraulicCylinder load_cylinder;
  /// A differential load cylinder's chamber that valve A relieves (compressed while the rod
  /// moves toward +u); valve B relieves the other. A through-rod cylinder's are both annuli.
  Chamber valve_A_chamber = Chamber::annulus;
  ReliefValve valve_A;
  ReliefValve valve_B;
  double pressure_limit_Pa = 0.0;

  /// The load cylinder's area that resists motion in `direction` (+1 toward +u: valve A's
  /// chamber; −1: valve B's), model.md §7, §13.
  double load_area_m2(int direction) const;
  /// The name of that chamber: "annulus" for a through-rod load cylinder.
  const char* load_chamber(int direction) const;
};

/// Physical-sense checks beyond the schema; `where` prefixes messages (the catalog file).
void check_bench(const Bench& bench, const std::string& where);

}  // namespace dutycycle

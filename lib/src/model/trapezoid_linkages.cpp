#include "dutycycle/model/trapezoid_linkages.hpp"

#include <cmath>
#include <tuple>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"

namespace dutycycle {
namespace {

double distance(const PlanPoint& a, const PlanPoint& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

/// Below a millimetre two joints are one point for any real axle.
constexpr double coincident_m = 1e-3;

void check_finite_point(const PlanPoint& p, const std::string& where, const std::string& key) {
  if (!(std::isfinite(p.x_m) && std::isfinite(p.y_m)))
    throw_data(fmt::format("{}: {} = [{}, {}]: expected a finite point in m", where, key, p.x_m, p.y_m));
}

}  // namespace

const char* to_string(LinkageType type) {
  switch (type) {
    case LinkageType::single_cylinder: return "single-cylinder";
    case LinkageType::twin_cylinder: return "twin-cylinder";
    case LinkageType::through_rod: break;
  }
  return "through-rod";
}

const char* to_string(Side side) { return side == Side::right ? "right" : "left"; }

std::string cylinder_key(const SingleCylinderLinkage&) { return "/steering_linkage/cylinder"; }
std::string cylinder_key(Side side) { return fmt::format("/steering_linkage/cylinders/{}", to_string(side)); }

void check_trapezoid(const SteeringTrapezoid& t, const std::string& where) {
  const std::string key = "/steering_linkage";
  check_finite_point(t.kingpin_R, where, key + "/kingpin_R_m");
  check_finite_point(t.kingpin_L, where, key + "/kingpin_L_m");
  check_finite_point(t.arm_R, where, key + "/arm_R_m");
  check_finite_point(t.arm_L, where, key + "/arm_L_m");
  if (!(t.kingpin_R.x_m - t.kingpin_L.x_m > coincident_m))
    throw_data(fmt::format(
        "{}: {}/kingpin_R_m = [{}, {}] and kingpin_L_m = [{}, {}]: expected the right kingpin to the "
        "right of the left one (x grows toward the right wheel)",
        where, key, t.kingpin_R.x_m, t.kingpin_R.y_m, t.kingpin_L.x_m, t.kingpin_L.y_m));
  for (const auto& [arm, kingpin, name] :
       {std::tuple{t.arm_R, t.kingpin_R, "arm_R_m"}, std::tuple{t.arm_L, t.kingpin_L, "arm_L_m"}})
    if (!(distance(arm, kingpin) > coincident_m))
      throw_data(
          fmt::format("{}: {}/{} = [{}, {}]: the arm's joint sits on its kingpin (a knuckle arm "
                      "needs a length)",
                      where, key, name, arm.x_m, arm.y_m));
  // The arm points are the straight-ahead pose: the track rod has to join them there.
  const double joined = distance(t.arm_R, t.arm_L);
  if (!(std::abs(t.track_rod_length_m - joined) <= 1e-6))
    throw_data(fmt::format(
        "{}: {}/track_rod_length_m = {}: the arm points straight ahead are {:.6f} m apart; expected "
        "the same length (within 1e-6 m), or both wheels are not straight ahead together",
        where, key, t.track_rod_length_m, joined));
  const double lock_deg = units::rad_to_deg(t.inner_lock_angle_rad);
  if (!(lock_deg > 0 && lock_deg < 90))
    throw_data(fmt::format("{}: {}/inner_lock_angle_deg = {:.10g}: expected 0 < lock < 90 degrees", where,
                           key, lock_deg));
}

void check_knuckle_cylinder(const KnuckleCylinderGeometry& c, const PlanPoint& kingpin,
                            const std::string& where, const std::string& key) {
  const HydraulicCylinder& h = c.cylinder;
  if (!(h.bore_m > 0 && h.rod_m > 0 && h.rod_m < h.bore_m))
    throw_data(fmt::format("{}: {}: bore_m = {} and rod_m = {}: expected 0 < rod < bore", where, key,
                           h.bore_m, h.rod_m));
  if (h.through_rod)
    throw_data(
        fmt::format("{}: {}/through_rod: a cylinder between the beam and one knuckle has its rod on "
                    "one side only (a differential cylinder)",
                    where, key));
  if (!(h.stroke_m > 0))
    throw_data(fmt::format("{}: {}/stroke_m = {}: expected a positive stroke", where, key, h.stroke_m));
  // The barrel houses the stroke, so even fully retracted the pins are further apart.
  if (!(c.retracted_length_m > h.stroke_m))
    throw_data(
        fmt::format("{}: {}/retracted_length_m = {}: expected more than the stroke ({} m): the "
                    "barrel houses the stroke",
                    where, key, c.retracted_length_m, h.stroke_m));
  check_finite_point(c.base, where, key + "/base_m");
  check_finite_point(c.rod_end, where, key + "/rod_end_m");
  if (!(distance(c.rod_end, kingpin) > coincident_m))
    throw_data(fmt::format("{}: {}/rod_end_m = [{}, {}]: on the kingpin, the cylinder has no lever", where,
                           key, c.rod_end.x_m, c.rod_end.y_m));
  if (!(distance(c.base, kingpin) > coincident_m))
    throw_data(fmt::format("{}: {}/base_m = [{}, {}]: on the kingpin, the cylinder has no lever", where, key,
                           c.base.x_m, c.base.y_m));
  // Straight ahead the cylinder must already fit between its pins (the sweep over the lock
  // range checks the rest, kinematics/trapezoid_axle.cpp).
  const double L0 = distance(c.base, c.rod_end);
  if (!(L0 >= c.retracted_length_m && L0 <= c.retracted_length_m + h.stroke_m))
    throw_data(
        fmt::format("{}: {}: base_m and rod_end_m are {:.6f} m apart straight ahead, outside the "
                    "cylinder's pin-to-pin range [{}, {}] m (retracted_length_m, + stroke_m)",
                    where, key, L0, c.retracted_length_m, c.retracted_length_m + h.stroke_m));
}

void check_single_cylinder_linkage(const SingleCylinderLinkage& k, const std::string& where) {
  check_trapezoid(k.trapezoid, where);
  check_knuckle_cylinder(k.cylinder,
                         k.cylinder_side == Side::right ? k.trapezoid.kingpin_R : k.trapezoid.kingpin_L,
                         where, cylinder_key(k));
}

void check_twin_cylinder_linkage(const TwinCylinderLinkage& k, const std::string& where) {
  check_trapezoid(k.trapezoid, where);
  check_knuckle_cylinder(k.cylinder_R, k.trapezoid.kingpin_R, where, cylinder_key(Side::right));
  check_knuckle_cylinder(k.cylinder_L, k.trapezoid.kingpin_L, where, cylinder_key(Side::left));
}

}  // namespace dutycycle

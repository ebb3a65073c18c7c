#pragma once
// Trapezoid geometries for the kinematics tests, written out by hand (model.md §13): a steering
// trapezoid behind the axle whose arm lines meet 2.64 m behind it (the Ackermann rule of thumb
// for a wheelbase of 2.64 m), with one cylinder on the right knuckle, the same on the left, and
// a mirror-symmetric pair of cylinders.
#include <numbers>

#include "dutycycle/model/trapezoid_linkages.hpp"

namespace dutycycle::test {

inline constexpr double wheelbase_m = 2.64;

inline SteeringTrapezoid trapezoid() {
  SteeringTrapezoid t;
  t.kingpin_R = {0.725, 0.0};
  t.kingpin_L = {-0.725, 0.0};
  // (0.725 − 0.672)/0.193 = 0.725/2.64: the arm line through O_R meets x = 0 at y = −2.64 m.
  t.arm_R = {0.672, -0.193};
  t.arm_L = {-0.672, -0.193};
  t.track_rod_length_m = 1.344;
  t.inner_lock_angle_rad = 50.0 * std::numbers::pi / 180.0;
  return t;
}

/// A differential cylinder from the beam near the middle to a knuckle, about square to its arm.
inline KnuckleCylinderGeometry cylinder(Side side, double bore_m, double rod_m) {
  const double s = side == Side::right ? 1.0 : -1.0;
  KnuckleCylinderGeometry c;
  c.cylinder = {"test", bore_m, rod_m, 0.22, false};
  c.retracted_length_m = 0.43;
  c.base = {s * 0.155, 0.0};
  c.rod_end = {s * 0.685, -0.145};
  return c;
}

inline SingleCylinderLinkage single_cylinder(Side side = Side::right) {
  return {trapezoid(), side, cylinder(side, 0.070, 0.040), true};
}

inline TwinCylinderLinkage twin_cylinder() {
  return {trapezoid(), cylinder(Side::right, 0.050, 0.028), cylinder(Side::left, 0.050, 0.028), true};
}

}  // namespace dutycycle::test

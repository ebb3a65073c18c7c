#pragma once
// Trapezoid geometries for the kinematics tests, written out by hand (model.md §13): a steering
// trapezoid behind the axle whose arm lines meet 2.64 m behind it (the Ackermann rule of thumb
// for a wheelbase of 2.64 m), with one cylinder on the right knuckle, the same on the left, and
// a mirror-symmetric pair of cylinders; and an asymmetric trapezoid (kingpins, arms, cylinders and
// pins all different left and right), whose left/right mix-ups do not cancel. The asymmetric ones
// are also tests/kinematics/asymmetric-*.json (the 40-digit reference of
// tests/cli/test_trapezoid_reference.py reads those; a test holds the two equal).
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

/// Not mirror-symmetric: the kingpins 0.735 and 0.715 m from the middle and 15 mm apart along
/// the heading, arms of 0.2001 m (right) and 0.1950 m (left) whose joints sit at the same y, so
/// that the track rod is exactly 1.330 m; the locks at 48°.
inline SteeringTrapezoid asymmetric_trapezoid() {
  SteeringTrapezoid t;
  t.kingpin_R = {0.735, 0.010};
  t.kingpin_L = {-0.715, -0.005};
  t.arm_R = {0.690, -0.185};
  t.arm_L = {-0.640, -0.185};
  t.track_rod_length_m = 1.330;
  t.inner_lock_angle_rad = 48.0 * std::numbers::pi / 180.0;
  return t;
}

/// Different cylinders on different pins: right 50/28 × 220, retracting while steering right;
/// left 56/32 × 240 (70/40 × 240 alone), extending.
inline KnuckleCylinderGeometry asymmetric_cylinder(Side side, bool single = false) {
  KnuckleCylinderGeometry c;
  if (side == Side::right) {
    c.cylinder = {"test cylinder 50/28 x 220", 0.050, 0.028, 0.220, false};
    c.retracted_length_m = 0.450;
    c.base = {0.150, 0.020};
    c.rod_end = {0.700, -0.130};
  } else {
    c.cylinder = single ? HydraulicCylinder{"test cylinder 70/40 x 240", 0.070, 0.040, 0.240, false}
                        : HydraulicCylinder{"test cylinder 56/32 x 240", 0.056, 0.032, 0.240, false};
    c.retracted_length_m = 0.400;
    c.base = {-0.170, -0.010};
    c.rod_end = {-0.670, -0.150};
  }
  return c;
}

/// tests/kinematics/asymmetric-single-cylinder.json: the cylinder on the left knuckle.
inline SingleCylinderLinkage asymmetric_single_cylinder() {
  return {asymmetric_trapezoid(), Side::left, asymmetric_cylinder(Side::left, true), true};
}

/// tests/kinematics/asymmetric-twin-cylinder.json.
inline TwinCylinderLinkage asymmetric_twin_cylinder() {
  return {asymmetric_trapezoid(), asymmetric_cylinder(Side::right), asymmetric_cylinder(Side::left), true};
}

}  // namespace dutycycle::test

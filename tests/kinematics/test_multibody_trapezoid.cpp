// The trapezoid axles' multibody model against their closed form (model.md §13): equal to
// round-off in the plane (δ = 0), a small explained departure with the kingpin inclination,
// the hydraulics' cylinder forces balancing the hub torques, and one model serving several
// workspaces.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "dutycycle/kinematics/axle_statics.hpp"
#include "dutycycle/kinematics/multibody_trapezoid.hpp"
#include "dutycycle/kinematics/trapezoid_axle.hpp"
#include "kinematics/trapezoid_geometries.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using dutycycle::test::central_difference;

namespace {

struct Layout {
  std::unique_ptr<TrapezoidAxle> closed_form;
  std::unique_ptr<MultibodyTrapezoid> multibody;
};

Layout layout(const std::string& name, double delta) {
  if (name == "twin") {
    const TwinCylinderLinkage k = test::twin_cylinder();
    return {std::make_unique<TwinCylinderAxle>(k), std::make_unique<MultibodyTrapezoid>(k, delta)};
  }
  const SingleCylinderLinkage k = test::single_cylinder(name == "single-left" ? Side::left : Side::right);
  return {std::make_unique<SingleCylinderAxle>(k), std::make_unique<MultibodyTrapezoid>(k, delta)};
}

}  // namespace

TEST_CASE("trapezoid multibody equals the closed form when delta = 0", "[multibody][trapezoid]") {
  const std::string name =
      GENERATE(std::string("single-right"), std::string("single-left"), std::string("twin"));
  INFO(name);
  const Layout a = layout(name, 0.0);
  MultibodyTrapezoid::Workspace ws = a.multibody->workspace();
  const double M_R = 900.0, M_L = 400.0;
  double worst_angle = 0, worst_rate = 0, worst_force = 0, worst_travel = 0;
  for (int i = 0; i <= 40; ++i) {
    const double u = a.closed_form->u_min() + (a.closed_form->u_max() - a.closed_form->u_min()) * i / 40;
    const AxleState c = a.closed_form->at(u);
    const MultibodyTrapezoid::Solution m = a.multibody->solve(ws, u, M_R, M_L);
    CHECK(m.constraint_residual < 1e-14);  // m: the Newton solve closed every joint
    REQUIRE(m.cylinder_count == c.cylinder_count);
    worst_angle = std::max(
        {worst_angle, std::abs(c.gamma_R_rad - m.gamma_R_rad), std::abs(c.gamma_L_rad - m.gamma_L_rad)});
    worst_rate = std::max({worst_rate, std::abs(m.dgamma_R_du / c.dgamma_R_du - 1),
                           std::abs(m.dgamma_L_du / c.dgamma_L_du - 1)});
    const double F = actuator_force_N(c, M_R, M_L);
    worst_force = std::max(worst_force, std::abs(m.force_N / F - 1));
    for (int k = 0; k < c.cylinder_count; ++k) {
      worst_travel = std::max({worst_travel, std::abs(m.travel_m[k] - c.cylinders[k].travel_m),
                               std::abs(m.dtravel_du[k] - c.cylinders[k].dtravel_du)});
    }
  }
  CHECK(worst_angle < 1e-9);   // rad, the bound (observed ~1e-14)
  CHECK(worst_rate < 1e-9);    // relative
  CHECK(worst_force < 1e-9);   // relative
  CHECK(worst_travel < 1e-9);  // m and dimensionless
}

TEST_CASE("trapezoid multibody: the hydraulics' cylinder forces leave the driver nothing",
          "[multibody][trapezoid]") {
  // The closed form splits the generalised force among the cylinders by the fed line's pressure
  // (steering_axle.hpp). Applied as forces along the multibody's cylinders they balance the hub
  // torques by themselves: the driver's multiplier vanishes.
  const std::string name = GENERATE(std::string("single-right"), std::string("twin"));
  INFO(name);
  const Layout a = layout(name, 0.0);
  MultibodyTrapezoid::Workspace ws = a.multibody->workspace();
  for (double u : {a.closed_form->u_min(), -0.04, 0.0, 0.07, a.closed_form->u_max()}) {
    const AxleState c = a.closed_form->at(u);
    const double F = actuator_force_N(c, 1200.0, 500.0);
    for (int direction : {+1, -1}) {
      const LinePressure p = line_pressure(*a.closed_form, c, F, direction);
      const MultibodyTrapezoid::Solution m = a.multibody->solve(ws, u, 1200.0, 500.0, p.cylinder_force_N);
      CHECK(std::abs(m.force_N) < 1e-9 * std::abs(F));  // relative to F: round-off of the multipliers
    }
    if (name == "twin" && std::abs(u) > 0.01) {
      // The fed line's pressure on the wrong chambers (bore and annulus swapped, as a plumbing
      // without the cross would have it) does not balance away from straight ahead, where the
      // two travels' rates differ: the check above can fail.
      const LinePressure p = line_pressure(*a.closed_form, c, F, +1);
      const FedChambers other = fed_chambers(*a.closed_form, c, -1);
      const std::array<double, 2> swapped = {
          std::copysign(p.pressure_Pa * other.fed_area_of[0], p.cylinder_force_N[0]),
          std::copysign(p.pressure_Pa * other.fed_area_of[1], p.cylinder_force_N[1])};
      const MultibodyTrapezoid::Solution m = a.multibody->solve(ws, u, 1200.0, 500.0, swapped);
      CHECK(std::abs(m.force_N) > 1e-3 * std::abs(F));
    }
  }
}

TEST_CASE("trapezoid multibody with the kingpin inclination: a departure of order 1 - cos(delta)",
          "[multibody][trapezoid]") {
  const std::string name = GENERATE(std::string("single-right"), std::string("twin"));
  INFO(name);
  const double delta = 7.5 * std::numbers::pi / 180;
  const Layout a = layout(name, delta);
  MultibodyTrapezoid::Workspace ws = a.multibody->workspace();
  for (double u : {-0.08, -0.04, 0.03, 0.08}) {
    const AxleState c = a.closed_form->at(u);
    const MultibodyTrapezoid::Solution m = a.multibody->solve(ws, u, 1000, 1000);
    CHECK(m.constraint_residual < 1e-14);
    // The arms turn in planes normal to the inclined kingpins, so the same cylinder travel needs
    // about 1/cos δ more hub angle (0.86 % at 7.5°): the departure is of that order and
    // direction (within a factor 3: the track rod's and cylinders' ends leave the plane too).
    const double relative = (std::abs(m.gamma_R_rad) - std::abs(c.gamma_R_rad)) / std::abs(c.gamma_R_rad);
    CHECK(relative > (1 / std::cos(delta) - 1) / 3);
    CHECK(relative < 3 * (1 / std::cos(delta) - 1));
    // Virtual work holds in the multibody model itself, with its own dγ/du.
    CHECK_THAT(m.force_N, WithinRel(1000 * m.dgamma_R_du + 1000 * m.dgamma_L_du, 1e-10));
  }
}

TEST_CASE(
    "trapezoid multibody with the kingpin inclination: its rates and force are those of its own positions",
    "[multibody][trapezoid][derivatives]") {
  // As for the paper's axle (test_multibody_axle.cpp): the rates from the velocity solve and the
  // force from the driver's multiplier against central differences of the solved hub angles
  // (h = 1e-5 m; truncation and round-off near 1e-8 rad/m against rates of order 1–10 rad/m).
  const std::string name = GENERATE(std::string("single-right"), std::string("twin"));
  INFO(name);
  const Layout a = layout(name, 7.5 * std::numbers::pi / 180);
  MultibodyTrapezoid::Workspace ws = a.multibody->workspace();
  const double h = 1e-5, M_R = 1200.0, M_L = 500.0;
  const auto gamma_R = [&](double x) { return a.multibody->solve(ws, x, M_R, M_L).gamma_R_rad; };
  const auto gamma_L = [&](double x) { return a.multibody->solve(ws, x, M_R, M_L).gamma_L_rad; };
  for (double u : {-0.08, -0.04, 0.0, 0.03, 0.08}) {
    const double fd_R = central_difference(gamma_R, u, h), fd_L = central_difference(gamma_L, u, h);
    const MultibodyTrapezoid::Solution m = a.multibody->solve(ws, u, M_R, M_L);
    CHECK_THAT(m.dgamma_R_du, WithinRel(fd_R, 1e-6));
    CHECK_THAT(m.dgamma_L_du, WithinRel(fd_L, 1e-6));
    CHECK_THAT(m.force_N, WithinRel(M_R * fd_R + M_L * fd_L, 1e-6));
  }
}

TEST_CASE("trapezoid multibody: one const model, independent workspaces", "[multibody][trapezoid]") {
  const Layout a = layout("twin", 0.0);
  MultibodyTrapezoid::Workspace first = a.multibody->workspace(), second = a.multibody->workspace();
  // The first workspace walks the stroke; the second jumps straight to each point from wherever
  // it was. The warm start changes the path, not the answer (round-off of O(1) angles).
  for (double u : {0.09, -0.1, 0.02, -0.03, 0.1}) {
    for (double v = 0.0; std::abs(v) < std::abs(u); v += std::copysign(0.01, u))
      a.multibody->solve(first, v, 0, 0);
    const MultibodyTrapezoid::Solution walked = a.multibody->solve(first, u, 800, 300);
    const MultibodyTrapezoid::Solution jumped = a.multibody->solve(second, u, 800, 300);
    CHECK_THAT(jumped.gamma_R_rad, WithinAbs(walked.gamma_R_rad, 1e-13));
    CHECK_THAT(jumped.gamma_L_rad, WithinAbs(walked.gamma_L_rad, 1e-13));
    CHECK_THAT(jumped.force_N, WithinRel(walked.force_N, 1e-12));
  }
}

// The trapezoid axles' multibody model against their closed form (model.md §13): equal to
// round-off in the plane (δ = 0), a small explained departure with the kingpin inclination,
// the hydraulics' cylinder forces balancing the hub torques, and one model serving several
// workspaces.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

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
  if (name == "twin" || name == "asymmetric-twin") {
    const TwinCylinderLinkage k = name == "twin" ? test::twin_cylinder() : test::asymmetric_twin_cylinder();
    return {std::make_unique<TwinCylinderAxle>(k), std::make_unique<MultibodyTrapezoid>(k, delta)};
  }
  if (name == "asymmetric-single") {
    const SingleCylinderLinkage k = test::asymmetric_single_cylinder();
    return {std::make_unique<SingleCylinderAxle>(k), std::make_unique<MultibodyTrapezoid>(k, delta)};
  }
  const SingleCylinderLinkage k = test::single_cylinder(name == "single-left" ? Side::left : Side::right);
  return {std::make_unique<SingleCylinderAxle>(k), std::make_unique<MultibodyTrapezoid>(k, delta)};
}

/// The inclined-kingpin trapezoid evaluated directly (model.md §13's multibody geometry, not its
/// constraint solver): every joint in the plane z = 0 straight ahead, each knuckle turning by γ
/// about its kingpin axis through O tilted by δ with the top inboard (γ about −k, k = (∓sin δ, 0,
/// cos δ) right/left), each cylinder the 3-D distance of its pins, the track rod the 3-D distance
/// of the arm joints. γ_L from the track rod by Newton near γ_R, γ_R from the driver by Newton.
class InclinedTrapezoid {
 public:
  struct Cylinder {
    Side side;
    PlanPoint base, rod_end;
  };
  InclinedTrapezoid(const SteeringTrapezoid& t, std::vector<Cylinder> cylinders, double delta)
      : t_(t), cylinders_(std::move(cylinders)), delta_(delta) {
    track_ = distance(turned(Side::right, t_.arm_R, 0.0), turned(Side::left, t_.arm_L, 0.0));
    for (const Cylinder& c : cylinders_) {
      // σ: the sign of the travel while the hubs turn toward +γ (steering right).
      const double L0 = length(c, 0.0);
      sigma_.push_back(length(c, 1e-6) > L0 ? 1.0 : -1.0);
      straight_.push_back(L0);
    }
  }
  double gamma_L(double gamma_R) const {
    const Vec A = turned(Side::right, t_.arm_R, gamma_R);
    return newton([&](double g) { return distance(A, turned(Side::left, t_.arm_L, g)) - track_; }, gamma_R);
  }
  double u(double gamma_R) const {
    const double left = gamma_L(gamma_R);
    double sum = 0.0;
    for (std::size_t i = 0; i < cylinders_.size(); ++i)
      sum += sigma_[i] *
             (length(cylinders_[i], cylinders_[i].side == Side::right ? gamma_R : left) - straight_[i]);
    return sum / double(cylinders_.size());
  }
  double gamma_R(double u_m) const {
    return newton([&](double g) { return u(g) - u_m; }, 0.0);
  }

 private:
  using Vec = std::array<double, 3>;
  static double distance(const Vec& a, const Vec& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
  }
  /// P (in the plane) on the knuckle of `side` turned by γ: Rodrigues about n = −k through O.
  Vec turned(Side side, const PlanPoint& P, double gamma) const {
    const PlanPoint& O = side == Side::right ? t_.kingpin_R : t_.kingpin_L;
    const double inboard = O.x_m > 0 ? -1.0 : 1.0;
    const Vec n = {-inboard * std::sin(delta_), 0.0, -std::cos(delta_)};
    const Vec v = {P.x_m - O.x_m, P.y_m - O.y_m, 0.0};
    const double c = std::cos(gamma), s = std::sin(gamma), nv = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
    const Vec nxv = {n[1] * v[2] - n[2] * v[1], n[2] * v[0] - n[0] * v[2], n[0] * v[1] - n[1] * v[0]};
    return {O.x_m + v[0] * c + nxv[0] * s + n[0] * nv * (1 - c),
            O.y_m + v[1] * c + nxv[1] * s + n[1] * nv * (1 - c), v[2] * c + nxv[2] * s + n[2] * nv * (1 - c)};
  }
  double length(const Cylinder& c, double gamma) const {
    return distance(turned(c.side, c.rod_end, gamma), {c.base.x_m, c.base.y_m, 0.0});
  }
  /// Newton with a central-difference slope (its error only slows the convergence), steps capped.
  template <class F>
  static double newton(const F& f, double x) {
    for (int i = 0; i < 100; ++i) {
      const double h = 1e-7, step = f(x) / ((f(x + h) - f(x - h)) / (2 * h));
      x -= std::clamp(step, -0.2, 0.2);
      if (std::abs(step) < 1e-16) break;
    }
    return x;
  }
  SteeringTrapezoid t_;
  std::vector<Cylinder> cylinders_;
  double delta_;
  double track_ = 0.0;
  std::vector<double> sigma_, straight_;
};

InclinedTrapezoid inclined(const std::string& name, double delta) {
  if (name == "twin" || name == "asymmetric-twin") {
    const TwinCylinderLinkage k = name == "twin" ? test::twin_cylinder() : test::asymmetric_twin_cylinder();
    return {k.trapezoid,
            {{Side::right, k.cylinder_R.base, k.cylinder_R.rod_end},
             {Side::left, k.cylinder_L.base, k.cylinder_L.rod_end}},
            delta};
  }
  const SingleCylinderLinkage k =
      name == "asymmetric-single" ? test::asymmetric_single_cylinder() : test::single_cylinder(Side::right);
  return {k.trapezoid, {{k.cylinder_side, k.cylinder.base, k.cylinder.rod_end}}, delta};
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

TEST_CASE("trapezoid multibody with the kingpin inclination: the hub angles of a direct 3-D evaluation",
          "[multibody][trapezoid]") {
  // The window above only bounds the departure within a factor 3. Here its value: against
  // InclinedTrapezoid (the joints' 3-D distances, Newton on one angle at a time; no constraint
  // solver, no Jacobian), at nine points from lock to lock, two inclinations, the mirror-symmetric
  // and the asymmetric layouts.
  const std::string name = GENERATE(std::string("single-right"), std::string("twin"),
                                    std::string("asymmetric-single"), std::string("asymmetric-twin"));
  const double delta_deg = GENERATE(7.5, 15.0);
  INFO(name << " delta " << delta_deg);
  const double delta = delta_deg * std::numbers::pi / 180;
  const Layout a = layout(name, delta);
  const InclinedTrapezoid direct = inclined(name, delta);
  MultibodyTrapezoid::Workspace ws = a.multibody->workspace();
  for (int i = 0; i <= 8; ++i) {
    const double span = a.closed_form->u_max() - a.closed_form->u_min();
    const double u = a.closed_form->u_min() + span * (0.02 + 0.96 * i / 8);
    const MultibodyTrapezoid::Solution m = a.multibody->solve(ws, u, 1000, 1000);
    const double gR = direct.gamma_R(u), gL = direct.gamma_L(gR);
    INFO("u = " << u << " gamma_R " << gR);
    // rad: the multibody closes its joints to 1e-14 m (levers of 0.15-0.2 m: 1e-13 rad), the
    // direct Newton to round-off; the departure from the planar closed form is 1e-3 to 1e-2 rad,
    // so a wrong sign of the tilt or a joint out of place is far outside.
    CHECK_THAT(m.gamma_R_rad, WithinAbs(gR, 1e-11));
    CHECK_THAT(m.gamma_L_rad, WithinAbs(gL, 1e-11));
    // The rates against central differences of the direct evaluation, h = 1e-6 m: truncation
    // h² γ‴/6 ~ 1e-10 and round-off 1e-16/1e-6 ~ 1e-10 rad/m against rates of 3-20 rad/m.
    const double h = 1e-6;
    const double up = direct.gamma_R(u + h), down = direct.gamma_R(u - h);
    CHECK_THAT(m.dgamma_R_du, WithinRel((up - down) / (2 * h), 1e-7));
    CHECK_THAT(m.dgamma_L_du, WithinRel((direct.gamma_L(up) - direct.gamma_L(down)) / (2 * h), 1e-7));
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

// The trapezoid axles' closed form (model.md §13) against finite differences, virtual work,
// the hydraulics' volume balance, mirror symmetry, a hand calculation of the Ackermann error,
// and the errors a bad geometry gets.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <string>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/kinematics/ackermann.hpp"
#include "dutycycle/kinematics/axle_statics.hpp"
#include "dutycycle/kinematics/trapezoid_axle.hpp"
#include "kinematics/trapezoid_geometries.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

/// The three layouts behind the common interface, and the asymmetric trapezoid's two.
std::unique_ptr<TrapezoidAxle> axle(const std::string& layout) {
  if (layout == "single-right")
    return std::make_unique<SingleCylinderAxle>(test::single_cylinder(Side::right));
  if (layout == "single-left") return std::make_unique<SingleCylinderAxle>(test::single_cylinder(Side::left));
  if (layout == "asymmetric-single")
    return std::make_unique<SingleCylinderAxle>(test::asymmetric_single_cylinder());
  if (layout == "asymmetric-twin")
    return std::make_unique<TwinCylinderAxle>(test::asymmetric_twin_cylinder());
  return std::make_unique<TwinCylinderAxle>(test::twin_cylinder());
}

/// Points across [u_min, u_max], the ends pulled in by `inset` so that u ± h stays inside.
std::vector<double> sweep(const SteeringAxle& a, double inset, int n = 9) {
  std::vector<double> u;
  for (int i = 0; i < n; ++i)
    u.push_back(a.u_min() + inset + (a.u_max() - a.u_min() - 2 * inset) * i / (n - 1));
  return u;
}
}  // namespace

TEST_CASE("knuckle cylinder: length derivatives and inverse", "[kinematics][trapezoid][derivatives]") {
  const KnuckleCylinderGeometry g = test::cylinder(Side::right, 0.07, 0.04);
  const KnuckleCylinder c({0.725, 0.0}, plan_vector(g.base), plan_vector(g.rod_end));
  const double gamma = GENERATE(-0.6, -0.3, 0.0, 0.4, 0.85);
  const auto L = [&](double x) { return c.at(x).L; };
  const auto dL = [&](double x) { return c.at(x).dL; };
  // L ≈ 0.5 m, L' ≈ 0.15 m/rad: with h = 1e-5 rad the central difference's truncation
  // (h²·L'''/6) and round-off (ε·L/h) are both ~1e-11 m/rad; 1e-9 leaves a margin of 100.
  CHECK_THAT(c.at(gamma).dL, WithinAbs(central_difference(L, gamma, 1e-5), 1e-9));
  CHECK_THAT(c.at(gamma).d2L, WithinAbs(central_difference(dL, gamma, 1e-5), 1e-9));
  // The header's second form of L': −ρc·sin ψ/L, from the triangle C–O–D (round-off).
  const double rho = std::hypot(0.685 - 0.725, -0.145), cc = std::hypot(0.155 - 0.725, 0.0);
  CHECK_THAT(c.at(gamma).dL, WithinAbs(-rho * cc * c.lever_sine(gamma) / c.at(gamma).L, 1e-15));
  // The closed-form inverse undoes the forward: γ = ψ0 − ψ to a few ulps of the O(1) angle.
  double back = 0.0;
  REQUIRE(c.angle(c.at(gamma).L, back));
  CHECK_THAT(back, WithinAbs(gamma, 1e-13));
  CHECK_FALSE(c.angle(2.0, back));  // farther than ρ + c: no pose
}

TEST_CASE("track rod: closure derivatives, inverse, mirror symmetry",
          "[kinematics][trapezoid][derivatives]") {
  const TrackRodClosure closure(test::trapezoid());
  const double gR = GENERATE(-0.6, -0.2, 0.0, 0.3, 0.87);
  double gL = 0.0;
  REQUIRE(closure.other_angle(Side::right, gR, gL));
  const auto g = [&](double x) {
    double y = 0.0;
    REQUIRE(closure.other_angle(Side::right, x, y));
    return y;
  };
  const auto dg = [&](double x) { return closure.derivatives(x, g(x)).dgL_dgR; };
  const TrackRodClosure::Derivatives d = closure.derivatives(gR, gL);
  // g' ≈ 0.4–2.6, g'' up to ≈ 10 near the left lock: h = 1e-5 rad keeps truncation and
  // round-off of the differences below 1e-9 (the closure's angles are good to ~1e-16).
  CHECK_THAT(d.dgL_dgR, WithinAbs(central_difference(g, gR, 1e-5), 1e-8));
  CHECK_THAT(d.d2gL_dgR2, WithinAbs(central_difference(dg, gR, 1e-5), 1e-7));
  // Straight ahead the arms are where the catalog puts them.
  CHECK_THAT(g(0.0), WithinAbs(0.0, 4e-15));  // rad: a few ulps of the O(1) polar angles subtracted
  // The reverse closure undoes the forward one (round-off of O(1) angles).
  double back = 0.0;
  REQUIRE(closure.other_angle(Side::left, gL, back));
  CHECK_THAT(back, WithinAbs(gR, 1e-13));
  // The trapezoid is mirror-symmetric: (γR, γL) is a pose, so is (−γL, −γR).
  double mirror = 0.0;
  REQUIRE(closure.other_angle(Side::right, -gL, mirror));
  CHECK_THAT(mirror, WithinAbs(-gR, 1e-13));
}

TEST_CASE("trapezoid axles: hub-angle and travel derivatives by finite differences",
          "[kinematics][trapezoid][derivatives]") {
  const std::string layout =
      GENERATE(std::string("single-right"), std::string("single-left"), std::string("twin"),
               std::string("asymmetric-single"), std::string("asymmetric-twin"));
  const auto a = axle(layout);
  const double h = 1e-6;  // m, against strokes of ~0.2 m
  for (double u : sweep(*a, 2 * h)) {
    INFO(layout << " u = " << u);
    const AxleState st = a->at(u);
    const auto field = [&](auto member) { return [&, member](double x) { return a->at(x).*member; }; };
    // γ' ≈ 5–21 rad/m, γ'' ≈ 0–500 rad/m²: with h = 1e-6 m the truncation h²·γ'''/6 is below
    // 1e-9 rad/m and the round-off ε·γ/h ≈ 2e-10 rad/m (the twin's root is solved to a few ulps).
    CHECK_THAT(st.dgamma_R_du, WithinAbs(central_difference(field(&AxleState::gamma_R_rad), u, h), 1e-7));
    CHECK_THAT(st.dgamma_L_du, WithinAbs(central_difference(field(&AxleState::gamma_L_rad), u, h), 1e-7));
    // Second derivatives from differences of the first: round-off ε·γ'/h ≈ 5e-9 rad/m²; near a
    // lock the inner wheel turns through a poor transmission, γ'' reaches 1300 rad/m² and the
    // truncation h²·γ''''/6 reaches 1e-8 relative.
    const double fd_R = central_difference(field(&AxleState::dgamma_R_du), u, h);
    const double fd_L = central_difference(field(&AxleState::dgamma_L_du), u, h);
    CHECK_THAT(st.d2gamma_R_du2, WithinAbs(fd_R, 1e-6) || WithinRel(fd_R, 1e-7));
    CHECK_THAT(st.d2gamma_L_du2, WithinAbs(fd_L, 1e-6) || WithinRel(fd_L, 1e-7));
    for (int i = 0; i < st.cylinder_count; ++i) {
      const auto x = [&](double v) { return a->at(v).cylinders[i].travel_m; };
      const auto dx = [&](double v) { return a->at(v).cylinders[i].dtravel_du; };
      // The travel is O(0.1 m) with x' ≈ 1: round-off ε·x/h ≈ 1e-11; truncation below that.
      CHECK_THAT(st.cylinders[i].dtravel_du, WithinAbs(central_difference(x, u, h), 1e-8));
      CHECK_THAT(st.cylinders[i].d2travel_du2, WithinAbs(central_difference(dx, u, h), 1e-6));
    }
  }
}

TEST_CASE("trapezoid axles: the coordinate u is what the interface says", "[kinematics][trapezoid]") {
  // Single cylinder: u = σ·x, σ = −1 here (the right cylinder retracts while steering right).
  const auto single = axle("single-right");
  CHECK(single->cylinder_sign(0) == -1);
  double previous = -1.0;
  for (double u : sweep(*single, 0.0)) {
    const AxleState st = single->at(u);
    // m: the length through the closed-form angle and back, round-off of O(0.5 m) lengths.
    CHECK_THAT(st.cylinders[0].travel_m, WithinAbs(-u, 1e-15));
    CHECK(st.gamma_R_rad > previous);  // u > 0 steers right: both hubs turn on with u
    previous = st.gamma_R_rad;
  }
  // Twin: u = (σ_R x_R + σ_L x_L)/2 with σ_R = −σ_L.
  const auto twin = axle("twin");
  CHECK(twin->cylinder_sign(0) == -twin->cylinder_sign(1));
  for (double u : sweep(*twin, 0.0)) {
    const AxleState st = twin->at(u);
    const double mean = 0.5 * (twin->cylinder_sign(0) * st.cylinders[0].travel_m +
                               twin->cylinder_sign(1) * st.cylinders[1].travel_m);
    CHECK_THAT(mean, WithinAbs(u, 1e-15));  // m: the root is solved to round-off of u
  }
  // The end stops are the locks: the inner wheel at the lock angle on each side.
  for (const auto& a : {axle("single-right"), axle("single-left"), axle("twin")}) {
    CHECK_THAT(a->at(a->u_max()).gamma_R_rad, WithinAbs(50 * deg, 1e-13));
    CHECK_THAT(a->at(a->u_min()).gamma_L_rad, WithinAbs(-50 * deg, 1e-13));
  }
}

TEST_CASE("trapezoid axles: the inverse from a hub angle", "[kinematics][trapezoid][inverse]") {
  const std::string layout =
      GENERATE(std::string("single-right"), std::string("single-left"), std::string("twin"),
               std::string("asymmetric-single"), std::string("asymmetric-twin"));
  const auto a = axle(layout);
  for (double u : sweep(*a, 0.0, 7)) {
    INFO(layout << " u = " << u);
    // Back and forth through closed forms (and the twin's root): round-off of O(0.1 m) values.
    CHECK_THAT(a->u_from_gamma_R(a->at(u).gamma_R_rad), WithinAbs(u, 1e-13));
  }
  CHECK_THROWS_AS(a->u_from_gamma_R(51 * deg), Error);  // past the right lock
  CHECK_THROWS_AS(a->u_from_gamma_R(-40 * deg), Error);  // past the left lock (the right wheel outer, −36.4°)
  CHECK_THROWS_AS(a->at(a->u_max() + 1e-6), Error);
  CHECK_THROWS_AS(a->at(std::nan("")), Error);
  CHECK_NOTHROW(a->at(a->u_max() * (1 + 1e-13)));  // a rounding hair past the stop is the stop
}

TEST_CASE("trapezoid axles: virtual work along the stroke", "[kinematics][trapezoid][statics]") {
  const std::string layout =
      GENERATE(std::string("single-right"), std::string("single-left"), std::string("twin"),
               std::string("asymmetric-single"), std::string("asymmetric-twin"));
  const auto a = axle(layout);
  const double M_R = 850.0, M_L = 620.0;  // N·m, unequal on purpose
  const double du = 1e-6;
  for (double u : sweep(*a, du)) {
    const AxleState before = a->at(u - du / 2), after = a->at(u + du / 2), mid = a->at(u);
    const double work =
        M_R * (after.gamma_R_rad - before.gamma_R_rad) + M_L * (after.gamma_L_rad - before.gamma_L_rad);
    // Midpoint rule over δu: relative error (δu)²·γ'''/(24γ') ≈ 1e-11, angle round-off ε/δγ ≈ 1e-10.
    CHECK_THAT(actuator_force_N(mid, M_R, M_L) * du, WithinRel(work, 1e-8));
  }
  // Not circular: ∫F du along the whole stroke with torques that vary with the hub angle,
  // M = M0 + k·γ, against ∫M dγ in closed form from the end angles only (no dγ/du).
  const auto torque = [](double M0, double k, double g) { return M0 + k * g; };
  const auto force = [&](double u) {
    const AxleState s = a->at(u);
    return actuator_force_N(s, torque(900, 400, s.gamma_R_rad), torque(700, -250, s.gamma_L_rad));
  };
  const int n = 2000;  // composite Simpson: error ~ h⁴·F''''·(u_max − u_min)/180 ≈ 1e-13 relative
  const double h = (a->u_max() - a->u_min()) / n;
  double integral = force(a->u_min()) + force(a->u_max());
  for (int i = 1; i < n; ++i) integral += (i % 2 ? 4 : 2) * force(a->u_min() + i * h);
  integral *= h / 3;
  const AxleState lo = a->at(a->u_min()), hi = a->at(a->u_max());
  const auto closed = [](double M0, double k, double g0, double g1) {
    return M0 * (g1 - g0) + k * (g1 * g1 - g0 * g0) / 2;
  };
  const double expected =
      closed(900, 400, lo.gamma_R_rad, hi.gamma_R_rad) + closed(700, -250, lo.gamma_L_rad, hi.gamma_L_rad);
  CHECK_THAT(integral, WithinRel(expected, 1e-9));  // the quadrature's error, with a margin of 1e4
}

TEST_CASE("hydraulics: fed chambers, pressure and the metered volume",
          "[kinematics][trapezoid][hydraulics]") {
  const auto single = axle("single-right");
  const double A_bore = std::numbers::pi / 4 * 0.07 * 0.07,
               A_annulus = std::numbers::pi / 4 * (0.07 * 0.07 - 0.04 * 0.04);
  const AxleState st = single->at(0.03);
  const double F = actuator_force_N(st, 900, 700);
  // Steering right the right cylinder retracts (σ = −1): its annulus is fed, and the bore the
  // other way. The pressure differs by the area ratio A_bore/A_annulus = 1.485.
  const LinePressure right = line_pressure(*single, st, F, +1), left = line_pressure(*single, st, F, -1);
  CHECK(right.fed.description == "right annulus");
  CHECK(left.fed.description == "right bore");
  CHECK_THAT(right.fed.fed_area_m2, WithinRel(A_annulus, 1e-15));
  CHECK_THAT(left.fed.fed_area_m2, WithinRel(A_bore, 1e-15));
  CHECK_THAT(right.pressure_Pa, WithinRel(F / A_annulus, 1e-14));
  CHECK_THAT(left.pressure_Pa, WithinRel(-F / A_bore, 1e-14));  // the load assists this way: p < 0
  // The cylinder's force does the generalised force's work: F_cyl·dx/du = F (round-off).
  CHECK_THAT(right.cylinder_force_N[0] * st.cylinders[0].dtravel_du, WithinRel(F, 1e-14));
  CHECK_THAT(left.cylinder_force_N[0] * st.cylinders[0].dtravel_du, WithinRel(F, 1e-14));

  // The power balance p·dV = F·du with the volume from the travels alone (not from dx/du).
  const std::string layout = GENERATE(std::string("single-right"), std::string("twin"),
                                      std::string("asymmetric-single"), std::string("asymmetric-twin"));
  const auto a = axle(layout);
  const double du = 1e-6;
  for (double u : sweep(*a, du)) {
    const AxleState before = a->at(u - du / 2), after = a->at(u + du / 2), mid = a->at(u);
    const double force = actuator_force_N(mid, 900, 700);
    for (int direction : {+1, -1}) {
      const AxleState& from = direction > 0 ? before : after;
      const AxleState& to = direction > 0 ? after : before;
      const double volume = metered_volume_m3(*a, from, to);
      const LinePressure p = line_pressure(*a, mid, force, direction);
      // Midpoint rule over δu: relative ~(δu)²·x'''/x' plus round-off ε·x/δx ≈ 1e-10.
      CHECK_THAT(p.pressure_Pa * volume, WithinRel(direction * force * du, 1e-8));
      double work = 0.0;  // the cylinders' forces along their travels: Σ F_i·δx_i = F·δu
      for (int i = 0; i < mid.cylinder_count; ++i)
        work += p.cylinder_force_N[i] * (after.cylinders[i].travel_m - before.cylinders[i].travel_m);
      CHECK_THAT(work, WithinRel(force * du, 1e-8));
    }
  }
}

TEST_CASE("twin cylinder: cross-plumbed, mirror-symmetric", "[kinematics][trapezoid][symmetry]") {
  const auto twin = axle("twin");
  const double A_bore = std::numbers::pi / 4 * 0.05 * 0.05,
               A_annulus = std::numbers::pi / 4 * (0.05 * 0.05 - 0.028 * 0.028);
  CHECK_THAT(twin->u_min(), WithinAbs(-twin->u_max(), 1e-15));
  for (double u : sweep(*twin, 0.0)) {
    const AxleState p = twin->at(u), m = twin->at(-u);
    // Mirror images: the same closed forms on mirrored points, so equal to round-off of O(1).
    CHECK_THAT(p.gamma_R_rad, WithinAbs(-m.gamma_L_rad, 1e-14));
    CHECK_THAT(p.dgamma_R_du, WithinRel(m.dgamma_L_du, 1e-13));
    CHECK_THAT(p.d2gamma_R_du2, WithinAbs(-m.d2gamma_L_du2, 1e-10));
    CHECK_THAT(p.cylinders[0].travel_m, WithinAbs(m.cylinders[1].travel_m, 1e-15));
    // Steering right feeds the right annulus and the left bore; left the other two. The fed
    // areas swap with the mirror image.
    const FedChambers right = fed_chambers(*twin, p, +1), left = fed_chambers(*twin, m, -1);
    CHECK(right.description == "right annulus + left bore");
    CHECK(left.description == "right bore + left annulus");
    CHECK_THAT(right.fed_area_m2, WithinRel(left.fed_area_m2, 1e-13));
  }
  // Straight ahead each line's area is the same, A_bore + A_annulus: the point of cross-plumbing.
  const AxleState centre = twin->at(0.0);
  CHECK_THAT(fed_chambers(*twin, centre, +1).fed_area_m2, WithinRel(A_bore + A_annulus, 1e-14));
  CHECK_THAT(fed_chambers(*twin, centre, -1).fed_area_m2, WithinRel(A_bore + A_annulus, 1e-14));
}

TEST_CASE("asymmetric trapezoids: the fixtures' JSON is the header's, each side feeds its own chambers",
          "[kinematics][trapezoid][asymmetric]") {
  // The 40-digit reference (tests/cli/test_trapezoid_reference.py) reads the JSON, these tests
  // the header: the same geometry, to the bit (both are the same decimals).
  const Tractor twin_json = load_tractor(data_dir + "/tests/kinematics/asymmetric-twin-cylinder.json");
  const Tractor single_json = load_tractor(data_dir + "/tests/kinematics/asymmetric-single-cylinder.json");
  REQUIRE(twin_json.twin_cylinder);
  REQUIRE(single_json.single_cylinder);
  const auto same_point = [](const PlanPoint& a, const PlanPoint& b) {
    return a.x_m == b.x_m && a.y_m == b.y_m;
  };
  const auto same_trapezoid = [&](const SteeringTrapezoid& a, const SteeringTrapezoid& b) {
    return same_point(a.kingpin_R, b.kingpin_R) && same_point(a.kingpin_L, b.kingpin_L) &&
           same_point(a.arm_R, b.arm_R) && same_point(a.arm_L, b.arm_L) &&
           a.track_rod_length_m == b.track_rod_length_m &&
           std::abs(a.inner_lock_angle_rad - b.inner_lock_angle_rad) <= 1e-15;  // deg → rad
  };
  const auto same_cylinder = [&](const KnuckleCylinderGeometry& a, const KnuckleCylinderGeometry& b) {
    return a.cylinder.bore_m == b.cylinder.bore_m && a.cylinder.rod_m == b.cylinder.rod_m &&
           a.cylinder.stroke_m == b.cylinder.stroke_m && a.retracted_length_m == b.retracted_length_m &&
           same_point(a.base, b.base) && same_point(a.rod_end, b.rod_end);
  };
  const TwinCylinderLinkage twin = test::asymmetric_twin_cylinder();
  const SingleCylinderLinkage single = test::asymmetric_single_cylinder();
  CHECK(same_trapezoid(twin_json.twin_cylinder->trapezoid, twin.trapezoid));
  CHECK(same_cylinder(twin_json.twin_cylinder->cylinder_R, twin.cylinder_R));
  CHECK(same_cylinder(twin_json.twin_cylinder->cylinder_L, twin.cylinder_L));
  CHECK(same_trapezoid(single_json.single_cylinder->trapezoid, single.trapezoid));
  CHECK(single_json.single_cylinder->cylinder_side == Side::left);
  CHECK(same_cylinder(single_json.single_cylinder->cylinder, single.cylinder));

  // Cross-plumbed: steering right the right cylinder retracts (its annulus, 50/28) and the left
  // extends (its bore, 56): the fed area is A_annulus,R·|x_R'| + A_bore,L·|x_L'|, with the areas
  // from the fixture's diameters here; steering left the other two chambers. A left/right mix-up of
  // the cylinders' constants changes these (the mirror-symmetric fixture cannot see it).
  const double quarter_pi = std::numbers::pi / 4;
  const double annulus_R = quarter_pi * (0.050 * 0.050 - 0.028 * 0.028), bore_R = quarter_pi * 0.050 * 0.050;
  const double annulus_L = quarter_pi * (0.056 * 0.056 - 0.032 * 0.032), bore_L = quarter_pi * 0.056 * 0.056;
  const auto a = axle("asymmetric-twin");
  CHECK(a->cylinder_sign(0) == -1);
  CHECK(a->cylinder_sign(1) == +1);
  for (double u : sweep(*a, 0.0)) {
    const AxleState st = a->at(u);
    const double rate_R = std::abs(st.cylinders[0].dtravel_du), rate_L = std::abs(st.cylinders[1].dtravel_du);
    // Sums of two products of O(1e-3) areas and O(1) rates: round-off.
    CHECK_THAT(fed_chambers(*a, st, +1).fed_area_m2, WithinRel(annulus_R * rate_R + bore_L * rate_L, 1e-14));
    CHECK_THAT(fed_chambers(*a, st, -1).fed_area_m2, WithinRel(bore_R * rate_R + annulus_L * rate_L, 1e-14));
    // Each cylinder's length is its own pins' distance, the knuckle turned by its own hub angle
    // (O + Rz(−γ)(D − O), model.md §13), from the fixture's points here.
    const auto length = [](const PlanPoint& O, const PlanPoint& D, const PlanPoint& C, double g) {
      const double dx = D.x_m - O.x_m, dy = D.y_m - O.y_m;
      const double x = O.x_m + dx * std::cos(g) + dy * std::sin(g),
                   y = O.y_m - dx * std::sin(g) + dy * std::cos(g);
      return std::hypot(x - C.x_m, y - C.y_m);
    };
    const PlanPoint O_R{0.735, 0.010}, D_R{0.700, -0.130}, C_R{0.150, 0.020};
    const PlanPoint O_L{-0.715, -0.005}, D_L{-0.670, -0.150}, C_L{-0.170, -0.010};
    // The travel from straight ahead; m: O(0.5 m) lengths through a few rotations, round-off.
    CHECK_THAT(st.cylinders[0].travel_m,
               WithinAbs(length(O_R, D_R, C_R, st.gamma_R_rad) - length(O_R, D_R, C_R, 0.0), 1e-14));
    CHECK_THAT(st.cylinders[1].travel_m,
               WithinAbs(length(O_L, D_L, C_L, st.gamma_L_rad) - length(O_L, D_L, C_L, 0.0), 1e-14));
  }
  const auto s = axle("asymmetric-single");
  const AxleState st = s->at(0.02);
  const double bore = quarter_pi * 0.070 * 0.070, annulus = quarter_pi * (0.070 * 0.070 - 0.040 * 0.040);
  // On the left knuckle it extends steering right: its bore is fed that way.
  CHECK(fed_chambers(*s, st, +1).description == "left bore");
  CHECK_THAT(fed_chambers(*s, st, +1).fed_area_m2,
             WithinRel(bore * std::abs(st.cylinders[0].dtravel_du), 1e-14));
  CHECK_THAT(fed_chambers(*s, st, -1).fed_area_m2,
             WithinRel(annulus * std::abs(st.cylinders[0].dtravel_du), 1e-14));
}

TEST_CASE("Ackermann error of the trapezoid: a hand calculation at 30 degrees",
          "[kinematics][trapezoid][ackermann]") {
  const SingleCylinderAxle a(test::single_cylinder());
  const AckermannError e = ackermann_error(a, Side::right, 30 * deg, test::wheelbase_m);
  // By hand (30 digits with mpmath, the steps of the four-bar's circle construction):
  //   A_R(30°) = O_R + Rz(−30°)(−0.053, −0.193) = (0.582600654, −0.140642903);
  //   w = A_R − O_L = (1.307600654, −0.140642903), W = 1.315142538; r_L = 0.200144947;
  //   K = (r_L² + W² − t²)/(2 r_L) = −0.091628855; θ = atan2(w) − acos(K/W) = −6.139018° −
  //   93.995159° = −100.134177°; θ0 = atan2(−0.193, 0.053) = −74.644451°;
  //   γ_o = θ0 − θ = 25.489726°.
  //   Ideal: cot γ_o = cot 30° + t/ℓ = 1.732050808 + 1.45/2.64 = 2.281293232, γ_o = 23.670139°.
  // Error +1.819587°: the outer wheel turns too far (the rule of thumb under-corrects here).
  CHECK_THAT(e.outer_rad / deg, WithinAbs(25.4897264179, 1e-9));  // deg: the hand value's digits
  CHECK_THAT(e.ideal_outer_rad / deg, WithinAbs(23.6701392390, 1e-9));
  CHECK_THAT(e.error_rad / deg, WithinAbs(1.8195871789, 1e-9));
  // Mirror-symmetric trapezoid: steering left gives the same error.
  CHECK_THAT(ackermann_error(a, Side::left, 30 * deg, test::wheelbase_m).error_rad,
             WithinAbs(e.error_rad, 1e-13));
  // The ideal itself satisfies cot γ_o − cot γ_i = t/ℓ (round-off).
  CHECK_THAT(1 / std::tan(e.ideal_outer_rad) - 1 / std::tan(30 * deg), WithinAbs(1.45 / 2.64, 1e-14));
  // Over the lock range the rule of thumb keeps the outer wheel within 2° of the ideal.
  for (double g = 2; g <= 50; g += 4)
    CHECK(std::abs(ackermann_error(a, Side::right, g * deg, test::wheelbase_m).error_rad) < 2 * deg);
}

TEST_CASE("Ackermann error of the trapezoid: a direct evaluation across the lock range",
          "[kinematics][trapezoid][ackermann]") {
  // The outer angle as the root of the track rod's distance equation |A_R(γ_R) − A_L(γ_L)| = t
  // (Newton, the arm joints turned about their kingpins, O + Rz(−γ)(A − O)) instead of the
  // library's circle construction; the ideal from cot γ_o = cot γ_i + t/ℓ (model.md §13).
  // Both ways, every 4° from 2° to 46° and at the lock, the mirror-symmetric single cylinder
  // and the asymmetric twin (whose two directions differ).
  const std::string layout = GENERATE(std::string("single-right"), std::string("asymmetric-twin"));
  const auto a = axle(layout);
  const SteeringTrapezoid t = layout == "single-right" ? test::trapezoid() : test::asymmetric_trapezoid();
  const auto joint = [](const PlanPoint& O, const PlanPoint& A, double g) {
    const double dx = A.x_m - O.x_m, dy = A.y_m - O.y_m;
    return PlanPoint{O.x_m + dx * std::cos(g) + dy * std::sin(g),
                     O.y_m - dx * std::sin(g) + dy * std::cos(g)};
  };
  const double rod = std::hypot(t.arm_R.x_m - t.arm_L.x_m, t.arm_R.y_m - t.arm_L.y_m);
  const auto other = [&](Side inner, double g_inner) {  // the other hub's angle, Newton from g_inner
    const auto f = [&](double g) {
      const PlanPoint R = joint(t.kingpin_R, t.arm_R, inner == Side::right ? g_inner : g);
      const PlanPoint L = joint(t.kingpin_L, t.arm_L, inner == Side::right ? g : g_inner);
      return std::hypot(R.x_m - L.x_m, R.y_m - L.y_m) - rod;
    };
    double g = g_inner;
    for (int i = 0; i < 100; ++i) {
      const double h = 1e-7, step = f(g) / ((f(g + h) - f(g - h)) / (2 * h));
      g -= step;
      if (std::abs(step) < 1e-16) break;
    }
    return g;
  };
  const double spacing = a->kingpin_spacing(), ell = test::wheelbase_m;
  int compared = 0;
  for (int k = 0; k <= 12; ++k) {
    const double gi = k < 12 ? (2.0 + 4.0 * k) * deg : t.inner_lock_angle_rad;
    const double ideal = std::atan(1 / (1 / std::tan(gi) + spacing / ell));
    for (Side inner : {Side::right, Side::left}) {
      INFO(layout << " inner " << to_string(inner) << " at " << gi / deg << " deg");
      const double outer = inner == Side::right ? other(Side::right, gi) : -other(Side::left, -gi);
      const AckermannError e = ackermann_error(*a, inner, gi, ell);
      // rad: both roots to round-off, conditioned by the transmission (20° at a 50° lock: 3×).
      CHECK_THAT(e.outer_rad, WithinAbs(outer, 1e-13));
      CHECK_THAT(e.ideal_outer_rad, WithinAbs(ideal, 1e-14));
      CHECK_THAT(e.error_rad, WithinAbs(outer - ideal, 1e-13));
      ++compared;
    }
  }
  CHECK(compared == 26);
}

TEST_CASE("bad trapezoid geometries are clear errors naming the key", "[kinematics][trapezoid][errors]") {
  const auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const Error& e) {
      CHECK(e.code() == ExitCode::data);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto single = [&](const SingleCylinderLinkage& k) {
    return message([&] {
      check_single_cylinder_linkage(k, "t.json");
      SingleCylinderAxle(k, "t.json");
    });
  };
  SECTION("a linkage that cannot reach a stop") {
    SingleCylinderLinkage k = test::single_cylinder();
    // Arms forward: steering right the right arm swings outboard until the left arm and the
    // track rod line up (at 39.98°), short of a 60° lock.
    k.trapezoid.arm_R.y_m = k.trapezoid.arm_L.y_m = 0.193;
    k.trapezoid.inner_lock_angle_rad = 60 * deg;
    const std::string m = single(k);
    CHECK_THAT(m, Catch::StartsWith("t.json: /steering_linkage/inner_lock_angle_deg = 60") &&
                      Catch::Contains("cannot reach the right lock"));
  }
  SECTION("a trapezoid that toggles inside the lock range") {
    SingleCylinderLinkage k = test::single_cylinder();
    k.trapezoid.inner_lock_angle_rad = 70 * deg;  // the right arm lines up with the track rod at 67.9°
    k.cylinder.cylinder.stroke_m = 0.4;
    k.cylinder.retracted_length_m = 0.41;
    CHECK_THAT(single(k),
               Catch::StartsWith("t.json: /steering_linkage/arm_R_m: the track rod lines up with the "
                                 "right arm at hub angles 67.9") &&
                   Catch::Contains("toggles"));
  }
  SECTION("a cylinder whose axis passes its kingpin inside the range") {
    SingleCylinderLinkage k = test::single_cylinder();
    // The base on the line O_R → D(20°), beyond D: at γR = 20° C, O and D are in one line.
    const double g = 20 * deg, dx = 0.685 - 0.725, dy = -0.145;
    const double rx = dx * std::cos(g) + dy * std::sin(g), ry = -dx * std::sin(g) + dy * std::cos(g);
    k.cylinder.base = {0.725 + 0.7 * rx / std::hypot(rx, ry), 0.7 * ry / std::hypot(rx, ry)};
    k.cylinder.retracted_length_m = 0.31;
    k.cylinder.cylinder.stroke_m = 0.3;
    CHECK_THAT(single(k), Catch::StartsWith("t.json: /steering_linkage/cylinder/base_m: the cylinder's axis "
                                            "passes through the right kingpin at a hub angle of 20.0"));
  }
  SECTION("a cylinder too short for the lock range") {
    SingleCylinderLinkage k = test::single_cylinder();
    k.cylinder.cylinder.stroke_m = 0.2;  // needs 0.4377–0.6395 m, reaches 0.43–0.63 m
    CHECK_THAT(single(k),
               Catch::StartsWith("t.json: /steering_linkage/cylinder/stroke_m = 0.2: between the locks") &&
                   Catch::Contains("too short"));
    k = test::single_cylinder();
    k.cylinder.retracted_length_m = 0.44;  // cannot close to 0.4377 m
    CHECK_THAT(single(k), Catch::StartsWith("t.json: /steering_linkage/cylinder/retracted_length_m = 0.44") &&
                              Catch::Contains("too long"));
  }
  SECTION("twin cylinders that cannot be cross-plumbed") {
    TwinCylinderLinkage k = test::twin_cylinder();
    k.cylinder_L.base = {-1.2,
                         -0.145};  // outboard of its rod end: it retracts steering right, as the right one
    const std::string m = message([&] { TwinCylinderAxle(k, "t.json"); });
    CHECK_THAT(m, Catch::StartsWith("t.json: /steering_linkage/cylinders: both cylinders retract"));
  }
  SECTION("geometry checks without kinematics") {
    SingleCylinderLinkage k = test::single_cylinder();
    k.trapezoid.track_rod_length_m = 1.35;
    CHECK_THAT(single(k), Catch::StartsWith("t.json: /steering_linkage/track_rod_length_m = 1.35"));
    k = test::single_cylinder();
    k.cylinder.cylinder.rod_m = 0.08;
    CHECK_THAT(single(k),
               Catch::StartsWith("t.json: /steering_linkage/cylinder: bore_m = 0.07 and rod_m = 0.08"));
    k = test::single_cylinder();
    k.cylinder.retracted_length_m = 0.2;
    CHECK_THAT(single(k),
               Catch::StartsWith("t.json: /steering_linkage/cylinder/retracted_length_m = 0.2: expected "
                                 "more than the stroke"));
    k = test::single_cylinder();
    std::swap(k.trapezoid.kingpin_R, k.trapezoid.kingpin_L);
    CHECK_THAT(single(k), Catch::StartsWith("t.json: /steering_linkage/kingpin_R_m"));
    k = test::single_cylinder();
    k.trapezoid.inner_lock_angle_rad = 95 * deg;
    CHECK_THAT(single(k), Catch::StartsWith("t.json: /steering_linkage/inner_lock_angle_deg = 95"));
    k = test::single_cylinder();
    k.cylinder.base = {0.0, 0.0};  // 0.707 m from the rod end, beyond 0.43 + 0.22
    CHECK_THAT(single(k),
               Catch::StartsWith("t.json: /steering_linkage/cylinder: base_m and rod_end_m are 0.70"));
    const TwinCylinderLinkage twin = test::twin_cylinder();
    TwinCylinderLinkage bad = twin;
    bad.cylinder_L.cylinder.through_rod = true;
    CHECK_THAT(message([&] { check_twin_cylinder_linkage(bad, "t.json"); }),
               Catch::StartsWith("t.json: /steering_linkage/cylinders/left/through_rod"));
  }
}

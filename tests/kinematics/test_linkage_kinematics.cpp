// Closed-form linkage kinematics and statics (model.md §3–4) against finite differences,
// virtual work, mirror symmetry and the closed-form inverse.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/kinematics/axle_statics.hpp"
#include "dutycycle/kinematics/linkage_kinematics.hpp"
#include "dutycycle/kinematics/steering_unit.hpp"
#include "dutycycle/model/bench.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
const Tractor tractor = load_tractor(data_dir + "/tractors/t4-75-4rm.json");
const Bench bench = load_bench(data_dir + "/share/bench/paper-platform.json");
const double stroke = bench.steering_cylinder.stroke_m;

}  // namespace

TEST_CASE("slider-crank derivatives match finite differences", "[kinematics][derivatives]") {
  const AxleKinematics kin(tractor.linkage, stroke);
  const SliderCrank& crank = kin.crank();
  const double alpha0 = kin.straight_ahead_crank_angle();
  const double alpha = alpha0 + GENERATE(-0.55, -0.3, 0.0, 0.2, 0.5);
  const auto s = [&](double x) { return crank.slider_position(x); };
  const auto ds = [&](double x) { return crank.ds_dalpha(x); };
  // s, ds/dα are O(0.1–0.5 m): the difference errs by h²·s'''/6 ≈ 3e-12 (truncation) plus
  // ε·f/h ≈ 1e-11 (round-off); 1e-10 m/rad (m/rad²) is ten times that.
  CHECK_THAT(crank.ds_dalpha(alpha), WithinAbs(central_difference(s, alpha, 1e-5), 1e-10));
  CHECK_THAT(crank.d2s_dalpha2(alpha), WithinAbs(central_difference(ds, alpha, 1e-5), 1e-10));
}

TEST_CASE("hub-angle derivatives match finite differences over the stroke", "[kinematics][derivatives]") {
  const AxleKinematics kin(tractor.linkage, stroke);
  const double h = 1e-6;  // m; the stroke is ±0.095 m, so the ends keep u ± h inside
  const double u = GENERATE(-0.095 + 1e-6, -0.06, -0.02, 0.0, 0.03, 0.07, 0.095 - 1e-6);
  const auto gR = [&](double x) { return kin.at(x).gamma_R_rad; };
  const auto gL = [&](double x) { return kin.at(x).gamma_L_rad; };
  const auto dgR = [&](double x) { return kin.at(x).dgamma_R_du; };
  const auto dgL = [&](double x) { return kin.at(x).dgamma_L_du; };
  const AxleKinematicState st = kin.at(u);
  // dγ/du ≈ 5–8 rad/m, d²γ/du² ≈ 10–60 rad/m²; with h = 1e-6 m the central difference is good
  // to ~1e-9 relative (truncation h²·γ'''/6, round-off ε·γ/h ≈ 1e-10).
  CHECK_THAT(st.dgamma_R_du, WithinRel(central_difference(gR, u, h), 1e-8));
  CHECK_THAT(st.dgamma_L_du, WithinRel(central_difference(gL, u, h), 1e-8));
  // d²γ/du² from differences of dγ/du (≈ 8 rad/m): round-off ε·8/h ≈ 2e-9 rad/m², truncation
  // h²·γ''''/6 far below; 1e-7 rad/m² (relative 1e-8 of the smallest |d²γ/du²| away from 0).
  CHECK_THAT(st.d2gamma_R_du2, WithinAbs(central_difference(dgR, u, h), 1e-7));
  CHECK_THAT(st.d2gamma_L_du2, WithinAbs(central_difference(dgL, u, h), 1e-7));
  // Hub rates are the chain rule of these.
  const HubRates rates = hub_rates(st, 0.02, -0.3);
  // One product; a product and a difference of two O(1) terms: a few ulps.
  CHECK_THAT(rates.gamma_dot_R, WithinRel(st.dgamma_R_du * 0.02, 1e-15));
  CHECK_THAT(rates.gamma_dot_L, WithinRel(st.dgamma_L_du * 0.02, 1e-15));
  CHECK_THAT(rates.gamma_ddot_R, WithinRel(st.d2gamma_R_du2 * 0.0004 - st.dgamma_R_du * 0.3, 1e-14));
  CHECK_THAT(rates.gamma_ddot_L, WithinRel(st.d2gamma_L_du2 * 0.0004 - st.dgamma_L_du * 0.3, 1e-14));
}

TEST_CASE("inverse after forward is the identity", "[kinematics][inverse]") {
  const AxleKinematics kin(tractor.linkage, stroke);
  const SliderCrank& crank = kin.crank();
  const double alpha0 = kin.straight_ahead_crank_angle();
  const int branch = crank.branch_through(alpha0);
  const double alpha = alpha0 + GENERATE(-0.6, -0.25, 0.0, 0.1, 0.45, 0.6);
  double back = 0.0;
  REQUIRE(crank.crank_angle(crank.slider_position(alpha), branch, back));
  CHECK(std::abs(back - alpha) < 1e-12);  // rad, the bound: a few ulps of π/2
  // u → γR → u as well, to round-off of the O(0.1 m) positions: s0 − u and back are each
  // exact to ε·s0 ≈ 1e-16 m, the crank angle to a few ulps of π/2 (times ds/dα ≤ 0.2 m):
  // 1e-15 m.
  const double u = GENERATE(-0.095, -0.04, 0.0, 0.061, 0.095);
  CHECK_THAT(kin.u_from_gamma_R(kin.at(u).gamma_R_rad), WithinAbs(u, 1e-15));
}

TEST_CASE("mirror symmetry: gamma_R(u) = gamma_L(-u)", "[kinematics][symmetry]") {
  const AxleKinematics kin(tractor.linkage, stroke);
  const double u = GENERATE(0.0, 0.01, 0.05, 0.095);
  const AxleKinematicState p = kin.at(u), m = kin.at(-u);
  // Identical arithmetic on both sides (s0 − u vs s0 + (−u)): equal to the last bit.
  CHECK(p.gamma_R_rad == -m.gamma_L_rad);
  CHECK(p.gamma_L_rad == -m.gamma_R_rad);
  CHECK(p.dgamma_R_du == m.dgamma_L_du);
  CHECK(p.beta_R_rad == m.beta_L_rad);
}

TEST_CASE("virtual work: F du = sum M dgamma across the stroke", "[kinematics][statics]") {
  const AxleKinematics kin(tractor.linkage, stroke);
  const double M_R = 850.0, M_L = 620.0;  // N·m, unequal on purpose
  const double u = GENERATE(-0.09, -0.05, 0.0, 0.04, 0.09);
  const double du = 1e-6;
  const AxleKinematicState before = kin.at(u - du / 2), after = kin.at(u + du / 2), mid = kin.at(u);
  const double work_hubs =
      M_R * (after.gamma_R_rad - before.gamma_R_rad) + M_L * (after.gamma_L_rad - before.gamma_L_rad);
  const double F = actuator_force_N(mid, M_R, M_L);
  // Midpoint rule over δu = 1e-6 m: relative error ~ (δu)²·γ'''/(24 γ') ≈ 1e-11, round-off
  // of the angle differences ε·γ/δγ ≈ 1e-10.
  CHECK_THAT(F * du, WithinRel(work_hubs, 1e-8));
  // Each hub's share (axle-kin --per-hub) is Eq. 3.6 per side with the corrected sign cos(α + β),
  // −M·sin β/(a·cos(α + β)), written here from the crank and tie-rod angles; and F is their sum.
  // 1e-13: two routes through trigonometry of the same angles, a few dozen roundings.
  const double a = kin.crank().a;
  const auto eq_3_6 = [&](double M, double alpha, double beta) {
    return -M * std::sin(beta) / (a * std::cos(alpha + beta));
  };
  const HubForceShares shares = hub_force_shares(mid, M_R, M_L);
  CHECK_THAT(shares.right_N, WithinRel(eq_3_6(M_R, mid.alpha_R_rad, mid.beta_R_rad), 1e-13));
  CHECK_THAT(shares.left_N, WithinRel(eq_3_6(M_L, mid.alpha_L_rad, mid.beta_L_rad), 1e-13));
  CHECK(shares.right_N + shares.left_N == F);  // the same products, the same sum
  // The printed cos(β − α) agrees only at α = 90° (straight ahead here): elsewhere it fails
  // virtual work by 2·cos α·cos β in the denominator.
  const double beta = mid.beta_R_rad, alpha = mid.alpha_R_rad;
  const double printed = M_R * std::sin(beta) / (a * std::cos(beta - alpha));
  if (std::abs(u) > 0.01) CHECK(std::abs(printed - shares.right_N) > 1.0);
}

TEST_CASE("the default linkage and bench: ~61 degrees per hub, 3.78 turns", "[kinematics][paper]") {
  const AxleKinematics kin(tractor.linkage, stroke);
  const AxleKinematicState lo = kin.at(-stroke / 2), hi = kin.at(stroke / 2);
  // model.md §2 quotes 60.97° per hub over the full stroke (the paper: ≈ 60°); to its 0.01°.
  CHECK_THAT((hi.gamma_R_rad - lo.gamma_R_rad) * 180 / pi, WithinAbs(60.97, 0.005));
  CHECK_THAT((hi.gamma_L_rad - lo.gamma_L_rad) * 180 / pi, WithinAbs(60.97, 0.005));
  // Asymmetric: the inner (right, for u > 0) wheel turns further.
  CHECK(hi.gamma_R_rad > hi.gamma_L_rad + 0.05);
  const SteeringUnit unit(bench);
  // model.md §3: 3.78 turns, to its 0.01; and the closed form stroke·A/V from the catalog's
  // cylinder and steering unit (1e-15: a few roundings).
  CHECK_THAT(unit.lock_to_lock_turns(), WithinAbs(3.78, 0.005));
  const double annulus = pi / 4 * (0.057 * 0.057 - 0.035 * 0.035);  // Ognibene 57/35, model.md §2
  CHECK_THAT(unit.lock_to_lock_turns(), WithinRel(stroke * annulus / 80e-6, 1e-15));
  // There and back: a multiply and a divide by the same factor.
  CHECK_THAT(unit.rod_position_m(unit.wheel_angle_rad(0.0123)), WithinRel(0.0123, 1e-15));
}

TEST_CASE("end stops and unreachable linkages are errors, never NaN", "[kinematics][errors]") {
  const AxleKinematics kin(tractor.linkage, stroke);
  CHECK_THROWS_AS(kin.at(0.0951), Error);
  CHECK_THROWS_AS(kin.at(std::nan("")), Error);
  CHECK_THROWS_AS(kin.u_from_gamma_R(1.0), Error);  // 57° is beyond the stroke
  SteeringLinkage far = tractor.linkage;
  far.cylinder_axis_offset_m = 0.4;  // reaches straight ahead, but |OB| > a + l at the stroke end
  CHECK_THROWS_WITH(AxleKinematics(far, stroke, "t.json"),
                    Catch::Contains("t.json: steering linkage") && Catch::Contains("cannot reach"));
  SteeringLinkage long_stroke = tractor.linkage;
  CHECK_THROWS_AS(AxleKinematics(long_stroke, 0.9), Error);  // a 0.9 m stroke passes the toggle
}

TEST_CASE("Eq. 3.1 rotation", "[kinematics][frames]") {
  const double g = 0.4, d = 0.13;
  const Eigen::Matrix3d R = kingpin_frame_rotation(g, d);
  Eigen::Matrix3d expected;
  expected << std::cos(g), -std::sin(g) * std::cos(d), std::sin(g) * std::sin(d), std::sin(g),
      std::cos(g) * std::cos(d), -std::cos(g) * std::sin(d), 0, std::sin(d), std::cos(d);
  CHECK((R - expected).cwiseAbs().maxCoeff() < 1e-15);  // the printed matrix, entry by entry
}

// The multibody axle against the closed form: equal to round-off in the plane (δ = 0), and
// a small, explained departure with the catalog's kingpin inclination.
#include <catch2/catch.hpp>

#include <cmath>

#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/kinematics/axle_statics.hpp"
#include "dutycycle/kinematics/linkage_kinematics.hpp"
#include "dutycycle/kinematics/multibody_axle.hpp"
#include "dutycycle/model/bench.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;
using Catch::Matchers::WithinRel;

TEST_CASE("multibody equals the closed form when delta = 0", "[multibody][kinematics]") {
  const Tractor tractor = load_tractor(data_dir + "/tractors/" +
                                       GENERATE(std::string("t4-75-4rm.json"), std::string("t6-180.json")));
  const double stroke = 0.19;
  const AxleKinematics kin(tractor.linkage, stroke);
  const MultibodyAxle mb(tractor.linkage, 0.0, stroke);
  MultibodyAxle::Data data = mb.make_data();
  const double M_R = 900.0, M_L = 400.0;
  double worst_angle = 0, worst_force = 0;
  for (int i = 0; i <= 40; ++i) {
    const double u = -0.095 + 0.19 * i / 40;
    const AxleKinematicState c = kin.at(u);
    const MultibodyAxle::Solution m = mb.solve(data, u, M_R, M_L);
    CHECK(m.constraint_residual < 1e-14);  // m: the Newton solve closed every joint
    worst_angle = std::max({worst_angle, std::abs(c.gamma_R_rad - m.gamma_R_rad),
                            std::abs(c.gamma_L_rad - m.gamma_L_rad), std::abs(c.beta_R_rad - m.beta_R_rad),
                            std::abs(c.beta_L_rad - m.beta_L_rad)});
    const double F = actuator_force_N(c, M_R, M_L);
    worst_force = std::max(worst_force, std::abs(m.force_N - F) / std::abs(F));
    // 1e-9 relative: the bound for the two independent solves (velocities from the
    // constraint Jacobian against the closed-form derivative).
    CHECK_THAT(m.dgamma_R_du, WithinRel(c.dgamma_R_du, 1e-9));
    CHECK_THAT(m.dgamma_L_du, WithinRel(c.dgamma_L_du, 1e-9));
  }
  CHECK(worst_angle < 1e-9);  // rad, the bound
  CHECK(worst_force < 1e-9);  // relative, the bound
}

TEST_CASE("multibody with the kingpin inclination: a departure of order 1 - cos(delta)",
          "[multibody][kinematics]") {
  const Tractor tractor = load_tractor(data_dir + "/tractors/t4-75-4rm.json");
  const AxleKinematics kin(tractor.linkage, 0.19);
  const MultibodyAxle mb(tractor.linkage, tractor.kingpin_angle_rad, 0.19);
  MultibodyAxle::Data data = mb.make_data();
  const double delta = tractor.kingpin_angle_rad;
  for (double u : {-0.095, -0.05, 0.02, 0.095}) {
    const AxleKinematicState c = kin.at(u);
    const MultibodyAxle::Solution m = mb.solve(data, u, 1000, 1000);
    // The crank turns in the plane normal to the inclined kingpin, so the same rod travel
    // needs about 1/cos δ more hub angle (0.86 % at 7.5°). The departure must be of that size
    // (within a factor 2), and in that direction.
    const double relative = (std::abs(m.gamma_R_rad) - std::abs(c.gamma_R_rad)) / std::abs(c.gamma_R_rad);
    CHECK(relative > 0.5 * (1 / std::cos(delta) - 1));
    CHECK(relative < 2.0 * (1 / std::cos(delta) - 1));
    // Virtual work holds in the multibody model itself: F = Σ M dγ/du with its own dγ/du.
    // 1e-10: the Lagrange multiplier from one linear solve against the same Jacobian's rates.
    CHECK_THAT(m.force_N, WithinRel(1000 * m.dgamma_R_du + 1000 * m.dgamma_L_du, 1e-10));
  }
}

TEST_CASE("multibody with the kingpin inclination: its rates and force are those of its own positions",
          "[multibody][kinematics][derivatives]") {
  // The velocity solve and the driver's multiplier use the constraint Jacobian, the positions
  // only its residual. Central differences of the solved hub angles must give the same rates,
  // and virtual work with them the same force: an error in the Jacobian's out-of-plane terms,
  // which vanish at δ = 0, shows here. h = 1e-5 m: truncation h²·γ‴/6 ≈ 1e-8 rad/m and
  // round-off from the 1e-14 m joint residual ≈ 1e-9 rad/m, against rates of 4–8 rad/m, so
  // 1e-6 relative holds with a wide margin.
  const Tractor tractor = load_tractor(data_dir + "/tractors/" +
                                       GENERATE(std::string("t4-75-4rm.json"), std::string("t6-180.json")));
  const MultibodyAxle mb(tractor.linkage, tractor.kingpin_angle_rad, 0.19);
  MultibodyAxle::Data data = mb.make_data();
  const double h = 1e-5, M_R = 900.0, M_L = 400.0;
  const auto gamma_R = [&](double x) { return mb.solve(data, x, M_R, M_L).gamma_R_rad; };
  const auto gamma_L = [&](double x) { return mb.solve(data, x, M_R, M_L).gamma_L_rad; };
  for (double u : {-0.09, -0.05, 0.0, 0.02, 0.09}) {
    const double fd_R = central_difference(gamma_R, u, h), fd_L = central_difference(gamma_L, u, h);
    const MultibodyAxle::Solution m = mb.solve(data, u, M_R, M_L);
    CHECK_THAT(m.dgamma_R_du, WithinRel(fd_R, 1e-6));
    CHECK_THAT(m.dgamma_L_du, WithinRel(fd_L, 1e-6));
    CHECK_THAT(m.force_N, WithinRel(M_R * fd_R + M_L * fd_L, 1e-6));
  }
}

TEST_CASE("multibody end stops", "[multibody][errors]") {
  const Tractor tractor = load_tractor(data_dir + "/tractors/t4-75-4rm.json");
  const MultibodyAxle mb(tractor.linkage, 0.0, 0.19);
  MultibodyAxle::Data data = mb.make_data();
  CHECK_THROWS(mb.solve(data, 0.1, 0, 0));
  // Far jumps converge (continuation restarts from straight ahead when needed).
  CHECK(mb.solve(data, 0.095, 0, 0).constraint_residual < 1e-14);
  CHECK(mb.solve(data, -0.095, 0, 0).constraint_residual < 1e-14);
}

// The one interface every axle type shares (model.md §13): the through-rod axle behind it gives
// exactly what the closed form of model.md §3 gives, bit for bit, and the hydraulics of a
// through rod are the same both ways.
#include <catch2/catch.hpp>

#include <cstring>
#include <memory>
#include <numbers>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/kinematics/axle_statics.hpp"
#include "dutycycle/kinematics/through_rod_axle.hpp"
#include "support/test_support.hpp"

using namespace dutycycle;
using namespace dutycycle::test;
using Catch::Matchers::WithinRel;

namespace {}  // namespace

TEST_CASE("the through-rod axle behind the interface is bit-identical to its closed form",
          "[kinematics][axles]") {
  const Tractor tractor = load_tractor(data_dir + "/tractors/" +
                                       GENERATE(std::string("t4-75-4rm.json"), std::string("t6-180.json")));
  const Bench bench = load_bench(data_dir + "/share/bench/paper-platform.json");
  const AxleKinematics closed(tractor.linkage, bench.steering_cylinder.stroke_m);
  const std::unique_ptr<SteeringAxle> axle =
      std::make_unique<ThroughRodAxle>(tractor.linkage, bench.steering_cylinder);
  CHECK(axle->type() == LinkageType::through_rod);
  CHECK(same_bits(axle->u_min(), -closed.half_stroke()));
  CHECK(same_bits(axle->u_max(), closed.half_stroke()));
  for (int i = 0; i <= 50; ++i) {
    const double u =
        i == 50 ? closed.half_stroke() : -closed.half_stroke() + 2 * closed.half_stroke() * i / 50;
    const AxleKinematicState c = closed.at(u);
    const AxleState s = axle->at(u);
    CHECK(same_bits(s.u_m, c.u_m));
    CHECK(same_bits(s.gamma_R_rad, c.gamma_R_rad));
    CHECK(same_bits(s.gamma_L_rad, c.gamma_L_rad));
    CHECK(same_bits(s.dgamma_R_du, c.dgamma_R_du));
    CHECK(same_bits(s.dgamma_L_du, c.dgamma_L_du));
    CHECK(same_bits(s.d2gamma_R_du2, c.d2gamma_R_du2));
    CHECK(same_bits(s.d2gamma_L_du2, c.d2gamma_L_du2));
    CHECK(same_bits(actuator_force_N(s, 900, 400), actuator_force_N(c, 900, 400)));
    CHECK(same_bits(axle->u_from_gamma_R(c.gamma_R_rad), closed.u_from_gamma_R(c.gamma_R_rad)));
    // One cylinder, the rod itself.
    REQUIRE(s.cylinder_count == 1);
    CHECK(same_bits(s.cylinders[0].travel_m, u));
    CHECK(s.cylinders[0].dtravel_du == 1.0);
  }
  CHECK_THROWS_AS(axle->at(0.0951), Error);  // the closed form's own end-stop check
}

TEST_CASE("a through rod's chambers are the same both ways", "[kinematics][axles][hydraulics]") {
  const Tractor tractor = load_tractor(data_dir + "/tractors/t4-75-4rm.json");
  const Bench bench = load_bench(data_dir + "/share/bench/paper-platform.json");
  const ThroughRodAxle axle(tractor.linkage, bench.steering_cylinder);
  const double A = std::numbers::pi / 4 * (0.057 * 0.057 - 0.035 * 0.035);  // 1589.6 mm², model.md §2
  const AxleState st = axle.at(0.04);
  const double F = actuator_force_N(st, 1000, 1000);
  const LinePressure plus = line_pressure(axle, st, F, +1), minus = line_pressure(axle, st, F, -1);
  CHECK(plus.fed.description == "+u");
  CHECK(minus.fed.description == "-u");
  CHECK_THAT(plus.fed.fed_area_m2, WithinRel(A, 1e-15));
  CHECK_THAT(minus.fed.fed_area_m2, WithinRel(A, 1e-15));
  CHECK_THAT(plus.pressure_Pa, WithinRel(F / A, 1e-15));  // model.md §7: Δp = F/A, one area
  CHECK_THAT(minus.pressure_Pa, WithinRel(-F / A, 1e-15));
  // The steering unit meters A per metre of rod travel either way (model.md §3).
  CHECK_THAT(metered_volume_m3(axle, axle.at(-0.02), axle.at(0.03)), WithinRel(A * 0.05, 1e-14));
  CHECK_THAT(metered_volume_m3(axle, axle.at(0.03), axle.at(-0.02)), WithinRel(A * 0.05, 1e-14));
}

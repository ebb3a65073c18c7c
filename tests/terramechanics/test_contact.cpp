// Tyre–soil contact (model.md §5) against the independent long-double reference
// (tests/terramechanics/reference_model.hpp: adaptive Gauss–Kronrod 61 in long double with an
// endpoint substitution, bisection for θs — a different method from the library's Gauss–Jacobi
// rule and Newton's method). Tolerances: 1e-12 relative on θs and everything derived from it,
// model.md §8's target; the library reaches about 1e-15 (benchmarks/run_benchmarks.py prints it).
#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "dutycycle/core/error.hpp"
#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "support/test_support.hpp"
#include "terramechanics/reference_adapters.hpp"

using namespace dutycycle::test;

namespace {

using Catch::Matchers::WithinAbs;
using dutycycle::ContactRequest;
using dutycycle::ContactSolution;
using dutycycle::ExitCode;
using ld = long double;

using reference_adapters::soil_named;
using reference_adapters::tractor_named;

using reference_adapters::digits20;
using reference_adapters::rel_diff;
using reference_adapters::to_ref;

/// The exit code of the dutycycle::Error that `f` throws, nothing if it throws none.
template <class F>
std::optional<ExitCode> error_code_of(F f) {
  try {
    f();
  } catch (const dutycycle::Error& e) {
    return e.code();
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("load_integral: n = 1 and n = 0 against their closed forms", "[contact][reference]") {
  const ld theta_s = GENERATE(0.02L, 0.1L, 0.3166L, 0.5L, 0.9L, 1.3L, 1.5707963267948966L);
  CAPTURE(digits20(theta_s));
  const double th = static_cast<double>(theta_s);
  // I_1 = θs/2 − sin θs cos θs/2 = (2θs − sin 2θs)/4, evaluated in long double.
  const ld closed_1 = (2 * ld(th) - std::sin(2 * ld(th))) / 4;
  // 1e-14: the 10-node Gauss–Jacobi rule's truncation error is below 1e-17 (model.md §8); what
  // remains is double round-off in ten node terms and the rule's tabulated nodes, ~1e-15.
  CHECK_REL(dutycycle::load_integral(th, 1.0), closed_1, 1e-14);
  // I_0 = sin θs.  1e-14: same reason.
  CHECK_REL(dutycycle::load_integral(th, 0.0), std::sin(ld(th)), 1e-14);
  // The reference itself must reproduce both to long-double round-off (1e-16: self-check).
  CHECK_REL(dutycycle_ref::load_integral(th, 1), closed_1, 1e-16);
  CHECK_REL(dutycycle_ref::load_integral(th, 0), std::sin(ld(th)), 1e-16);
}

TEST_CASE("load_integral: fractional n against the reference", "[contact][reference]") {
  const double n = GENERATE(0.11, 0.7, 1.01);
  const double th = GENERATE(0.05, 0.3166, 0.6, 1.2, 1.5707963267948966);
  CAPTURE(n, th);
  // 1e-14: the (θs − θ)^n edge is the rule's weight, so fractional n costs nothing (see above).
  CHECK_REL(dutycycle::load_integral(th, n), dutycycle_ref::load_integral(th, n), 1e-14);
}

TEST_CASE("solve_contact: load balance for every tractor and deformable soil", "[contact][reference]") {
  const std::string soil_id =
      GENERATE(as<std::string>{}, "standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  const std::string tractor_id = GENERATE(as<std::string>{}, "t4-75-4rm", "t6-180");
  const double fraction = GENERATE(1.0, 0.5);
  CAPTURE(soil_id, tractor_id, fraction);
  const auto soil = soil_named(soil_id);
  const auto tractor = tractor_named(tractor_id);
  const double W = fraction * tractor.front_axle_load_N;

  const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
  const auto rs = to_ref(soil);
  const auto rw = to_ref(tractor);
  const auto ref = dutycycle_ref::solve_contact(rs, rw, W);
  CAPTURE(ref.minimal_imprint);

  // 1e-12 on θs: model.md §8's target.
  CHECK_REL(c.theta_s_rad, ref.theta_s, 1e-12);
  // 1e-12 on zs and L (zs = 2r sin²(θs/2) doubles θs's relative error, still far below).
  CHECK_REL(c.sinkage_m, ref.zs, 1e-12);
  CHECK_REL(c.contact_length_m, ref.L, 1e-12);
  // 1e-12 on C: Bekker value, or rescaled by the minimal imprint through I_n.
  CHECK_REL(c.pressure_coefficient_Pa, ref.C, 1e-12);
  // 1e-12 on σ(0) = C·(1 − cos θs)^n.
  CHECK_REL(c.peak_pressure_Pa, ref.peak, 1e-12);
  CHECK(c.exponent_n == soil.n);
  CHECK(c.wheel_load_N == W);
  CHECK(c.minimal_imprint == ref.minimal_imprint);
  CHECK_FALSE(c.forced_sinkage);
  CHECK_FALSE(c.rigid);
  // Eq. 3.9 with the library's own θs and C gives W back (reference I_n). 1e-12: §8 target.
  CHECK_REL(2 * ld(tractor.tyre.width_m) * tractor.tyre.radius_m * c.pressure_coefficient_Pa *
                dutycycle_ref::load_integral(c.theta_s_rad, c.exponent_n),
            ld(W), 1e-12);
}

TEST_CASE("solve_contact: minimal imprint (T6.180 on moist heavy clay, half the front load)",
          "[contact][reference]") {
  // model.md §5: half the load gives 3.3 cm from Eq. 3.9, which the minimal imprint lifts to
  // 4.4 cm. (It also triggers for T6.180 on the two loams at either load, and for T4.75.4RM on
  // every soil at half load; the load-balance test above checks the flag for all of them.)
  const auto soil = soil_named("moist-heavy-clay");
  const auto tractor = tractor_named("t6-180");
  const double W = 0.5 * tractor.front_axle_load_N;
  const double b = tractor.tyre.width_m, r = tractor.tyre.radius_m;

  // The reference's unclamped load balance: L < b, so the branch must trigger.
  auto rs = to_ref(soil);
  const ld C0 = dutycycle_ref::bekker_C(rs, to_ref(tractor));
  ld lo = 0, hi = dutycycle_ref::pi / 2;
  for (int i = 0; i < 100; ++i) {
    const ld mid = (lo + hi) / 2;
    (2 * b * r * C0 * dutycycle_ref::load_integral(mid, rs.n) < W ? lo : hi) = mid;
  }
  REQUIRE(2 * r * std::sin(lo) < b);
  // the 3.3 cm of share/doc/model.md, ±1 mm: quoted to the millimetre
  CHECK_THAT(static_cast<double>(r * (1 - std::cos(lo))), WithinAbs(0.033, 0.001));

  const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
  CHECK(c.minimal_imprint);
  CHECK_FALSE(c.rigid);
  CHECK_FALSE(c.forced_sinkage);
  // 1e-15: θs = asin(b/(2r)) is a closed form; a few ulp of double.
  CHECK_REL(c.theta_s_rad, std::asin(ld(b) / (2 * ld(r))), 1e-15);
  // 1e-14: L = b up to the round trip sin(asin(·)).
  CHECK_REL(c.contact_length_m, ld(b), 1e-14);
  CHECK_THAT(c.sinkage_m, WithinAbs(0.044, 0.001));  // the 4.4 cm of share/doc/model.md, ±1 mm
  // C is rescaled, away from the Bekker value, so that Eq. 3.9 gives W. 1e-12: §8 target.
  CHECK(std::fabs(c.pressure_coefficient_Pa / C0 - 1) > 1e-3);
  CHECK_REL(
      2 * ld(b) * r * c.pressure_coefficient_Pa * dutycycle_ref::load_integral(c.theta_s_rad, c.exponent_n),
      ld(W), 1e-12);
  CHECK(c.exponent_n == soil.n);  // n is kept, only C changes
}

TEST_CASE("solve_contact: the paper's ≈ 10 cm (T6.180, moist heavy clay, whole front load)", "[contact]") {
  // model.md §5: 10.9 cm on moist heavy clay with W = 1.0 × front load. ±0.5 mm: rounding.
  const auto tractor = tractor_named("t6-180");
  const ContactSolution c = dutycycle::solve_contact(soil_named("moist-heavy-clay"), tractor.tyre,
                                                     ContactRequest{tractor.front_axle_load_N, {}});
  CHECK_FALSE(c.minimal_imprint);
  CHECK_THAT(c.sinkage_m, WithinAbs(0.109, 0.0005));
}

TEST_CASE("solve_contact: rigid surface (asphalt)", "[contact][reference]") {
  const auto soil = soil_named("asphalt");
  const std::string tractor_id = GENERATE(as<std::string>{}, "t4-75-4rm", "t6-180");
  const double fraction = GENERATE(1.0, 0.5);
  CAPTURE(tractor_id, fraction);
  const auto tractor = tractor_named(tractor_id);
  const double W = fraction * tractor.front_axle_load_N;
  const double b = tractor.tyre.width_m, r = tractor.tyre.radius_m;

  const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
  CHECK(c.rigid);
  CHECK(c.minimal_imprint);  // model.md §5: a rigid contact counts as a minimal imprint
  CHECK_FALSE(c.forced_sinkage);
  CHECK(c.exponent_n == 0.0);
  // 1e-15: θs = asin(b/(2r)) is a closed form; a few ulp of double.
  CHECK_REL(c.theta_s_rad, std::asin(ld(b) / (2 * ld(r))), 1e-15);
  // 1e-14: L = 2r sin θs = b up to round-off.
  CHECK_REL(c.contact_length_m, ld(b), 1e-14);
  // 1e-14: zs = 2r sin²(θs/2), free of the cancellation of 1 − cos θs.
  CHECK_REL(c.sinkage_m, ld(r) * (1 - std::cos(std::asin(ld(b) / (2 * ld(r))))), 1e-14);
  // 1e-14: C = W/(b·L), plain arithmetic.
  CHECK_REL(c.pressure_coefficient_Pa, ld(W) / (ld(b) * c.contact_length_m), 1e-14);
  CHECK_REL(c.peak_pressure_Pa, ld(W) / (ld(b) * c.contact_length_m), 1e-14);
  // Eq. 3.9 with n = 0 (I_0 = sin θs) gives W back. 1e-14: arithmetic only.
  CHECK_REL(2 * ld(b) * r * c.pressure_coefficient_Pa * std::sin(ld(c.theta_s_rad)), ld(W), 1e-14);
}

TEST_CASE("solve_contact: forced sinkage", "[contact][reference]") {
  const std::string soil_id =
      GENERATE(as<std::string>{}, "standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  const std::string tractor_id = GENERATE(as<std::string>{}, "t4-75-4rm", "t6-180");
  // All give L > b, so the minimal imprint does not interfere.
  const double zs = GENERATE(0.06, 0.15, 0.3);
  CAPTURE(soil_id, tractor_id, zs);
  const auto soil = soil_named(soil_id);
  const auto tractor = tractor_named(tractor_id);
  const double W = tractor.front_axle_load_N;
  const double b = tractor.tyre.width_m, r = tractor.tyre.radius_m;

  const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, zs});
  const auto ref = dutycycle_ref::solve_forced(to_ref(soil), to_ref(tractor), W, zs);
  REQUIRE(ref.L > b);
  CHECK(c.forced_sinkage);
  CHECK_FALSE(c.minimal_imprint);
  CHECK_FALSE(c.rigid);
  // 1e-14: θs = acos(1 − zs/r), a closed form (acos is well conditioned away from 0).
  CHECK_REL(c.theta_s_rad, std::acos(1 - ld(zs) / r), 1e-14);
  // 1e-13: zs reproduced through r(1 − cos θs).
  CHECK_REL(c.sinkage_m, ld(zs), 1e-13);
  // W is the requested load; C is what Eq. 3.9 needs to carry it (model.md §5 "C from Eq. 3.9").
  CHECK(c.wheel_load_N == W);
  // 1e-12: §8 target, the only numerics is I_n(θs).
  CHECK_REL(c.pressure_coefficient_Pa, ref.C, 1e-12);
  CHECK_REL(
      2 * ld(b) * r * c.pressure_coefficient_Pa * dutycycle_ref::load_integral(c.theta_s_rad, c.exponent_n),
      ld(W), 1e-12);
}

TEST_CASE("solve_contact: a forced sinkage of exactly r is allowed", "[contact][reference]") {
  const auto soil = soil_named("fertile-loam");
  const auto tractor = tractor_named("t4-75-4rm");
  const double r = tractor.tyre.radius_m;
  const ContactSolution c =
      dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{tractor.front_axle_load_N, r});
  // 1e-15: acos(0) = π/2.
  CHECK_REL(c.theta_s_rad, dutycycle_ref::pi / 2, 1e-15);
}

TEST_CASE("solve_contact: loads and sinkages the model cannot carry are data errors",
          "[contact][reference]") {
  const std::string soil_id =
      GENERATE(as<std::string>{}, "standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  const std::string tractor_id = GENERATE(as<std::string>{}, "t4-75-4rm", "t6-180");
  CAPTURE(soil_id, tractor_id);
  const auto soil = soil_named(soil_id);
  const auto tractor = tractor_named(tractor_id);
  const double r = tractor.tyre.radius_m;
  const ld W_max = dutycycle_ref::max_load(to_ref(soil), to_ref(tractor));  // θs = 90°
  CAPTURE(digits20(W_max));

  // 1 % over what θs = 90° carries: the wheel would sink past its axle.
  CHECK(
      error_code_of([&] {
        dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{static_cast<double>(1.01L * W_max), {}});
      }) == ExitCode::data);
  // 1 % under: a valid contact close to 90°. 1e-12: §8 target.
  const double W_ok = static_cast<double>(0.99L * W_max);
  const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W_ok, {}});
  CHECK_REL(c.theta_s_rad, dutycycle_ref::solve_contact(to_ref(soil), to_ref(tractor), W_ok).theta_s, 1e-12);
  // 1e-13 under what 90° carries (the library's capacity agrees to ~1e-15): θs = 90° to 1e-12.
  const double W_90 = static_cast<double>((1 - 1e-13L) * W_max);
  CHECK_REL(dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W_90, {}}).theta_s_rad,
            dutycycle_ref::pi / 2, 1e-12);

  // Forced sinkage outside (0, r].
  for (const double zs : {1.01 * r, 2.0 * r, 0.0, -0.01}) {
    CAPTURE(zs);
    CHECK(error_code_of([&] {
            dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{tractor.front_axle_load_N, zs});
          }) == ExitCode::data);
  }
}

TEST_CASE("contact_pressure_Pa: σ(θ) = C (cos θ − cos θs)^n, full precision at the edge",
          "[contact][reference]") {
  const std::string soil_id =
      GENERATE(as<std::string>{}, "standard-sandy-loam", "moist-heavy-clay", "asphalt");
  CAPTURE(soil_id);
  const auto soil = soil_named(soil_id);
  const auto tractor = tractor_named("t6-180");
  const double W = tractor.front_axle_load_N;
  const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
  for (const double frac : {0.0, 0.3, -0.7, 0.99, -0.999999, 1.0 - 1e-12}) {
    const double theta = frac * c.theta_s_rad;
    CAPTURE(frac, theta);
    // The same θs and C as the library: this checks the evaluation, not the solve. The gap
    // θs − |θ| is exact in double here (Sterbenz), and cos θ − cos θs is formed in long double
    // as 2 sin((θs+|θ|)/2) sin((θs−|θ|)/2).
    const ld ts = c.theta_s_rad, th = std::fabs(ld(theta));
    const ld gap = 2 * std::sin((ts + th) / 2) * std::sin((ts - th) / 2);
    const ld expected = c.pressure_coefficient_Pa * dutycycle_ref::pow_n(gap, c.exponent_n);
    // 1e-12: double round-off of a few trigonometric evaluations, no cancellation left.
    CHECK_REL(dutycycle::contact_pressure_Pa(c, theta), expected, 1e-12);
  }
}

TEST_CASE("load_integral_derivative: closed forms for n = 0 and 1, finite differences otherwise",
          "[contact][reference]") {
  const double th = GENERATE(0.02, 0.3166, 0.6, 1.2, 1.5707963267948966);
  CAPTURE(th);
  // dI_0/dθs = cos θs, dI_1/dθs = sin² θs. 1e-15 absolute (cos θs vanishes at 90°) and 1e-13
  // relative: the same nodes as I_n, and the derivative's integrand has no cancellation.
  CHECK_THAT(dutycycle::load_integral_derivative(th, 0.0), WithinAbs(std::cos(th), 1e-15));
  CHECK_REL(dutycycle::load_integral_derivative(th, 1.0), std::sin(ld(th)) * std::sin(ld(th)), 1e-13);
  for (const double n : {0.11, 0.7, 1.3, 2.0}) {
    CAPTURE(n);
    // Central difference of the reference in long double, h = 1e-5·θs: truncation h²·I'''/6
    // ~ 1e-11 relative, round-off 1e-19/h ~ 1e-14.
    const ld h = 1e-5L * th;
    const ld fd =
        (dutycycle_ref::load_integral(th + h, n) - dutycycle_ref::load_integral(th - h, n)) / (2 * h);
    // 1e-9: the finite difference's own error with margin; the derivative only steers Newton.
    CHECK_REL(dutycycle::load_integral_derivative(th, n), fd, 1e-9);
  }
}

TEST_CASE("solve_contact: random soils, n from 0.1 to 1.3, loads from the imprint to near 90 degrees",
          "[contact][reference]") {
  std::mt19937_64 rng(20240613);
  const auto uniform = [&](double a, double b) {
    return a + (b - a) * std::generate_canonical<double, 53>(rng);
  };
  int balanced = 0, imprint = 0;
  for (int i = 0; i < 60; ++i) {
    auto soil = soil_named("fertile-loam");
    soil.n = i < 2 ? (i == 0 ? 0.0 : 2.0) : uniform(0.1, 1.3);  // and both ends of [0, 2]
    soil.k_c = uniform(0.0, 5000.0);
    soil.k_phi = std::exp(uniform(std::log(1e5), std::log(6e6)));
    const auto tractor = tractor_named(i % 2 ? "t6-180" : "t4-75-4rm");
    const auto rs = to_ref(soil);
    const auto rw = to_ref(tractor);
    const ld W_max = dutycycle_ref::max_load(rs, rw);
    const double W = static_cast<double>(W_max * std::exp(uniform(std::log(1e-4), std::log(0.98))));
    CAPTURE(i, soil.n, soil.k_c, soil.k_phi, W, digits20(W_max));
    const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
    const auto ref = dutycycle_ref::solve_contact(rs, rw, W);
    CHECK(c.minimal_imprint == ref.minimal_imprint);
    (ref.minimal_imprint ? imprint : balanced)++;
    // 1e-12 on θs, C and σ(0): model.md §8's target.
    CHECK_REL(c.theta_s_rad, ref.theta_s, 1e-12);
    CHECK_REL(c.pressure_coefficient_Pa, ref.C, 1e-12);
    CHECK_REL(c.peak_pressure_Pa, ref.peak, 1e-12);
    CHECK_REL(c.sinkage_m, ref.zs, 1e-12);
  }
  // Both branches were exercised.
  CHECK(balanced >= 20);
  CHECK(imprint >= 10);
}

TEST_CASE("solve_contact: the minimal imprint decided at its boundary", "[contact][reference]") {
  const auto soil = soil_named("fertile-loam");
  const auto tractor = tractor_named("t6-180");
  const double b = tractor.tyre.width_m, r = tractor.tyre.radius_m;
  const ld theta_min = std::asin(ld(b) / (2 * ld(r)));
  // The load the Bekker contact carries with L = b exactly.
  const ld W_edge = 2 * ld(b) * r * dutycycle_ref::bekker_C(to_ref(soil), to_ref(tractor)) *
                    dutycycle_ref::load_integral(theta_min, soil.n);
  for (const ld factor : {1 - 1e-9L, 1 + 1e-9L, 1 - 1e-4L, 1 + 1e-4L}) {
    const double W = static_cast<double>(factor * W_edge);
    CAPTURE(digits20(factor));
    const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
    CHECK(c.minimal_imprint == (factor < 1));
    // 1e-12: §8 target, on either side.
    CHECK_REL(c.theta_s_rad, dutycycle_ref::solve_contact(to_ref(soil), to_ref(tractor), W).theta_s, 1e-12);
  }
  // A vanishing load: the imprint, with C carrying it.
  const ContactSolution tiny = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{1e-6, {}});
  CHECK(tiny.minimal_imprint);
  CHECK_REL(
      2 * ld(b) * r * tiny.pressure_coefficient_Pa * dutycycle_ref::load_integral(tiny.theta_s_rad, soil.n),
      1e-6L, 1e-12);
}

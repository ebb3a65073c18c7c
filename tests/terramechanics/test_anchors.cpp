// Anchors from outside the spec. The long-double reference (reference_model.hpp) checks the
// library's numerics, but it re-types its formulas from model.md §5–6; here the terms are held
// against results that come from elsewhere: a published formula (Barton & Fieldhouse's kingpin
// lift moment, Bekker's compaction resistance), mechanics derived in the test itself (the
// vehicle's rise under an inclined kingpin by virtual work, a Coulomb wedge for Hegedus's
// coefficients) and geometry (mean distances over a square patch).
#include <catch2/catch.hpp>

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"
#include "dutycycle/terramechanics/bulldozing.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "dutycycle/terramechanics/hub_torque.hpp"
#include "support/test_support.hpp"
#include "terramechanics/reference_adapters.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using dutycycle::ContactRequest;
using dutycycle::ContactSolution;
using dutycycle::ModelPreset;
using dutycycle::TorqueOptions;
using dutycycle::TorqueTerms;
using dutycycle::WheelFreedom;
using reference_adapters::soil_named;
using reference_adapters::tractor_named;

using namespace dutycycle::test;

namespace {
const TorqueOptions paper{ModelPreset::paper, WheelFreedom::rolling};
const TorqueOptions rolling{ModelPreset::extended, WheelFreedom::rolling};
const TorqueOptions locked{ModelPreset::extended, WheelFreedom::locked};

/// How far the axle rises when the wheel steers by γ about a kingpin inclined by δ in the
/// lateral plane that meets the ground a distance d inboard of the contact centre: the contact
/// point is rotated about the kingpin axis (Eigen's angle-axis, not the library's Eq. 3.1 code)
/// and drops below the ground; the ground pushes it back up, lifting the axle by as much.
long double axle_rise_m(long double d, long double delta, long double gamma) {
  using Vector = Eigen::Matrix<long double, 3, 1>;
  const Vector axis(0.0L, -std::sin(delta), std::cos(delta));  // top leans inboard (−y)
  const Vector contact(0.0L, d, 0.0L);                         // from the kingpin's ground point, outboard
  return -(Eigen::AngleAxis<long double>(gamma, axis) * contact).z();
}
}  // namespace

TEST_CASE("kingpin lift: Barton & Fieldhouse's moment and the rise of the axle by virtual work",
          "[anchor][torque]") {
  // Barton & Fieldhouse, Automotive Chassis Engineering (Springer, 2018), steering chapter: the
  // moment the weight W exerts about an inclined kingpin of inclination k and ground offset d
  // at steer angle α is W·d·sin k·cos k·sin α. The book's worked-example figures were not
  // available to this test; it uses the catalog's T4.75.4RM on fertile loam (d = 0.281 m,
  // δ = 7.5°) and a second, steeper geometry, which is where the library's numbers come from.
  const auto soil = soil_named("fertile-loam");
  auto tractor = tractor_named("t4-75-4rm");
  const double delta_deg = GENERATE(7.5, 15.0);
  tractor.kingpin_angle_rad = delta_deg * deg;
  CAPTURE(delta_deg);
  const double W = 0.5 * tractor.front_axle_load_N;
  const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
  const TorqueTerms extended = dutycycle::compute_torque_terms(soil, tractor, c, rolling);
  const TorqueTerms printed = dutycycle::compute_torque_terms(soil, tractor, c, paper);
  const double d = extended.kingpin_ground_offset_m, k = tractor.kingpin_angle_rad;
  for (const double gamma_deg : {2.0, 10.0, 25.0, 45.0, 60.0}) {
    CAPTURE(gamma_deg);
    const double alpha = gamma_deg * deg;
    const double barton = W * d * std::sin(k) * std::cos(k) * std::sin(alpha);
    // 1e-14: sin k·cos k against sin 2k/2, a few roundings each; the identity is exact.
    CHECK_THAT(dutycycle::lift_torque_Nm(extended, alpha), WithinRel(barton, 1e-14));
    // Virtual work: the torque the linkage supplies is dU/dγ with U = W·rise(γ). Central
    // difference in long double, h = 1e-5 rad: truncation h²/6 ≈ 2e-11 (relative); round-off
    // ε_ld·d/(h·d·sin k·cos k·sin γ) ≈ 3e-12 at 2°. 1e-10 covers both and the double result.
    const long double h = 1e-5L;
    const double virtual_work =
        static_cast<double>(W * (axle_rise_m(d, k, alpha + h) - axle_rise_m(d, k, alpha - h)) / (2 * h));
    CHECK_THAT(dutycycle::lift_torque_Nm(extended, alpha), WithinRel(virtual_work, 1e-10));
    // The paper's Eq. 3.17, W·d·sin 2δ·sin(γ/2), is that moment divided by cos(γ/2) (model.md
    // §6: 8 % high at 45°). 1e-14: a few roundings.
    CHECK_THAT(dutycycle::lift_torque_Nm(printed, alpha), WithinRel(barton / std::cos(alpha / 2), 1e-14));
  }
  // The rise itself: d·sin δ·cos δ·(1 − cos γ) (the integral of the moment over W). 1e-14.
  CHECK_THAT(double(axle_rise_m(d, k, 0.7)),
             WithinRel(d * std::sin(k) * std::cos(k) * (1 - std::cos(0.7)), 1e-14));
}

namespace {
/// Passive resistance per unit width of a Coulomb wedge in front of a smooth vertical blade of
/// depth z, whose failure plane rises at angle X from the blade's toe: the force balance of
/// the wedge (weight, blade push P horizontal, and on the failure plane a normal force, friction
/// tan φ of it and cohesion c along it) solved as a 2×2 linear system for P and the normal force.
long double wedge_push(long double X, long double phi, long double c, long double rho, long double z) {
  const long double G = rho * z * z / (2 * std::tan(X));                     // wedge weight per unit width
  const long double L = z / std::sin(X);                                     // failure-plane length
  const Eigen::Matrix<long double, 2, 1> up(std::cos(X), std::sin(X));       // up the plane
  const Eigen::Matrix<long double, 2, 1> normal(-std::sin(X), std::cos(X));  // into the wedge
  // P·e_x + N·(normal − tan φ·up) = G·e_y + c·L·up   (soil below resists the wedge sliding up)
  Eigen::Matrix<long double, 2, 2> A;
  A.col(0) << 1, 0;
  A.col(1) = normal - std::tan(phi) * up;
  const Eigen::Matrix<long double, 2, 1> rhs = Eigen::Matrix<long double, 2, 1>(0, G) + c * L * up;
  return A.colPivHouseholderQr().solve(rhs)(0);
}

/// The critical wedge: golden-section search for the X that minimises the push (Coulomb's
/// passive case), on (0, π/2 − φ) where the wedge can slide.
std::pair<long double, long double> critical_wedge(long double phi, long double c, long double rho,
                                                   long double z) {
  const long double g = (std::sqrt(5.0L) - 1) / 2;
  long double lo = 1e-6L, hi = std::numbers::pi_v<long double> / 2 - phi - 1e-6L;
  long double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  long double f1 = wedge_push(x1, phi, c, rho, z), f2 = wedge_push(x2, phi, c, rho, z);
  for (int i = 0; i < 200; ++i) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = wedge_push(x1, phi, c, rho, z);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = wedge_push(x2, phi, c, rho, z);
    }
  }
  const long double X = (lo + hi) / 2;
  return {X, wedge_push(X, phi, c, rho, z)};
}
}  // namespace

TEST_CASE("Hegedus's D1: the cohesive resistance of the critical Coulomb wedge, 2c at phi = 0",
          "[anchor][bulldozing]") {
  const double phi_deg = GENERATE(0.0, 1e-4, 6.0, 29.8, 35.0);
  CAPTURE(phi_deg);
  const double phi = phi_deg * deg;
  const auto k = dutycycle::hegedus_coefficients(phi);
  const double z = 0.08;
  // Cohesion only (ρ = 0): the wedge's minimum is c·z·(cot X + tan(X + φ)) at X = π/4 − φ/2,
  // Rankine's passive cohesion term 2c·z·√Nφ. Hegedus's X_c must be that critical angle and
  // D1 its coefficient. The push is stationary at the minimum: the golden section finds X to
  // ~√ε_ld ≈ 1e-9 rad but P to ~ε_ld, so 1e-12 on D1 and 1e-7 on X_c.
  const auto [X, push] = critical_wedge(phi, 1.0L, 0.0L, z);
  CHECK_THAT(static_cast<double>(X), WithinAbs(pi / 4 - phi / 2, 1e-7));
  CHECK_THAT(dutycycle::bulldozing_resistance_N_per_m(k, 1.0, 0.0, z), WithinRel(double(push), 1e-12));
  CHECK_THAT(k.D1, WithinRel(double(push / z), 1e-12));
  if (phi_deg == 0.0) {
    // φ → 0, the undrained clay: Bell's 2c (D1 = 2) and D2 = cot 45° = 1, to the last bit.
    CHECK_THAT(k.D1, WithinRel(2.0, 1e-15));
    CHECK_THAT(k.D2, WithinRel(1.0, 1e-15));
  }
  if (phi_deg == 1e-4) {
    // D1 = 2·tan(π/4 + φ/2) = 2 + 2φ + O(φ²): the slope at φ = 0 is 2. 1e-5: the O(φ²) term.
    CHECK_THAT((k.D1 - 2.0) / phi, WithinRel(2.0, 1e-5));
  }
}

TEST_CASE("Hegedus's weight term against the Coulomb wedge: twice Rankine's at phi = 0",
          "[anchor][bulldozing]") {
  // Weight only (c = 0): the critical wedge pushes Nφ·ρ·z²/2 (Rankine's passive earth pressure
  // on a smooth wall, Nφ = tan²(π/4 + φ/2)). The paper's Eq. 3.16, which the library implements
  // as printed (model.md §6), gives D1·D2·ρ·z²/2, and D1·D2 = 2·Nφ·(1 + √Nφ·tan φ): at φ = 0
  // exactly twice the wedge. This pins that departure down (it is not a numerical error; see
  // the report of issue 11): a change to D2 or to the ρ term fails here.
  const double phi_deg = GENERATE(0.0, 6.0, 29.8);
  CAPTURE(phi_deg);
  const double phi = phi_deg * deg, rho = 14000.0, z = 0.08;
  const auto [X, push] = critical_wedge(phi, 0.0L, rho, z);
  const long double N_phi = std::pow(std::tan(std::numbers::pi_v<long double> / 4 + phi / 2.0L), 2);
  // 1e-12: the wedge's stationary minimum, as above.
  CHECK_THAT(double(push), WithinRel(double(N_phi * rho * z * z / 2), 1e-12));
  const double hegedus =
      dutycycle::bulldozing_resistance_N_per_m(dutycycle::hegedus_coefficients(phi), 0.0, rho, z);
  // 1e-12: the wedge again; the factor is the algebra of D1·D2 at X_c.
  CHECK_THAT(hegedus / double(push), WithinRel(double(2 * (1 + std::sqrt(N_phi) * std::tan(phi))), 1e-12));
}

namespace {
/// A rigid surface and a wheel so large (r = 1e4·b) that its contact is a flat b × b square
/// of uniform pressure: the shear torque is μ·W times the mean lever over the square. The area
/// element r dθ = dx/√(1 − x²/r²) exceeds dx by at most b²/(8r²) = 1.25e-9 (relative).
struct FlatSquare {
  dutycycle::Soil asphalt = soil_named("asphalt");
  dutycycle::Tractor tractor = tractor_named("t6-180");
  double b = tractor.tyre.width_m, W = 10000.0, curvature = 0.0;
  explicit FlatSquare(double kingpin_offset_m) {
    tractor.tyre.radius_m = 1e4 * b;
    tractor.kingpin_offset_m = kingpin_offset_m;
    tractor.kingpin_angle_rad = 0.0;  // d = e
    curvature = b * b / (8 * tractor.tyre.radius_m * tractor.tyre.radius_m);
  }
  TorqueTerms terms(const TorqueOptions& options) const {
    const ContactSolution c = dutycycle::solve_contact(asphalt, tractor.tyre, ContactRequest{W, {}});
    return dutycycle::compute_torque_terms(asphalt, tractor, c, options);
  }
  double mu_W() const { return asphalt.friction_coefficient * W; }
};
}  // namespace

TEST_CASE("square patch: mean distances 0.3826·b about the centre and b/4 along the lever of Eq. 3.18",
          "[anchor][torque]") {
  // The mean distance of a unit square's points from its centre is (√2 + ln(1 + √2))/6 =
  // 0.38259785823... (OEIS A103712; model.md §6 quotes 0.3826·b). First that constant, by a
  // direct 2-D quadrature of √(x² + y²) over a quarter square (tanh-sinh absorbs the cone point
  // at the corner): 1e-12.
  boost::math::quadrature::tanh_sinh<double> ts;
  const double quarter = ts.integrate(
      [&](double x) { return ts.integrate([&](double y) { return std::hypot(x, y); }, 0.0, 0.5); }, 0.0, 0.5);
  const double mean_distance = 4 * quarter;
  CHECK_THAT(mean_distance, WithinAbs(0.3826, 5e-5));  // the 4 digits model.md quotes
  CHECK_THAT(mean_distance, WithinRel((std::sqrt(2.0) + std::log1p(std::sqrt(2.0))) / 6, 1e-12));

  const FlatSquare square(0.0);
  const double tol = square.curvature + 1e-10;  // the curvature bound plus model.md §8's 1e-10
  // Extended, rolling: twist about the centre, mean lever 0.3826·b.
  CHECK_THAT(square.terms(rolling).shear_Nm, WithinRel(square.mu_W() * mean_distance * square.b, tol));
  // Paper (Eq. 3.18/3.20): the longitudinal arm |x| only; its mean over the square is b/4, so
  // the printed lever is 0.25/0.3826 = 0.653 of the true one ("35 % low", model.md §6).
  const double printed = square.terms(paper).shear_Nm;
  CHECK_THAT(printed, WithinRel(square.mu_W() * square.b / 4, tol));
  CHECK_THAT(printed / square.terms(rolling).shear_Nm, WithinAbs(0.653, 5e-4));
}

TEST_CASE("square patch far from its kingpin: a locked wheel scrubs like a point at distance d",
          "[anchor][torque]") {
  // The mean of √(x² + (y + d)²) over the square is d + b²/(24d) + c4·b⁴/d³ with
  // c4 = 1/288 − 1/640 (the series of the root; the odd terms vanish by symmetry). At d = 20·b
  // the two-term form is good to 2e-3·b⁴/d³ = 1.2e-8 of d·μW.
  const double d = 20 * 0.480;
  const FlatSquare square(d);
  const TorqueTerms t = square.terms(locked);
  REQUIRE(t.kingpin_ground_offset_m == d);  // δ = 0: d = e
  const double b = square.b;
  const double expected = square.mu_W() * (d + b * b / (24 * d));
  CHECK_THAT(t.shear_Nm, WithinRel(expected, 2e-3 * std::pow(b / d, 4) * d / (d + b * b / (24 * d)) +
                                                 square.curvature + 1e-10));
}

TEST_CASE("rolling resistance: Bekker's closed form for a rigid wheel in the small-sinkage limit",
          "[anchor][torque]") {
  // Bekker (Theory of Land Locomotion, 1956; Wong, Theory of Ground Vehicles, "motion resistance
  // of a rigid wheel"): a wheel of diameter D and width b rolling under load W' on a soil
  // p = (k_c/b + k_φ)·z^n compacts a rut at
  //   R_c = (3W')^((2n+2)/(2n+1)) / [(3 − n)^((2n+2)/(2n+1))·(n + 1)·(k_c + b·k_φ)^(1/(2n+1))·
  //         D^((n+1)/(2n+1))],
  // eliminating the sinkage with the small-angle circle x² = D·(z0 − z) and, for n ≠ 0, 1, a
  // two-term series of the resulting Beta function B(n + 1, 1/2)/2 ≈ (3 − n)/3 (exact at n = 0
  // and n = 1). A stationary wheel's contact is symmetric: its front half, the rolling wheel's
  // contact, carries W' = W/2. So the library's R_c (extended, rolling; its sinkage from the
  // exact load balance of Eq. 3.9) must tend to this formula as zs/D → 0. The tyre is narrowed
  // to b = 0.05 m so that the minimal imprint (L ≥ b) stays out of the way.

  // Each shipped soil at its own n, and the fertile loam at n = 1 exactly.
  const auto [soil_id, exponent] = GENERATE(table<std::string, double>({{"fertile-loam", 1.0},
                                                                        {"fertile-loam", 1.01},
                                                                        {"standard-sandy-loam", 0.7},
                                                                        {"moist-heavy-clay", 0.11}}));
  auto soil = soil_named(soil_id);
  soil.n = exponent;
  const double n = soil.n;
  CAPTURE(soil_id, n);
  auto tractor = tractor_named("t4-75-4rm");
  tractor.tyre.width_m = 0.05;
  const double b = tractor.tyre.width_m, D = 2 * tractor.tyre.radius_m;
  const double bk = soil.k_c + b * soil.k_phi;
  // Bekker's formula as published.
  const auto bekker = [&](double W_front) {
    const double e = (2 * n + 2) / (2 * n + 1);
    return std::pow(3 * W_front, e) / (std::pow(3 - n, e) * (n + 1) * std::pow(bk, 1 / (2 * n + 1)) *
                                       std::pow(D, (n + 1) / (2 * n + 1)));
  };
  // The same small-angle limit without the series: W' = (b·k·√D/2)·B(n + 1, 1/2)·z0^(n+1/2),
  // R_c = b·k·z0^(n+1)/(n + 1).
  const auto small_angle_limit = [&](double W_front) {
    const double z0 =
        std::pow(2 * W_front / (bk * std::sqrt(D) * boost::math::beta(n + 1, 0.5)), 1 / (n + 0.5));
    return bk * std::pow(z0, n + 1) / (n + 1);
  };
  // At n = 1 the series is exact: B(2, 1/2)/2 = 2/3 = (3 − n)/3. 1e-14: pow and beta roundings.
  if (n == 1.0) CHECK_THAT(bekker(1000.0), WithinRel(small_angle_limit(1000.0), 1e-14));
  double previous_gap = 1.0;
  for (const double W : {2000.0, 500.0, 250.0}) {
    CAPTURE(W);
    const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
    REQUIRE_FALSE(c.minimal_imprint);
    const TorqueTerms t = dutycycle::compute_torque_terms(soil, tractor, c, rolling);
    const double gap = std::abs(t.rolling_resistance_N / small_angle_limit(W / 2) - 1);
    CAPTURE(c.sinkage_m / D, gap);
    // The small-angle circle errs by O(z/D) in the load integral: the gap must be below zs/D
    // and shrink with it (it runs at 0.4·zs/D for n = 1, 0.5 for n = 0.7, 0.85 for n = 0.11).
    CHECK(gap < c.sinkage_m / D);
    CHECK(gap < previous_gap);
    previous_gap = gap;
  }
}

// The flexible tyre (model.md §11): the rectangle's lever integrals against long-double
// quadrature, the uniform-pressure limit of an n = 0 soil, Bekker's criterion at and around the
// switch, the flat patch's scaling far below it, monotonic trends, and bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/bulldozing.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "dutycycle/terramechanics/flexible_tyre.hpp"
#include "dutycycle/terramechanics/hub_torque.hpp"
#include "terramechanics/reference_adapters.hpp"

namespace {

using dutycycle::ContactRequest;
using dutycycle::ContactSolution;
using dutycycle::FlatPatch;
using dutycycle::ModelPreset;
using dutycycle::Soil;
using dutycycle::TorqueOptions;
using dutycycle::TorqueTerms;
using dutycycle::Tractor;
using dutycycle::TyreContact;
using dutycycle::WheelFreedom;
using ld = long double;
using reference_adapters::digits20;
using reference_adapters::soil_named;
using reference_adapters::tractor_named;

const TorqueOptions all_options[] = {{ModelPreset::paper, WheelFreedom::rolling},
                                     {ModelPreset::extended, WheelFreedom::rolling},
                                     {ModelPreset::extended, WheelFreedom::locked}};

/// ∫_{a}^{b} f by the reference's adaptive long-double Gauss–Kronrod, split at 0 where 0 lies
/// inside (the distance has a kink there).
template <class F>
ld gk_split(F f, ld a, ld b, ld tol) {
  if (a < 0 && b > 0) return dutycycle_ref::gk(f, a, ld(0), tol) + dutycycle_ref::gk(f, ld(0), b, tol);
  return dutycycle_ref::gk(f, a, b, tol);
}

/// ∫∫ g(x, y) over [x1, x2] × [y1, y2] as a nested quadrature in long double.
template <class G>
ld rectangle_quadrature(G g, ld x1, ld x2, ld y1, ld y2) {
  return gk_split(
      [&](ld x) { return gk_split([&](ld y) { return g(x, y); }, y1, y2, dutycycle_ref::gk_tol_inner); }, x1,
      x2, dutycycle_ref::gk_tol_outer);
}

/// ∫∫ lever over [x1, x2] × [y1, y2] with the width integral in closed form (long double,
/// ∫ √(x² + y²) dy = (y·√(x² + y²) + x²·asinh(y/|x|))/2) and the length by adaptive
/// Gauss–Kronrod: a different route from the library's corner formula, and fast enough for
/// the many patches below (the full 2-D quadrature is the rectangle test's).
ld distance_integral_semi_analytic(ld x1, ld x2, ld y1, ld y2) {
  const auto width = [&](ld x) {
    const auto F = [&](ld y) {
      const ld ax = std::fabs(x);
      return ax == 0 ? y * std::fabs(y) / 2 : (y * std::hypot(ax, y) + ax * ax * std::asinh(y / ax)) / 2;
    };
    return F(y2) - F(y1);
  };
  return gk_split(width, x1, x2, dutycycle_ref::gk_tol);
}

/// k of Bekker's σ = k·z^n, as the test computes it.
ld bekker_k(const Soil& soil, const Tractor& tractor) {
  return ld(soil.k_c) / tractor.tyre.width_m + ld(soil.k_phi);
}

/// The flat-patch torque terms as the test derives them, independently of the library: the
/// levers by 2-D quadrature, τ and R_b from their definitions.
struct ExpectedTerms {
  ld shear, bulldozing, rolling, lift, d;
};
ExpectedTerms expected_flat_terms(const Soil& soil, const Tractor& tractor, ld W, ld p_g, ld L, ld z0,
                                  const TorqueOptions& o) {
  const ld b = tractor.tyre.width_m, r = tractor.tyre.radius_m, delta = tractor.kingpin_angle_rad;
  ExpectedTerms e{};
  e.d = tractor.kingpin_offset_m + (r - z0) * std::tan(delta);
  const ld mu = soil.friction_coefficient;
  const ld tau = soil.rigid
                     ? mu * p_g
                     : std::min(mu * p_g, ld(soil.cohesion_Pa) + p_g * std::tan(ld(soil.friction_angle_rad)));
  const ld d = e.d;
  ld lever = 0;
  if (o.preset == ModelPreset::paper)  // |x| over the rectangle: b·L²/4
    lever = b * 2 * dutycycle_ref::gk([](ld x) { return x; }, ld(0), L / 2, dutycycle_ref::gk_tol);
  else if (o.wheel == WheelFreedom::rolling)
    lever = distance_integral_semi_analytic(-L / 2, L / 2, -b / 2, b / 2);
  else
    lever = distance_integral_semi_analytic(-L / 2, L / 2, d - b / 2, d + b / 2);
  e.shear = tau * lever;
  if (!soil.rigid) {
    const ld phi = soil.friction_angle_rad, Xc = dutycycle_ref::pi / 4 - phi / 2;
    const ld D1 = 1 / std::tan(Xc) + std::tan(Xc + phi);
    const ld D2 = 1 / std::tan(Xc) + std::tan(phi) / (std::tan(Xc) * std::tan(Xc));
    const ld Rb = D1 * (ld(soil.cohesion_Pa) * z0 + D2 * ld(soil.unit_weight_N_per_m3) * z0 * z0 / 2);
    // Strips dx at depth z_0 along the patch, each at lever |x|.
    e.bulldozing = dutycycle_ref::gk([&](ld x) { return Rb * x; }, ld(0), L / 2, dutycycle_ref::gk_tol) * 2;
  }
  if (o.preset == ModelPreset::extended && o.wheel == WheelFreedom::rolling) {
    const ld n = soil.n;
    const ld Rc = soil.rigid ? ld(soil.rolling_resistance_coefficient) * W
                             : b * bekker_k(soil, tractor) * std::pow(z0, n + 1) / (n + 1);
    e.rolling = d * Rc;
  }
  e.lift = o.preset == ModelPreset::paper ? W * d * std::sin(2 * delta) : W * d * std::sin(2 * delta) / 2;
  return e;
}

void check_terms(const TorqueTerms& t, const ExpectedTerms& e, const TorqueOptions& o) {
  CAPTURE(dutycycle::to_string(o.preset), dutycycle::to_string(o.wheel));
  // 1e-12: closed forms in double against long-double quadrature (1e-15); d and the lift are
  // the same elementary expressions, to a few ulp.
  CHECK_REL(t.kingpin_ground_offset_m, e.d, 1e-14);
  CHECK_REL(t.shear_Nm, e.shear, 1e-12);
  CHECK_REL(t.bulldozing_Nm, e.bulldozing, 1e-12);
  CHECK_REL(t.rolling_Nm, e.rolling, 1e-12);
  CHECK_REL(t.lift_amplitude_Nm, e.lift, 1e-13);
}

void check_same_terms(const TorqueTerms& a, const TorqueTerms& b) {
  CHECK(a.kingpin_ground_offset_m == b.kingpin_ground_offset_m);
  CHECK(a.shear_Nm == b.shear_Nm);
  CHECK(a.bulldozing_Nm == b.bulldozing_Nm);
  CHECK(a.rolling_Nm == b.rolling_Nm);
  CHECK(a.rolling_resistance_N == b.rolling_resistance_N);
  CHECK(a.lift_amplitude_Nm == b.lift_amplitude_Nm);
}

void check_same_contact(const ContactSolution& a, const ContactSolution& b) {
  CHECK(a.wheel_load_N == b.wheel_load_N);
  CHECK(a.theta_s_rad == b.theta_s_rad);
  CHECK(a.sinkage_m == b.sinkage_m);
  CHECK(a.contact_length_m == b.contact_length_m);
  CHECK(a.pressure_coefficient_Pa == b.pressure_coefficient_Pa);
  CHECK(a.exponent_n == b.exponent_n);
  CHECK(a.peak_pressure_Pa == b.peak_pressure_Pa);
  CHECK(a.minimal_imprint == b.minimal_imprint);
  CHECK(a.forced_sinkage == b.forced_sinkage);
  CHECK(a.rigid == b.rigid);
}

template <class F>
std::string data_error_of(F&& f) {
  try {
    f();
  } catch (const dutycycle::Error& e) {
    CHECK(e.code() == dutycycle::ExitCode::data);
    return e.what();
  }
  FAIL("no error thrown");
  return {};
}

}  // namespace

TEST_CASE("rectangle lever integrals: closed forms against long-double quadrature", "[tyre][reference]") {
  struct Rect {
    double x1, x2, y1, y2;
  };
  // Centred (rolling), offset past the edge (locked, d > b/2), offset across the centre line
  // (d < b/2), one off the axes entirely, a long thin one, a tiny one.
  const Rect rect =
      GENERATE(Rect{-0.2, 0.2, -0.14, 0.14}, Rect{-0.25, 0.25, 0.16, 0.44}, Rect{-0.3, 0.3, -0.05, 0.43},
               Rect{0.1, 0.7, -0.9, -0.2}, Rect{-1.1, 1.1, -0.01, 0.02}, Rect{-1e-4, 3e-4, 2e-4, 5e-4});
  CAPTURE(rect.x1, rect.x2, rect.y1, rect.y2);
  const ld distance =
      rectangle_quadrature([](ld x, ld y) { return std::hypot(x, y); }, rect.x1, rect.x2, rect.y1, rect.y2);
  const ld abs_x =
      rectangle_quadrature([](ld x, ld) { return std::fabs(x); }, rect.x1, rect.x2, rect.y1, rect.y2);
  // 1e-13: a handful of double operations and asinh per corner; the four-corner sum of an offset
  // rectangle cancels at most a factor (|y2| + |y1|)/(y2 − y1) ≈ 5 of it.
  CHECK_REL(dutycycle::rectangle_distance_integral(rect.x1, rect.x2, rect.y1, rect.y2), distance, 1e-13);
  // 1e-15: a polynomial, no cancellation beyond its terms.
  CHECK_REL(dutycycle::rectangle_abs_x_integral(rect.x1, rect.x2, rect.y1, rect.y2), abs_x, 1e-15);
}

TEST_CASE("rectangle lever integrals: the square's mean distance and degenerate rectangles", "[tyre]") {
  // Mean distance of a square's points from its centre: a·(√2 + ln(1 + √2))/6 for side a.
  const double a = 0.48;
  const ld mean = a * (std::sqrt(2.0L) + std::log(1 + std::sqrt(2.0L))) / 6;
  // 1e-14: closed form against closed form, double against long double.
  CHECK_REL(dutycycle::rectangle_distance_integral(-a / 2, a / 2, -a / 2, a / 2) / (a * a), mean, 1e-14);
  CHECK(dutycycle::rectangle_distance_integral(0.1, 0.1, -1, 1) == 0.0);
  CHECK(dutycycle::rectangle_distance_integral(-1, 1, 0.3, 0.3) == 0.0);
  CHECK(dutycycle::rectangle_abs_x_integral(-1, 1, 0.3, 0.3) == 0.0);
}

TEST_CASE("n = 0 soil, p_g equal to the rigid wheel's uniform pressure: the rigid answer", "[tyre]") {
  // With n = 0 the rigid wheel's pressure is uniform, σ = C = k; Eq. 3.9 then gives
  // W = 2·b·r·C·sin θs = b·L·C: the same length as the flat patch at p_g = C. The torque terms
  // differ only in the area element: the rigid wheel integrates along its arc (r dθ), the flat
  // patch along the chord (dx = r cos θ dθ), so the paper lever's ratio is exactly
  // sin²θs/(2(1 − cos θs)) = (1 + cos θs)/2, and every 2-D lever lies between cos θs and 1 times
  // the rigid one; both tend to the rigid answer as the contact flattens (r → ∞).
  Soil soil = soil_named("fertile-loam");
  soil.n = 0.0;
  soil.k_c = 0.0;
  soil.k_phi = 40000.0;  // k = 40 kPa uniform: L = W/(b k) = 0.68 m, longer than b
  auto tractor = tractor_named("t6-180");
  const double radius = GENERATE(0.67, 50.0);
  tractor.tyre.radius_m = radius;
  tractor.kingpin_angle_rad = 0.0;  // d = e whatever the sinkage, so the locked levers compare
  CAPTURE(radius);
  const double W = 13000.0;
  const ContactSolution rigid = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
  REQUIRE_FALSE(rigid.minimal_imprint);
  const double p_g = rigid.peak_pressure_Pa;
  // 1e-15: σ = C·(…)^0 = C.
  CHECK_REL(p_g, ld(soil.k_phi), 1e-15);

  SECTION("at p_g = σ_max the criterion keeps the rigid wheel") {
    CHECK_FALSE(dutycycle::tyre_flattens(rigid, p_g));
    const TyreContact c = dutycycle::solve_tyre_contact(soil, tractor.tyre, ContactRequest{W, {}}, p_g);
    CHECK_FALSE(c.flat.has_value());
    check_same_contact(dutycycle::contact_used(c), rigid);
  }
  SECTION("the flat-patch formulas just below p_g = σ_max reproduce the rigid wheel's uniform patch") {
    // Just below: at p_g = k exactly an n = 0 soil carries the patch at any depth (no z_0).
    const FlatPatch flat = dutycycle::solve_flat_patch(soil, tractor.tyre, W, p_g * (1 - 1e-13));
    CHECK(flat.sinkage_m == 0.0);
    // 1e-11: p_g 1e-13 low, θs from the load balance to 1e-15, asin conditioned by tan θs.
    CHECK_REL(flat.length_m, ld(rigid.contact_length_m), 1e-11);
    CHECK_REL(flat.chord_half_angle_rad, ld(rigid.theta_s_rad), 1e-11);
    const ld cos_s = std::cos(ld(rigid.theta_s_rad));
    for (const TorqueOptions& o : all_options) {
      CAPTURE(dutycycle::to_string(o.preset), dutycycle::to_string(o.wheel));
      const TorqueTerms tr = dutycycle::compute_torque_terms(soil, tractor, rigid, o);
      TorqueOptions o_flat = o;
      const TorqueTerms tf = dutycycle::flat_patch_torque_terms(soil, tractor, flat, o_flat);
      const ld ratio = tf.shear_Nm / ld(tr.shear_Nm);
      CAPTURE(digits20(ratio), digits20(cos_s));
      if (o.preset == ModelPreset::paper) {
        // 1e-10: the rigid shear integral to §8's 1e-10.
        CHECK_REL(ratio, (1 + cos_s) / 2, 1e-10);
      } else {
        CHECK(ratio <= 1 + 1e-10);
        CHECK(ratio >= cos_s - 1e-10);
      }
      // Bulldozing, rolling and lift follow the sinkage, which an n = 0 soil does not fix at
      // p_g = k (the rigid wheel's zs is its geometry, the flat patch's z_0 = 0): not compared.
    }
  }
}

TEST_CASE("Bekker's criterion: above σ_max every number is the rigid one, just below the flat patch",
          "[tyre][switch]") {
  const std::string soil_id =
      GENERATE(as<std::string>{}, "standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  const std::string tractor_id = GENERATE(as<std::string>{}, "t4-75-4rm", "t6-180");
  const double fraction = GENERATE(1.0, 0.5);
  CAPTURE(soil_id, tractor_id, fraction);
  const Soil soil = soil_named(soil_id);
  const Tractor tractor = tractor_named(tractor_id);
  const double W = fraction * tractor.front_axle_load_N;
  const double b = tractor.tyre.width_m;
  const ContactSolution rigid = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
  const double sigma_max = rigid.peak_pressure_Pa;
  const ld k = bekker_k(soil, tractor);

  SECTION("above the critical pressure, and at it") {
    for (const double p_g : {sigma_max, sigma_max * (1 + 1e-12), 2 * sigma_max, 1e6}) {
      CAPTURE(p_g);
      const TyreContact c = dutycycle::solve_tyre_contact(soil, tractor.tyre, ContactRequest{W, {}}, p_g);
      CHECK(c.model == dutycycle::TyreModel::flexible);
      CHECK_FALSE(c.flat.has_value());
      check_same_contact(dutycycle::contact_used(c), rigid);
      for (const TorqueOptions& o : all_options)
        check_same_terms(dutycycle::tyre_torque_terms(soil, tractor, c, o),
                         dutycycle::compute_torque_terms(soil, tractor, rigid, o));
    }
  }
  SECTION("just below: the flat-patch formulas, and the sinkage continuous where C is Bekker's") {
    const double p_g = sigma_max * (1 - 1e-12);
    const TyreContact c = dutycycle::solve_tyre_contact(soil, tractor.tyre, ContactRequest{W, {}}, p_g);
    REQUIRE(c.flat.has_value());
    const ContactSolution used = dutycycle::contact_used(c);
    const ld L = ld(W) / (b * ld(p_g)), z0 = std::pow(ld(p_g) / k, 1 / ld(soil.n));
    // 1e-15: one division; one pow.
    CHECK_REL(used.contact_length_m, L, 1e-15);
    CHECK_REL(used.sinkage_m, z0, 1e-14);
    CHECK(used.peak_pressure_Pa == p_g);
    CHECK(used.exponent_n == 0.0);
    CHECK_FALSE(used.minimal_imprint);
    // Without the minimal imprint σ_max = k·zs^n (C = k·r^n), so z_0(σ_max) = zs: the sinkage
    // does not jump at the switch; with it (C rescaled down) z_0 lies below zs.
    if (!rigid.minimal_imprint)
      CHECK_REL(used.sinkage_m, ld(rigid.sinkage_m), 1e-10);  // 1e-10: zs from θs to 1e-15, pow^(1/n)
    else
      CHECK(used.sinkage_m < rigid.sinkage_m);
    // The flat patch carries W at its peak pressure, the arc at a lower mean: it is shorter.
    CHECK(used.contact_length_m < rigid.contact_length_m);
    for (const TorqueOptions& o : all_options)
      check_terms(dutycycle::tyre_torque_terms(soil, tractor, c, o),
                  expected_flat_terms(soil, tractor, W, p_g, L, z0, o), o);
  }
}

/// A case of the criterion's tests: a catalog soil, a catalog tractor, a share of its front-axle load.
struct SwitchCase {
  std::string soil, tractor;
  double fraction;
};

/// The flat patch's lowest ground pressure here: the one whose patch is 90 % of the tyre's diameter.
double lowest_ground_pressure(const SwitchCase& k) {
  const Tractor tractor = tractor_named(k.tractor);
  return k.fraction * tractor.front_axle_load_N / (tractor.tyre.width_m * 0.9 * 2 * tractor.tyre.radius_m);
}

double rigid_peak_pressure(const SwitchCase& k) {
  const Tractor tractor = tractor_named(k.tractor);
  return dutycycle::solve_contact(soil_named(k.soil), tractor.tyre,
                                  ContactRequest{k.fraction * tractor.front_axle_load_N, {}})
      .peak_pressure_Pa;
}

/// The cases with room below the switch: from σ_max/2 down to the lowest ground pressure.
bool has_room_below(const SwitchCase& k) { return lowest_ground_pressure(k) < rigid_peak_pressure(k) / 2; }

const std::vector<SwitchCase> switch_cases = {
    {"standard-sandy-loam", "t4-75-4rm", 1.0}, {"standard-sandy-loam", "t4-75-4rm", 0.5},
    {"standard-sandy-loam", "t6-180", 1.0},    {"standard-sandy-loam", "t6-180", 0.5},
    {"fertile-loam", "t4-75-4rm", 1.0},        {"fertile-loam", "t4-75-4rm", 0.5},
    {"fertile-loam", "t6-180", 1.0},           {"fertile-loam", "t6-180", 0.5},
    {"moist-heavy-clay", "t4-75-4rm", 1.0},    {"moist-heavy-clay", "t4-75-4rm", 0.5},
    {"moist-heavy-clay", "t6-180", 1.0},       {"moist-heavy-clay", "t6-180", 0.5}};

TEST_CASE("Bekker's criterion: the cases far below the switch are the ones with room for it",
          "[tyre][switch]") {
  // The clay under the T6.180's whole load peaks at a pressure whose half is already below the
  // 90 %-of-diameter patch's: no flat patch far below its switch fits under that tyre.
  for (const SwitchCase& k : switch_cases) {
    CAPTURE(k.soil, k.tractor, k.fraction);
    CHECK(has_room_below(k) == !(k.soil == "moist-heavy-clay" && k.tractor == "t6-180" && k.fraction == 1.0));
  }
}

TEST_CASE("Bekker's criterion far below: patch and sinkage follow L_f = W/(b p_g) and z_0 = (p_g/k)^(1/n)",
          "[tyre][switch]") {
  const SwitchCase k = GENERATE(filter(has_room_below, from_range(switch_cases)));
  CAPTURE(k.soil, k.tractor, k.fraction);
  const Soil soil = soil_named(k.soil);
  const Tractor tractor = tractor_named(k.tractor);
  const double W = k.fraction * tractor.front_axle_load_N;
  const double b = tractor.tyre.width_m;
  const double sigma_max = rigid_peak_pressure(k), p_low = lowest_ground_pressure(k);
  const ld bekker = bekker_k(soil, tractor);
  for (const double p_g : {sigma_max / 2, std::sqrt(p_low * sigma_max / 2), p_low}) {
    CAPTURE(p_g);
    const TyreContact c = dutycycle::solve_tyre_contact(soil, tractor.tyre, ContactRequest{W, {}}, p_g);
    REQUIRE(c.flat.has_value());
    const ld L = ld(W) / (b * ld(p_g)), z0 = std::pow(ld(p_g) / bekker, 1 / ld(soil.n));
    // 1e-15: one division; 1e-14: one pow.
    CHECK_REL(c.flat->length_m, L, 1e-15);
    CHECK_REL(c.flat->sinkage_m, z0, 1e-14);
    for (const TorqueOptions& o : all_options)
      check_terms(dutycycle::tyre_torque_terms(soil, tractor, c, o),
                  expected_flat_terms(soil, tractor, W, p_g, L, z0, o), o);
  }
}

TEST_CASE("flat patch on a soil that fails first: τ = c + p_g tan φ", "[tyre][switch]") {
  // The catalog soils keep τ = μ p_g on every flat patch they form (the clay fails first only
  // above 106 kPa, where its tyre stays rigid), so make one fail: the fertile loam with
  // μ = 0.9 > tan φ, σ* = c/(μ − tan φ) = 9.5 kPa, far below any p_g.
  Soil soil = soil_named("fertile-loam");
  soil.friction_coefficient = 0.9;
  const Tractor tractor = tractor_named("t6-180");
  const double W = tractor.front_axle_load_N, b = tractor.tyre.width_m;
  const double p_g = 1.2e5;
  const TyreContact c = dutycycle::solve_tyre_contact(soil, tractor.tyre, ContactRequest{W, {}}, p_g);
  REQUIRE(c.flat.has_value());
  REQUIRE(soil.cohesion_Pa + p_g * std::tan(soil.friction_angle_rad) < soil.friction_coefficient * p_g);
  const ld L = ld(W) / (b * ld(p_g)), z0 = std::pow(ld(p_g) / bekker_k(soil, tractor), 1 / ld(soil.n));
  for (const TorqueOptions& o : all_options)
    check_terms(dutycycle::tyre_torque_terms(soil, tractor, c, o),
                expected_flat_terms(soil, tractor, W, p_g, L, z0, o), o);
}

TEST_CASE("a rigid surface: the flexible tyre always flattens, z_0 = 0", "[tyre][asphalt]") {
  const Soil asphalt = soil_named("asphalt");
  const std::string tractor_id = GENERATE(as<std::string>{}, "t4-75-4rm", "t6-180");
  CAPTURE(tractor_id);
  const Tractor tractor = tractor_named(tractor_id);
  const double W = 0.5 * tractor.front_axle_load_N;
  const ContactSolution rigid = dutycycle::solve_contact(asphalt, tractor.tyre, ContactRequest{W, {}});
  // From 0.8 + 0.3 bar to far above the minimal imprint's uniform pressure.
  for (const double p_g : {1.1e5, 1.9e5, 2.7e5, 10 * rigid.peak_pressure_Pa}) {
    CAPTURE(p_g);
    const TyreContact c = dutycycle::solve_tyre_contact(asphalt, tractor.tyre, ContactRequest{W, {}}, p_g);
    REQUIRE(c.flat.has_value());
    CHECK(c.flat->sinkage_m == 0.0);
    const ld L = ld(W) / (tractor.tyre.width_m * ld(p_g));
    for (const TorqueOptions& o : all_options) {
      const TorqueTerms t = dutycycle::tyre_torque_terms(asphalt, tractor, c, o);
      check_terms(t, expected_flat_terms(asphalt, tractor, W, p_g, L, 0, o), o);
      CHECK(t.bulldozing_Nm == 0.0);
      if (o.preset == ModelPreset::extended && o.wheel == WheelFreedom::rolling)
        CHECK(t.rolling_resistance_N == asphalt.rolling_resistance_coefficient * W);  // f_r·W
    }
  }
}

TEST_CASE("monotonic trends in the inflation pressure", "[tyre][trend]") {
  const std::string tractor_id = GENERATE(as<std::string>{}, "t4-75-4rm", "t6-180");
  CAPTURE(tractor_id);
  const Tractor tractor = tractor_named(tractor_id);
  const double p_c = *tractor.tyre.carcass_stiffness_pressure_Pa;
  std::vector<double> inflation;  // 0.8 to 2.4 bar
  for (int i = 0; i <= 16; ++i) inflation.push_back(0.8e5 + i * 0.1e5);

  SECTION("asphalt: lower pressure, larger patch, more torque in every preset") {
    const Soil asphalt = soil_named("asphalt");
    const double W = 0.5 * tractor.front_axle_load_N;
    for (const TorqueOptions& o : all_options) {
      CAPTURE(dutycycle::to_string(o.preset), dutycycle::to_string(o.wheel));
      double last_length = std::numeric_limits<double>::infinity(), last_torque = last_length;
      for (const double p_i : inflation) {
        CAPTURE(p_i);
        const TyreContact c =
            dutycycle::solve_tyre_contact(asphalt, tractor.tyre, ContactRequest{W, {}}, p_i + p_c);
        const double torque =
            dutycycle::hub_torque_Nm(dutycycle::tyre_torque_terms(asphalt, tractor, c, o), 0, 1);
        CHECK(c.flat->length_m < last_length);
        CHECK(torque < last_torque);
        last_length = c.flat->length_m;
        last_torque = torque;
      }
    }
  }
  SECTION("soil: lower pressure, longer patch and less sinkage while the tyre is flat") {
    const std::string soil_id = GENERATE(as<std::string>{}, "standard-sandy-loam", "fertile-loam");
    CAPTURE(soil_id);
    const Soil soil = soil_named(soil_id);
    // The whole front load (the paper preset's): with half of it the minimal imprint spreads the
    // rigid wheel's pressure below 0.9 bar, and a tyre at p_g ≥ 1.1 bar never flattens.
    const double W = tractor.front_axle_load_N;
    double last_length = 0, last_sinkage = 0;
    int flat_cases = 0;
    for (auto p = inflation.rbegin(); p != inflation.rend(); ++p) {  // from high to low pressure
      CAPTURE(*p);
      const TyreContact c =
          dutycycle::solve_tyre_contact(soil, tractor.tyre, ContactRequest{W, {}}, *p + p_c);
      if (!c.flat) continue;
      if (flat_cases++ > 0) {
        CHECK(c.flat->length_m > last_length);
        CHECK(c.flat->sinkage_m < last_sinkage);
      }
      last_length = c.flat->length_m;
      last_sinkage = c.flat->sinkage_m;
    }
    CHECK(flat_cases >= 2);  // the catalog soils do flatten the tyre somewhere in 0.8–2.4 bar
  }
}

TEST_CASE("flat patch: bad pressures and impossible patches are data errors", "[tyre][errors]") {
  const Soil loam = soil_named("fertile-loam");
  const Tractor tractor = tractor_named("t4-75-4rm");
  const double W = tractor.front_axle_load_N;
  for (const double p_g : {0.0, -1e5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    CAPTURE(p_g);
    const std::string message = data_error_of([&] {
      dutycycle::solve_tyre_contact(loam, tractor.tyre, ContactRequest{W, {}}, p_g, "here");
    });
    CHECK_THAT(message, Catch::Matchers::StartsWith("here: ground pressure"));
  }
  // W/(2 b r) = 35 kPa: below it the patch is longer than the tyre's diameter.
  const std::string rim =
      data_error_of([&] { dutycycle::solve_flat_patch(loam, tractor.tyre, W, 3e4, "here"); });
  CHECK_THAT(rim, Catch::Matchers::Contains("not shorter than the tyre's diameter") &&
                      Catch::Matchers::Contains("expected p_g > W/(2 b r) = 35035.7 Pa"));
  Soil n0 = loam;
  n0.n = 0;
  n0.k_c = 0;
  n0.k_phi = 8e4;
  const std::string unbounded = data_error_of([&] { dutycycle::solve_flat_patch(n0, tractor.tyre, W, 9e4); });
  CHECK_THAT(unbounded, Catch::Matchers::Contains("sink without bound"));
  CHECK(dutycycle::solve_flat_patch(n0, tractor.tyre, W, 7e4).sinkage_m == 0.0);
}

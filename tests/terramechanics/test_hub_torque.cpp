// Hub torque terms (model.md §6) against the independent long-double reference
// (tests/terramechanics/reference_model.hpp: nested adaptive Gauss–Kronrod 61 in long double, the
// two-dimensional terms as genuine 2-D quadratures, kink of min() found by bisection). The
// library uses closed forms and fixed rules instead (model.md §8); 1e-12 relative on every term
// is the target, about 1e-15 what it reaches.
#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>

#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"
#include "dutycycle/terramechanics/bulldozing.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "dutycycle/terramechanics/hub_torque.hpp"
#include "support/test_support.hpp"
#include "terramechanics/reference_adapters.hpp"

using namespace dutycycle::test;

namespace {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using dutycycle::ContactRequest;
using dutycycle::ContactSolution;
using dutycycle::ModelPreset;
using dutycycle::TorqueOptions;
using dutycycle::TorqueTerms;
using dutycycle::WheelFreedom;
using ld = long double;

using reference_adapters::soil_named;
using reference_adapters::tractor_named;

using reference_adapters::digits20;
using reference_adapters::rel_diff;
using reference_adapters::to_ref;

struct Variant {
  const char* name;
  TorqueOptions options;
  dutycycle_ref::Preset ref;
};

const Variant variants[] = {
    {"paper", {ModelPreset::paper, WheelFreedom::rolling}, dutycycle_ref::Preset::paper},
    {"extended/rolling", {ModelPreset::extended, WheelFreedom::rolling}, dutycycle_ref::Preset::rolling},
    {"extended/locked", {ModelPreset::extended, WheelFreedom::locked}, dutycycle_ref::Preset::locked},
};

}  // namespace

TEST_CASE("hegedus_coefficients: D1 is the Rankine passive coefficient 2·√Nφ", "[torque][reference]") {
  const double phi_deg = GENERATE(0.0, 6.0, 15.0, 29.0, 29.8, 35.0, 45.0);
  CAPTURE(phi_deg);
  const double phi = phi_deg * 3.14159265358979323846 / 180;
  const auto k = dutycycle::hegedus_coefficients(phi);
  const ld N_phi = std::pow(std::tan(dutycycle_ref::pi / 4 + ld(phi) / 2), 2);
  // 1e-14: cot and tan in double, a few ulp each; the identity is exact.
  CHECK_REL(k.D1, 2 * std::sqrt(N_phi), 1e-14);
  // 1e-14: D2 = cot X_c + cot² X_c·tan φ, same evaluation count.
  CHECK_REL(k.D2, dutycycle_ref::hegedus(phi).D2, 1e-14);
  // R_b(z) = D1 (c z + D2 ρ z²/2). 1e-14: arithmetic on the coefficients above.
  for (const double z : {0.01, 0.1, 0.4}) {
    CAPTURE(z);
    const auto h = dutycycle_ref::hegedus(phi);
    CHECK_REL(dutycycle::bulldozing_resistance_N_per_m(k, 3100.0, 14000.0, z),
              h.D1 * (3100.0L * z + h.D2 * 14000.0L * ld(z) * z / 2), 1e-14);
  }
}

TEST_CASE("shear_limit_Pa: min(μσ, c + σ tan φ), μσ on a rigid surface", "[torque][reference]") {
  const auto clay = soil_named("moist-heavy-clay");  // μ > tan φ: the min switches
  const auto asphalt = soil_named("asphalt");
  for (const double sigma : {0.0, 1e3, 5e4, 1.0612e5, 2e5, 1e6}) {
    CAPTURE(sigma);
    const ld mc = clay.cohesion_Pa + sigma * std::tan(ld(clay.friction_angle_rad));
    // 1e-15: one multiply-add.
    CHECK_REL(dutycycle::shear_limit_Pa(clay, sigma), std::fmin(clay.friction_coefficient * ld(sigma), mc),
              1e-15);
    CHECK_REL(dutycycle::shear_limit_Pa(asphalt, sigma), asphalt.friction_coefficient * ld(sigma), 1e-15);
  }
}

TEST_CASE("default_wheel_load_fraction: paper 1.0, extended 0.5", "[torque]") {
  CHECK(dutycycle::default_wheel_load_fraction(ModelPreset::paper) == 1.0);
  CHECK(dutycycle::default_wheel_load_fraction(ModelPreset::extended) == 0.5);
}

namespace {

/// All terms of `terms` against the reference for the same case.
void check_terms_against_reference(const dutycycle::Soil& soil, const dutycycle::Tractor& tractor,
                                   const dutycycle_ref::Contact& ref_contact, const Variant& v,
                                   const TorqueTerms& t) {
  CAPTURE(v.name);
  const auto ref = dutycycle_ref::torque_terms(to_ref(soil), to_ref(tractor), ref_contact, v.ref);
  CHECK(t.preset == v.options.preset);
  if (v.options.preset == ModelPreset::extended) CHECK(t.wheel == v.options.wheel);
  CHECK(t.kingpin_angle_rad == tractor.kingpin_angle_rad);
  // 1e-12 on every term: model.md §8's target (θs's error, ~1e-15, enters each term once).
  CHECK_REL(t.kingpin_ground_offset_m, ref.d, 1e-12);
  CHECK_REL(t.shear_Nm, ref.shear, 1e-12);
  if (soil.rigid) {
    CHECK(t.bulldozing_Nm == 0.0);  // no soil to push on a rigid surface
  } else {
    CHECK_REL(t.bulldozing_Nm, ref.bulldozing, 1e-12);
  }
  if (v.ref == dutycycle_ref::Preset::rolling) {
    CHECK_REL(t.rolling_resistance_N, ref.rolling_resistance, 1e-12);
    CHECK_REL(t.rolling_Nm, ref.rolling, 1e-12);
  } else {
    CHECK(t.rolling_resistance_N == 0.0);  // header: 0 unless extended + rolling
    CHECK(t.rolling_Nm == 0.0);
  }
  CHECK_REL(t.lift_amplitude_Nm, ref.lift_amplitude, 1e-12);
}

}  // namespace

TEST_CASE("compute_torque_terms: every tractor × soil, both presets, against the reference",
          "[torque][reference]") {
  const std::string soil_id =
      GENERATE(as<std::string>{}, "standard-sandy-loam", "fertile-loam", "moist-heavy-clay", "asphalt");
  const std::string tractor_id = GENERATE(as<std::string>{}, "t4-75-4rm", "t6-180");
  const double fraction = GENERATE(1.0, 0.5);
  CAPTURE(soil_id, tractor_id, fraction);
  const auto soil = soil_named(soil_id);
  const auto tractor = tractor_named(tractor_id);
  const double W = fraction * tractor.front_axle_load_N;
  const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
  const auto ref_contact = dutycycle_ref::solve_contact(to_ref(soil), to_ref(tractor), W);
  for (const Variant& v : variants) {
    check_terms_against_reference(soil, tractor, ref_contact, v,
                                  dutycycle::compute_torque_terms(soil, tractor, c, v.options));
  }
}

TEST_CASE("compute_torque_terms: the kink of min(μσ, c + σ tan φ) inside the contact",
          "[torque][reference]") {
  // The shipped soils never reach the Mohr–Coulomb branch under these loads (on the clay σ stays
  // below c/(μ − tan φ) = 106 kPa; on the loams μ < tan φ), so modify two: the clay with a
  // lower cohesion (n = 0.11: the kink sits close to the contact edge, where σ ~ (θs − θ)^n
  // climbs steeply), and the fertile loam with μ = 0.9 > tan φ (n = 1.01: a kink well inside).
  // Each with the load balance and with a forced sinkage.
  const std::string variant = GENERATE(as<std::string>{}, "clay c=5 kPa", "loam mu=0.9");
  CAPTURE(variant);
  auto soil = soil_named(variant == "clay c=5 kPa" ? "moist-heavy-clay" : "fertile-loam");
  if (variant == "clay c=5 kPa")
    soil.cohesion_Pa = 5000.0;
  else
    soil.friction_coefficient = 0.9;
  const auto tractor = tractor_named("t6-180");
  const double W = tractor.front_axle_load_N;
  for (const bool forced : {false, true}) {
    CAPTURE(forced);
    const ContactRequest request = forced ? ContactRequest{W, 0.2} : ContactRequest{W, std::nullopt};
    const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, request);
    const auto ref_contact = forced ? dutycycle_ref::solve_forced(to_ref(soil), to_ref(tractor), W, 0.2)
                                    : dutycycle_ref::solve_contact(to_ref(soil), to_ref(tractor), W);
    const ld t_kink = dutycycle_ref::kink_t(to_ref(soil), ref_contact);
    CAPTURE(digits20(t_kink), digits20(ref_contact.theta_s));
    REQUIRE(t_kink > 0);  // the kink lies inside the contact
    REQUIRE(t_kink < ref_contact.theta_s);
    for (const Variant& v : variants) {
      check_terms_against_reference(soil, tractor, ref_contact, v,
                                    dutycycle::compute_torque_terms(soil, tractor, c, v.options));
    }
  }
}

TEST_CASE("extended lever with d = 0 on a rigid contact", "[torque][reference]") {
  const auto asphalt = soil_named("asphalt");
  auto tractor = tractor_named("t6-180");
  tractor.kingpin_offset_m = 0.0;   // e = 0
  tractor.kingpin_angle_rad = 0.0;  // δ = 0, so d = e + (r − zs) tan δ = 0
  const double b = tractor.tyre.width_m;
  const double W = 10000.0;
  const TorqueOptions rolling{ModelPreset::extended, WheelFreedom::rolling};
  const TorqueOptions locked{ModelPreset::extended, WheelFreedom::locked};

  SECTION("catalog radius: rolling and locked levers coincide") {
    const ContactSolution c = dutycycle::solve_contact(asphalt, tractor.tyre, ContactRequest{W, {}});
    const TorqueTerms tr = dutycycle::compute_torque_terms(asphalt, tractor, c, rolling);
    const TorqueTerms tl = dutycycle::compute_torque_terms(asphalt, tractor, c, locked);
    CHECK(tr.kingpin_ground_offset_m == 0.0);
    CHECK(tl.kingpin_ground_offset_m == 0.0);
    // 1e-14: with d = 0 the two levers are the same width integral (the same code then).
    CHECK_REL(tl.shear_Nm, ld(tr.shear_Nm), 1e-14);
    CHECK(tr.rolling_Nm == 0.0);  // M_roll = d·R_c with d = 0
    CHECK(tr.lift_amplitude_Nm == 0.0);
  }

  SECTION("r = 1e4·b: the strip is flat, M_sh → μ·W·b·(√2 + ln(1 + √2))/6") {
    tractor.tyre.radius_m = 1e4 * b;
    const double r = tractor.tyre.radius_m;
    const ContactSolution c = dutycycle::solve_contact(asphalt, tractor.tyre, ContactRequest{W, {}});
    const TorqueTerms tr = dutycycle::compute_torque_terms(asphalt, tractor, c, rolling);
    const TorqueTerms tl = dutycycle::compute_torque_terms(asphalt, tractor, c, locked);
    const ld sqrt2 = std::sqrt(2.0L);
    // Mean distance of a square's points from its centre: b·(√2 + ln(1 + √2))/6 = 0.3826·b.
    const ld flat = ld(asphalt.friction_coefficient) * W * b * (sqrt2 + std::log1p(sqrt2)) / 6;
    // On the cylinder x = r sin θ spans exactly [−b/2, b/2] and the arm is √(x² + y²), but the
    // area element r dθ = dx/√(1 − x²/r²) exceeds dx by at most x²/(2r²) ≤ b²/(8r²) = 1.25e-9:
    // M_sh/flat − 1 lies in (0, b²/(8r²)] (the reference puts it at 5.1e-10). Tolerance: that
    // bound plus 1e-12 for the quadrature.
    const ld curvature = ld(b) * b / (8 * ld(r) * r);
    CHECK_REL(tr.shear_Nm, flat, curvature + 1e-12);
    CHECK_REL(tl.shear_Nm, flat, curvature + 1e-12);
    CHECK(tr.shear_Nm > flat * (1 - 1e-12));  // the curvature only adds area
    // 1e-14: identical integrands with d = 0.
    CHECK_REL(tl.shear_Nm, ld(tr.shear_Nm), 1e-14);
    // And the reference for this very geometry. 1e-12: the torque-term target.
    const auto ref_contact = dutycycle_ref::solve_contact(to_ref(asphalt), to_ref(tractor), W);
    CHECK_REL(tr.shear_Nm, dutycycle_ref::shear_extended(to_ref(asphalt), to_ref(tractor), ref_contact, 0),
              1e-12);
    // The reference itself against the flat limit (self-check, same bound).
    CHECK_REL(dutycycle_ref::shear_extended(to_ref(asphalt), to_ref(tractor), ref_contact, 0), flat,
              curvature + 1e-15);
  }
}

TEST_CASE("hub_torque_Nm and lift_torque_Nm: the per-side formula of each preset", "[torque]") {
  const std::string soil_id = GENERATE(as<std::string>{}, "moist-heavy-clay", "asphalt");
  const std::string tractor_id = GENERATE(as<std::string>{}, "t4-75-4rm", "t6-180");
  CAPTURE(soil_id, tractor_id);
  const auto soil = soil_named(soil_id);
  const auto tractor = tractor_named(tractor_id);
  const double cd = std::cos(tractor.kingpin_angle_rad);

  for (const Variant& v : variants) {
    CAPTURE(v.name);
    const bool paper = v.options.preset == ModelPreset::paper;
    const double W = dutycycle::default_wheel_load_fraction(v.options.preset) * tractor.front_axle_load_N;
    const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, ContactRequest{W, {}});
    const TorqueTerms t = dutycycle::compute_torque_terms(soil, tractor, c, v.options);
    const ld friction = ld(t.shear_Nm) + t.bulldozing_Nm + t.rolling_Nm;
    const ld scale = friction + std::fabs(t.lift_amplitude_Nm);
    REQUIRE(t.lift_amplitude_Nm > 0);  // the linkage works against the restoring torque
    for (const double gamma : {-0.9, -0.3, 0.0, 0.2, 0.55, 1.0}) {
      // Lift law: paper A·sin(γ/2) (Eq. 3.17), extended A·sin γ.
      const ld lift =
          paper ? t.lift_amplitude_Nm * std::sin(ld(gamma) / 2) : t.lift_amplitude_Nm * std::sin(ld(gamma));
      CAPTURE(gamma);
      // 1e-14 of the magnitude: one sine and one product.
      CHECK(std::fabs(dutycycle::lift_torque_Nm(t, gamma) - lift) <= 1e-14L * scale);
      for (const double s : {-1.0, -0.25, 0.0, 0.6, 1.0}) {
        CAPTURE(s);
        // paper:    M = cos δ·[s·(M_sh + M_bu) + M_lift]   (the sum projected on the kingpin)
        // extended: M = s·cos δ·(M_sh + M_bu + M_roll) + M_lift   (lift already about it)
        const ld expected = paper ? cd * (s * friction + lift) : s * cd * friction + lift;
        // 1e-14 of the magnitude: a few products and sums of the terms.
        CHECK(std::fabs(dutycycle::hub_torque_Nm(t, gamma, s) - expected) <= 1e-14L * scale);
      }
      // Sign: friction opposes the motion, so the torque to supply is larger moving +γ.
      CHECK(dutycycle::hub_torque_Nm(t, gamma, 1.0) > dutycycle::hub_torque_Nm(t, gamma, -1.0));
      // Odd symmetry: the mirror motion needs the mirror torque.
      CHECK(std::fabs(dutycycle::hub_torque_Nm(t, -gamma, -1.0) + dutycycle::hub_torque_Nm(t, gamma, 1.0)) <=
            1e-14L * scale);
    }
    // At γ = 0 only friction remains; the lift torque points back to centre (restoring).
    // 1e-14: a few products.
    CHECK_THAT(dutycycle::hub_torque_Nm(t, 0.0, 1.0), WithinRel(static_cast<double>(cd * friction), 1e-14));
    CHECK(dutycycle::lift_torque_Nm(t, 0.4) > 0);
  }
}

TEST_CASE("compute_torque_terms: the lever values model.md §6 quotes for T6.180 under 27.8 kN", "[torque]") {
  // model.md §6 compares an SCM simulation with this model for the T6.180 wheel under the
  // whole front load: paper lever 1152 (fertile loam) and 1607 N·m (moist heavy clay),
  // two-component lever 2066 and 2045 N·m. These reproduce as the paper shear on the loam
  // (1152.2; + bulldozing would be 1152.6), paper shear + paper bulldozing on the clay
  // (1586.6 + 20.3), and the extended rolling shear alone (2066.4, 2044.6).
  // ±0.5 N·m: the quoted values are rounded to 1 N·m. These pin the library to the quote; the
  // independent evaluation (the mpmath reference, and soil-sinkage against it to 1e-9) is
  // tests/cli/test_quoted_figures.py.
  const auto tractor = tractor_named("t6-180");
  const double W = tractor.front_axle_load_N;
  const auto loam = soil_named("fertile-loam");
  const auto clay = soil_named("moist-heavy-clay");
  const ContactSolution cl = dutycycle::solve_contact(loam, tractor.tyre, ContactRequest{W, {}});
  const ContactSolution cc = dutycycle::solve_contact(clay, tractor.tyre, ContactRequest{W, {}});
  const TorqueOptions paper{ModelPreset::paper, WheelFreedom::rolling};
  const TorqueOptions rolling{ModelPreset::extended, WheelFreedom::rolling};
  const auto pl = dutycycle::compute_torque_terms(loam, tractor, cl, paper);
  const auto pc = dutycycle::compute_torque_terms(clay, tractor, cc, paper);
  const auto el = dutycycle::compute_torque_terms(loam, tractor, cl, rolling);
  const auto ec = dutycycle::compute_torque_terms(clay, tractor, cc, rolling);
  CHECK_THAT(pl.shear_Nm, WithinAbs(1152, 0.5));
  CHECK_THAT(pc.shear_Nm + pc.bulldozing_Nm, WithinAbs(1607, 0.5));
  CHECK_THAT(el.shear_Nm, WithinAbs(2066, 0.5));
  CHECK_THAT(ec.shear_Nm, WithinAbs(2045, 0.5));
}

TEST_CASE("compute_torque_terms: random soils (n from 0.1 to 1.3), with and without the kink, all presets",
          "[torque][reference]") {
  std::mt19937_64 rng(20240614);
  const auto uniform = [&](double a, double b) {
    return a + (b - a) * std::generate_canonical<double, 53>(rng);
  };
  int kinks = 0, forced_left_out = 0;
  for (int i = 0; i < 40; ++i) {
    auto soil = soil_named("moist-heavy-clay");
    soil.n = uniform(0.1, 1.3);
    soil.k_c = uniform(0.0, 5000.0);
    soil.k_phi = std::exp(uniform(std::log(1e5), std::log(6e6)));
    soil.cohesion_Pa = std::exp(uniform(std::log(500.0), std::log(40000.0)));
    soil.friction_angle_rad = uniform(2.0, 35.0) * dutycycle_ref::pi / 180;
    soil.friction_coefficient = uniform(0.2, 0.9);
    soil.unit_weight_N_per_m3 = uniform(12000.0, 21000.0);
    const auto tractor = tractor_named(i % 2 ? "t6-180" : "t4-75-4rm");
    const ld W_max = dutycycle_ref::max_load(to_ref(soil), to_ref(tractor));
    const double W = static_cast<double>(W_max * std::exp(uniform(std::log(1e-3), std::log(0.9))));
    // Every fourth case a forced sinkage instead of the load balance.
    const bool forced = i % 4 == 3;
    const double zs = uniform(0.05, 0.4) * tractor.tyre.radius_m;
    CAPTURE(i, soil.n, soil.k_c, soil.k_phi, soil.cohesion_Pa, soil.friction_angle_rad,
            soil.friction_coefficient, W, forced, zs);
    const ContactSolution c =
        dutycycle::solve_contact(soil, tractor.tyre, forced ? ContactRequest{W, zs} : ContactRequest{W, {}});
    const auto ref_contact = forced ? dutycycle_ref::solve_forced(to_ref(soil), to_ref(tractor), W, zs)
                                    : dutycycle_ref::solve_contact(to_ref(soil), to_ref(tractor), W);
    if (forced && ref_contact.L < tractor.tyre.width_m) {  // the reference has no imprint for it
      ++forced_left_out;
      continue;
    }
    // 1e-12: model.md §8's target.
    CHECK_REL(c.theta_s_rad, ref_contact.theta_s, 1e-12);
    if (dutycycle_ref::kink_t(to_ref(soil), ref_contact) > 0) ++kinks;
    for (const Variant& v : variants)
      check_terms_against_reference(soil, tractor, ref_contact, v,
                                    dutycycle::compute_torque_terms(soil, tractor, c, v.options));
  }
  // The draw covers soils with and without the kink.
  CHECK(kinks >= 8);
  CHECK(kinks <= 32);
  // Of the 10 forced sinkages, those shallower than the minimal imprint are left out (counted,
  // not skipped in silence; 1 with this seed): the others are compared.
  CHECK(forced_left_out <= 2);
}

TEST_CASE("compute_torque_terms: the kink swept from the contact edge to its centre",
          "[torque][reference][sweep]") {
  // σ* = c/(μ − tan φ) set to σ(θ*) for a kink at θ* = f·θs, from the centre (f → 0) to the edge
  // (f → 1); θs/2 is where the library switches between its two forms of E(φ*) (model.md §8).
  // (Closer to the edge than f = 0.999 the reference itself loses digits: its adaptive rule cannot
  // resolve the (θs − θ)^n edge next to a split point 1e-19 rad away.)
  const std::string soil_id =
      GENERATE(as<std::string>{}, "moist-heavy-clay", "standard-sandy-loam", "fertile-loam");
  const bool forced = GENERATE(false, true);
  auto soil = soil_named(soil_id);
  soil.friction_coefficient = 0.9;  // above tan φ on all three
  const auto tractor = tractor_named("t6-180");
  const double W = tractor.front_axle_load_N;
  const ContactRequest request = forced ? ContactRequest{W, 0.2} : ContactRequest{W, std::nullopt};
  const ContactSolution c = dutycycle::solve_contact(soil, tractor.tyre, request);
  for (const double f : {0.001, 0.1, 0.45, 0.499, 0.501, 0.55, 0.9, 0.99, 0.999}) {
    const double sigma_kink = dutycycle::contact_pressure_Pa(c, f * c.theta_s_rad);
    soil.cohesion_Pa = sigma_kink * (soil.friction_coefficient - std::tan(soil.friction_angle_rad));
    CAPTURE(soil_id, forced, f, soil.cohesion_Pa);
    const auto ref_contact = forced ? dutycycle_ref::solve_forced(to_ref(soil), to_ref(tractor), W, 0.2)
                                    : dutycycle_ref::solve_contact(to_ref(soil), to_ref(tractor), W);
    const ld t_kink = dutycycle_ref::kink_t(to_ref(soil), ref_contact);
    REQUIRE(t_kink > 0);
    REQUIRE(t_kink < ref_contact.theta_s);
    for (const Variant& v : variants)
      check_terms_against_reference(soil, tractor, ref_contact, v,
                                    dutycycle::compute_torque_terms(soil, tractor, c, v.options));
  }
}

TEST_CASE("extended locked lever: the kingpin's ground point near the tyre's edge and inside its width",
          "[torque][reference]") {
  // The width integral Λ has singularities at θ = ±i·asinh(|d ± b/2|/r) (model.md §8): a kingpin
  // ground point close to the tyre's edge puts one next to the contact centre, inside the width
  // adds the x² ln x of the centre. Vary d − b/2 over five decades and through zero.
  const auto soil = soil_named("fertile-loam");
  const auto base = tractor_named("t6-180");
  const double b = base.tyre.width_m, r = base.tyre.radius_m;
  const double W = 0.5 * base.front_axle_load_N;
  const ContactSolution c = dutycycle::solve_contact(soil, base.tyre, ContactRequest{W, {}});
  const auto ref_contact = dutycycle_ref::solve_contact(to_ref(soil), to_ref(base), W);
  const Variant locked = variants[2];
  for (const double offset : {0.3, 0.05, 1e-2, 1e-3, 1e-4, 1e-5, 0.0, -1e-4, -1e-2, -0.3, -0.45, -0.9}) {
    CAPTURE(offset);
    auto tractor = base;
    // d = e + (r − zs)·tan δ = b/2 + offset·b
    tractor.kingpin_offset_m = b / 2 + offset * b - (r - c.sinkage_m) * std::tan(tractor.kingpin_angle_rad);
    check_terms_against_reference(soil, tractor, ref_contact, locked,
                                  dutycycle::compute_torque_terms(soil, tractor, c, locked.options));
  }
}

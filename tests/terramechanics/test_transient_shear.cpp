// The transient shear-displacement contact (model.md §10) on the plastic sinkage field (§14)
// against independent references: the static presets' torque terms in their limits at the first
// sample, where the wheel sits in §5's pit (themselves checked against the long-double reference
// model), a closed form derived for a uniform square patch, a finite-difference check of the
// vehicle kinematics, the sinkage field's own outputs reaching the torque, symmetry, energy and
// the grid's own convergence.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "dutycycle/terramechanics/hub_torque.hpp"
#include "dutycycle/terramechanics/rolling_arc.hpp"
#include "dutycycle/terramechanics/transient/transient_contact.hpp"
#include "dutycycle/terramechanics/vehicle_motion.hpp"
#include "support/test_support.hpp"
#include "terramechanics/reference_adapters.hpp"

namespace {

using namespace dutycycle;
using namespace dutycycle::test;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using reference_adapters::soil_named;
using reference_adapters::to_ref;
using reference_adapters::tractor_named;
using ld = long double;

constexpr double omega_eps = 0.5 * deg;  // model.md §6's default
/// K_e, SCM's default order (model.md §14), set on the soil here: the catalogs' key is read by
/// the use case, not by these tests.
constexpr double unloading_modulus = 2e8;

/// model.md §10's representative shear-deformation moduli.
double representative_Ks(const std::string& soil) {
  if (soil == "asphalt") return 0.005;
  if (soil == "standard-sandy-loam") return 0.025;
  if (soil == "fertile-loam") return 0.015;
  return 0.006;  // moist heavy clay
}

struct Wheel {
  Soil soil;
  Tractor tractor;
  ContactSolution contact;
  TransientModel model;
  TransientState state;
};

/// One wheel at half the front-axle load (the extended preset's default, model.md §5); K_s by
/// default the representative value, d (K's distance from C) by default Eq. 3.17's.
Wheel make_wheel(const std::string& soil, const std::string& tractor, WheelFreedom wheel,
                 std::optional<double> Ks = std::nullopt, TransientGrid grid = {},
                 std::optional<double> d = std::nullopt, WheelSide side = WheelSide::right,
                 const SinkageFieldOptions& sinkage_field = {}) {
  Wheel w{soil_named(soil), tractor_named(tractor), {}, {}, {}};
  if (!w.soil.rigid) w.soil.elastic_unloading_modulus_Pa_per_m = unloading_modulus;
  w.contact = solve_contact(w.soil, w.tractor.tyre, {0.5 * w.tractor.front_axle_load_N, std::nullopt});
  TransientOptions o;
  o.wheel = wheel;
  o.shear_deformation_modulus_m = Ks.value_or(representative_Ks(soil));
  o.grid = grid;
  o.omega_eps_rad_per_s = omega_eps;
  o.kingpin_ground_offset_m = d;
  o.sinkage_field = sinkage_field;
  w.model = make_transient_model(w.soil, w.tractor, w.contact, side, o);
  w.state = make_transient_state(w.model);
  return w;
}

/// A pivot (V = 0) from the wheel's current angle γ0 to γ0 + sweep at a constant rate.
TransientOutputs pivot(Wheel& w, double gamma0, double sweep, double rate, double dt) {
  const int n = int(std::lround(std::abs(sweep / rate) / dt));
  const double signed_rate = sweep >= 0 ? std::abs(rate) : -std::abs(rate);
  TransientOutputs out;
  for (int s = 1; s <= n; ++s) {
    WheelMotion m;
    m.hub_rate_rad_per_s = signed_rate;
    m.hub_angle_rad = gamma0 + signed_rate * dt * s;
    out = step(w.model, w.state, m, dt);
  }
  return out;
}

/// M(h) = M* + c h^p from three grids refined by 2: the observed order p and the extrapolate M*.
struct Richardson {
  double order, limit;
};
Richardson richardson(double coarse, double medium, double fine) {
  const double ratio = (coarse - medium) / (medium - fine);
  const double p = std::log2(ratio);
  return {p, fine + (fine - medium) / (std::pow(2.0, p) - 1.0)};
}

/// The torque `run` gives on 32 × 16, 64 × 32 and 128 × 64 cells, extrapolated; the values in
/// the test's message.
template <class Run>
Richardson refine(const Run& run, double reference) {
  const double coarse = run(TransientGrid{32, 16}), medium = run(TransientGrid{64, 32}),
               fine = run(TransientGrid{128, 64});
  const Richardson r = richardson(coarse, medium, fine);
  UNSCOPED_INFO("grids 32x16, 64x32, 128x64: " << coarse << ", " << medium << ", " << fine << "; reference "
                                               << reference << "; observed order " << r.order
                                               << ", extrapolate " << r.limit);
  return r;
}

/// θ_f by bisection in long double on the one-sided load balance W = b·r·C·I_n(θ_f), I_n by the
/// reference model's substituted Gauss–Kronrod.
ld reference_theta_f(const dutycycle_ref::Soil& s, const dutycycle_ref::Wheel& wheel, ld W) {
  const ld C = dutycycle_ref::bekker_C(s, wheel);
  ld lo = 0, hi = dutycycle_ref::pi / 2;
  for (int i = 0; i < 80; ++i) {
    const ld mid = (lo + hi) / 2;
    (wheel.b * wheel.r * C * dutycycle_ref::load_integral(mid, s.n) < W ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

}  // namespace

TEST_CASE("rolling arc: θ_f from the one-sided load balance with Bekker's C", "[transient][reference]") {
  const char* soil_id = GENERATE("standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  const char* tractor_id = GENERATE("t4-75-4rm", "t6-180");
  CAPTURE(soil_id, tractor_id);
  const Soil soil = soil_named(soil_id);
  const Tractor tractor = tractor_named(tractor_id);
  const double W = 0.5 * tractor.front_axle_load_N;
  const RollingArc arc = solve_rolling_arc(soil, tractor.tyre, W);
  // Independent: long-double bisection on the reference model's load integral.
  const auto s = to_ref(soil);
  const auto wheel = to_ref(tractor);
  const ld C = dutycycle_ref::bekker_C(s, wheel);
  const ld theta_f = reference_theta_f(s, wheel, W);
  // 1e-10: the library's TOMS 748 stops at 52 bits and its I_n (20-node Gauss–Jacobi) is at
  // round-off; the reference bisection is converged to long double.
  CHECK_REL(arc.theta_f_rad, theta_f, 1e-10);
  CHECK_REL(arc.pressure_coefficient_Pa, C, 1e-14);  // one multiply and a pow
  CHECK_REL(arc.sinkage_m, wheel.r * (1 - std::cos(theta_f)), 1e-9);
  // The patch 0 ≤ x ≤ r sin θ_f; 1e-10: θ_f's.
  CHECK_REL(arc.arc_length_m, wheel.r * std::sin(theta_f), 1e-10);
  // The arc carries W: b·r·∫₀^θf σ_f cos θ dθ, the same reference integral at the library's θ_f.
  CHECK_REL(W, wheel.b * wheel.r * C * dutycycle_ref::load_integral(arc.theta_f_rad, s.n), 1e-9);
}

TEST_CASE("rolling arc: a rigid surface has none, an overload is refused", "[transient][errors]") {
  const Tractor t6 = tractor_named("t6-180");
  CHECK_THROWS_AS(solve_rolling_arc(soil_named("asphalt"), t6.tyre, 10000.0), Error);
  CHECK_THROWS_WITH(solve_rolling_arc(soil_named("fertile-loam"), t6.tyre, 1e9),
                    Catch::Contains("rolling arc of 90 degrees"));
  CHECK_THROWS_WITH(solve_rolling_arc(soil_named("fertile-loam"), t6.tyre, -1.0),
                    Catch::Contains("expected a positive, finite load"));
}

TEST_CASE("vehicle motion: Ackermann yaw rate, v_K the derivative of K's ground position",
          "[transient][kinematics]") {
  const VehicleGeometry g{2.65, 1.85};
  const double V = GENERATE(-2.0, 0.0, 1.5, 3.0);
  const double gR = GENERATE(-20.0, 0.0, 12.0), gL = 0.8 * gR;
  CAPTURE(V, gR);
  const double Omega = vehicle_yaw_rate(g, V, gR * deg, gL * deg);
  // Ω = V tan γ̄/ℓ; 1e-15: the formula.
  CHECK_THAT(Omega, WithinAbs(V * std::tan(0.5 * (gR + gL) * deg) / 2.65, 1e-15));
  for (const WheelSide side : {WheelSide::right, WheelSide::left}) {
    const WheelMotion m = wheel_motion(g, side, V, Omega, gR * deg, 0.0);
    // K's ground position while the rear-axle centre drives at V along its heading ψ (ψ̇ = Ω,
    // positive to the right, y to the right): O(t) + R(ψ)·(ℓ, ±t/2). Central difference at t = 0,
    // h = 1e-5 s: truncation ~h²·Ω³·ℓ, far below the 1e-9 m/s asked.
    const double Ky = side_sign(side) * 1.85 / 2;
    const auto K_ground = [&](double t, double& x, double& y) {
      const double psi = Omega * t;
      // The centre of the rear axle follows the circle of radius V/Ω (a line when Ω = 0).
      const double ox = Omega == 0 ? V * t : V / Omega * std::sin(psi);
      const double oy = Omega == 0 ? 0.0 : V / Omega * (1 - std::cos(psi));
      x = ox + std::cos(psi) * 2.65 - std::sin(psi) * Ky;
      y = oy + std::sin(psi) * 2.65 + std::cos(psi) * Ky;
    };
    double x1, y1, x2, y2;
    const double h = 1e-5;
    K_ground(-h, x1, y1);
    K_ground(h, x2, y2);
    CHECK_THAT(m.kingpin_velocity_x_m_per_s, WithinAbs((x2 - x1) / (2 * h), 1e-9));
    CHECK_THAT(m.kingpin_velocity_y_m_per_s, WithinAbs((y2 - y1) / (2 * h), 1e-9));
    // Ackermann: v_K is perpendicular to the line from the turn centre (0, V/Ω) to K.
    if (Omega != 0) {
      const double dot =
          m.kingpin_velocity_x_m_per_s * 2.65 + m.kingpin_velocity_y_m_per_s * (Ky - V / Omega);
      CHECK_THAT(dot, WithinAbs(0.0, 1e-12 * (1 + std::abs(V / Omega))));  // round-off of the products
    }
  }
}

TEST_CASE("transient: a wheel at rest carries no shear", "[transient][limits]") {
  const char* soil_id = GENERATE("asphalt", "fertile-loam", "moist-heavy-clay");
  const WheelFreedom wheel = GENERATE(WheelFreedom::rolling, WheelFreedom::locked);
  CAPTURE(soil_id, to_string(wheel));
  Wheel w = make_wheel(soil_id, "t6-180", wheel);
  const double W = w.contact.wheel_load_N, r = w.model.radius_m;
  for (int s = 0; s < 20; ++s) {
    const TransientOutputs out = step(w.model, w.state, WheelMotion{}, 1e-3);
    // Exactly zero: no motion adds no slip, and a zero field has no stress.
    CHECK(out.shear_Nm == 0.0);
    CHECK(out.mobilised_fraction == 0.0);
    CHECK(out.wheel_speed_rad_per_s == 0.0);
    CHECK(out.bulldozing_Nm == 0.0);  // tanh(0) of each face
    CHECK(out.lift_Nm == 0.0);        // no lift at γ = 0
    // In §5's symmetric pit the normal stress pushes the tread back at the front as much as
    // forward at the rear: R and its moment vanish but for the round-off of the two sums
    // (1e-12 of W and of W·r). A rigid surface reports f_r·W, whose moment needs rolling.
    CHECK_THAT(out.rolling_resistance_N,
               WithinAbs(w.soil.rigid ? w.model.rolling_resistance_rigid_N : 0.0, 1e-12 * W));
    CHECK_THAT(out.rolling_Nm, WithinAbs(0.0, 1e-12 * W * r));
    CHECK_THAT(out.hub_torque_Nm, WithinAbs(0.0, 1e-12 * W * r));
  }
  for (const double j : w.state.jx) CHECK(j == 0.0);
  for (const double j : w.state.jy) CHECK(j == 0.0);
}

TEST_CASE("transient: the first sample sits in §5's pit, on soil with its stresses", "[transient][limits]") {
  const char* soil_id = GENERATE("asphalt", "standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  const char* tractor_id = GENERATE("t4-75-4rm", "t6-180");
  CAPTURE(soil_id, tractor_id);
  Wheel w = make_wheel(soil_id, tractor_id, WheelFreedom::rolling);
  const TransientOutputs out = step(w.model, w.state, WheelMotion{}, 0.0);
  // The sinkage field's first balance reproduces §5's sinkage to its lattice's 5e-5–7e-5
  // (test_wheel_sinkage.cpp; here measured 6.2e-5–8.1e-5 at these loads): 2e-4. A rigid surface keeps §5's
  // chord, exactly.
  if (w.soil.rigid) {
    CHECK(out.sinkage_m == w.contact.sinkage_m);
    CHECK(w.state.sinkage.memory.depth_m.empty());  // no field
  } else {
    CHECK_REL(out.sinkage_m, w.contact.sinkage_m, 2e-4);
  }
  // The cells' capacity sums to §6's ∫τ(σ(θ)) dA over the tread area r dθ dy of §5's contact, the
  // reference model's long-double Gauss–Kronrod on its own solution of the contact.
  const auto s = to_ref(w.soil);
  const auto wheel = to_ref(w.tractor);
  const dutycycle_ref::Contact k = dutycycle_ref::solve_contact(s, wheel, w.contact.wheel_load_N);
  const ld reference =
      2 * wheel.b * wheel.r * dutycycle_ref::theta_integral_with_tau(s, k, [](ld, ld tau) { return tau; });
  double capacity = 0.0;
  for (const double T : w.state.cell_capacity) capacity += T;
  // Rigid: the static tables' tanh-sinh, 1e-9 (measured 6e-15). Soil: τ of each 5 mm lattice
  // interval's mean stress (exact where τ is linear in σ, the interval's mean being the balance's
  // own) and the first sample's settling of s: measured 3.0e-6–5.3e-6, 2e-5.
  CHECK_REL(capacity, reference, w.soil.rigid ? 1e-9 : 2e-5);
}

TEST_CASE("transient: K_s → 0, V = 0, locked reproduces extended locked's shear term at the first sample",
          "[transient][limits][reference]") {
  const char* soil_id = GENERATE("asphalt", "standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  const char* tractor_id = GENERATE("t4-75-4rm", "t6-180");
  CAPTURE(soil_id, tractor_id);
  // One sample of 0.01° from rest: with K_s = 1 nm every cell in contact is fully mobilised along
  // the slip ψ ẑ × (p − K), while the wheel is still in §5's pit (it digs in as it pivots on, so
  // the limit holds at the first sample only, model.md §14: K_e's stiff unloading moves the
  // stress toward the moving faces at once, by 4.5e-3 of the torque after a first sample of 0.1°
  // on loam, 7e-4 after 0.01°).
  const auto run = [&](TransientGrid grid) {
    Wheel w = make_wheel(soil_id, tractor_id, WheelFreedom::locked, 1e-9, grid);
    step(w.model, w.state, WheelMotion{}, 0.0);
    return pivot(w, 0.0, 0.01 * deg, 5 * deg, 0.002).shear_Nm;
  };
  Wheel ref = make_wheel(soil_id, tractor_id, WheelFreedom::locked, 1e-9);
  const double extended =
      compute_torque_terms(ref.soil, ref.tractor, ref.contact, {ModelPreset::extended, WheelFreedom::locked})
          .shear_Nm;
  const double coarse = run(TransientGrid{}), fine = run(TransientGrid{64, 32});
  INFO("32x16 " << coarse << ", 64x32 " << fine << ", extended " << extended);
  // Rigid: the static patch's tables and the midpoint lever, second order: the default grid
  // within 0.2 % (measured 5e-5–1.7e-4; 64 × 32 1.3e-5–4.3e-5). Soil: the sample's own digging-in
  // (linear in its angle, above) and the lever over cells the contact's edge crosses: measured
  // 3.0e-4–7.2e-4 (32 × 16) and 1.7e-4–5.1e-4 (64 × 32), 1.5e-3 for both.
  CHECK_REL(coarse, extended, ref.soil.rigid ? 2e-3 : 1.5e-3);
  CHECK_REL(fine, extended, ref.soil.rigid ? 1e-4 : 1.5e-3);
}

TEST_CASE(
    "transient: a pivot about the contact centre (K = C) gives the 2-D centre lever at the first sample",
    "[transient][limits][reference]") {
  const char* soil_id = GENERATE("asphalt", "fertile-loam", "moist-heavy-clay");
  const WheelFreedom wheel = GENERATE(WheelFreedom::locked, WheelFreedom::rolling);
  CAPTURE(soil_id, to_string(wheel));
  Wheel w = make_wheel(soil_id, "t6-180", wheel, 1e-9, {}, 0.0);
  step(w.model, w.state, WheelMotion{}, 0.0);
  const TransientOutputs out = pivot(w, 0.0, 0.01 * deg, 5 * deg, 0.002);
  // A twist about C rolls nothing: the root finds ω = 0 by symmetry.
  CHECK_THAT(out.wheel_speed_rad_per_s, WithinAbs(0.0, 1e-12));
  const double extended =
      compute_torque_terms(w.soil, w.tractor, w.contact, {ModelPreset::extended, WheelFreedom::rolling})
          .shear_Nm;
  // The default grid's lever with its cone at C (measured 9.0e-4 on asphalt, model.md §10) and,
  // on soil, the first sample's digging-in: measured 1.6e-3 (loam), 1.6e-3 (clay): 3e-3.
  CHECK_REL(out.shear_Nm, extended, 3e-3);
}

TEST_CASE("transient: a pivot about the contact centre digs in, its pit's walls resist the twist",
          "[transient][sinkage]") {
  const char* soil_id = GENERATE("fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  Wheel w = make_wheel(soil_id, "t6-180", WheelFreedom::rolling, std::nullopt, {}, 0.0);
  const TransientOutputs start = step(w.model, w.state, WheelMotion{}, 0.0);
  const double W = w.contact.wheel_load_N;
  double previous_s = start.sinkage_m, previous_M = 0.0, gamma = 0.0;
  for (const double to : {5.0, 10.0, 20.0}) {
    const TransientOutputs out = pivot(w, gamma, to * deg - gamma, 10 * deg, 5e-3);
    gamma = to * deg;
    CAPTURE(to, out.sinkage_m, out.rolling_resistance_N, out.rolling_Nm, out.shear_Nm);
    // The rotated patch's corners press virgin soil: the wheel sinks (model.md §14).
    CHECK(out.sinkage_m > previous_s);
    previous_s = out.sinkage_m;
    // Point symmetry about C (the pit, the tread and the rotation map onto themselves under
    // x, y → −x, −y): the front pushes back as much as the rear forward, R = 0 (1e-9 of W: the
    // sinkage grid keeps the symmetry to its interpolation's round-off).
    CHECK_THAT(out.rolling_resistance_N, WithinAbs(0.0, 1e-9 * W));
    // The free wheel does not roll: ω r below 1e-5 m/s against the corners' 0.05 m/s (the same
    // symmetry, measured 5e-6 rad/s).
    CHECK_THAT(out.wheel_speed_rad_per_s, WithinAbs(0.0, 1e-5));
    // But R's rows do not cancel in moment: where the twist moves the tread's front face forward
    // (the inboard half) it presses the pit's front wall and the other half lifts off its wall,
    // behind the axle the other way round, and the walls' push Σ y·dR turns against the twist:
    // the linkage supplies M_roll in +γ, growing as the walls form (model.md §14).
    CHECK(out.rolling_Nm > previous_M);
    previous_M = out.rolling_Nm;
  }
}

TEST_CASE("transient: a rolling wheel pivoting about an offset K rolls back along its arc",
          "[transient][limits]") {
  // Not extended rolling: the wheel rolls back along the arc of radius d, ω r ≈ −ψ̇ d, and rolls
  // out of its pit: the rear of the tread now presses the pit's rear wall, so the rolling
  // resistance builds up from zero against the (backward) rolling.
  Wheel w = make_wheel("fertile-loam", "t6-180", WheelFreedom::rolling, 1e-9);
  const double rate = 5 * deg, d = w.model.kingpin_ground_offset_m, b = w.model.width_m;
  const TransientOutputs first = pivot(w, 0.0, 0.5 * deg, rate, 5e-3);
  const TransientOutputs out = pivot(w, 0.5 * deg, 9.5 * deg, rate, 5e-3);
  INFO("omega r / (psi_dot d) after 0.5 deg "
       << -first.wheel_speed_rad_per_s * w.model.radius_m / (rate * d) << ", after 10 deg "
       << -out.wheel_speed_rad_per_s * w.model.radius_m / (rate * d) << "; R " << first.rolling_resistance_N
       << " N, " << out.rolling_resistance_N << " N; M_roll " << first.rolling_Nm << ", " << out.rolling_Nm
       << " N m");
  // The free wheel's balance is a capacity-weighted median of the slip across the rows (their
  // levers from K run from d − b/2 to d + b/2), so ω r lies between the rows' extremes; on §10's
  // static patch it was 3.2 % above ψ̇ d (the tread's cos θ), on the sinkage field it follows the
  // capacity toward the pit's rear wall the wheel climbs (measured 0.98 at 0.5°, 0.94 at 10°).
  for (const TransientOutputs* o : {&first, &out}) {
    CHECK(-o->wheel_speed_rad_per_s * w.model.radius_m > rate * std::max(0.0, d - b / 2));
    CHECK(-o->wheel_speed_rad_per_s * w.model.radius_m < rate * (d + b / 2));
  }
  // Rolling backward: R along +x̂ (negative), growing as the wheel climbs its pit's rear wall.
  CHECK(first.rolling_resistance_N < 0.0);
  CHECK(out.rolling_resistance_N < 2 * first.rolling_resistance_N);
  // Its moment resists the pivot: the linkage supplies it in +γ.
  CHECK(first.rolling_Nm > 0.0);
  CHECK(out.rolling_Nm > first.rolling_Nm);
}

TEST_CASE("transient: a straight roll's sinkage and rolling resistance reach the torque",
          "[transient][rolling][sinkage]") {
  // The wheel towed straight on fertile loam at 1 m/s: the same motion drives a bare sinkage
  // field (wheel_sinkage.hpp, whose steady roll test_wheel_sinkage.cpp checks against its
  // closed form); the transient contact's sinkage and R are that field's, and M_roll is R's
  // moment about K, y_K·R (the rows' moment Σy·dR vanishes by the roll's symmetry in y).
  const char* side_name = GENERATE("right", "left");
  const WheelSide side = std::string(side_name) == "right" ? WheelSide::right : WheelSide::left;
  CAPTURE(side_name);
  Wheel w = make_wheel("fertile-loam", "t6-180", WheelFreedom::rolling, std::nullopt, {}, std::nullopt, side);
  WheelSinkageState bare = make_wheel_sinkage_state(*w.model.sinkage);
  const double V = 1.0, dt = 5e-3;
  WheelMotion m;
  m.kingpin_velocity_x_m_per_s = m.vehicle_speed_m_per_s = V;
  TransientOutputs out;
  SinkageOutputs alone;
  for (int s = 0; s < 200; ++s) {  // 1 m, more than a patch length (model.md §14: steady within one)
    out = step(w.model, w.state, m, dt);
    for (int k = 0; k < out.substeps; ++k)
      alone = step_sinkage(*w.model.sinkage, bare, SoilMotion{V, 0.0, 0.0}, w.contact.wheel_load_N,
                           dt / out.substeps);
  }
  // The same calls in the same order: bit for bit.
  CHECK(out.sinkage_m == alone.sinkage_m);
  CHECK(out.rolling_resistance_N == alone.rolling_resistance_N);
  CHECK(out.rolling_resistance_N > 0.0);       // rolling forward: along −x̂
  CHECK(out.sinkage_m > w.contact.sinkage_m);  // deeper than the pit, toward the rolling sinkage
  // About K = (0, y_K): the soil's force −R x̂ at y = 0 has the moment −y_K·R, the linkage's is
  // y_K·R (model.md §10's sign for d·R_c against a forward roll, K inboard): negative for the
  // right wheel (y_K = −d), positive for the left.
  const double yK = w.model.kingpin_y_m;
  CHECK_THAT(alone.rolling_resistance_y_moment_Nm, WithinAbs(0.0, 1e-9 * out.rolling_resistance_N));
  CHECK_THAT(out.rolling_Nm, WithinAbs(yK * out.rolling_resistance_N, 1e-9 * out.rolling_resistance_N));
  CHECK((side == WheelSide::right ? out.rolling_Nm < 0.0 : out.rolling_Nm > 0.0));
  // The hub torque assembles the terms as model.md §10 says.
  CHECK_THAT(out.hub_torque_Nm, WithinAbs(std::cos(w.tractor.kingpin_angle_rad) *
                                                  (out.shear_Nm + out.rolling_Nm + out.bulldozing_Nm) +
                                              out.lift_Nm,
                                          1e-12 * std::abs(out.rolling_Nm)));
  // Steady: the next 0.25 m change s and R by less than 0.5 % (measured: the field settles within
  // about one patch length on loam, model.md §14).
  TransientOutputs later;
  for (int s = 0; s < 50; ++s) later = step(w.model, w.state, m, dt);
  CHECK_REL(later.sinkage_m, out.sinkage_m, 5e-3);
  CHECK_REL(later.rolling_resistance_N, out.rolling_resistance_N, 5e-3);
}

namespace {

/// The torque of a locked square patch of half-side c under a uniform shear limit τ0, pivoting
/// from rest about its centre to the angle ψ, derived by hand (model.md §10 "Closed form"):
/// a soil element at radius ρ slips ρ·Δ, Δ the angle turned since it entered the patch, along
/// the tangent, so M = τ0 ∫ρ² ∫(1 − e^{−ρΔ/K}) dφ dρ. Within ρ ≤ c no element has left: Δ = ψ
/// all round. For c < ρ < c√2 the circle is inside the square on four arcs of length
/// A = π/2 − 2 acos(c/ρ); an element a distance s from its arc's end (in the sense it came from)
/// has Δ = min(ψ, s), and ∫₀^A (1 − e^{−ρ min(ψ, s)/K}) ds is elementary.
ld square_pivot_torque(ld tau0, ld c, ld K, ld psi) {
  const auto arc = [&](ld rho) {
    const ld A = dutycycle_ref::pi / 2 - 2 * std::acos(c / rho);
    const ld e = -std::expm1(-rho * psi / K);
    if (A <= psi) return A + (K / rho) * std::expm1(-rho * A / K);
    return psi - (K / rho) * e + (A - psi) * e;
  };
  const ld inner = dutycycle_ref::gk(
      [&](ld rho) { return rho * rho * 2 * dutycycle_ref::pi * -std::expm1(-rho * psi / K); }, 0, c);
  // A(ρ*) = ψ: the integrand's kink; A ~ √(c√2 − ρ) at the corner, which the adaptive rule takes.
  const ld corner = c * std::sqrt(ld(2)), kink = c / std::cos((dutycycle_ref::pi / 2 - psi) / 2);
  const auto outer = [&](ld rho) { return rho * rho * 4 * arc(rho); };
  const ld ring = kink < corner ? dutycycle_ref::gk(outer, c, kink) + dutycycle_ref::gk(outer, kink, corner)
                                : dutycycle_ref::gk(outer, c, corner);
  return tau0 * (inner + ring);
}

}  // namespace

TEST_CASE("transient: a uniform square pivoting about its centre follows the closed form",
          "[transient][reference]") {
  // Asphalt (uniform pressure over the minimal imprint, a b × b square) on a tyre of r = 1 km, so
  // that the tread area r dθ is the flat dx to 3e-8; locked, K = C, K_s = 5 mm.
  Soil asphalt = soil_named("asphalt");
  Tractor t6 = tractor_named("t6-180");
  t6.tyre.radius_m = 1000.0;
  const double W = 0.5 * t6.front_axle_load_N, b = t6.tyre.width_m, Ks = 0.005;
  const ContactSolution contact = solve_contact(asphalt, t6.tyre, {W, std::nullopt});
  const ld tau0 = ld(asphalt.friction_coefficient) * W / (ld(b) * b);
  const auto run = [&](TransientGrid grid, double angle) {
    TransientOptions o;
    o.wheel = WheelFreedom::locked;
    o.shear_deformation_modulus_m = Ks;
    o.grid = grid;
    o.omega_eps_rad_per_s = omega_eps;
    o.kingpin_ground_offset_m = 0.0;
    Wheel w{asphalt, t6, contact, make_transient_model(asphalt, t6, contact, WheelSide::right, o), {}};
    w.state = make_transient_state(w.model);
    return pivot(w, 0.0, angle, 5 * deg, 5e-3).shear_Nm;
  };
  for (const double angle : {1.0, 2.0, 5.0, 10.0}) {
    CAPTURE(angle);
    const ld reference = square_pivot_torque(tau0, b / 2, Ks, angle * deg);
    // 5e-3 on 16 × 16 and 3e-3 on 32 × 32 and 64 × 64: the interior is exact (a rigid rotation
    // carries the linear field ψ ẑ × p), the error is the layers of fresh soil that enter at
    // the corners, thinner than a cell at these angles; measured 4.5e-3 (16², 1°) and at most
    // 1.6e-3 from 32² on, a level that does not shrink further with the grid (128²: 1.3e-3).
    CHECK_REL(run({16, 16}, angle * deg), reference, 5e-3);
    CHECK_REL(run({32, 32}, angle * deg), reference, 3e-3);
    CHECK_REL(run({64, 64}, angle * deg), reference, 3e-3);
  }
}

namespace {

/// Both wheels of the T6.180's axle through a manoeuvre: drive at V, steer both hubs at `rate`
/// from γ0 to γ1 (the left one by `ratio` as much), then hold for `hold_s`. Returns the last
/// outputs, right and left.
struct TransientAxle {
  Wheel right, left;
  VehicleGeometry geometry{2.65, 1.85};  // model.md §10's representative T6.180
};
TransientAxle make_axle(const std::string& soil, WheelFreedom wheel = WheelFreedom::rolling,
                        TransientGrid grid = {}) {
  return {make_wheel(soil, "t6-180", wheel, std::nullopt, grid, std::nullopt, WheelSide::right),
          make_wheel(soil, "t6-180", wheel, std::nullopt, grid, std::nullopt, WheelSide::left)};
}
std::array<TransientOutputs, 2> drive(TransientAxle& a, double V, double gR0, double gR1, double ratio,
                                      double rate, double hold_s, double dt) {
  std::array<TransientOutputs, 2> out;
  const int n_steer = int(std::lround(std::abs(gR1 - gR0) / rate / dt)),
            n_hold = int(std::lround(hold_s / dt));
  const double signed_rate = gR1 >= gR0 ? rate : -rate;
  for (int s = 1; s <= n_steer + n_hold; ++s) {
    const bool steering = s <= n_steer;
    const double gR = steering ? gR0 + signed_rate * dt * s : gR1;
    const double rR = steering ? signed_rate : 0.0;
    const auto m = axle_wheel_motions(a.geometry, V, gR, ratio * gR, rR, ratio * rR);
    out[0] = step(a.right.model, a.right.state, m[0], dt);
    out[1] = step(a.left.model, a.left.state, m[1], dt);
  }
  return out;
}

}  // namespace

TEST_CASE("transient: the two wheels mirror", "[transient][symmetry][sweep]") {
  const char* soil_id = GENERATE("asphalt", "moist-heavy-clay");
  const double V = GENERATE(0.0, 2.0);
  CAPTURE(soil_id, V);
  // A right turn (the inner right hub turns 1.2 times the left one) and its mirror image, a left
  // turn: the mirrored manoeuvre swaps the wheels and flips every torque.
  TransientAxle right_turn = make_axle(soil_id), left_turn = make_axle(soil_id);
  const auto a = drive(right_turn, V, 0.0, 20 * deg, 1 / 1.2, 20 * deg, 0.2, 5e-3);
  const auto b = drive(left_turn, V, 0.0, -20 * deg / 1.2, 1.2, 20 * deg / 1.2, 0.2, 5e-3);
  for (int side = 0; side < 2; ++side) {
    const TransientOutputs &p = a[side], &q = b[1 - side];
    CAPTURE(side);
    // 1e-9 of the torque: the mirrored grids (shear and sinkage) are the same up to the last bit
    // of their centres.
    const double scale = std::abs(p.shear_Nm) + std::abs(p.hub_torque_Nm);
    CHECK_THAT(q.hub_torque_Nm, WithinAbs(-p.hub_torque_Nm, 1e-9 * scale));
    CHECK_THAT(q.shear_Nm, WithinAbs(-p.shear_Nm, 1e-9 * scale));
    CHECK_THAT(q.bulldozing_Nm, WithinAbs(-p.bulldozing_Nm, 1e-9 * scale));
    CHECK_THAT(q.rolling_Nm, WithinAbs(-p.rolling_Nm, 1e-9 * scale));
    CHECK_THAT(q.lift_Nm, WithinAbs(-p.lift_Nm, 1e-9 * scale));
    CHECK_THAT(q.mobilised_fraction, WithinAbs(p.mobilised_fraction, 1e-9));
    CHECK_THAT(q.wheel_speed_rad_per_s,
               WithinAbs(p.wheel_speed_rad_per_s, 1e-9 * (1 + std::abs(p.wheel_speed_rad_per_s))));
    // s and R are mirror-invariant (model.md §14's mirror limit).
    CHECK_THAT(q.sinkage_m, WithinRel(p.sinkage_m, 1e-9));
    CHECK_THAT(q.rolling_resistance_N,
               WithinAbs(p.rolling_resistance_N, 1e-9 * (1 + std::abs(p.rolling_resistance_N))));
  }
  // And the two wheels of one axle differ (inner and outer wheel, K on opposite sides of C), by far
  // more than the mirror's 1e-9: 1e-4 of the shear (the least measured: the clay at rest after
  // the turn, both wheels nearly fully mobilised, 0.63 of 776 N·m).
  CHECK(std::abs(a[0].shear_Nm - a[1].shear_Nm) > 1e-4 * std::abs(a[0].shear_Nm));
}

TEST_CASE("transient: rolling on asphalt, a steady turn's torque hardly depends on the speed",
          "[transient][rolling][sweep]") {
  // Its twist per metre rolled is the path's curvature: at a constant hub angle, the field over
  // the patch is the same at any V once the soil under it has been replaced. On asphalt only:
  // on soil the sinkage of a turning wheel keeps changing over metres (on the clay toward its
  // one-sided arc, model.md §14), so there is no steady torque within a test's distance.
  std::vector<double> torque;
  for (const double V : {0.5, 1.0, 3.0}) {
    TransientAxle a = make_axle("asphalt");
    const auto out = drive(a, V, 10 * deg, 10 * deg, 1.0, 1.0, 2.5 / V, 2e-3);
    // Steady: the next 0.5 m change the shear moment by less than 0.1 %.
    const auto later = drive(a, V, 10 * deg, 10 * deg, 1.0, 1.0, 0.5 / V, 2e-3);
    CAPTURE(V);
    CHECK_THAT(later[0].shear_Nm, WithinRel(out[0].shear_Nm, 1e-3));
    torque.push_back(later[0].shear_Nm);
  }
  INFO("steady shear moment of the right wheel at 0.5, 1, 3 m/s: " << torque[0] << ", " << torque[1] << ", "
                                                                   << torque[2]);
  // 2 %: the physics has no V in it; the discretisation does, through the soil's displacement
  // per step against the cell: measured 1.0 % on asphalt, whose small K_s makes its rolling
  // field the hardest to resolve on the default grid (model.md §10, grid study).
  for (const double t : torque) CHECK_THAT(t, WithinRel(torque[0], 0.02));
}

TEST_CASE("transient: rolling, at a given wheel rate the shear falls as the speed grows",
          "[transient][rolling][sweep]") {
  // Fewer degrees of steering per metre of fresh soil: after rolling in 0.5 m, steer both hubs at
  // 20°/s to 10°; the shear moment at 10° falls strictly with V.
  const char* soil_id = GENERATE("asphalt", "fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  double previous = std::numeric_limits<double>::infinity();
  for (const double V : {0.25, 1.0, 3.0}) {
    TransientAxle a = make_axle(soil_id);
    const double dt = 5e-3 / V;  // 5 mm of travel per sample: one sinkage balance per sample
    drive(a, V, 0.0, 0.0, 1.0, 1.0, 0.5 / V, dt);
    const auto out = drive(a, V, 0.0, 10 * deg, 1.0, 20 * deg, 0.0, dt);
    CAPTURE(V, out[0].shear_Nm, out[1].shear_Nm);
    CHECK(out[0].shear_Nm < previous);
    previous = out[0].shear_Nm;
  }
}

namespace {

/// Over a pivot cycle at V = 0: the work of the shear moment, Σ M_sh Δγ, and the work of the
/// stress on the slip computed from the field, Σ Δt Σ_cells T·G(|j|)·(j · v_s): v_s from §10's
/// slip velocity at the cells' τ-centroids, written out here, ω from the step's output.
struct EnergyBalance {
  double hub_work_J = 0.0, gross_hub_work_J = 0.0, field_work_J = 0.0, stored_J = 0.0;
};
EnergyBalance pivot_cycle(Wheel& w, double amplitude, double rate, double dt) {
  EnergyBalance e;
  const int n = int(std::lround(amplitude / rate / dt));
  const TransientModel& m = w.model;
  double gamma = 0.0;
  for (int s = 1; s <= 2 * n; ++s) {
    const double r = s <= n ? rate : -rate;
    WheelMotion motion;
    motion.hub_rate_rad_per_s = r;
    motion.hub_angle_rad = gamma + r * dt;
    const TransientOutputs out = step(m, w.state, motion, dt);
    e.hub_work_J += out.shear_Nm * (motion.hub_angle_rad - gamma);
    e.gross_hub_work_J += std::abs(out.shear_Nm * (motion.hub_angle_rad - gamma));
    gamma = motion.hub_angle_rad;
    const double omega = out.wheel_speed_rad_per_s;
    for (int i = w.state.field_lo; i <= w.state.field_hi; ++i)
      for (int k = 0; k < m.ny; ++k) {
        const int c = field_index(m, i, k);
        const double T = w.state.cell_capacity[c];
        const double jx = w.state.jx[c], jy = w.state.jy[c], q = std::hypot(jx, jy);
        if (q == 0.0 || T == 0.0) continue;
        const double g = -std::expm1(-q / m.shear_modulus_m);
        // the cell's τ-centroid and mean cos θ, where the model puts its stress
        const double x = w.state.cell_moment[c] / T, y = m.y[k];
        const double cos_theta = w.state.cell_axle[c] / T;
        // v_s = ψ̇ ẑ × (p − K) − ω r cos θ x̂, ẑ × (a, b) = (−b, a) with y to the right
        const double vx = -r * (y - m.kingpin_y_m) - omega * m.radius_m * cos_theta;
        const double vy = r * x;
        e.field_work_J += dt * T * g * (jx * vx + jy * vy) / q;
      }
  }
  e.stored_J = field_energy_J(m, w.state);
  return e;
}

}  // namespace

TEST_CASE("transient: over a pivot cycle the hub's work is the work of the stress on the slip",
          "[transient][energy][sweep]") {
  const char* soil_id = GENERATE("asphalt", "fertile-loam", "moist-heavy-clay");
  const WheelFreedom wheel = GENERATE(WheelFreedom::locked, WheelFreedom::rolling);
  CAPTURE(soil_id, to_string(wheel));
  // Virtual work: M_sh ψ̇ = Σ(−f)·v_s for the stress at the cells' τ-centroids, plus the tread's
  // moment about the axle times ω, which the free wheel's root makes zero; here the field's side
  // takes one midpoint stress per cell, where the model splits the cells along a face where soil
  // enters into two halves (the fresh layer's profile). The identity holds sample by sample
  // whatever the capacity, so also while the sinkage field changes it under the pivot. The
  // stress law f(j) = −∇G is elastic: over the cycle most of the work comes back, the net is what
  // the soil that left the patch took with it, and the two sides are compared on the gross work.
  Wheel w = make_wheel(soil_id, "t6-180", wheel);
  const EnergyBalance e = pivot_cycle(w, 15 * deg, 10 * deg, 2e-3);
  INFO("hub " << e.hub_work_J << " J (gross " << e.gross_hub_work_J << " J), field " << e.field_work_J
              << " J, stored at the end " << e.stored_J << " J");
  // 1 % of the gross work (2.5 % on soil): the boundary cells' two quadratures differ by the share
  // of a cell the fresh layer fills against K_s, measured 0.7–1.0 % on §10's static patch
  // (asphalt), 0.2–0.6 % on fertile loam; on soil the stretch's ends lie inside the cells (model.md
  // §14, the wiring), where the face-side part from a centre to the end is shorter than half a
  // cell and the layer fills more of it: moist heavy clay 1.0 % locked, 1.6 % rolling (0.6 % and
  // 1.0 % with the ends at the cells' faces).
  const double share = std::string(soil_id) == "asphalt" ? 0.01 : 0.025;
  CHECK_THAT(e.field_work_J - e.hub_work_J, WithinAbs(0.0, share * e.gross_hub_work_J));
  CHECK(e.hub_work_J > 0.0);  // the cycle dissipates
  // What is not stored in the field at the end has been dissipated: 0 ≤ stored ≤ work. On soil the
  // capacity under a cell changes as the wheel digs in, so the stored energy is that of the
  // final capacity, still below the work done.
  CHECK(e.stored_J >= 0.0);
  CHECK(e.stored_J < e.hub_work_J);
}

TEST_CASE("transient: a wheel that rolled and stopped keeps its rut, its resistance and its shear",
          "[transient][rolling][sinkage]") {
  const char* soil_id = GENERATE("fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  Wheel w = make_wheel(soil_id, "t6-180", WheelFreedom::rolling);
  WheelMotion m;
  m.kingpin_velocity_x_m_per_s = m.vehicle_speed_m_per_s = 1.0;
  TransientOutputs rolling;
  for (int s = 0; s < 100; ++s) rolling = step(w.model, w.state, m, 5e-3);
  TransientOutputs first = step(w.model, w.state, WheelMotion{}, 5e-3), rest = first;
  for (int s = 0; s < 20; ++s) rest = step(w.model, w.state, WheelMotion{}, 5e-3);
  INFO("rolling: s " << rolling.sinkage_m << " R " << rolling.rolling_resistance_N << "; at rest s "
                     << rest.sinkage_m << " R " << rest.rolling_resistance_N);
  // Nothing moves: the front wall still pushes the tread back (the rear has unloaded
  // elastically), the free wheel's ω relaxes to rest, and the sinkage field stands but for its
  // own settling after a roll: s creeps by 5e-6 (loam) and 2.5e-5 (clay) over 0.1 s at rest
  // (measured; the field's settling in its pit is 1e-12, test_wheel_sinkage.cpp): 1e-4.
  CHECK_REL(rest.sinkage_m, first.sinkage_m, 1e-4);
  CHECK_REL(rest.rolling_resistance_N, first.rolling_resistance_N, 1e-4);
  CHECK(rest.rolling_resistance_N > 0.0);
  CHECK_REL(rest.sinkage_m, rolling.sinkage_m, 1e-3);  // the rut it stopped in
  CHECK_THAT(rest.wheel_speed_rad_per_s, WithinAbs(0.0, 1e-9));
}

TEST_CASE("transient: bulldozing and lift at the first sample are the extended preset's",
          "[transient][limits]") {
  const char* soil_id = GENERATE("standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  const double rate = GENERATE(0.3, 5.0, 30.0) * deg;  // across the regularisation ω_ε = 0.5°/s
  CAPTURE(rate);
  Wheel twist = make_wheel(soil_id, "t6-180", WheelFreedom::locked, std::nullopt, {}, 0.0);
  const TorqueTerms ext = compute_torque_terms(twist.soil, twist.tractor, twist.contact,
                                               {ModelPreset::extended, WheelFreedom::rolling});
  WheelMotion m;
  m.hub_rate_rad_per_s = rate;
  m.hub_angle_rad = 12 * deg;
  const TransientOutputs t = step(twist.model, twist.state, m, 1e-4);
  // A twist about C moves each side face at ψ̇ x: M_bu = tanh(ψ̇/ω_ε)·extended's strips, at the
  // tread's depth s − (r − √(r² − x²)), which at the first sample is §5's z(θ) with s = zs to the
  // field's 8e-5 (the strips grow like z^2–z^3 in s): measured 1.6e-4–1.8e-4, 5e-4.
  CHECK_THAT(t.bulldozing_Nm, WithinRel(std::tanh(rate / omega_eps) * ext.bulldozing_Nm, 5e-4));
  // Lift: extended's exact form at the sample's hub angle (the same function).
  CHECK_THAT(t.lift_Nm, WithinRel(lift_torque_Nm(ext, 12 * deg), 1e-15));
  // The hub torque assembles them as model.md §10 says.
  CHECK_THAT(t.hub_torque_Nm, WithinRel(std::cos(twist.tractor.kingpin_angle_rad) *
                                                (t.shear_Nm + t.rolling_Nm + t.bulldozing_Nm) +
                                            t.lift_Nm,
                                        1e-14));
}

TEST_CASE("transient: grid refinement converges for a build-up with finite K_s", "[transient][convergence]") {
  // A rolling pivot to 10° on fertile loam (K_s = 15 mm) and on asphalt (5 mm): three shear
  // grids over the same sinkage field.
  const char* soil_id = GENERATE("asphalt", "fertile-loam");
  CAPTURE(soil_id);
  const auto run = [&](TransientGrid grid) {
    Wheel w = make_wheel(soil_id, "t6-180", WheelFreedom::rolling, std::nullopt, grid);
    return pivot(w, 0.0, 10 * deg, 5 * deg, 5e-3).shear_Nm;
  };
  const double coarse = run({16, 8}), medium = run({32, 16}), fine = run({64, 32});
  INFO("16x8, 32x16, 64x32: " << coarse << ", " << medium << ", " << fine);
  // On asphalt the static patch's faces are cell faces and the order is observed as in model.md
  // §10 (1.2–1.5). On soil the shear grid spans the tread's reach and the contact's edges cross
  // the cells as the wheel digs in: first order and not monotone (loam: 840.7, 850.5, 848.9 N·m),
  // so the test is the distance to the finest grid: the default within 0.5 %, as §10's study
  // requires of it, and the coarse grid's error larger.
  if (std::string(soil_id) == "asphalt") CHECK(richardson(coarse, medium, fine).order > 1.0);
  CHECK_THAT(medium, WithinRel(fine, 5e-3));
  CHECK(std::abs(coarse - fine) > std::abs(medium - fine));
}

TEST_CASE("transient: at 1 kHz the sinkage field's grid and margins, refined, move the torque < 0.5 %",
          "[transient][convergence][sweep]") {
  // MODEL §14's limit on the hub torque at the bench's sample rate (the sinkage field's own test
  // holds s and R to it): moist heavy clay, the grid study's worst case (model.md §14, its pivots
  // dig in 1–3 cm here), a free wheel pivoting 20° at 20°/s in 1 ms samples about K 0.30 m aside
  // and about the contact centre. Refined in turn: the memory's cells with the lattice's intervals
  // halved, the lattice's rows halved, both margins doubled; the shear grid kept. Compared at every
  // sample, relative to the run's largest |M| (the torque passes through small values as the
  // build-up starts); also at the measured table's yaw angles (1, 2, 5, 10, 20°). Measured: memory
  // × 2 0.14 % (K) and 0.07 % (C) at any sample, rows × 2 0.03 %, margins 1e-13; before the shear
  // field's edge columns kept their covered part's mean past their centre (model.md §14, the
  // wiring) single samples differed by 1.7 %.
  const double d = GENERATE(0.30, 0.0);
  CAPTURE(d);
  const auto run = [&](const SinkageFieldOptions& field) {
    Wheel w = make_wheel("moist-heavy-clay", "t6-180", WheelFreedom::rolling, std::nullopt, {}, d,
                         WheelSide::right, field);
    std::vector<double> torque;
    for (int s = 1; s <= 1000; ++s) {
      WheelMotion m;
      m.hub_rate_rad_per_s = 20 * deg;
      m.hub_angle_rad = 20 * deg * 1e-3 * s;
      torque.push_back(step(w.model, w.state, m, 1e-3).hub_torque_Nm);
    }
    return std::pair{torque, w.model.sinkage->static_half_length_m};
  };
  const SinkageFieldOptions standard;
  const auto [base, half_length] = run(standard);
  SinkageFieldOptions memory = standard, rows = standard, margins = standard;
  memory.cells_across *= 2;
  rows.lattice_rows *= 2;
  margins.margin_along_m = 2 * (2 * half_length);                      // twice the default, L_s
  margins.margin_across_m = 2 * tractor_named("t6-180").tyre.width_m;  // twice the default, b
  const double largest = std::abs(*std::max_element(
      base.begin(), base.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }));
  for (const auto& [name, field] :
       {std::pair{"memory and intervals x2", memory}, {"rows x2", rows}, {"margins x2", margins}}) {
    const std::vector<double> refined = run(field).first;
    double at_angles = 0.0, anywhere = 0.0;
    for (const int sample : {50, 100, 250, 500, 1000})  // 1, 2, 5, 10, 20° at 20°/s, 1 ms
      at_angles = std::max(at_angles, std::abs(base[sample - 1] - refined[sample - 1]));
    for (std::size_t i = 0; i < base.size(); ++i)
      anywhere = std::max(anywhere, std::abs(base[i] - refined[i]));
    INFO(name << ": largest difference at the table's angles " << at_angles << " N·m, at any sample "
              << anywhere << " N·m, of " << largest << " N·m");
    CHECK(at_angles < 5e-3 * largest);  // MODEL §14's 0.5 %
    CHECK(anywhere < 5e-3 * largest);   // the same at every sample
  }
}

TEST_CASE("transient: bad inputs are refused with the quantity named", "[transient][errors]") {
  Wheel w = make_wheel("fertile-loam", "t6-180", WheelFreedom::locked);
  WheelMotion m;
  m.vehicle_speed_m_per_s = m.kingpin_velocity_x_m_per_s = 1.0;
  try {
    step(w.model, w.state, m, 1e-3);
    FAIL("a locked wheel drove");
  } catch (const Error& e) {
    CHECK(e.code() == ExitCode::usage);
    CHECK_THAT(e.what(), Catch::Contains("locked wheel cannot drive"));
  }
  m = WheelMotion{};
  m.hub_rate_rad_per_s = std::nan("");
  CHECK_THROWS_WITH(step(w.model, w.state, m, 1e-3), Catch::Contains("hub rate"));
  CHECK_THROWS_WITH(step(w.model, w.state, WheelMotion{}, -1e-3), Catch::Contains("time step"));
  m = WheelMotion{};
  m.hub_rate_rad_per_s = 1e6;  // a million rad/s for a second: more sub-steps than any sample needs
  CHECK_THROWS_WITH(step(w.model, w.state, m, 1.0), Catch::Contains("expected a shorter step"));
  TransientOptions o;
  o.shear_deformation_modulus_m = 0.0;
  o.omega_eps_rad_per_s = omega_eps;
  CHECK_THROWS_WITH(make_transient_model(w.soil, w.tractor, w.contact, WheelSide::right, o),
                    Catch::Contains("shear deformation modulus"));
  o.shear_deformation_modulus_m = 0.015;
  o.grid = {31, 16};
  CHECK_THROWS_WITH(make_transient_model(w.soil, w.tractor, w.contact, WheelSide::right, o),
                    Catch::Contains("expected an even number"));
  // A deformable soil without K_e: the sinkage field cannot be built (model.md §14).
  o.grid = {};
  Soil no_Ke = w.soil;
  no_Ke.elastic_unloading_modulus_Pa_per_m.reset();
  try {
    make_transient_model(no_Ke, w.tractor, w.contact, WheelSide::right, o);
    FAIL("a soil without K_e was accepted");
  } catch (const Error& e) {
    CHECK(e.code() == ExitCode::data);
    CHECK_THAT(e.what(),
               Catch::Contains("elastic_unloading_modulus_Pa_per_m") && Catch::Contains("fertile-loam"));
  }
  // A rigid surface needs none.
  Wheel a = make_wheel("asphalt", "t6-180", WheelFreedom::locked);
  CHECK(!a.soil.elastic_unloading_modulus_Pa_per_m);
  CHECK(!a.model.sinkage);
}

namespace {

/// A wheel in the scm comparison conventions (model.md §14).
Wheel make_scm_wheel(const std::string& soil, WheelFreedom wheel, std::optional<double> d = std::nullopt) {
  Wheel w{soil_named(soil), tractor_named("t6-180"), {}, {}, {}};
  w.soil.elastic_unloading_modulus_Pa_per_m = unloading_modulus;
  w.contact = solve_contact(w.soil, w.tractor.tyre, {0.5 * w.tractor.front_axle_load_N, std::nullopt});
  TransientOptions o;
  o.wheel = wheel;
  o.shear_deformation_modulus_m = representative_Ks(soil);
  o.omega_eps_rad_per_s = omega_eps;
  o.kingpin_ground_offset_m = d;
  o.conventions = ContactConventions::scm;
  w.model = make_transient_model(w.soil, w.tractor, w.contact, WheelSide::right, o);
  w.state = make_transient_state(w.model);
  return w;
}

}  // namespace

TEST_CASE("scm conventions: b_eff = 2A/P of the loaded patch's outline", "[transient][scm]") {
  // A lattice of 40 intervals × 8 rows over b = 0.48 m; a loaded block of 12 × 8 intervals is a
  // rectangle L × b: 2A/P = L·b/(L + b). With a corner cut off, the outline's staircase.
  const TreadLattice t = make_tread_lattice(0.7, 0.48, 0.1, 0.005, 8);
  std::vector<double> stress(std::size_t(t.nodes - 1) * t.rows, 0.0);
  for (int row = 0; row < t.rows; ++row)
    for (int j = 14; j < 26; ++j) stress[std::size_t(row) * (t.nodes - 1) + j] = 1e4;
  const double L = 12 * t.spacing_m, b = 0.48;
  CHECK_THAT(loaded_patch_effective_width(t, stress), WithinRel(L * b / (L + b), 1e-14));
  stress[14] = 0.0;  // one interval of the first row unloaded: A less δ·w, P unchanged
  CHECK_THAT(loaded_patch_effective_width(t, stress),
             WithinRel(2 * (L * b - t.spacing_m * t.row_width_m) / (2 * (L + b)), 1e-14));
  std::fill(stress.begin(), stress.end(), 0.0);
  CHECK(loaded_patch_effective_width(t, stress) == 0.0);
}

TEST_CASE("scm conventions: the start is §5's rigid pit with SCM's k, without the minimal imprint",
          "[transient][scm]") {
  const char* soil_id = GENERATE("fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  Wheel w = make_scm_wheel(soil_id, WheelFreedom::rolling);
  const ContactSolution& c = w.model.contact;
  const double r = w.tractor.tyre.radius_m, b = w.tractor.tyre.width_m, n = w.soil.n;
  // The fixed point: the pit's own b_eff = L·b/(L + b) gives its C, and Eq. 3.9 carries W with it.
  const double L = 2 * r * std::sin(c.theta_s_rad), b_eff = L * b / (L + b);
  CHECK_THAT(c.pressure_coefficient_Pa,
             WithinRel((w.soil.k_c / b_eff + w.soil.k_phi) * std::pow(r, n), 1e-12));
  CHECK_THAT(2 * b * r * c.pressure_coefficient_Pa * load_integral(c.theta_s_rad, n),
             WithinRel(c.wheel_load_N, 1e-12));  // θs by 80 bisections: to round-off
  CHECK(!c.minimal_imprint);
  // The first sample sits in that pit (the field's first balance, as the paper's: 2e-4).
  const TransientOutputs first = step(w.model, w.state, WheelMotion{}, 0.0);
  CHECK_REL(first.sinkage_m, c.sinkage_m, 2e-4);
  // No bulldozing in scm, a twist or not.
  WheelMotion m;
  m.hub_rate_rad_per_s = 10 * deg;
  m.hub_angle_rad = 0.05 * deg;
  const TransientOutputs twist = step(w.model, w.state, m, 5e-3);
  CHECK(twist.bulldozing_Nm == 0.0);
  CHECK(twist.rolling_Nm == 0.0);  // a vertical normal stress has no horizontal part
  CHECK(twist.rolling_resistance_N == 0.0);
}

TEST_CASE("scm conventions: the shear limit c + σ tan φ over the first sample's cells", "[transient][scm]") {
  // Fertile loam: μσ = 0.45σ against 3100 Pa + 0.57σ, so the paper's limit is μσ everywhere here
  // and SCM's Mohr–Coulomb holds more. Σ T against c·A + tan φ·∫σ dA over the tread area of the
  // scm start's pit, σ(θ) = C(cos θ − cos θs)^n by long-double Gauss–Kronrod.
  Wheel w = make_scm_wheel("fertile-loam", WheelFreedom::locked);
  step(w.model, w.state, WheelMotion{}, 0.0);
  const ContactSolution& c = w.model.contact;
  const ld r = w.tractor.tyre.radius_m, b = w.tractor.tyre.width_m;
  const ld sigma_integral =
      2 * dutycycle_ref::gk(
              [&](ld t) {
                const ld g = std::cos(t) - std::cos(ld(c.theta_s_rad));
                return g > 0 ? ld(c.pressure_coefficient_Pa) * std::pow(g, ld(c.exponent_n)) : 0;
              },
              ld(0), ld(c.theta_s_rad));
  const ld reference =
      b * r *
      (2 * ld(c.theta_s_rad) * w.soil.cohesion_Pa + std::tan(ld(w.soil.friction_angle_rad)) * sigma_integral);
  double capacity = 0.0;
  for (const double T : w.state.cell_capacity) capacity += T;
  // The cohesion counts over every lattice interval the contact touches, the edge ones whole
  // (their σ̄ > 0): first order in the 5 mm interval at the two edges of a 0.3 m patch (measured
  // below 1 %): 2e-2.
  CHECK_REL(capacity, reference, 2e-2);
  CHECK(capacity > 0.0);
}

TEST_CASE("scm conventions: the vertical stress's moment about the axle enters the free wheel",
          "[transient][scm]") {
  // A towed wheel rolling straight out of its pit: the front wall's vertical stress brakes the
  // wheel (Σσ·x·ΔA > 0) and only the shear drives it, so it turns slower than in the paper's
  // conventions, whose radial stress passes through the axle. Where no ω
  // balances the axle it skids at the edge of its range (counted).
  const char* soil_id = GENERATE("fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  Wheel scm = make_scm_wheel(soil_id, WheelFreedom::rolling);
  Wheel paper = make_wheel(soil_id, "t6-180", WheelFreedom::rolling);
  WheelMotion m;
  m.kingpin_velocity_x_m_per_s = m.vehicle_speed_m_per_s = 1.0;
  TransientOutputs a, p;
  int skids = 0;
  for (int s = 0; s < 100; ++s) {
    a = step(scm.model, scm.state, m, 5e-3);
    p = step(paper.model, paper.state, m, 5e-3);
    skids += a.skidding ? 1 : 0;
    CHECK(!p.skidding);
  }
  const double r = scm.model.radius_m;
  INFO("omega r / V after 0.5 m: scm " << a.wheel_speed_rad_per_s * r << ", paper "
                                       << p.wheel_speed_rad_per_s * r << "; scm skidded in " << skids
                                       << " of 100 samples");
  // Both turn faster than V/r (the tread's cos θ: the stress sits where the tread moves slower
  // than ω r over the ground), the braked one less: measured ω r/V 1.004 against 1.046 (loam),
  // 1.036 against 1.093 (clay), no skidding within 0.5 m.
  CHECK(a.wheel_speed_rad_per_s < p.wheel_speed_rad_per_s);
  CHECK(a.wheel_speed_rad_per_s >= 0.0);  // never beyond locked
  const double moment = vertical_stress_axle_moment(scm.model.sinkage->lattice, scm.state.sinkage.stress_Pa);
  CHECK(moment > 0.0);
}

namespace {

/// The shear's force along the heading recomputed from the state's field after a step, in long
/// double from model.md §10's stress law: per cell −T·g(|j|)·ĵ_x, g(q) = 1 − e^{−q/K_s}; a cell
/// with a fresh layer along a face as its two halves, the face side's g the mean over the
/// layer's profile (1 − f)·g(q) + f·(1 − K_s·g(q)/q), f = min(2·share, 1), the inner one at j
/// interpolated toward the next cell inward. Also Σ over the cells of the same force with the
/// axle moment's weight ∫τ cos θ dA (the balance about the axle), and Σ T·g (the mobilised
/// capacity, a scale).
struct FieldForce {
  ld force_x = 0, axle_balance = 0, mobilised = 0;
};
FieldForce recompute_field_force(const TransientModel& m, const TransientState& st) {
  const ld K = m.shear_modulus_m;
  const auto g_over_q = [&](ld jx, ld jy, ld share) {  // g/q of a half (share 0: the plain cell)
    const ld q = std::sqrt(jx * jx + jy * jy);
    if (q == 0) return ld(1) / K;
    const ld g = -std::expm1(-q / K), f = std::min(2 * share, ld(1));
    return ((1 - f) * g + f * (1 - K * g / q)) / q;
  };
  FieldForce out;
  for (int c = 0; c < m.nx * m.ny; ++c) {
    const ld T = st.cell_capacity[c], A = st.cell_axle[c];
    if (T == 0) continue;
    const ld jx = st.jx[c], jy = st.jy[c];
    ld fx = 0, g = 0;  // per unit capacity
    if (st.layer[c] == 0.0) {
      fx = -g_over_q(jx, jy, 0) * jx;
      g = g_over_q(jx, jy, 0) * std::sqrt(jx * jx + jy * jy);
    } else {
      const int n = st.layer_inner[c];
      const ld t = st.layer_toward[c];
      const ld ix = jx + t * (st.jx[n] - jx), iy = jy + t * (st.jy[n] - jy);
      fx = -0.5L * (g_over_q(jx, jy, st.layer[c]) * jx + g_over_q(ix, iy, 0) * ix);
      g = 0.5L * (g_over_q(jx, jy, st.layer[c]) * std::sqrt(jx * jx + jy * jy) +
                  g_over_q(ix, iy, 0) * std::sqrt(ix * ix + iy * iy));
    }
    out.force_x += T * fx;
    out.axle_balance += A * fx;
    out.mobilised += T * g;
  }
  return out;
}

}  // namespace

TEST_CASE("transient: the shear's longitudinal force is the field's Σ f_x ΔA", "[transient][scm]") {
  SECTION("a locked pivot: the field at ω = 0, no root") {
    Wheel w = make_wheel("fertile-loam", "t6-180", WheelFreedom::locked);
    step(w.model, w.state, WheelMotion{}, 0.0);
    const TransientOutputs out = pivot(w, 0.0, 10 * deg, 5 * deg, 5e-3);
    const FieldForce ref = recompute_field_force(w.model, w.state);
    INFO("F_sh,x " << out.shear_force_x_N << " N, recomputed " << double(ref.force_x) << " N; mobilised "
                   << double(ref.mobilised) << " N");
    // The same field and law, summed in another order and precision: round-off of 512 terms.
    CHECK_THAT(out.shear_force_x_N, WithinAbs(double(ref.force_x), 1e-12 * double(ref.mobilised)));
    CHECK(ref.mobilised > 0);
  }
  SECTION("scm: a towed wheel's drag is the shear's, its moment the vertical stress's") {
    Wheel w = make_scm_wheel("fertile-loam", WheelFreedom::rolling);
    step(w.model, w.state, WheelMotion{}, 0.0);
    WheelMotion m;
    m.kingpin_velocity_x_m_per_s = m.vehicle_speed_m_per_s = 1.0;
    TransientOutputs out;
    for (int s = 0; s < 200; ++s) out = step(w.model, w.state, m, 5e-3);  // 1 m: a steady roll (§14)
    REQUIRE(!out.skidding);
    const FieldForce ref = recompute_field_force(w.model, w.state);
    const double r = w.model.radius_m;
    const double moment = vertical_stress_axle_moment(w.model.sinkage->lattice, w.state.sinkage.stress_Pa);
    // The tread's farthest loaded cell face: every cell's ∫τ cos θ dA is at least cos θ_max of its T.
    double x_max = 0.0;
    for (int i = 0; i < w.model.nx; ++i)
      if (w.state.col_capacity[i] > 0.0)
        x_max = std::max({x_max, std::abs(w.model.x_faces[i]), std::abs(w.model.x_faces[i + 1])});
    const double cos_max = std::sqrt(1.0 - x_max * x_max / (r * r));
    const double drag = -out.shear_force_x_N;
    INFO("drag " << drag << " N, recomputed " << -double(ref.force_x) << " N; Σσ·x·ΔA/r " << moment / r
                 << " N, the recomputed shear's " << -double(ref.axle_balance) << " N; cos θ_max " << cos_max
                 << "; mobilised " << double(ref.mobilised) << " N");
    // The free wheel's last Newton step may be followed linearly (model.md §10): it changes G by
    // 1e-3 at most and the linear model by 1e-6 of the stress: 1e-5 of the mobilised capacity.
    CHECK_THAT(out.shear_force_x_N, WithinAbs(double(ref.force_x), 1e-5 * double(ref.mobilised)));
    // The balance the free wheel solves, F + Σσ·x·ΔA/r = 0, recomputed from the field (the same
    // 1e-5; the root's own tolerance is 1e-10 W).
    CHECK_THAT(-double(ref.axle_balance), WithinAbs(moment / r, 1e-5 * double(ref.mobilised)));
    // So the drag is the vertical stress's moment over r, but for the levers: each cell's
    // horizontal stress acts r cos θ below the axle, so |D − Σσ·x·ΔA/r| ≤ (1 − cos θ_max)·Σ T·g.
    CHECK(std::abs(drag - moment / r) <= (1.0 - cos_max) * double(ref.mobilised));
    CHECK(drag > 0.0);  // it brakes
    CHECK(out.rolling_resistance_N == 0.0);
  }
}

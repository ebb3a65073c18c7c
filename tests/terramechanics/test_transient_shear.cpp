// The transient shear-displacement contact (model.md §10) against independent references: the
// static presets' torque terms in their limits (themselves checked against the long-double
// reference model), a closed form derived for a uniform square patch, long-double quadratures of
// the leading arc, a finite-difference check of the vehicle kinematics, symmetry, energy and the
// grid's own convergence.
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
#include "dutycycle/terramechanics/transient_shear.hpp"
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
                 std::optional<double> d = std::nullopt, WheelSide side = WheelSide::right) {
  Wheel w{soil_named(soil), tractor_named(tractor), {}, {}, {}};
  w.contact = solve_contact(w.soil, w.tractor.tyre, {0.5 * w.tractor.front_axle_load_N, std::nullopt});
  TransientOptions o;
  o.wheel = wheel;
  o.shear_deformation_modulus_m = Ks.value_or(representative_Ks(soil));
  o.grid = grid;
  o.omega_eps_rad_per_s = omega_eps;
  o.kingpin_ground_offset_m = d;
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
  for (int s = 0; s < 50; ++s) {
    const TransientOutputs out = step(w.model, w.state, WheelMotion{}, 1e-3);
    // Exactly zero: no motion adds no slip, and a zero field has no stress.
    CHECK(out.shear_Nm == 0.0);
    CHECK(out.mobilised_fraction == 0.0);
    CHECK(out.wheel_speed_rad_per_s == 0.0);
    CHECK(out.rolling_Nm == 0.0);
    CHECK(out.bulldozing_Nm == 0.0);  // tanh(0) of each face
    CHECK(out.hub_torque_Nm == 0.0);  // and no lift at γ = 0
  }
  for (const double j : w.state.jx) CHECK(j == 0.0);
  for (const double j : w.state.jy) CHECK(j == 0.0);
}

TEST_CASE("transient: K_s → 0, V = 0, locked reproduces extended locked's shear term",
          "[transient][limits][reference]") {
  const char* soil_id = GENERATE("asphalt", "standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  const char* tractor_id = GENERATE("t4-75-4rm", "t6-180");
  CAPTURE(soil_id, tractor_id);
  const auto run = [&](TransientGrid grid) {
    Wheel w = make_wheel(soil_id, tractor_id, WheelFreedom::locked, 1e-9, grid);
    return pivot(w, 0.0, 2.5 * deg, 5 * deg, 0.01).shear_Nm;
  };
  Wheel ref = make_wheel(soil_id, tractor_id, WheelFreedom::locked, 1e-9);
  const double extended =
      compute_torque_terms(ref.soil, ref.tractor, ref.contact, {ModelPreset::extended, WheelFreedom::locked})
          .shear_Nm;
  // With K_s = 1 nm every sheared cell is fully mobilised after the first step, along the slip
  // ψ ẑ × (p − K), which the scheme carries exactly (it is linear in p). What is left is the
  // quadrature of the lever |p − K| with one stress direction per cell: second order.
  const Richardson r = refine(run, extended);
  CHECK(r.order > 1.8);  // the midpoint rule's 2 (the default grid's cells are far from K)
  CHECK(r.order < 2.3);
  // 1e-6: the extrapolate removes the h² term; what remains is h³ and the tables' 1e-10.
  CHECK_THAT(r.limit, WithinRel(extended, 1e-6));
  // The default grid on its own: within 0.2 % (measured 0.02–0.1 %).
  CHECK_THAT(run(TransientGrid{}), WithinRel(extended, 2e-3));
}

TEST_CASE("transient: a pivot about the contact centre (K = C) gives the 2-D centre lever",
          "[transient][limits][reference]") {
  const char* soil_id = GENERATE("asphalt", "fertile-loam", "moist-heavy-clay");
  const WheelFreedom wheel = GENERATE(WheelFreedom::locked, WheelFreedom::rolling);
  CAPTURE(soil_id, to_string(wheel));
  const auto run = [&](TransientGrid grid) {
    Wheel w = make_wheel(soil_id, "t6-180", wheel, 1e-9, grid, 0.0);
    const TransientOutputs out = pivot(w, 0.0, 2.5 * deg, 5 * deg, 0.01);
    // A twist about C rolls nothing: the root finds ω = 0 by symmetry, the patch stays static.
    CHECK_THAT(out.wheel_speed_rad_per_s, WithinAbs(0.0, 1e-12));
    CHECK(out.patch_blend == 0.0);
    return out.shear_Nm;
  };
  Wheel ref = make_wheel(soil_id, "t6-180", wheel, 1e-9);
  // extended rolling: the twist about the contact centre, ∫∫ τ √(x² + y²) r dθ dy
  const double extended =
      compute_torque_terms(ref.soil, ref.tractor, ref.contact, {ModelPreset::extended, WheelFreedom::rolling})
          .shear_Nm;
  const Richardson r = refine(run, extended);
  // The lever |p| has its cone at C, inside the patch: the central cells add h³ to the
  // midpoint rule's h², so the order is observed near 2 and the extrapolate is good to 1e-5.
  CHECK(r.order > 1.7);
  CHECK(r.order < 2.5);
  CHECK_THAT(r.limit, WithinRel(extended, 1e-5));
  CHECK_THAT(run(TransientGrid{}), WithinRel(extended, 3e-3));  // the default grid: measured 1e-3
}

TEST_CASE("transient: a rolling wheel pivoting about an offset K rolls along its arc",
          "[transient][limits]") {
  // Not extended rolling: the patch rolls back along the arc of radius d (λ < 0), so the slip
  // that the static preset takes as a twist about C turns. The difference is reported in
  // model.md §10; here the kinematics: ω r = −ψ̇ d to within the tread's arc slip.
  Wheel w = make_wheel("fertile-loam", "t6-180", WheelFreedom::rolling, 1e-9);
  const double rate = 5 * deg;
  const TransientOutputs out = pivot(w, 0.0, 10 * deg, rate, 1e-3);
  const double d = w.model.kingpin_ground_offset_m;
  // 5 %: the tread moves at ω r cos θ over the ground (θ up to 0.37 rad here), so the free wheel
  // turns faster than its centre moves, by the mean 1/cos θ of the stress (measured 3.2 %).
  CHECK_THAT(out.wheel_speed_rad_per_s * w.model.radius_m, WithinRel(-rate * d, 0.05));
  CHECK(std::abs(out.wheel_speed_rad_per_s * w.model.radius_m) > rate * d);
  CHECK(out.patch_blend < 0.0);  // rolled back
  // λ = ∫ω r dt / L_s: 10° at ψ̇ = 5°/s is 2 s.
  CHECK_THAT(out.patch_blend,
             WithinRel(out.wheel_speed_rad_per_s * w.model.radius_m * 2.0 / w.model.static_length_m,
                       0.02));  // ω drifts by 2 % over the sweep
  const double extended =
      compute_torque_terms(w.soil, w.tractor, w.contact, {ModelPreset::extended, WheelFreedom::rolling})
          .shear_Nm;
  INFO("transient rolling about K at 10 deg: " << out.shear_Nm << " N m, extended rolling " << extended);
  CHECK(std::abs(out.shear_Nm / extended - 1) > 1e-3);  // it differs
  CHECK(std::abs(out.shear_Nm / extended - 1) < 0.1);   // but stays close (reported)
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
  const auto a = drive(right_turn, V, 0.0, 20 * deg, 1 / 1.2, 20 * deg, 0.3, 1e-3);
  const auto b = drive(left_turn, V, 0.0, -20 * deg / 1.2, 1.2, 20 * deg / 1.2, 0.3, 1e-3);
  for (int side = 0; side < 2; ++side) {
    const TransientOutputs &p = a[side], &q = b[1 - side];
    CAPTURE(side);
    // 1e-9 of the torque: the mirrored grid is the same up to the last bit of its centres.
    const double scale = std::abs(p.shear_Nm) + std::abs(p.hub_torque_Nm);
    CHECK_THAT(q.hub_torque_Nm, WithinAbs(-p.hub_torque_Nm, 1e-9 * scale));
    CHECK_THAT(q.shear_Nm, WithinAbs(-p.shear_Nm, 1e-9 * scale));
    CHECK_THAT(q.bulldozing_Nm, WithinAbs(-p.bulldozing_Nm, 1e-9 * scale));
    CHECK_THAT(q.rolling_Nm, WithinAbs(-p.rolling_Nm, 1e-9 * scale));
    CHECK_THAT(q.lift_Nm, WithinAbs(-p.lift_Nm, 1e-9 * scale));
    CHECK_THAT(q.mobilised_fraction, WithinAbs(p.mobilised_fraction, 1e-9));
    CHECK_THAT(q.wheel_speed_rad_per_s,
               WithinAbs(p.wheel_speed_rad_per_s, 1e-9 * (1 + std::abs(p.wheel_speed_rad_per_s))));
    CHECK_THAT(q.patch_blend, WithinAbs(p.patch_blend, 1e-9));
  }
  // And the two wheels of one axle differ (inner and outer wheel, K on opposite sides of C).
  CHECK(std::abs(a[0].shear_Nm - a[1].shear_Nm) > 1.0);
}

TEST_CASE("transient: rolling, a steady turn's torque hardly depends on the speed",
          "[transient][rolling][sweep]") {
  // Its twist per metre rolled is the path's curvature: at a constant hub angle, the field over
  // the patch is the same at any V once the soil under it has been replaced.
  const char* soil_id = GENERATE("asphalt", "standard-sandy-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  std::vector<double> torque;
  for (const double V : {0.5, 1.0, 3.0}) {
    TransientAxle a = make_axle(soil_id);
    // Hold 10° from the start and drive 2.5 m: the static patch (λ = 0) rolls into the rut
    // (λ = 1) within L_s, the soil under the patch is replaced after its length.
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
  // per step against the cell (numerical diffusion falls as it nears one cell): measured 0.1 %
  // on the soils and 1.0 % on asphalt, whose small K_s makes its rolling field the hardest to
  // resolve on the default grid (model.md §10, grid study).
  for (const double t : torque) CHECK_THAT(t, WithinRel(torque[0], 0.02));
}

TEST_CASE("transient: rolling, at a given wheel rate the torque falls as the speed grows",
          "[transient][rolling][sweep]") {
  // Fewer degrees of steering per metre of fresh soil: after rolling in 1 m, steer both hubs at
  // 20°/s to 20°; the shear moment at 20° falls strictly with V, and at V → 0 approaches the
  // rolled-in pivot.
  const char* soil_id = GENERATE("asphalt", "fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  double previous = std::numeric_limits<double>::infinity();
  for (const double V : {0.25, 0.5, 1.0, 2.0, 3.0}) {
    TransientAxle a = make_axle(soil_id);
    drive(a, V, 0.0, 0.0, 1.0, 1.0, 1.0 / V, 1e-3);
    const auto out = drive(a, V, 0.0, 20 * deg, 1.0, 20 * deg, 0.0, 1e-3);
    CAPTURE(V, out[0].shear_Nm, out[1].shear_Nm);
    CHECK(out[0].shear_Nm < previous);
    previous = out[0].shear_Nm;
  }
}

namespace {

/// Over a pivot cycle at V = 0: the work of the shear moment, Σ M_sh Δγ, and the work of the
/// stress on the slip computed from the field, Σ Δt Σ_cells T·G(|j|)·(j · v_s): v_s from §10's
/// slip velocity at the cell centres, written out here, ω from the step's output.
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
        const double jx = w.state.jx[c], jy = w.state.jy[c], q = std::hypot(jx, jy);
        if (q == 0.0) continue;
        const double g = -std::expm1(-q / m.shear_modulus_m);
        // the column's τ-centroid and mean cos θ, where the model puts its stress
        const double x = w.state.col_moment[i] / w.state.col_capacity[i], y = m.y[k];
        const double cos_theta = w.state.col_axle[i] / w.state.col_capacity[i];
        // v_s = ψ̇ ẑ × (p − K) − ω r cos θ x̂, ẑ × (a, b) = (−b, a) with y to the right
        const double vx = -r * (y - m.kingpin_y_m) - omega * m.radius_m * cos_theta;
        const double vy = r * x;
        e.field_work_J += dt * w.state.col_capacity[i] * g * (jx * vx + jy * vy) / q;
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
  // enters into two halves (the fresh layer's profile). The stress law f(j) = −∇G is elastic:
  // over the cycle most of the work comes back, the net is what the soil that left the patch
  // took with it, and the two sides are compared on the gross work Σ|M_sh Δγ|.
  Wheel w = make_wheel(soil_id, "t6-180", wheel);
  const EnergyBalance e = pivot_cycle(w, 15 * deg, 10 * deg, 1e-3);
  INFO("hub " << e.hub_work_J << " J (gross " << e.gross_hub_work_J << " J), field " << e.field_work_J
              << " J, stored at the end " << e.stored_J << " J");
  // 1 % of the gross work: the boundary cells' two quadratures differ by the share of a cell the
  // fresh layer fills against K_s, measured 0.2–0.6 % (and 1e-14 with the layer cells off).
  CHECK_THAT(e.field_work_J - e.hub_work_J, WithinAbs(0.0, 0.01 * e.gross_hub_work_J));
  CHECK(e.hub_work_J > 0.0);  // the cycle dissipates
  // What is not stored in the field at the end has been dissipated (soil that left the patch
  // took its shear energy with it): 0 ≤ stored ≤ work.
  CHECK(e.stored_J >= 0.0);
  CHECK(e.stored_J < e.hub_work_J);
}

TEST_CASE("transient: a wheel that rolled in and stopped pivots on its leading arc",
          "[transient][rolling][sweep]") {
  const char* soil_id = GENERATE("fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  // Roll 1 m straight (more than L_s), stop: the patch has moved to the leading arc, λ = 1.
  Wheel rolled = make_wheel(soil_id, "t6-180", WheelFreedom::rolling);
  for (int s = 0; s < 1000; ++s) {
    WheelMotion m;
    m.kingpin_velocity_x_m_per_s = m.vehicle_speed_m_per_s = 1.0;
    step(rolled.model, rolled.state, m, 1e-3);
  }
  TransientOutputs rest;
  for (int s = 0; s < 100; ++s) rest = step(rolled.model, rolled.state, WheelMotion{}, 1e-3);
  // Clamped at 1, and kept at rest but for the turn that relaxes the field's stored moment about
  // the axle as the wheel stops (measured 2e-7 on loam, 7e-6 on clay).
  CHECK(rest.patch_blend > 1.0 - 1e-4);
  CHECK_THAT(rest.wheel_speed_rad_per_s, WithinAbs(0.0, 1e-9));
  // The same wheel fresh on its arc (λ = 1, no field), and fresh on its static patch.
  Wheel arc = make_wheel(soil_id, "t6-180", WheelFreedom::rolling), fresh = arc;
  arc.state.patch_blend = 1.0;
  double gamma = 0.0;
  for (const double to : {5.0, 10.0, 30.0}) {
    CAPTURE(to);
    const TransientOutputs a = pivot(rolled, gamma, to * deg - gamma, 5 * deg, 1e-3);
    const TransientOutputs b = pivot(arc, gamma, to * deg - gamma, 5 * deg, 1e-3);
    const TransientOutputs c = pivot(fresh, gamma, to * deg - gamma, 5 * deg, 1e-3);
    gamma = to * deg;
    // 3 %: what the rolled-in wheel still carries of its rolling field (measured 2 % at 5° on
    // clay, 0.1 % from 10°).
    CHECK_THAT(a.hub_torque_Nm, WithinRel(b.hub_torque_Nm, 0.03));
    CHECK_THAT(a.shear_Nm, WithinRel(b.shear_Nm, 0.03));
    // and the leading arc is not the static patch: shear over a shorter, one-sided patch, rolling
    // resistance and bulldozing of the rut (7–30 % in the shear while the pivot has not yet rolled
    // the wheel back along its arc, λ > 0.85)
    if (to <= 10.0) CHECK(std::abs(a.shear_Nm / c.shear_Nm - 1) > 0.05);
    CHECK(std::abs(a.rolling_Nm / c.rolling_Nm - 1) > 0.1);
  }
}

TEST_CASE("transient: on its leading arc, K_s → 0 and a pivot about C give the arc's centre lever",
          "[transient][limits][reference]") {
  const char* soil_id = GENERATE("standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  const auto run = [&](TransientGrid grid) {
    Wheel w = make_wheel(soil_id, "t6-180", WheelFreedom::rolling, 1e-9, grid, 0.0);
    w.state.patch_blend = 1.0;
    return pivot(w, 0.0, 2.5 * deg, 5 * deg, 0.01).shear_Nm;
  };
  // Reference: the arc θ ∈ [0, θ_f] with σ_f = C(cos θ − cos θ_f)^n, θ_f by long-double bisection
  // on the one-sided load balance, the extended centre lever by the reference model's nested
  // quadrature, which integrates the symmetric [−θ_f, θ_f]: half of it.
  const Soil soil = soil_named(soil_id);
  const Tractor t6 = tractor_named("t6-180");
  const auto s = to_ref(soil);
  const auto wheel = to_ref(t6);
  const ld W = 0.5L * t6.front_axle_load_N;
  dutycycle_ref::Contact arc;
  arc.W = W;
  arc.theta_s = reference_theta_f(s, wheel, W);
  arc.C = dutycycle_ref::bekker_C(s, wheel);
  arc.n = s.n;
  dutycycle_ref::finish(arc, wheel);
  const ld reference = dutycycle_ref::shear_extended(s, wheel, arc, 0) / 2;
  const Richardson r = refine(run, double(reference));
  CHECK(r.order > 1.5);  // second order with the cone of |p| at C on the patch's rear edge
  CHECK(r.order < 2.5);
  CHECK_REL(r.limit, reference, 2e-5);               // the h³ that the extrapolate leaves
  CHECK_REL(run(TransientGrid{}), reference, 5e-3);  // the default grid (measured 1–2e-3)
}

TEST_CASE("transient: the patch blend follows the rolling and runs back on reversing",
          "[transient][rolling]") {
  Wheel w = make_wheel("fertile-loam", "t6-180", WheelFreedom::rolling);
  const double L = w.model.static_length_m, r = w.model.radius_m, dt = 1e-3;
  double rolled = 0.0;  // Σ ω r dt: dλ/dt = ω r/L_s, clamped to [−1, 1]
  const auto drive_straight = [&](double V, int steps) {
    TransientOutputs out;
    for (int s = 0; s < steps; ++s) {
      WheelMotion m;
      m.kingpin_velocity_x_m_per_s = m.vehicle_speed_m_per_s = V;
      out = step(w.model, w.state, m, dt);
      rolled = std::clamp(rolled + out.wheel_speed_rad_per_s * r * dt / L, -1.0, 1.0);
      CHECK_THAT(out.patch_blend, WithinAbs(rolled, 1e-12));  // the integral of the outputs
    }
    return out;
  };
  const TransientOutputs half = drive_straight(1.0, int(std::lround(0.5 * L / 1.0 / dt)));
  // Half a patch length rolled at V = 1 m/s: λ ≈ ½ (3 %: the free wheel's rolling slip).
  CHECK_THAT(half.patch_blend, WithinAbs(0.5, 0.03));
  CHECK(drive_straight(1.0, 1000).patch_blend == 1.0);
  const TransientOutputs back = drive_straight(-1.0, int(std::lround(L / dt)));  // through 0 ...
  CHECK_THAT(back.patch_blend, WithinAbs(0.0, 0.05));
  CHECK(drive_straight(-1.0, 1000).patch_blend == -1.0);  // ... to the rear arc
  // On a rigid surface the patch stays static.
  Wheel a = make_wheel("asphalt", "t6-180", WheelFreedom::rolling);
  WheelMotion m;
  m.kingpin_velocity_x_m_per_s = m.vehicle_speed_m_per_s = 2.0;
  for (int s = 0; s < 1000; ++s) CHECK(step(a.model, a.state, m, dt).patch_blend == 0.0);
}

TEST_CASE("transient: bulldozing, rolling resistance and lift are the extended preset's",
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
  const TransientOutputs t = step(twist.model, twist.state, m, 1e-3);
  // A twist about C moves each side face at ψ̇ x: M_bu = tanh(ψ̇/ω_ε)·extended's strips. 1e-9: the
  // columns' 30-point Gauss–Legendre against the library's over the whole patch.
  CHECK_THAT(t.bulldozing_Nm, WithinRel(std::tanh(rate / omega_eps) * ext.bulldozing_Nm, 1e-9));
  // Lift: extended's exact form at the sample's hub angle (the same function).
  CHECK_THAT(t.lift_Nm, WithinRel(lift_torque_Nm(ext, 12 * deg), 1e-15));
  // A rolling wheel pivoting about K (offset d): on its first step λ = 0, R_c is extended's and
  // acts at C, M_roll = d·R_c·tanh(ω r/(ω_ε d)), ω r ≈ −ψ̇ d (the sign's scale d makes it
  // extended's tanh(ψ̇/ω_ε) to the tread's rolling slip).
  Wheel roll = make_wheel(soil_id, "t6-180", WheelFreedom::rolling);
  const TransientOutputs p = step(roll.model, roll.state, m, 1e-3);
  CHECK_THAT(p.rolling_resistance_N, WithinRel(ext.rolling_resistance_N, 1e-12));
  const double d = roll.model.kingpin_ground_offset_m;
  CHECK_THAT(p.rolling_Nm,
             WithinRel(d * ext.rolling_resistance_N *
                           std::tanh(-p.wheel_speed_rad_per_s * roll.model.radius_m / (omega_eps * d)),
                       1e-12));
  CHECK(p.rolling_Nm > 0.0);  // resists the pivot
  // The hub torque assembles them as model.md §10 says.
  CHECK_THAT(p.hub_torque_Nm, WithinRel(std::cos(roll.tractor.kingpin_angle_rad) *
                                                (p.shear_Nm + p.rolling_Nm + p.bulldozing_Nm) +
                                            p.lift_Nm,
                                        1e-14));
}

TEST_CASE("transient: grid refinement converges for a build-up with finite K_s", "[transient][convergence]") {
  // A rolling pivot to 10° on fertile loam (K_s = 15 mm) and on asphalt (5 mm): three grids.
  const char* soil_id = GENERATE("asphalt", "fertile-loam");
  CAPTURE(soil_id);
  const auto run = [&](TransientGrid grid) {
    Wheel w = make_wheel(soil_id, "t6-180", WheelFreedom::rolling, std::nullopt, grid);
    return pivot(w, 0.0, 10 * deg, 5 * deg, 2e-3).shear_Nm;
  };
  const double coarse = run({16, 8}), medium = run({32, 16}), fine = run({64, 32});
  const Richardson r = richardson(coarse, medium, fine);
  INFO("16x8, 32x16, 64x32: " << coarse << ", " << medium << ", " << fine << "; observed order " << r.order
                              << ", extrapolate " << r.limit);
  // Observed 1.2–1.5: second order where the field is resolved, first where a fresh layer of
  // soil is thinner than a cell (model.md §10). The default grid within 0.5 % of the extrapolate.
  CHECK(r.order > 1.0);
  CHECK_THAT(medium, WithinRel(r.limit, 5e-3));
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
}

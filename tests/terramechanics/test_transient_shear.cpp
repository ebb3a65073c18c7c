// The transient shear-displacement contact (model.md §10) against independent references: the
// static presets' torque terms in their limits (themselves checked against the long-double
// reference model), a closed form derived for a uniform square patch, long-double quadratures of
// the leading arc, a finite-difference check of the vehicle kinematics, symmetry, energy and the
// grid's own convergence.
#include <catch2/catch.hpp>

#include <cmath>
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
#include "terramechanics/reference_adapters.hpp"

namespace {

using namespace dutycycle;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using reference_adapters::soil_named;
using reference_adapters::to_ref;
using reference_adapters::tractor_named;
using ld = long double;

constexpr double deg = std::numbers::pi / 180.0;
constexpr double omega_eps = 0.5 * deg;  // model.md §6's default

/// model.md §10's representative shear-deformation moduli.
double representative_Ks(const std::string& soil) {
  if (soil == "asphalt") return 0.005;
  if (soil == "standard-sandy-loam") return 0.025;
  if (soil == "fertile-loam") return 0.015;
  return 0.006;  // moist heavy clay
}

const char* const soils[] = {"asphalt", "standard-sandy-loam", "fertile-loam", "moist-heavy-clay"};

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

}  // namespace

TEST_CASE("rolling arc: θ_f from the one-sided load balance with Bekker's C", "[transient][reference]") {
  const char* soil_id = GENERATE("standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  const char* tractor_id = GENERATE("t4-75-4rm", "t6-180");
  CAPTURE(soil_id, tractor_id);
  const Soil soil = soil_named(soil_id);
  const Tractor tractor = tractor_named(tractor_id);
  const double W = 0.5 * tractor.front_axle_load_N;
  const RollingArc arc = solve_rolling_arc(soil, tractor.tyre, W);
  // Independent: bisection in long double on W = b·r·C·I_n(θ_f), I_n by the reference model's
  // substituted Gauss–Kronrod.
  const auto s = to_ref(soil);
  const auto wheel = to_ref(tractor);
  const ld C = dutycycle_ref::bekker_C(s, wheel);
  ld lo = 0, hi = dutycycle_ref::pi / 2;
  for (int i = 0; i < 80; ++i) {
    const ld mid = (lo + hi) / 2;
    (wheel.b * wheel.r * C * dutycycle_ref::load_integral(mid, s.n) < W ? lo : hi) = mid;
  }
  // 1e-10: the library's TOMS 748 stops at 52 bits and its I_n (20-node Gauss–Jacobi) is at
  // round-off; the reference bisection is converged to long double.
  CHECK_REL(arc.theta_f_rad, (lo + hi) / 2, 1e-10);
  CHECK_REL(arc.pressure_coefficient_Pa, C, 1e-14);  // one multiply and a pow
  CHECK_REL(arc.sinkage_m, wheel.r * (1 - std::cos((lo + hi) / 2)), 1e-9);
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
  const double coarse = run({32, 16}), medium = run({64, 32}), fine = run({128, 64});
  const Richardson r = richardson(coarse, medium, fine);
  INFO("grids 32x16, 64x32, 128x64: " << coarse << ", " << medium << ", " << fine << "; extended " << extended
                                      << "; observed order " << r.order << ", extrapolate " << r.limit);
  CHECK(r.order > 1.8);  // the midpoint rule's 2 (the default grid's cells are far from K)
  CHECK(r.order < 2.3);
  // 1e-6: the extrapolate removes the h² term; what remains is h³ and the tables' 1e-10.
  CHECK_THAT(r.limit, WithinRel(extended, 1e-6));
  // The default grid on its own: within 0.2 % (measured 0.02–0.1 %).
  CHECK_THAT(run(TransientGrid{}), WithinRel(extended, 2e-3));
}

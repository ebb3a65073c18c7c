// The plastic sinkage field under a wheel (model.md §14) against independent references: §5's
// contact from the long-double reference model, a closed form of the elastic unloading of the
// pit, the steady straight roll's one-dimensional balance and Bekker's closed form, the one-sided
// arc of §10 (K_e → ∞), an RK4 integration of the soil's motion, a Lagrangian reference that
// follows material points fixed on the ground (sinkage_reference.hpp), symmetry and the grid's
// convergence.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/contact.hpp"
#include "dutycycle/terramechanics/rolling_arc.hpp"
#include "dutycycle/terramechanics/transient/sinkage_memory.hpp"
#include "dutycycle/terramechanics/transient/soil_loading_law.hpp"
#include "dutycycle/terramechanics/transient/soil_trace.hpp"
#include "dutycycle/terramechanics/transient/tread_depth.hpp"
#include "dutycycle/terramechanics/transient/wheel_sinkage.hpp"
#include "support/test_support.hpp"
#include "terramechanics/reference_adapters.hpp"
#include "terramechanics/sinkage_reference.hpp"

namespace {

using namespace dutycycle;
using namespace dutycycle::test;
using reference_adapters::soil_named;
using reference_adapters::to_ref;
using reference_adapters::tractor_named;
using ld = long double;

constexpr double scm_Ke = 2e8;  // SCM's default order of the elastic unloading modulus, Pa/m

struct SinkageWheel {
  Soil soil;
  Tractor tractor;
  double W = 0.0;
  ContactSolution contact;
  WheelSinkageModel model;
  WheelSinkageState state;
};

/// The T6.180 wheel under a share of the front-axle load (1 = the 27.8 kN of the SCM runs).
SinkageWheel sinkage_wheel(const std::string& soil, double load_share = 1.0, double Ke = scm_Ke,
                           SinkageFieldOptions options = {}) {
  SinkageWheel w{soil_named(soil), tractor_named("t6-180"), 0.0, {}, {}, {}};
  w.W = load_share * w.tractor.front_axle_load_N;
  w.contact = solve_contact(w.soil, w.tractor.tyre, {w.W, std::nullopt});
  options.unloading_modulus_Pa_per_m = Ke;
  w.model = make_wheel_sinkage_model(w.soil, w.tractor.tyre, w.contact, options);
  w.state = make_wheel_sinkage_state(w.model);
  return w;
}

/// n steps of a motion held constant.
SinkageOutputs run(SinkageWheel& w, const SoilMotion& motion, double dt, int n) {
  SinkageOutputs out = step_sinkage(w.model, w.state, {}, w.W, 0.0);
  for (int i = 0; i < n; ++i) out = step_sinkage(w.model, w.state, motion, w.W, dt);
  return out;
}

/// The steady straight roll of a rigid wheel on soil with memory, in one dimension: ahead of the
/// axle virgin loading over the one-sided arc, W_front = b·C·r·I_n(θ) (C = k r^n, s = r(1 − cos θ));
/// behind it the rut stays at z_p = s and the tread unloads elastically over rise(x) ≤ Δ =
/// k s^n/K_e, W_rear = b·∫(k s^n − K_e·rise(x)) dx in closed form. s from W_front + W_rear = W by
/// bisection in long double; the rolling resistance is ∫σ dz over both:
/// R = b·(k s^(n+1)/(n+1) − (k s^n)²/(2 K_e)).
struct SteadyRoll {
  ld sinkage = 0, resistance = 0;
};
SteadyRoll steady_roll(ld k, ld n, ld Ke, ld r, ld b, ld W) {
  const auto rear = [&](ld s) {
    if (!std::isfinite(double(Ke))) return ld(0);
    const ld D = k * std::pow(s, n) / Ke, x = std::sqrt(2 * r * D - D * D);
    // ∫₀^x rise = r x − (x √(r² − x²) + r² asin(x/r))/2
    const ld rise_integral = r * x - (x * std::sqrt(r * r - x * x) + r * r * std::asin(x / r)) / 2;
    return b * (k * std::pow(s, n) * x - Ke * rise_integral);
  };
  const auto load = [&](ld s) {
    const ld theta = std::acos(1 - s / r);
    return b * k * std::pow(r, n) * r * dutycycle_ref::load_integral(theta, n) + rear(s);
  };
  ld lo = 1e-6L, hi = r * 0.999L;
  for (int i = 0; i < 90; ++i) {
    const ld mid = (lo + hi) / 2;
    (load(mid) < W ? lo : hi) = mid;
  }
  const ld s = (lo + hi) / 2, ksn = k * std::pow(s, n);
  const ld elastic = std::isfinite(double(Ke)) ? ksn * ksn / (2 * Ke) : 0;
  return {s, b * (k * std::pow(s, n + 1) / (n + 1) - elastic)};
}

}  // namespace

TEST_CASE("sinkage field: the loading and unloading law", "[sinkage][law]") {
  const SoilLoadingLaw law{4.0e6, 1.01, scm_Ke};
  // Loading, unloading, the meeting point and the surface.
  CHECK(normal_stress_Pa(law, 0.05, 0.0) == Approx(4.0e6 * std::pow(0.05, 1.01)).epsilon(1e-15));
  CHECK(normal_stress_Pa(law, 0.05, 0.05) == Approx(4.0e6 * std::pow(0.05, 1.01)).epsilon(1e-15));
  CHECK(normal_stress_Pa(law, 0.0499, 0.05) ==
        Approx(4.0e6 * std::pow(0.05, 1.01) - scm_Ke * 1e-4).epsilon(1e-12));
  CHECK(normal_stress_Pa(law, 0.04, 0.05) == 0.0);  // 2 MPa of unloading exceeds the 0.19 MPa held
  CHECK(normal_stress_Pa(law, -0.01, 0.0) == 0.0);
  // The interval means against a 200 000-point midpoint rule of the point law along linear
  // depths (independent of the closed form), including an interval cut by the contact edge and
  // one that crosses from loading to unloading; the s-derivative against a central difference.
  struct Interval {
    double za, zb, pa, pb;
  };
  const SoilLoadingLaw clay{107166.0, 0.11, scm_Ke};
  for (const SoilLoadingLaw& l : {law, clay})
    for (const Interval& c :
         {Interval{0.03, 0.031, 0.0, 0.0}, Interval{0.002, -0.003, -0.001, -0.004},
          Interval{0.0301, 0.0300, 0.0300, 0.02995}, Interval{0.0200, 0.0199, 0.0200, 0.0200}}) {
      CAPTURE(l.exponent_n, c.za, c.zb, c.pa, c.pb);
      const IntervalStress st = interval_stress(l, c.za, c.zb, c.pa, c.pb);
      const int N = 200000;
      double mean = 0.0;
      for (int i = 0; i < N; ++i) {
        const double t = (i + 0.5) / N;
        mean += normal_stress_Pa(l, c.za + (c.zb - c.za) * t, std::max(0.0, c.pa + (c.pb - c.pa) * t)) / N;
      }
      // Loading: the closed form is the exact mean (the midpoint rule's own error, largest at a
      // z^0.11 edge, 1e-7). Unloading: the law at the midpoint is linear in z_t and near-linear in
      // z_p over 0.1 mm: exact to 1e-6.
      CHECK(st.sigma_Pa == Approx(mean).epsilon(1e-6).margin(1e-6));
      const double h = 1e-9;
      const double up = interval_stress(l, c.za + h, c.zb + h, c.pa, c.pb).sigma_Pa;
      const double down = interval_stress(l, c.za - h, c.zb - h, c.pa, c.pb).sigma_Pa;
      // central difference, 1e-5: its truncation (h² σ''') and rounding (ε σ/h ≈ 1e-7 σ/z)
      CHECK(st.dsigma_ds == Approx((up - down) / (2 * h)).epsilon(1e-5));
    }
}

TEST_CASE("sinkage field: the soil's motion through the wheel frame against RK4", "[sinkage][kinematics]") {
  // ṗ = −v_C − ψ̇ ẑ × p, ẑ × (a, b) = (−b, a), integrated backward by classical RK4 in 10 000 steps.
  const SoilMotion motion{1.3, -0.4, 0.7};
  const double tau = 0.8, px = 0.3, py = -0.2;
  double x = px, y = py;
  const int N = 10000;
  const double h = -tau / N;
  const auto f = [&](double a, double b, double& fa, double& fb) {
    fa = -motion.centre_velocity_x_m_per_s + motion.yaw_rate_rad_per_s * b;
    fb = -motion.centre_velocity_y_m_per_s - motion.yaw_rate_rad_per_s * a;
  };
  for (int i = 0; i < N; ++i) {
    double k1x, k1y, k2x, k2y, k3x, k3y, k4x, k4y;
    f(x, y, k1x, k1y);
    f(x + h / 2 * k1x, y + h / 2 * k1y, k2x, k2y);
    f(x + h / 2 * k2x, y + h / 2 * k2y, k3x, k3y);
    f(x + h * k3x, y + h * k3y, k4x, k4y);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    y += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
  }
  const RigidMap back = soil_trace_back(motion, tau);
  CHECK(back.x(px, py) == Approx(x).margin(1e-12));  // RK4's error (h⁴) is 1e-16 here
  CHECK(back.y(px, py) == Approx(y).margin(1e-12));
  // Two half steps compose to the whole one; the inverse undoes the map.
  const RigidMap half = soil_trace_back(motion, tau / 2), two = compose(half, half);
  CHECK(two.x(px, py) == Approx(x).margin(1e-12));
  CHECK(two.y(px, py) == Approx(y).margin(1e-12));
  CHECK(back.inverse_x(back.x(px, py), back.y(px, py)) == Approx(px).margin(1e-15));
  CHECK(back.inverse_y(back.x(px, py), back.y(px, py)) == Approx(py).margin(1e-15));
}

TEST_CASE("sinkage field: the memory follows the ground through a changing motion", "[sinkage][kinematics]") {
  // Marks pressed at the grid's centres (§5's pit) are carried through a roll, a pivot about an
  // offset kingpin and a turn at speed, one after the other (maps of motions that differ do not
  // commute, so the order in which a step's trace joins the map matters). Their wheel-frame
  // positions now by RK4 of ṗ = −v_C − ψ̇ ẑ × p through the same phases; the memory must hold
  // each mark's depth exactly there (a mark at a centre needs no interpolation).
  const SinkageMemoryGrid g = make_sinkage_memory_grid(0.67, 0.48, 0.3, 0.6, 0.6, 24);
  SinkageMemory m = make_sinkage_memory(g);
  start_in_pit(g, m, 0.04, 0.2);
  struct Mark {
    double x, y, depth;
  };
  std::vector<Mark> marks;
  for (const double x : {-0.15, -0.05, 0.09, 0.17})
    for (const double y : {-0.21, -0.03, 0.13}) {
      const double cx = -g.half_length_m + (std::floor((x + g.half_length_m) / g.cell_m) + 0.5) * g.cell_m;
      const double cy = -g.half_width_m + (std::floor((y + g.half_width_m) / g.cell_m) + 0.5) * g.cell_m;
      marks.push_back({cx, cy, plastic_sinkage_at(g, m, cx, cy)});
    }
  const std::vector<std::pair<SoilMotion, int>> phases{
      {{0.5, 0.0, 0.0}, 20}, {{5.0 * deg * -0.30, 0.0, 5.0 * deg}, 30}, {{1.0, 0.05, -0.2}, 15}};
  const double dt = 0.01;
  for (const auto& phase : phases)
    for (int i = 0; i < phase.second; ++i) {
      const SoilMotion& motion = phase.first;  // (a lambda may not capture a structured binding in C++20)
      REQUIRE_FALSE(follow_wheel(g, m, motion, dt, 0.04));  // no re-map: the map alone carries them
      for (Mark& k : marks) {                               // RK4 forward over dt
        const auto f = [&](double a, double b, double& fa, double& fb) {
          fa = -motion.centre_velocity_x_m_per_s + motion.yaw_rate_rad_per_s * b;
          fb = -motion.centre_velocity_y_m_per_s - motion.yaw_rate_rad_per_s * a;
        };
        double k1x, k1y, k2x, k2y, k3x, k3y, k4x, k4y;
        f(k.x, k.y, k1x, k1y);
        f(k.x + dt / 2 * k1x, k.y + dt / 2 * k1y, k2x, k2y);
        f(k.x + dt / 2 * k2x, k.y + dt / 2 * k2y, k3x, k3y);
        f(k.x + dt * k3x, k.y + dt * k3y, k4x, k4y);
        k.x += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        k.y += dt / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
      }
    }
  for (const Mark& k : marks) {
    CAPTURE(k.x, k.y);
    REQUIRE(k.depth > 0.0);
    // 1e-9 m: RK4's error over 65 steps (1e-13 m of position) times the depth's slope
    CHECK(plastic_sinkage_at(g, m, k.x, k.y) == Approx(k.depth).margin(1e-9));
  }
}

TEST_CASE("sinkage field: the first sample is §5's wheel in its pit", "[sinkage][limits]") {
  const char* soil_id = GENERATE("standard-sandy-loam", "fertile-loam", "moist-heavy-clay");
  const double share = GENERATE(0.5, 1.0);
  CAPTURE(soil_id, share);
  SinkageWheel w = sinkage_wheel(soil_id, share);
  const SinkageOutputs out = step_sinkage(w.model, w.state, {}, w.W, 0.0);
  const dutycycle_ref::Contact ref = dutycycle_ref::solve_contact(to_ref(w.soil), to_ref(w.tractor), w.W);
  // 2e-4: the lattice's intervals carry the tread's depth as a chord (second order in the 5 mm
  // interval; measured 5e-5 to 7e-5 relative); the reference is long-double §5.
  CHECK_REL(out.sinkage_m, ref.zs, 2e-4);
  CHECK_REL(out.vertical_force_N, w.W, 1e-11);             // the balance's tolerance, 1e-12 W
  CHECK(std::abs(out.rolling_resistance_N) < 1e-9 * w.W);  // a symmetric pit: none
  // At rest it stays: the next sample finds the pit as pressed (its depth interpolated between
  // the grid's centres, a third-order error that moves s by < 1e-4), and then nothing changes.
  const SinkageOutputs next = step_sinkage(w.model, w.state, {}, w.W, 0.01);
  CHECK(next.sinkage_m == Approx(out.sinkage_m).epsilon(1e-4));
  const SinkageOutputs later = run(w, {}, 0.01, 5);
  CHECK(later.sinkage_m == Approx(next.sinkage_m).epsilon(1e-12));
}

TEST_CASE("sinkage field: unloaded and reloaded at rest, the wheel returns to its sinkage",
          "[sinkage][limits]") {
  const char* soil_id = GENERATE("fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  SinkageWheel w = sinkage_wheel(soil_id);
  const double s0 = step_sinkage(w.model, w.state, {}, w.W, 0.0).sinkage_m;
  double s_half = 0.0;
  for (int i = 0; i < 3; ++i) s_half = step_sinkage(w.model, w.state, {}, 0.5 * w.W, 0.01).sinkage_m;
  double s_back = 0.0;
  for (int i = 0; i < 3; ++i) s_back = step_sinkage(w.model, w.state, {}, w.W, 0.01).sinkage_m;
  // Reloading follows the unloading line back to z_p: the same root (to the balance's tolerance).
  CHECK(s_back == Approx(s0).epsilon(1e-10));
  // Independent closed form of the elastic unloading: every point of §5's patch drops by the same
  // Δ = s0 − s, σ = max(0, σ_5(θ) − K_e Δ), and b·r·∫σ cos θ dθ = W/2 (σ_5 from the long-double
  // reference model; Δ by bisection, the integral by a 20 000-point midpoint rule in θ).
  const dutycycle_ref::Contact ref = dutycycle_ref::solve_contact(to_ref(w.soil), to_ref(w.tractor), w.W);
  const auto carried = [&](ld delta) {
    const int N = 20000;
    ld sum = 0;
    for (int i = 0; i < N; ++i) {
      const ld t = -ref.theta_s + (i + 0.5L) * 2 * ref.theta_s / N;
      sum += std::max(ld(0), dutycycle_ref::sigma_t(ref, std::fabs(t)) - ld(scm_Ke) * delta) * std::cos(t);
    }
    return ld(w.tractor.tyre.width_m) * ld(w.tractor.tyre.radius_m) * sum * 2 * ref.theta_s / N;
  };
  ld lo = 0, hi = 0.01L;
  for (int i = 0; i < 60; ++i) {
    const ld mid = (lo + hi) / 2;
    (carried(mid) > 0.5L * ld(w.W) ? lo : hi) = mid;
  }
  // 5 %: the grid's memory of the pit's rim, where the stress falls to 0 within K_eΔ of the
  // edge's σ and the rim's depth is interpolated between centres (measured 3.3 % loam, 2.1 % clay).
  CHECK_REL(s0 - s_half, (lo + hi) / 2, 5e-2);
}

TEST_CASE("sinkage field: a straight roll reaches the steady balance and Bekker's resistance",
          "[sinkage][limits]") {
  const char* soil_id = GENERATE("fertile-loam", "standard-sandy-loam");
  CAPTURE(soil_id);
  SinkageWheel w = sinkage_wheel(soil_id);
  // 3 m at 1 m/s, 1 cm per sample: the rolling resistance builds up from 0 in the pit.
  const SinkageOutputs first = step_sinkage(w.model, w.state, {}, w.W, 0.0);
  CHECK(std::abs(first.rolling_resistance_N) < 1e-9 * w.W);
  const SinkageOutputs early = run(w, {1.0, 0.0, 0.0}, 0.01, 5);
  SinkageOutputs out = run(w, {1.0, 0.0, 0.0}, 0.01, 250);
  const SinkageOutputs later = run(w, {1.0, 0.0, 0.0}, 0.01, 50);
  CHECK(early.rolling_resistance_N < 0.9 * later.rolling_resistance_N);  // it builds up
  // Steady: the last half metre changes s and R by less than 1e-4.
  CHECK(later.sinkage_m == Approx(out.sinkage_m).epsilon(1e-4));
  CHECK(later.rolling_resistance_N == Approx(out.rolling_resistance_N).epsilon(1e-4));
  out = later;
  const WheelSinkageModel& m = w.model;
  const SteadyRoll ref = steady_roll(m.law.modulus, m.law.exponent_n, m.law.unloading_modulus_Pa_per_m,
                                     m.radius_m, m.width_m, w.W);
  // The lattice's second-order quadrature and the grid's memory of the elastic zone behind the
  // axle, k s^n/K_e ≈ 1.3 mm of rise (4 cm, two cells), where the rut's flat bottom meets the
  // tread's profile in a crease that the interpolation between centres rounds (measured: s 1.6e-3,
  // R 3.5e-3 on fertile loam, 1.5e-3 and 2.7e-3 on standard sandy loam).
  CHECK_REL(out.sinkage_m, ref.sinkage, 2e-3);
  CHECK_REL(out.rolling_resistance_N, ref.resistance, 5e-3);
  // Bekker's closed form at the field's own sinkage, minus the elastic rebound behind the axle.
  const ld s = out.sinkage_m, k = m.law.modulus, n = m.law.exponent_n;
  const ld bekker = m.width_m * k * std::pow(s, n + 1) / (n + 1);
  const ld rebound = m.width_m * std::pow(k * std::pow(s, n), 2) / (2 * ld(scm_Ke));
  CHECK_REL(out.rolling_resistance_N, bekker - rebound, 3e-3);  // measured 3e-4, 1e-4
  // No lateral asymmetry: R's moment about C's line vanishes.
  CHECK(std::abs(out.rolling_resistance_y_moment_Nm) < 1e-9 * w.W);
}

TEST_CASE("sinkage field: K_e → ∞ and a long straight roll give §10's one-sided arc",
          "[sinkage][limits][sweep]") {
  // K_e = 1e14 Pa/m: the rebound behind the axle is k s^n/K_e ≈ 3 nm, so once rolled the soil
  // behind the lowest point carries nothing and the whole load rests on the leading arc (model.md
  // §10's rolling arc with this wheel's k). Fertile loam under the whole front load (k is §5's,
  // rescaled by the minimal imprint, so the limit is the arc of that k: the steady balance above
  // with K_e = ∞, an independent long-double evaluation); 3.7 m at 1 m/s, 2 cm per sample (four
  // sub-steps each). Moist heavy clay (n = 0.11) approaches its arc over metres (measured: 1.5 %
  // short at 6 m, 0.8 % at 12 m, model.md §14), too long for this suite.
  SinkageWheel loam = sinkage_wheel("fertile-loam", 1.0, 1e14);
  const SinkageOutputs l = run(loam, {1.0, 0.0, 0.0}, 0.02, 185);
  const SteadyRoll lim = steady_roll(loam.model.law.modulus, loam.model.law.exponent_n,
                                     std::numeric_limits<ld>::infinity(), 0.67L, 0.48L, loam.W);
  // 1e-3: measured 1e-4 (s) and 2e-4 (R), the lattice's quadrature; a balance per 2 cm instead of
  // per lattice interval stops 3.2 % short (see wheel_sinkage.cpp)
  CHECK_REL(l.sinkage_m, lim.sinkage, 1e-3);
  CHECK_REL(l.rolling_resistance_N, lim.resistance, 2e-3);
  CHECK(l.substeps >= 4);  // 2 cm over intervals of 4.95 mm
  // Bekker's compaction resistance of the arc: R_c = b k z_f^(n+1)/(n+1) at the arc's sinkage.
  const ld k = loam.model.law.modulus, n = loam.model.law.exponent_n;
  CHECK_REL(l.rolling_resistance_N, 0.48L * k * std::pow(lim.sinkage, n + 1) / (n + 1), 2e-3);
  // With Bekker's own k (no minimal imprint: the clay's §5 contact), the arc is rolling_arc.cpp's:
  // the steady balance with K_e = ∞ reproduces its sinkage (two independent evaluations of §10).
  SinkageWheel clay = sinkage_wheel("moist-heavy-clay", 1.0, 1e14);
  REQUIRE_FALSE(clay.contact.minimal_imprint);
  const RollingArc arc = solve_rolling_arc(clay.soil, clay.tractor.tyre, clay.W);
  const SteadyRoll clay_lim = steady_roll(clay.model.law.modulus, clay.model.law.exponent_n,
                                          std::numeric_limits<ld>::infinity(), 0.67L, 0.48L, clay.W);
  CHECK_REL(arc.sinkage_m, clay_lim.sinkage, 1e-9);
}

TEST_CASE("sinkage field: the two wheels mirror", "[sinkage][symmetry]") {
  // A turning roll and its mirror image (y → −y: the lateral velocity and the yaw rate flip).
  SinkageWheel right = sinkage_wheel("fertile-loam"), left = sinkage_wheel("fertile-loam");
  const SoilMotion turn{1.5, 0.2, 0.3}, mirror{1.5, -0.2, -0.3};
  const SinkageOutputs a = run(right, turn, 0.01, 60), b = run(left, mirror, 0.01, 60);
  CHECK(a.sinkage_m == Approx(b.sinkage_m).epsilon(1e-12));
  CHECK(a.rolling_resistance_N == Approx(b.rolling_resistance_N).epsilon(1e-10));
  CHECK(a.rolling_resistance_y_moment_Nm == Approx(-b.rolling_resistance_y_moment_Nm).epsilon(1e-8));
  CHECK(std::abs(a.rolling_resistance_y_moment_Nm) > 1e-3);  // the turn loads one side more (0.09 N·m)
}

TEST_CASE("sinkage field: errors name the quantity and the expected range", "[sinkage][errors]") {
  const Tractor t6 = tractor_named("t6-180");
  const Soil asphalt = soil_named("asphalt"), loam = soil_named("fertile-loam");
  const ContactSolution rigid = solve_contact(asphalt, t6.tyre, {10000.0, std::nullopt});
  SinkageFieldOptions o;
  o.unloading_modulus_Pa_per_m = scm_Ke;
  CHECK_THROWS_WITH(make_wheel_sinkage_model(asphalt, t6.tyre, rigid, o),
                    Catch::Contains("keeps the static patch"));
  const ContactSolution c = solve_contact(loam, t6.tyre, {10000.0, std::nullopt});
  for (const double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    o.unloading_modulus_Pa_per_m = bad;
    CHECK_THROWS_WITH(make_wheel_sinkage_model(loam, t6.tyre, c, o, "soils/x.json"),
                      Catch::Contains("soils/x.json: elastic unloading modulus") &&
                          Catch::Contains("expected a positive, finite value"));
  }
  o.unloading_modulus_Pa_per_m = scm_Ke;
  o.cells_across = 0;
  CHECK_THROWS_WITH(make_wheel_sinkage_model(loam, t6.tyre, c, o), Catch::Contains("expected [1, 1000]"));
  o.cells_across = 24;
  o.lattice_rows = 1001;
  CHECK_THROWS_WITH(make_wheel_sinkage_model(loam, t6.tyre, c, o),
                    Catch::Contains("1001 lattice rows across the tyre: expected [1, 1000]"));
  o.lattice_rows = 12;  // the lattice's rows are their own, not the memory's cells across
  CHECK(make_wheel_sinkage_model(loam, t6.tyre, c, o).lattice.rows == 12);
  o.lattice_rows = 24;
  const WheelSinkageModel m = make_wheel_sinkage_model(loam, t6.tyre, c, o);
  WheelSinkageState st = make_wheel_sinkage_state(m);
  CHECK_THROWS_WITH(step_sinkage(m, st, {std::nan(""), 0.0, 0.0}, 10000.0, 0.01),
                    Catch::Contains("expected a finite value"));
  CHECK_THROWS_WITH(step_sinkage(m, st, {}, 10000.0, -0.01), Catch::Contains("expected a finite value >= 0"));
  CHECK_THROWS_WITH(step_sinkage(m, st, {}, -1.0, 0.01), Catch::Contains("wheel load -1 N"));
  CHECK_THROWS_WITH(step_sinkage(m, st, {}, 1e9, 0.01), Catch::Contains("beyond the field's reach"));
}

namespace {

/// The library and the Lagrangian reference over the same samples of one motion: the wheel's
/// frame moves with C's velocity (vx, 0) and the yaw rate held, which on the ground is C on a
/// circle (or a line) — for a pivot about K = (0, Ky), vx = ψ̇·Ky — and the reference takes the
/// same poses in closed form. Returns the largest relative differences of s and of R (R relative
/// to its largest magnitude over the run) at the samples.
struct ReferenceGap {
  double sinkage = 0.0, resistance = 0.0, first_s = 0.0, final_s = 0.0, final_R = 0.0, ref_s = 0.0,
         ref_R = 0.0;
};
/// One phase of a motion: C's forward speed V over ground (the kingpin's, for a pivot about
/// K = (0, Ky), V = 0) and the yaw rate, held over `samples` samples of dt.
struct Phase {
  double V = 0.0, yaw_rate = 0.0, Ky = 0.0, dt = 0.0;
  int samples = 0;
};
ReferenceGap against_lagrangian(const std::string& soil, const std::vector<Phase>& phases, ld box_x1,
                                ld box_y0, ld box_y1) {
  SinkageWheel w = sinkage_wheel(soil);
  const dutycycle_ref::Contact c = dutycycle_ref::solve_contact(to_ref(w.soil), to_ref(w.tractor), w.W);
  const dutycycle_ref::Wheel wheel = to_ref(w.tractor);
  sinkage_ref::Case rc;
  rc.r = wheel.r;
  rc.b = wheel.b;
  rc.k = c.C / std::pow(wheel.r, c.n);
  rc.n = c.n;
  rc.Ke = scm_Ke;
  rc.W = w.W;
  rc.zs = c.zs;
  // material points every 5 mm, quadrature intervals of 4 mm and 12 rows: halving all three
  // changes the reference's s by < 4e-5 and R by < 1e-3 of the library's gap (measured)
  const ld reach = soil == "moist-heavy-clay" ? 0.55L : 0.32L;
  sinkage_ref::Lagrangian ref(rc, -0.8L, box_x1, box_y0, box_y1, 0.005L, reach, 0.004L, 12);
  ReferenceGap gap;
  ref.step({0, 0, 0});
  gap.first_s = step_sinkage(w.model, w.state, {}, w.W, 0.0).sinkage_m;
  std::vector<double> s_lib, s_ref, R_lib, R_ref;
  sinkage_ref::Pose start;  // the pose at the phase's start, on the ground
  for (const Phase& ph : phases) {
    const ld vx =
        ld(ph.V) + ld(ph.yaw_rate) * ld(ph.Ky);  // C's velocity in the wheel frame, v_K + ψ̇ ẑ × (C − K)
    // The pose after τ of the phase: ψ = ψ0 + ψ̇τ, C = C0 + R(ψ0)·τ·[[sinc, −cosc], [cosc, sinc]]·(vx, 0).
    const auto pose = [&](ld tau) {
      const ld a = ld(ph.yaw_rate) * tau;
      const ld sinc = a == 0 ? 1 : std::sin(a) / a, cosc = a == 0 ? 0 : (1 - std::cos(a)) / a;
      const ld dx = tau * sinc * vx, dy = tau * cosc * vx;
      sinkage_ref::Pose p;
      p.psi = start.psi + a;
      p.cx = start.cx + std::cos(start.psi) * dx - std::sin(start.psi) * dy;
      p.cy = start.cy + std::sin(start.psi) * dx + std::cos(start.psi) * dy;
      return p;
    };
    // The reference, too, solves its balance at poses no more than one of its quadrature
    // intervals apart (the tread's continuous motion, as the library's sub-steps do).
    const int sub =
        std::max(1, int(std::ceil(ph.dt * double(std::abs(vx) + std::abs(ph.yaw_rate) * 0.4L) / 0.004)));
    for (int i = 1; i <= ph.samples; ++i) {
      sinkage_ref::Result r;
      for (int j = 1; j <= sub; ++j) r = ref.step(pose((i - 1 + ld(j) / sub) * ld(ph.dt)));
      const SinkageOutputs o = step_sinkage(w.model, w.state, {double(vx), 0.0, ph.yaw_rate}, w.W, ph.dt);
      s_lib.push_back(o.sinkage_m), s_ref.push_back(double(r.sinkage));
      R_lib.push_back(o.rolling_resistance_N), R_ref.push_back(double(r.resistance));
    }
    start = pose(ph.samples * ld(ph.dt));
  }
  double R_scale = 1.0;
  for (const double R : R_ref) R_scale = std::max(R_scale, std::abs(R));
  for (std::size_t i = 0; i < s_lib.size(); ++i) {
    gap.sinkage = std::max(gap.sinkage, std::abs(s_lib[i] / s_ref[i] - 1.0));
    gap.resistance = std::max(gap.resistance, std::abs(R_lib[i] - R_ref[i]) / R_scale);
  }
  gap.final_s = s_lib.back(), gap.ref_s = s_ref.back(), gap.final_R = R_lib.back(), gap.ref_R = R_ref.back();
  UNSCOPED_INFO(soil << ": s " << gap.final_s << " (reference " << gap.ref_s << "), R " << gap.final_R
                     << " N (reference " << gap.ref_R << "); largest gaps s " << gap.sinkage << ", R "
                     << gap.resistance);
  return gap;
}

}  // namespace

TEST_CASE("sinkage field: against a Lagrangian reference of material points", "[sinkage][reference][sweep]") {
  constexpr double rate = 5.0 * deg;  // the SCM runs' 5°/s
  SECTION("pivot about the contact centre, 30° in 1° samples") {
    for (const char* soil : {"fertile-loam", "moist-heavy-clay"}) {
      const ReferenceGap g = against_lagrangian(soil, {{0.0, rate, 0.0, 0.2, 30}}, 0.8L, -0.8L, 0.8L);
      CHECK(g.final_s > 1.15 * g.first_s);  // it digs in: progressive sinkage, nothing added for it
      // 0.6 %: measured 0.07 % (loam) and 0.33 % (clay) on the default 1 cm grid (0.26 % and
      // 0.53 % on 2 cm), the library deeper (the creases a turning tread leaves in the pit,
      // rounded between centres)
      CHECK(g.sinkage < 6e-3);
      CHECK(g.resistance * std::max(1.0, std::abs(g.ref_R)) < 1.0);  // both 0 by symmetry (a re-map: 3 mN)
    }
  }
  SECTION("a wheel 0.30 m from the pivot (it rolls back 0.16 m over 30°)") {
    for (const char* soil : {"fertile-loam", "moist-heavy-clay"}) {
      const ReferenceGap g = against_lagrangian(soil, {{0.0, rate, -0.30, 0.2, 30}}, 0.8L, -1.0L, 0.8L);
      // 0.6 % and 1.5 % of the largest R: measured 0.03 % and 0.12 % (loam), 0.31 % and 0.56 %
      // (clay) on the default 1 cm grid (0.07/0.29 %, 0.31/0.94 % on 2 cm)
      CHECK(g.sinkage < 6e-3);
      CHECK(g.resistance < 1.5e-2);
    }
  }
  SECTION("a short roll out of the pit, 0.5 m at 0.25 m/s") {
    const ReferenceGap g =
        against_lagrangian("fertile-loam", {{0.25, 0.0, 0.0, 0.04, 50}}, 1.3L, -0.4L, 0.4L);
    // measured 0.04 % and 0.09 % (0.08 % and 0.19 % on 2 cm cells)
    CHECK(g.sinkage < 3e-3);
    CHECK(g.resistance < 6e-3);
  }
  SECTION("turning at 10°/s while rolling at 2 m/s, 0.6 m") {
    const ReferenceGap g =
        against_lagrangian("fertile-loam", {{2.0, 2 * rate, 0.0, 0.01, 30}}, 1.4L, -0.5L, 0.6L);
    // measured 0.03 % and 0.07 % of the peak R while it builds up (0.27 % and 1.3 % on 2 cm cells)
    CHECK(g.sinkage < 6e-3);
    CHECK(g.resistance < 2.5e-2);
  }
}

TEST_CASE("sinkage field: grid and margin refinement change sinkage and rolling resistance by < 0.5 %",
          "[sinkage][grid][sweep]") {
  const char* soil = GENERATE("fertile-loam", "moist-heavy-clay");
  CAPTURE(soil);
  // A wheel 0.30 m from its pivot, 30° at 5°/s in 1° samples (the case the memory works hardest
  // for: the pit rotates and moves back under the tread).
  const auto pivot = [&](SinkageFieldOptions o) {
    SinkageWheel w = sinkage_wheel(soil, 1.0, scm_Ke, o);
    const double rate = 5.0 * deg;
    return run(w, {rate * -0.30, 0.0, rate}, 0.2, 30);
  };
  SinkageFieldOptions base, fine, sub, rows, margin;
  fine.cells_across = 2 * base.cells_across;
  sub.subdivisions = 2 * base.subdivisions;
  rows.lattice_rows = 2 * base.lattice_rows;
  margin.margin_along_m = 2.0 * solve_contact(soil_named(soil), tractor_named("t6-180").tyre,
                                              {tractor_named("t6-180").front_axle_load_N, std::nullopt})
                                    .contact_length_m;
  margin.margin_across_m = 2.0 * 0.48;
  const SinkageOutputs a = pivot(base);
  for (const SinkageFieldOptions& o : {fine, sub, rows, margin}) {
    const SinkageOutputs b = pivot(o);
    CAPTURE(o.cells_across, o.subdivisions, o.lattice_rows, a.sinkage_m, b.sinkage_m, a.rolling_resistance_N,
            b.rolling_resistance_N);
    CHECK(a.sinkage_m == Approx(b.sinkage_m).epsilon(5e-3));
    CHECK(a.rolling_resistance_N == Approx(b.rolling_resistance_N).epsilon(5e-3));
  }
}

TEST_CASE("sinkage field: at 1 kHz the default grid is within 0.5 % of the grid refined by 2",
          "[sinkage][grid][sweep]") {
  // MODEL §14's limit at the bench's sample rate, on its worst case (benchmarks/sinkage_grid_study.py,
  // model.md §14 "Numerics": moist heavy clay, whose pivots dig in 3–4 cm and whose sinkage the
  // memory's cell moves most): the pivots about C and about K 0.30 m aside, 30° at 20°/s in 1 ms
  // samples (1500 samples each, so that the test takes seconds; at 5°/s over 6 s the gaps measured
  // 0.38 % in s and 0.31 % in R). Refined: the memory's cells and the lattice's intervals halved,
  // the lattice's rows kept. Compared at every sample: the largest relative difference of s, and
  // of R relative to the run's largest |R| (as against the Lagrangian reference).
  SinkageFieldOptions fine;
  fine.cells_across = 2 * SinkageFieldOptions{}.cells_across;
  const double rate = 20.0 * deg;
  for (const double kingpin : {0.0, -0.30}) {
    CAPTURE(kingpin);
    SinkageWheel coarse = sinkage_wheel("moist-heavy-clay"),
                 refined = sinkage_wheel("moist-heavy-clay", 1.0, scm_Ke, fine);
    const SoilMotion pivot{rate * kingpin, 0.0, rate};
    step_sinkage(coarse.model, coarse.state, {}, coarse.W, 0.0);
    step_sinkage(refined.model, refined.state, {}, refined.W, 0.0);
    double worst_s = 0.0, worst_R = 0.0, largest_R = 1.0;
    for (int i = 0; i < 1500; ++i) {
      const SinkageOutputs a = step_sinkage(coarse.model, coarse.state, pivot, coarse.W, 1e-3);
      const SinkageOutputs b = step_sinkage(refined.model, refined.state, pivot, refined.W, 1e-3);
      worst_s = std::max(worst_s, std::abs(a.sinkage_m / b.sinkage_m - 1.0));
      worst_R = std::max(worst_R, std::abs(a.rolling_resistance_N - b.rolling_resistance_N));
      largest_R = std::max(largest_R, std::abs(b.rolling_resistance_N));
    }
    INFO("largest differences: s " << worst_s << ", R " << worst_R / largest_R << " of " << largest_R
                                   << " N");
    CHECK(coarse.state.sinkage_m >
          1.2 * coarse.model.static_sinkage_m);  // it dug in: the case is the hard one
    CHECK(worst_s < 5e-3);                       // MODEL §14's 0.5 %
    CHECK(worst_R < 5e-3 * largest_R);           // the same, of R
  }
}

TEST_CASE("sinkage field: z_p at the lattice's nodes, cached, is memory_value_at", "[sinkage][memory]") {
  // memory_values_on_lattice (each centre's profile term computed once, the
  // stencil reused between nodes, u and v linear along a row) against memory_value_at, the plain
  // definition, at every node of the lattice: after a pivot 0.30 m from K (the grid turned under
  // the lattice, the pit's creases), a roll (a whole-cell shift, the rut) and at rest.
  const char* soil_id = GENERATE("fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  SinkageWheel w = sinkage_wheel(soil_id);
  const TreadLattice& t = w.model.lattice;
  std::vector<double> cached(std::size_t(t.nodes) * t.rows, 0.0);
  const double rate = 5.0 * deg;
  for (const auto& [motion, samples] : std::vector<std::pair<SoilMotion, int>>{
           {{}, 1}, {{rate * -0.30, 0.0, rate}, 40}, {{2.0, 0.0, 0.0}, 40}, {{}, 2}}) {
    run(w, motion, 0.05, samples);
    memory_values_on_lattice(w.model.grid, w.state.memory, t, 0, t.nodes, cached);
    double worst = 0.0;
    for (int row = 0; row < t.rows; ++row)
      for (int j = 0; j < t.nodes; ++j)
        worst =
            std::max(worst, std::abs(cached[std::size_t(row) * t.nodes + j] -
                                     memory_value_at(w.model.grid, w.state.memory, t.x[j], t.row_y[row])));
    // the same arithmetic but for u, v computed along the row (a few ulp of u in cells, times the
    // field's slope): measured 4e-15 m
    INFO("largest difference " << worst << " m");
    CHECK(worst < 1e-13);
  }
  CHECK(w.state.memory.remaps > 0);
}

namespace {

/// z_p at the lattice's nodes by the plain definition, memory_value_at, node by node.
class PlainMemory final : public LatticePlasticSource {
 public:
  PlainMemory(const WheelSinkageModel& m, const SinkageMemory& memory) : m_(m), memory_(memory) {}
  void fill(int begin, int end, std::vector<double>& plastic) override {
    for (int row = 0; row < m_.lattice.rows; ++row)
      for (int j = begin; j < end; ++j)
        plastic[std::size_t(row) * m_.lattice.nodes + j] =
            memory_value_at(m_.grid, memory_, m_.lattice.x[j], m_.lattice.row_y[row]);
  }

 private:
  const WheelSinkageModel& m_;
  const SinkageMemory& memory_;
};

}  // namespace

TEST_CASE("sinkage field: the balance over the tread's reach is the balance over the whole lattice",
          "[sinkage][balance]") {
  // The balance evaluates only the intervals that can carry stress (within s + k z_max^n/K_e of
  // the surface), shares powers between intervals and rows and skips unloading means that K_e·gap
  // clips. Against it: Σ interval_stress·ΔA over EVERY interval of the lattice, its root by
  // bisection, in §5's pit unloaded by 1 % (the tread lifts ~6 µm: unloading everywhere, less than
  // k z_p^n/K_e, so the whole pit still pushes back).
  const char* soil_id = GENERATE("fertile-loam", "moist-heavy-clay");
  CAPTURE(soil_id);
  SinkageWheel w = sinkage_wheel(soil_id);
  step_sinkage(w.model, w.state, {}, w.W, 0.0);
  const TreadLattice& t = w.model.lattice;
  const int intervals = t.nodes - 1;
  std::vector<double> plastic(std::size_t(t.nodes) * t.rows, 0.0);
  PlainMemory plain(w.model, w.state.memory);
  plain.fill(0, t.nodes, plastic);
  const auto stress_of = [&](double s, int row, int j) {
    const std::size_t node = std::size_t(row) * t.nodes + j;
    return interval_stress(w.model.law, s - t.rise[j], s - t.rise[j + 1], plastic[node], plastic[node + 1])
        .sigma_Pa;
  };
  const auto force = [&](double s) {
    double sum = 0.0;
    for (int row = 0; row < t.rows; ++row)
      for (int j = 0; j < intervals; ++j) sum += stress_of(s, row, j);
    return sum * t.spacing_m * t.row_width_m;
  };
  const double W = 0.99 * w.W;
  double lo = 0.0, hi = w.model.max_sinkage_m;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) < W ? lo : hi) = mid;
  }
  BalanceWorkspace workspace = make_balance_workspace(t);
  std::vector<double> stress(std::size_t(intervals) * t.rows, 0.0);
  const BalanceResult r = solve_vertical_balance(t, w.model.law, plain, plastic_bound(w.state.memory), W,
                                                 w.state.sinkage_m, w.model.max_sinkage_m, workspace, stress);
  // s: the bisection's root and the balance's tolerance (1e-12 W over a slope of ~W/s)
  CHECK(r.sinkage_m == Approx(0.5 * (lo + hi)).epsilon(1e-11));
  double worst = 0.0, largest = 0.0, edge = 0.0;
  for (int row = 0; row < t.rows; ++row)
    for (int j = 0; j < intervals; ++j) {
      const double sigma = stress_of(r.sinkage_m, row, j);
      largest = std::max(largest, sigma);
      worst = std::max(worst, std::abs(stress[std::size_t(row) * intervals + j] - sigma));
      // the interval the contact's edge crosses, the outermost the balance must visit
      if (std::min(t.rise[j], t.rise[j + 1]) < r.sinkage_m &&
          std::max(t.rise[j], t.rise[j + 1]) > r.sinkage_m)
        edge = std::max(edge, sigma);
    }
  CHECK(worst <= 1e-12 * largest);  // the same closed forms at the same s
  CHECK(edge > 0.0);                // the range's last interval carries stress: none may be left out
}

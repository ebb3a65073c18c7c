#include "dutycycle/terramechanics/contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/edge_pressure.hpp"
#include "dutycycle/terramechanics/gauss_jacobi.hpp"
#include "dutycycle/terramechanics/node_math.hpp"
#include "dutycycle/terramechanics/quadrature.hpp"

namespace dutycycle {
namespace {

constexpr double half_pi = std::numbers::pi / 2.0;

/// I_n(θs) and its logarithmic slope d ln I/d ln θs, from the same nodes. In x = φ/θs the
/// integrand of I is x^n times a smooth function of (θs, x), so its derivative in θs at fixed x
/// is smooth too:  dI/dθs = (1/θs)∫₀^θs (cos θ − cos θs)^n·D dφ with
///   D = cos θ·(1 + n·(θs sin θs − θ sin θ)/(cos θ − cos θs)) − θ sin θ,
/// where (θs sin θs − θ sin θ)/(cos θ − cos θs) = θs·cot(θs − φ/2) + φ sin θ/(cos θ − cos θs)
/// has no cancellation at the edge (model.md §8).
struct LoadIntegral {
  double value = 0.0;
  double log_slope = 0.0;
};

DUTYCYCLE_NODE_LOOPS
LoadIntegral load_integral_and_slope(const GaussJacobiRule& rule, double theta_s) {
  EdgeNodes e;
  evaluate_edge_nodes(rule, theta_s, theta_s, e);
  const double n = rule.beta, inv_S = 1.0 / e.sin_s;
  double D[EdgeNodes::size];
  for (int i = 0; i < EdgeNodes::size; ++i) {
    const double theta = theta_s - e.phi[i];
    // φ/(cos θ − cos θs) = 1/(gap_ratio·sin θs)
    const double lever = theta_s * e.cos_mid[i] / e.sin_mid[i] + e.sin_theta[i] * inv_S / e.gap_ratio[i];
    D[i] = e.cos_theta[i] * (1.0 + n * lever) - theta * e.sin_theta[i];
  }
  const double value = edge_sum(e, e.cos_theta);
  return {value, edge_sum(e, D) / value};
}

/// (1 + u)^a: the binomial series to u⁴ for |u| ≤ 0.1 (within 1e-6: a first guess needs no more),
/// e^(a ln(1 + u)) otherwise.
double power_near_one(double u, double a) {
  if (std::fabs(u) > 0.1) return node_math::exp_normal(a * node_math::log_normal(1.0 + u));
  return 1.0 +
         a * u * (1.0 + (a - 1.0) * u / 2.0 * (1.0 + (a - 2.0) * u / 3.0 * (1.0 + (a - 3.0) * u / 4.0)));
}

/// ln(1 + x) and e^x for the steps of Newton's method, which end below 1e-8: the series to x³
/// below 1e-4 (their error x⁴/4 below 3e-17), the kernels otherwise.
double log_one_plus(double x) {
  if (std::fabs(x) > 1e-4) return node_math::log_normal(1.0 + x);
  return x * (1.0 - x * (0.5 - x / 3.0));
}
double exp_small(double x) {
  if (std::fabs(x) > 1e-4) return node_math::exp_normal(x);
  return 1.0 + x * (1.0 + x * (0.5 + x / 6.0));
}

/// The small-angle form of Eq. 3.9 to second order in θs², with cos θ − cos θs =
/// (θs² − θ²)/2·[1 − (θs² + θ²)/12 + (θs² − θ²)²/360 + ...]:
///   I_n ≈ K·θs^(2n+1)·(1 + a1 θs² + a2 θs⁴),  K = 2^−n·√π·Γ(n+1)/(2Γ(n+3/2)),
/// a first guess within 3e-5 of θs up to 0.5 rad and 2e-3 at 90° (model.md §8).
double small_angle_guess(double target, double n) {
  const double m2 = 1.0 / (2.0 * n + 3.0), m4 = 3.0 * m2 / (2.0 * n + 5.0);  // moments of t², t⁴
  const double a1 = -(n * n + 2.0 * n + 3.0) * m2 / 6.0;
  const double a2 = n * (1.0 - 2.0 * m2 + m4) / 360.0 + n * (n - 1.0) * (1.0 + 2.0 * m2 + m4) / 288.0 +
                    n * (m2 + m4) / 24.0 + m4 / 24.0;
  thread_local double last_n = -1.0, last_log_K = 0.0;  // a catalog soil's n: the series once
  if (n != last_n) {
    last_log_K = n >= 0.0 && n <= quadrature_tables::gauss_jacobi_beta_max
                     ? chebyshev_sum(quadrature_tables::small_angle_log_K,
                                     quadrature_tables::small_angle_log_K_terms, series_argument(n))
                     : std::log(std::sqrt(std::numbers::pi) * std::tgamma(n + 1.0) /
                                (2.0 * std::tgamma(n + 1.5)) * std::exp2(-n));
    last_n = n;
  }
  const double inv_order = 1.0 / (2.0 * n + 1.0);
  const double log_target = std::isnormal(target) ? node_math::log_normal(target) : std::log(target);
  const double log_theta0 = (log_target - last_log_K) * inv_order;
  const double theta0 = log_theta0 > -700.0 ? node_math::exp_normal(log_theta0) : std::exp(log_theta0);
  double theta = theta0;
  for (int i = 0; i < 2; ++i) {  // θ = θ0·(1 + a1θ² + a2θ⁴)^(−1/(2n+1)), two fixed-point steps
    const double t2 = std::min(theta * theta, half_pi * half_pi);
    theta = theta0 * power_near_one(t2 * (a1 + t2 * a2), -inv_order);
  }
  return theta;
}

/// The contact angle at which I_n(θs) = target, by Newton's method on ln I(θs) in ln θs (nearly
/// linear: I ∝ θs^(2n+1) at small angles) from the small-angle guess. A bracket [lo, hi] is
/// kept from every evaluation; a step that leaves it is replaced by bisection (the safeguard).
/// Stops when a step changes ln θs by less than 1e-8: Newton's error after it is below
/// 1e-16 (it squares the previous error, times L''/2L' = O(θs²)).
/// `theta_min` is the minimal imprint: a root below it is not solved for, but reported as
/// theta_min with `below_min`, and I_n(θmin) in `value_at_min`. Throws Error(data) through
/// `over_capacity` if I_n(90°) < target.
struct BalanceRoot {
  double theta_s = 0.0;
  bool below_min = false;
  double value_at_min = 0.0;
};

template <class OverCapacity>
BalanceRoot solve_load_balance(const GaussJacobiRule& rule, double target, double theta_min,
                               const OverCapacity& over_capacity) {
  double lo = 0.0, hi = half_pi;  // I(lo) < target ≤ I(hi) once hi is checked
  bool hi_checked = false, min_checked = false;
  if (!(target <= std::numeric_limits<double>::max())) over_capacity(load_integral(half_pi, rule.beta));
  double theta = std::min(small_angle_guess(target, rule.beta), half_pi);
  if (!(theta > theta_min)) theta = theta_min;  // includes a NaN guess
  for (int iteration = 0; iteration < 200; ++iteration) {
    const LoadIntegral I = load_integral_and_slope(rule, theta);
    if (theta == theta_min) {
      min_checked = true;
      if (I.value >= target) return {theta_min, true, I.value};
    }
    if (theta == half_pi) {
      hi_checked = true;
      if (I.value < target) over_capacity(I.value);
    }
    if (I.value < target)
      lo = theta;
    else
      hi = theta;
    // |step| ≤ 50 keeps e^step in range; any step that large leaves the bracket anyway.
    const double step = std::clamp(-log_one_plus((I.value - target) / target) / I.log_slope, -50.0, 50.0);
    double next = theta * exp_small(step);
    if (std::fabs(step) < 1e-8 && next >= lo && next <= hi && (min_checked || next >= theta_min))
      return {next, false, 0.0};
    if (!(next > lo && next < hi)) {
      // Outside the bracket: first test the ends that are not yet known, then bisect.
      if (next >= hi && !hi_checked)
        next = half_pi;
      else if (next <= lo && !min_checked && lo < theta_min)
        next = theta_min;
      else
        next = 0.5 * (lo + hi);
    } else if (next < theta_min && !min_checked) {
      next = theta_min;  // the root may lie below the minimal imprint: decide there
    }
    if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi) return {0.5 * (lo + hi), false, 0.0};
    theta = next;
  }
  throw Error(ExitCode::software, "load balance: no convergence in 200 steps");
}

}  // namespace

double load_integral(double theta_s, double n) {
  EdgeNodes e;
  evaluate_edge_nodes(gauss_jacobi_rule(n), theta_s, theta_s, e);
  return edge_sum(e, e.cos_theta);
}

double load_integral_derivative(double theta_s, double n) {
  const LoadIntegral I = load_integral_and_slope(gauss_jacobi_rule(n), theta_s);
  return I.log_slope * I.value / theta_s;
}

double contact_pressure_Pa(const ContactSolution& contact, double theta) {
  const double phi = contact.theta_s_rad - std::abs(theta);
  if (phi < 0) return 0.0;
  return contact.pressure_coefficient_Pa * edge_profile(contact.theta_s_rad, phi, contact.exponent_n);
}

ContactSolution solve_contact(const Soil& soil, const Tyre& tyre, const ContactRequest& request,
                              const std::string& where) {
  const double b = tyre.width_m, r = tyre.radius_m, W = request.wheel_load_N;
  if (!(std::isfinite(W) && W > 0))
    throw_data(fmt::format("{}wheel load {} N: expected a positive, finite load", message_prefix(where), W));

  ContactSolution s;
  s.wheel_load_N = W;
  s.rigid = soil.rigid;
  // Minimal imprint (paper §3.1): the contact is never shorter than the tyre is wide.
  const double theta_min = std::asin(b / (2.0 * r));

  if (soil.rigid) {
    if (request.forced_sinkage_m)
      throw_data(
          fmt::format("{}a forced sinkage of {} m on the rigid surface \"{}\": a rigid "
                      "surface does not sink",
                      message_prefix(where), *request.forced_sinkage_m, soil.id));
    // model.md §5: uniform pressure over the minimal imprint, C = W/(b·L).
    s.theta_s_rad = theta_min;
    s.exponent_n = 0.0;
    s.contact_length_m = 2.0 * r * std::sin(theta_min);
    s.pressure_coefficient_Pa = W / (b * s.contact_length_m);
    s.minimal_imprint = true;
  } else {
    s.exponent_n = soil.n;
    const double n = soil.n;
    const GaussJacobiRule& rule = gauss_jacobi_rule(n);
    // Eq. 3.11; r^n to 2 ulp (|n ln r| ≤ 1 for tyres: node_math::pow_normal's error bound).
    const double bekker_C = (soil.k_c / b + soil.k_phi) * node_math::pow_normal(r, n);
    // Eq. 3.9: W = b·r·∫σ cos θ dθ = 2·b·r·C·I_n(θs).
    const double load_per_C = 2.0 * b * r;
    double carried_integral = 0.0;  // I_n(θs) when C must be rescaled to carry W

    if (request.forced_sinkage_m) {
      const double zs = *request.forced_sinkage_m;
      if (!(std::isfinite(zs) && zs > 0 && zs <= r))
        throw_data(
            fmt::format("{}forced sinkage {} m: expected 0 < zs <= r = {} m (deeper than "
                        "the axle the wheel is not carried by its tyre)",
                        message_prefix(where), zs, r));
      s.forced_sinkage = true;
      s.theta_s_rad = std::max(std::acos(1.0 - zs / r), theta_min);  // a shallow one: the imprint
      s.minimal_imprint = s.theta_s_rad == theta_min;
      carried_integral = load_integral(s.theta_s_rad, n);
    } else {
      const auto over_capacity = [&](double integral_at_90) {
        const double capacity = load_per_C * bekker_C * integral_at_90;
        throw_data(
            fmt::format("{}wheel load {} N exceeds the {:.1f} N that \"{}\" carries at a contact angle of "
                        "90 degrees: the wheel would sink past its axle (expected W <= {:.1f} N)",
                        message_prefix(where), W, capacity, soil.id, capacity));
      };
      const BalanceRoot root =
          solve_load_balance(rule, W / (load_per_C * bekker_C), theta_min, over_capacity);
      s.theta_s_rad = root.theta_s;
      s.minimal_imprint = root.below_min;  // the balance θs would be shorter than b
      carried_integral = root.value_at_min;
    }
    // Bekker's C, unless the imprint or a forced sinkage fixed θs: then C makes Eq. 3.9 hold.
    const bool balance = !s.minimal_imprint && !s.forced_sinkage;
    s.pressure_coefficient_Pa = balance ? bekker_C : W / (load_per_C * carried_integral);
  }
  double h, c;
  node_math::sincos_quarter_pi(0.5 * s.theta_s_rad, h, c);
  if (!soil.rigid) s.contact_length_m = 4.0 * r * h * c;  // L = 2r sin θs
  s.sinkage_m = 2.0 * r * h * h;  // Eq. 3.10, zs = r(1 − cos θs) without cancellation
  // σ(0) = C(1 − cos θs)^n
  s.peak_pressure_Pa = s.exponent_n == 0.0 ? s.pressure_coefficient_Pa
                                           : s.pressure_coefficient_Pa * std::pow(2.0 * h * h, s.exponent_n);
  return s;
}

}  // namespace dutycycle

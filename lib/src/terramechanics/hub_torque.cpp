#include "dutycycle/terramechanics/hub_torque.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "dutycycle/terramechanics/bulldozing.hpp"
#include "dutycycle/terramechanics/edge_pressure.hpp"
#include "dutycycle/terramechanics/gauss_jacobi.hpp"
#include "dutycycle/terramechanics/node_math.hpp"
#include "dutycycle/terramechanics/quadrature.hpp"
#include "dutycycle/terramechanics/sinkage_terms.hpp"

namespace dutycycle {
namespace {

/// sin(θ/2) for 0 ≤ θ ≤ π/2.
double half_sin_of(double theta) {
  double s, c;
  node_math::sincos_quarter_pi(0.5 * theta, s, c);
  return s;
}

/// Where τ = min(μσ, c + σ tan φ) switches (Eq. 3.12): σ falls from the centre to the edge, so
/// τ = μσ on the edge side of θ* and c + σ tan φ on the centre side. `gap` is
/// cos θ* − cos θs = (σ*/C)^(1/n) at σ* = c/(μ − tan φ); absent when τ = μσ on the whole contact.
struct ShearKink {
  bool present = false;
  double sigma = 0.0;  ///< σ* = c/(μ − tan φ)
  double gap = 0.0;    ///< cos θ* − cos θs (0: the whole contact is on the Mohr–Coulomb branch)
  double theta = 0.0;  ///< θ*
};

ShearKink shear_kink(const Soil& soil, const ContactSolution& s, double tan_phi) {
  const double mu = soil.friction_coefficient;
  ShearKink k;
  if (soil.rigid || !(mu > tan_phi)) return k;
  const double sigma_kink = soil.cohesion_Pa / (mu - tan_phi);  // μσ = c + σ tan φ
  const double n = s.exponent_n, theta_s = s.theta_s_rad;
  k.sigma = sigma_kink;
  if (n == 0.0) {
    k.present = s.pressure_coefficient_Pa > sigma_kink;
  } else if (s.peak_pressure_Pa > sigma_kink) {
    k.present = true;
    k.gap = std::pow(sigma_kink / s.pressure_coefficient_Pa, 1.0 / n);
  }
  if (k.present) {
    // cos θ* − cos θs = 2(sin²(θs/2) − sin²(θ*/2)): no acos of a number near 1.
    const double h = half_sin_of(theta_s);
    k.theta = 2.0 * std::asin(std::sqrt(std::max(0.0, h * h - k.gap / 2.0)));
  }
  return k;
}

/// Paper preset, Eq. 3.18/3.20: M_sh = 2 b r²∫₀^θs τ sin θ dθ, in closed form: sin θ dθ is
/// −d(cos θ − cos θs), so C∫ (cos θ − cos θs)^n sin θ dθ = C(cos θ − cos θs)^(n+1)/(n + 1), which
/// is σ·(cos θ − cos θs)/(n + 1): σ(0) = C(1 − cos θs)^n at the centre, σ* at the kink.
double shear_torque_paper(const Soil& soil, const ContactSolution& s, double b, double r, double tan_phi) {
  const double n = s.exponent_n;
  const double h = half_sin_of(s.theta_s_rad), peak_gap = 2.0 * h * h;  // 1 − cos θs
  const double whole = s.peak_pressure_Pa * peak_gap / (n + 1.0);       // C∫₀^θs gap^n sin θ dθ
  const ShearKink k = shear_kink(soil, s, tan_phi);
  const double mu = soil.friction_coefficient;
  if (!k.present) return 2.0 * b * r * r * mu * whole;
  // edge side μσ from θ* to θs; centre side c + σ tan φ from 0 to θ*, 1 − cos θ* = peak_gap − gap*
  const double edge_side = k.sigma * k.gap / (n + 1.0);
  return 2.0 * b * r * r *
         (mu * edge_side + soil.cohesion_Pa * (peak_gap - k.gap) + tan_phi * (whole - edge_side));
}

/// The extended preset's width integral Λ(x) = ∫_{y1}^{y2} √(x² + y²) dy at the longitudinal
/// position x = r sin θ, y measured from the point the wheel turns about (model.md §6). With
/// F(y) = ½ y√(x² + y²) + ½ x² asinh(y/x) = sgn y·[½|y|R + ½x² ln(|y| + R)] − ½ sgn y·x² ln x:
///   Λ(x) = S(x) − κ x² ln x,  S = Σ ±[½|y_k| R_k + ½ x² ln(|y_k| + R_k)],  κ = (sgn y2 − sgn y1)/2,
/// S analytic at x = 0. κ x² ln x is the singular point at the contact centre (κ = 1 when the
/// pivot lies within the tyre's width); S is nearly singular at x = ±i|y_k|, i.e. at
/// θ = ±i·asinh(|y_k|/r), when a |y_k| is small.
struct WidthIntegral {
  int terms = 0;
  double coefficient[2] = {};  ///< ±sgn y_k, equal |y_k| merged
  double a[2] = {};            ///< |y_k|
  double kappa = 0.0;
  double nearest = 0.0;  ///< the smallest asinh(|y_k|/r): S's singularities nearest to θ = 0 (0: none)

  WidthIntegral(double y1, double y2, double r) {
    add(-1.0, y1);
    add(1.0, y2);
    kappa = (sign(y2) - sign(y1)) / 2.0;
    for (int k = 0; k < terms; ++k) {
      const double e = std::asinh(a[k] / r);
      if (nearest == 0.0 || e < nearest) nearest = e;
    }
  }
  static double sign(double y) { return y > 0 ? 1.0 : y < 0 ? -1.0 : 0.0; }
  void add(double orientation, double y) {
    const double c = orientation * sign(y);
    if (c == 0.0) return;  // F(0) = 0
    for (int k = 0; k < terms; ++k)
      if (a[k] == std::abs(y)) {
        coefficient[k] += c;
        return;
      }
    coefficient[terms] = c;
    a[terms++] = std::abs(y);
  }
  /// S at the nodes x[0..count), count ≤ 32.
  void smooth(const double* x, int count, double* out) const {
    double R[32], L[32];
    for (int j = 0; j < count; ++j) out[j] = 0.0;
    for (int k = 0; k < terms; ++k) {
      const double c = coefficient[k] / 2.0, ak = a[k];
      for (int j = 0; j < count; ++j) R[j] = std::sqrt(x[j] * x[j] + ak * ak);
      for (int j = 0; j < count; ++j) L[j] = node_math::log_normal(ak + R[j]);
      for (int j = 0; j < count; ++j) out[j] += c * (ak * R[j] + x[j] * x[j] * L[j]);
    }
  }
};

/// Nodes a Gauss–Legendre rule on [−1, 1] needs for an error near 1e-16 of the integral when the
/// integrand's nearest singularity is at z: the error falls like ρ^(−2N), ρ = a + √(a² − 1) the
/// Bernstein ellipse through z, a its semi-major axis (model.md §8).
int nodes_for(double re, double im) {
  const double a = (std::hypot(re - 1.0, im) + std::hypot(re + 1.0, im)) / 2.0;
  const double rho = a + std::sqrt((a - 1.0) * (a + 1.0));
  return static_cast<int>(std::ceil(std::log(1e16) / (2.0 * std::log(rho))));
}

constexpr int max_centre_nodes = max_gauss_legendre_nodes;

/// Node counts rounded up to whole vectors of 4 lanes: the loops then have no scalar remainder,
/// and the rule is only more accurate.
int whole_vectors(int nodes) { return (nodes + 3) / 4 * 4; }

/// ∫₀^Θ P·Λ dθ for Θ ≤ θs/2 (P the pressure profile) or Θ ≤ θs (P = 1), θ from the centre.
/// Λ = G + κ x²·(−ln(θ/Θ)) with G = S − κ x²·(ln(x/θ) + ln Θ) analytic at θ = 0: G by
/// Gauss–Legendre, the logarithm by the Gauss rule for the weight −ln t, both fixed. The number
/// of Legendre nodes follows from the nearest singularity: the profile's edge at θ = θs, and
/// S's at θ = ±i·asinh(|y_k|/r); when a |y_k| is so small that this needs more than 20 nodes,
/// θ = ε sinh s (ε the smallest of those distances) moves it to s = ±iπ/2 (model.md §8).
DUTYCYCLE_NODE_LOOPS
double centre_integral(const ContactSolution& s, const WidthIntegral& lever, double r, double end,
                       bool with_profile) {
  const double theta_s = s.theta_s_rad, n = s.exponent_n;
  const bool profile = with_profile && n != 0.0;
  const int edge_nodes = profile ? nodes_for(2.0 * theta_s / end - 1.0, 0.0) : 4;
  const double eps = lever.nearest;
  int nodes = whole_vectors(std::max(edge_nodes, eps > 0.0 ? nodes_for(-1.0, 2.0 * eps / end) : 4));
  double theta[max_centre_nodes], weight[max_centre_nodes];
  if (nodes <= 20) {
    const FixedRule gl = gauss_legendre_rule(nodes);
    for (int j = 0; j < nodes; ++j) {
      theta[j] = end * gl.x[j];
      weight[j] = end * gl.w[j];
    }
  } else {
    // In s = asinh(θ/ε): S's nearest singularity at s = iπ/2, the others at acosh(ε_k/ε) + iπ/2,
    // the profile's edge at asinh(θs/ε).
    const double S_end = std::asinh(end / eps);
    nodes = 4;
    for (int k = 0; k < lever.terms; ++k) {
      const double ratio = std::asinh(lever.a[k] / r) / eps;
      nodes = std::max(
          nodes, nodes_for(2.0 * std::acosh(std::max(ratio, 1.0)) / S_end - 1.0, std::numbers::pi / S_end));
    }
    if (profile) nodes = std::max(nodes, nodes_for(2.0 * std::asinh(theta_s / eps) / S_end - 1.0, 0.0));
    nodes = std::min(whole_vectors(nodes), max_centre_nodes);
    const FixedRule gl = gauss_legendre_rule(nodes);
    for (int j = 0; j < nodes; ++j) {
      double sinh_t, cosh_t;
      node_math::sinh_cosh(S_end * gl.x[j], sinh_t, cosh_t);
      theta[j] = eps * sinh_t;
      weight[j] = S_end * gl.w[j] * eps * cosh_t;
    }
  }
  const int N = nodes;
  double half_sin[max_centre_nodes], half_cos[max_centre_nodes], x[max_centre_nodes], f[max_centre_nodes];
  for (int j = 0; j < N; ++j) node_math::sincos_quarter_pi(0.5 * theta[j], half_sin[j], half_cos[j]);
  for (int j = 0; j < N; ++j) x[j] = 2.0 * r * half_sin[j] * half_cos[j];  // r sin θ_j
  lever.smooth(x, N, f);
  if (lever.kappa != 0.0) {
    const double log_end = std::log(end);
    double log_ratio[max_centre_nodes];
    for (int j = 0; j < N; ++j) log_ratio[j] = node_math::log_normal(x[j] / theta[j]);
    for (int j = 0; j < N; ++j) f[j] -= lever.kappa * x[j] * x[j] * (log_ratio[j] + log_end);
  }
  const double h = half_sin_of(theta_s);
  if (profile) {
    double P[max_centre_nodes];
    centre_profile(h, n, half_sin, N, P);
    for (int j = 0; j < N; ++j) f[j] *= P[j];
  }
  double sum = 0.0;
  for (int j = 0; j < N; ++j) sum += weight[j] * f[j];
  if (lever.kappa != 0.0) {
    // κ·Θ·∫₀¹ P x² (−ln t) dt, P x² analytic: as many nodes as the profile's edge asks for.
    const int L = whole_vectors(profile ? std::max(6, edge_nodes) : 8);
    const FixedRule gl = gauss_log_rule(L);
    for (int j = 0; j < L; ++j) node_math::sincos_quarter_pi(0.5 * end * gl.x[j], half_sin[j], half_cos[j]);
    for (int j = 0; j < L; ++j) {
      const double xj = 2.0 * r * half_sin[j] * half_cos[j];
      f[j] = xj * xj;
    }
    if (profile) {
      double P[max_centre_nodes];
      centre_profile(h, n, half_sin, L, P);
      for (int j = 0; j < L; ++j) f[j] *= P[j];
    }
    double log_sum = 0.0;
    for (int j = 0; j < L; ++j) log_sum += gl.w[j] * f[j];
    sum += lever.kappa * end * log_sum;
  }  // The profile was relative to its peak (1 − cos θs)^n = σ(0)/C.
  return profile ? s.peak_pressure_Pa / s.pressure_coefficient_Pa * sum : sum;
}

/// ∫₀^Φ (cos θ − cos θs)^n Λ dφ over the edge side, Φ ≤ θs/2: the Gauss–Jacobi edge sum.
DUTYCYCLE_NODE_LOOPS
double edge_integral(const ContactSolution& s, const WidthIntegral& lever, double r, double end) {
  if (!(end > 0.0)) return 0.0;
  EdgeNodes e;
  evaluate_edge_nodes(gauss_jacobi_rule(s.exponent_n), s.theta_s_rad, end, e);
  constexpr int N = EdgeNodes::size;
  double x[N], f[N];
  for (int i = 0; i < N; ++i) x[i] = r * e.sin_theta[i];
  lever.smooth(x, N, f);
  if (lever.kappa != 0.0) {
    double log_x[N];
    for (int i = 0; i < N; ++i) log_x[i] = node_math::log_normal(x[i]);
    for (int i = 0; i < N; ++i) f[i] -= lever.kappa * x[i] * x[i] * log_x[i];
  }
  return edge_sum(e, f);
}

/// Extended preset: M_sh = 2r∫₀^θs τ Λ dθ with τ = min(μσ, c + σ tan φ). The integral of σΛ over
/// the contact is split at θs/2 into an edge part (Gauss–Jacobi) and a centre part; with a kink
/// at θ* (φ* = θs − θ*) the edge side's μσ and the centre side's c + σ tan φ are
///   μ·E(φ*) + c·∫₀^θ* Λ dθ + tan φ·(E(θs) − E(φ*)),  E(Φ) = ∫₀^Φ σΛ dφ,
/// with E(φ*) an edge integral when φ* ≤ θs/2 and E(θs) − (a centre integral over θ*) otherwise:
/// every piece keeps its singularities at its ends or at least its own length away.
double shear_torque_extended(const Soil& soil, const ContactSolution& s, const WidthIntegral& lever, double r,
                             double tan_phi) {
  const double theta_s = s.theta_s_rad, half = theta_s / 2.0, C = s.pressure_coefficient_Pa;
  const double mu = soil.friction_coefficient;
  const double whole = s.exponent_n == 0.0
                           ? centre_integral(s, lever, r, theta_s, false)
                           : edge_integral(s, lever, r, half) + centre_integral(s, lever, r, half, true);
  const ShearKink k = shear_kink(soil, s, tan_phi);
  if (!k.present) return 2.0 * r * mu * C * whole;
  const double phi_kink = theta_s - k.theta;
  double edge_side = 0.0;  // E(φ*)
  if (phi_kink <= 0.0)
    edge_side = 0.0;
  else if (phi_kink <= half && s.exponent_n != 0.0)
    edge_side = edge_integral(s, lever, r, phi_kink);
  else
    edge_side = whole - centre_integral(s, lever, r, k.theta, true);
  const double centre_lever = centre_integral(s, lever, r, k.theta, false);
  return 2.0 * r * (mu * C * edge_side + soil.cohesion_Pa * centre_lever + tan_phi * C * (whole - edge_side));
}

/// Paper Eq. 3.19–3.20 as printed: M_bu = 2∫₀^θs sin θ ∫_{r−z(θ)}^{r} r_s·R_b(r_s cos θ − r cos θs)
/// dr_s dθ. In q = cos θ (sin θ dθ = −dq) and r_s = r − z + p the depth is z(1 − q) + p q without
/// cancellation, and the integrand is a polynomial: degree 3 in p, 6 in q after the inner
/// integral, so 2 × 4 Gauss–Legendre nodes are exact.
double bulldozing_torque_paper(const Soil& soil, const ContactSolution& s, double r) {
  const HegedusCoefficients k = hegedus_coefficients(soil.friction_angle_rad);
  const double h = half_sin_of(s.theta_s_rad), span = 2.0 * h * h;  // 1 − cos θs
  const FixedRule outer = gauss_legendre_rule(4), inner = gauss_legendre_rule(2);
  double sum = 0.0;
  for (int j = 0; j < outer.size; ++j) {
    const double u = outer.x[j];
    const double q = 1.0 - span * (1.0 - u);  // cos θ, from cos θs (u = 0) to 1
    const double z = r * span * u;            // z(θ) = r(cos θ − cos θs), Eq. 3.8
    const double one_minus_q = span * (1.0 - u);
    double inner_sum = 0.0;
    for (int m = 0; m < inner.size; ++m) {
      const double p = z * inner.x[m];
      inner_sum += inner.w[m] * (r - z + p) *
                   bulldozing_resistance_N_per_m(k, soil.cohesion_Pa, soil.unit_weight_N_per_m3,
                                                 z * one_minus_q + p * q);
    }
    sum += outer.w[j] * z * inner_sum;
  }
  return 2.0 * span * sum;
}

/// Extended: the sunk side face at x = r sin θ is a blade of width r cos θ dθ and depth z(θ):
/// M_bu = 2∫₀^θs r sin θ·R_b(z(θ))·r cos θ dθ = 2r²∫_{cos θs}^{1} q·R_b(r(q − cos θs)) dq
/// (model.md §6), a cubic in q: two Gauss–Legendre nodes are exact.
double bulldozing_torque_strips(const Soil& soil, const ContactSolution& s, double r) {
  const HegedusCoefficients k = hegedus_coefficients(soil.friction_angle_rad);
  const double h = half_sin_of(s.theta_s_rad), span = 2.0 * h * h;  // 1 − cos θs
  const FixedRule rule = gauss_legendre_rule(2);
  double sum = 0.0;
  for (int j = 0; j < rule.size; ++j) {
    const double u = rule.x[j];
    const double q = 1.0 - span * (1.0 - u), z = r * span * u;
    sum += rule.w[j] * q * bulldozing_resistance_N_per_m(k, soil.cohesion_Pa, soil.unit_weight_N_per_m3, z);
  }
  return 2.0 * r * r * span * sum;
}

}  // namespace

std::string to_string(ModelPreset preset) { return preset == ModelPreset::paper ? "paper" : "extended"; }
std::string to_string(WheelFreedom wheel) { return wheel == WheelFreedom::rolling ? "rolling" : "locked"; }

double default_wheel_load_fraction(ModelPreset preset) { return preset == ModelPreset::paper ? 1.0 : 0.5; }

double shear_limit_Pa(const Soil& soil, double sigma) {
  if (soil.rigid) return soil.friction_coefficient * sigma;
  return std::min(soil.friction_coefficient * sigma,
                  soil.cohesion_Pa + sigma * std::tan(soil.friction_angle_rad));
}

TorqueTerms compute_torque_terms(const Soil& soil, const Tractor& tractor, const ContactSolution& contact,
                                 const TorqueOptions& options) {
  const double b = tractor.tyre.width_m, r = tractor.tyre.radius_m;
  const double delta = tractor.kingpin_angle_rad, W = contact.wheel_load_N;
  TorqueTerms t;
  t.preset = options.preset;
  t.wheel = options.wheel;
  t.kingpin_angle_rad = delta;
  t.kingpin_ground_offset_m = kingpin_ground_offset_m(tractor, contact.sinkage_m);
  const double d = t.kingpin_ground_offset_m;
  const bool paper = options.preset == ModelPreset::paper;
  const double tan_phi = soil.rigid ? 0.0 : std::tan(soil.friction_angle_rad);

  if (paper) {  // Eq. 3.18/3.20: longitudinal arm |r sin θ| only
    t.shear_Nm = shear_torque_paper(soil, contact, b, r, tan_phi);
  } else if (options.wheel == WheelFreedom::rolling) {  // twist about the contact centre
    t.shear_Nm = shear_torque_extended(soil, contact, WidthIntegral(-b / 2, b / 2, r), r, tan_phi);
  } else {  // locked: scrub about the kingpin's ground point, a distance d inboard of the centre
    t.shear_Nm = shear_torque_extended(soil, contact, WidthIntegral(d - b / 2, d + b / 2, r), r, tan_phi);
  }
  if (!soil.rigid)
    t.bulldozing_Nm =
        paper ? bulldozing_torque_paper(soil, contact, r) : bulldozing_torque_strips(soil, contact, r);
  if (!paper && options.wheel == WheelFreedom::rolling) {
    // Bekker's compaction resistance R_c = b·k·zs^(n+1)/(n+1), k = C/r^n; f_r·W when rigid.
    const double n = contact.exponent_n;
    // k·zs^n = C·(1 − cos θs)^n is the peak pressure σ(0).
    t.rolling_resistance_N = soil.rigid
                                 ? soil.rolling_resistance_coefficient * W
                                 : compaction_resistance_N(b, contact.peak_pressure_Pa, contact.sinkage_m, n);
    t.rolling_Nm = d * t.rolling_resistance_N;
  }
  // Eq. 3.17 (paper) and its exact form (extended, model.md §6).
  t.lift_amplitude_Nm = lift_amplitude_Nm(options.preset, W, d, delta);
  return t;
}

double lift_torque_Nm(const TorqueTerms& t, double gamma) {
  return t.preset == ModelPreset::paper ? t.lift_amplitude_Nm * std::sin(gamma / 2.0)
                                        : t.lift_amplitude_Nm * std::sin(gamma);
}

double hub_torque_Nm(const TorqueTerms& t, double gamma, double s) {
  const double cos_delta = std::cos(t.kingpin_angle_rad);
  if (t.preset == ModelPreset::paper)
    return cos_delta * (s * (t.shear_Nm + t.bulldozing_Nm) + lift_torque_Nm(t, gamma));
  return s * cos_delta * (t.shear_Nm + t.bulldozing_Nm + t.rolling_Nm) + lift_torque_Nm(t, gamma);
}

}  // namespace dutycycle

#include "dutycycle/terramechanics/hub_torque.hpp"

#include <array>
#include <cmath>
#include <functional>

#include "dutycycle/terramechanics/bulldozing.hpp"
#include "dutycycle/terramechanics/gauss_jacobi.hpp"
#include "dutycycle/terramechanics/quadrature.hpp"
#include "dutycycle/terramechanics/sinkage_terms.hpp"

namespace dutycycle {
namespace {

/// ∫_{y1}^{y2} √(x² + y²) dy in closed form: the width integral of the extended levers.
double width_integral_of_distance(double x, double y1, double y2) {
  const double ax = std::abs(x);
  const auto F = [ax](double y) {
    if (ax == 0.0) return 0.5 * y * std::abs(y);
    return 0.5 * (y * std::hypot(ax, y) + ax * ax * std::asinh(y / ax));
  };
  return F(y2) - F(y1);
}

/// Λ(θ) = ∫ lever(θ, y) dy across the tyre width: the shear torque is M_sh = 2r∫₀^θs τ·Λ dθ.
std::function<double(double)> lever_width_integral(const TorqueOptions& options, double b, double r,
                                                   double d) {
  if (options.preset == ModelPreset::paper)  // Eq. 3.18/3.20: longitudinal arm |r sin θ| only
    return [=](double theta) { return b * r * std::sin(theta); };
  if (options.wheel == WheelFreedom::rolling)  // twist about the contact centre
    return [=](double theta) { return width_integral_of_distance(r * std::sin(theta), -b / 2, b / 2); };
  // locked: scrub about the kingpin's ground point, a distance d inboard of the contact centre
  return [=](double theta) { return width_integral_of_distance(r * std::sin(theta), d - b / 2, d + b / 2); };
}

/// M_sh = 2r∫₀^θs τ(θ)·Λ(θ) dθ with τ = min(μσ, c + σ tan φ) (Eq. 3.12), in φ = θs − θ.
/// σ falls from the centre to the edge, so τ = μσ on the edge side of the kink φ* and
/// c + σ tan φ on the centre side. The centre part is written as
/// c·∫_{φ*}^{θs} Λ + tan φ·(∫₀^{θs} σΛ − ∫₀^{φ*} σΛ), so that every integral has its
/// singularities (σ's (φ)^n, Λ's x² ln x) at its endpoints only (model.md §8).
double shear_torque(const Soil& soil, const ContactSolution& s, const std::function<double(double)>& lever,
                    bool smooth_lever, double r) {
  const double theta_s = s.theta_s_rad, n = s.exponent_n;
  const auto gap = [&](double phi) { return 2.0 * std::sin(theta_s - phi / 2.0) * std::sin(phi / 2.0); };
  const auto sigma = [&](double phi) { return s.pressure_coefficient_Pa * std::pow(gap(phi), n); };
  // ∫₀^Φ σΛ dφ. With the paper's lever, analytic, Gauss–Jacobi with the weight (φ/Φ)^n takes the
  // edge exactly (as in load_integral); the extended levers have x² ln x at the centre (φ = θs),
  // which tanh-sinh absorbs at an endpoint.
  const GaussJacobiRule& rule = gauss_jacobi_rule(n);
  const auto edge_part = [&](double phi_end) {
    if (!smooth_lever)
      return integrate_endpoint_singular([&](double phi) { return sigma(phi) * lever(theta_s - phi); }, 0.0,
                                         phi_end);
    double sum = 0.0;
    for (int i = 0; i < gauss_jacobi_nodes; ++i) {
      const double phi = phi_end * rule.x[i];
      sum += rule.w[i] * std::pow(gap(phi) / phi, n) * lever(theta_s - phi);
    }
    return s.pressure_coefficient_Pa * std::pow(phi_end, n + 1.0) * sum;
  };
  const double mu = soil.friction_coefficient;
  const double tan_phi = std::tan(soil.friction_angle_rad), c = soil.cohesion_Pa;
  double phi_kink = theta_s;  // τ = μσ over the whole contact unless the soil fails first
  if (!soil.rigid && mu > tan_phi) {
    const double sigma_kink = c / (mu - tan_phi);  // μσ = c + σ tan φ
    if (n == 0.0) {
      if (s.pressure_coefficient_Pa > sigma_kink) phi_kink = 0.0;
    } else if (s.peak_pressure_Pa > sigma_kink) {
      const double gap = std::pow(sigma_kink / s.pressure_coefficient_Pa, 1.0 / n);
      phi_kink = theta_s - std::acos(std::cos(theta_s) + gap);
    }
  }
  const double whole = edge_part(theta_s);
  if (phi_kink >= theta_s) return 2.0 * r * mu * whole;
  const double edge = phi_kink > 0.0 ? edge_part(phi_kink) : 0.0;
  const auto lever_of_phi = [&](double phi) { return lever(theta_s - phi); };
  const double centre_lever = smooth_lever ? integrate_smooth(lever_of_phi, phi_kink, theta_s)
                                           : integrate_endpoint_singular(lever_of_phi, phi_kink, theta_s);
  return 2.0 * r * (mu * edge + c * centre_lever + tan_phi * (whole - edge));
}

/// Paper Eq. 3.19–3.20 as printed: M_bu = 2∫₀^θs sin θ ∫_{r−z(θ)}^{r} r_s·R_b(r_s cos θ − r cos θs)
/// dr_s dθ. The inner integrand is a cubic in r_s: two-point Gauss–Legendre is exact.
double bulldozing_torque_paper(const Soil& soil, const ContactSolution& s, double r) {
  const HegedusCoefficients k = hegedus_coefficients(soil.friction_angle_rad);
  const double cos_s = std::cos(s.theta_s_rad);
  const auto inner = [&](double theta) {
    const double q = std::cos(theta);
    const double r1 = r - r * (q - cos_s), half = (r - r1) / 2.0, mid = (r + r1) / 2.0;
    const double offset = half / std::sqrt(3.0);
    double sum = 0.0;
    for (const double rs : std::array{mid - offset, mid + offset})
      sum += rs * bulldozing_resistance_N_per_m(k, soil.cohesion_Pa, soil.unit_weight_N_per_m3,
                                                rs * q - r * cos_s);
    return half * sum;
  };
  return 2.0 *
         integrate_smooth([&](double theta) { return std::sin(theta) * inner(theta); }, 0.0, s.theta_s_rad);
}

/// Extended: the sunk side face at x = r sin θ is a blade of width r cos θ dθ and depth z(θ):
/// M_bu = 2∫₀^θs r sin θ·R_b(z(θ))·r cos θ dθ (model.md §6).
double bulldozing_torque_strips(const Soil& soil, const ContactSolution& s, double r) {
  const HegedusCoefficients k = hegedus_coefficients(soil.friction_angle_rad);
  const double cos_s = std::cos(s.theta_s_rad);
  return 2.0 * integrate_smooth(
                   [&](double theta) {
                     const double z = r * (std::cos(theta) - cos_s);  // Eq. 3.8
                     return r * std::sin(theta) *
                            bulldozing_resistance_N_per_m(k, soil.cohesion_Pa, soil.unit_weight_N_per_m3, z) *
                            r * std::cos(theta);
                   },
                   0.0, s.theta_s_rad);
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

  t.shear_Nm = shear_torque(soil, contact, lever_width_integral(options, b, r, d),
                            options.preset == ModelPreset::paper, r);
  const bool paper = options.preset == ModelPreset::paper;
  if (!soil.rigid)
    t.bulldozing_Nm =
        paper ? bulldozing_torque_paper(soil, contact, r) : bulldozing_torque_strips(soil, contact, r);
  if (!paper && options.wheel == WheelFreedom::rolling) {
    // Bekker's compaction resistance R_c = b·k·zs^(n+1)/(n+1), k = C/r^n; f_r·W when rigid.
    const double n = contact.exponent_n;
    t.rolling_resistance_N =
        soil.rigid ? soil.rolling_resistance_coefficient * W
                   : compaction_resistance_N(b, contact.pressure_coefficient_Pa / std::pow(r, n),
                                             contact.sinkage_m, n);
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

#include "dutycycle/terramechanics/flexible_tyre.hpp"

#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/bulldozing.hpp"
#include "dutycycle/terramechanics/sinkage_terms.hpp"

namespace dutycycle {
namespace {

/// k in Bekker's σ = k·z^n (Eq. 3.7): k_c/b + k_φ.
double bekker_modulus(const Soil& soil, double b) { return soil.k_c / b + soil.k_phi; }

/// ∫_{x1}^{x2} |x| dx.
double abs_moment(double x1, double x2) { return (x2 * std::abs(x2) - x1 * std::abs(x1)) / 2.0; }

/// ∫₀^X ∫₀^Y √(x² + y²) dy dx for X, Y ≥ 0: the rectangle split along its diagonal into two
/// right triangles, each ∫ (X/cos ϑ)³/3 dϑ in polar coordinates:
/// X·Y·ρ/3 + X³ asinh(Y/X)/6 + Y³ asinh(X/Y)/6, ρ = √(X² + Y²).
double corner_distance_integral(double X, double Y) {
  if (X == 0.0 || Y == 0.0) return 0.0;
  const double rho = std::hypot(X, Y);
  return X * Y * rho / 3.0 + X * X * X * std::asinh(Y / X) / 6.0 + Y * Y * Y * std::asinh(X / Y) / 6.0;
}

/// ∫₀^x ∫₀^y √(x² + y²) as signed integrals: the distance is even in both coordinates.
double signed_corner_distance_integral(double x, double y) {
  const double sign = (x < 0) == (y < 0) ? 1.0 : -1.0;
  return sign * corner_distance_integral(std::abs(x), std::abs(y));
}

}  // namespace

std::string to_string(TyreModel model) { return model == TyreModel::rigid ? "rigid" : "flexible"; }

double ground_pressure_Pa(double inflation_pressure_Pa, double carcass_stiffness_pressure_Pa) {
  return inflation_pressure_Pa + carcass_stiffness_pressure_Pa;
}

bool tyre_flattens(const ContactSolution& rigid, double p_g) {
  return rigid.rigid || p_g < rigid.peak_pressure_Pa;
}

FlatPatch solve_flat_patch(const Soil& soil, const Tyre& tyre, double W, double p_g,
                           const std::string& where) {
  const double b = tyre.width_m, r = tyre.radius_m;
  if (!(std::isfinite(W) && W > 0))
    throw_data(fmt::format("{}wheel load {} N: expected a positive, finite load", message_prefix(where), W));
  if (!(std::isfinite(p_g) && p_g > 0))
    throw_data(fmt::format("{}ground pressure {} Pa: expected a positive, finite pressure",
                           message_prefix(where), p_g));
  FlatPatch p;
  p.wheel_load_N = W;
  p.ground_pressure_Pa = p_g;
  p.width_m = b;
  p.rigid_surface = soil.rigid;
  p.length_m = W / (b * p_g);  // the whole load on the flat part
  if (!(p.length_m < 2.0 * r))
    throw_data(
        fmt::format("{}the ground pressure p_g = {} Pa spreads the wheel load {} N over a flat patch "
                    "L_f = W/(b p_g) = {:.6f} m, not shorter than the tyre's diameter 2r = {} m: the tyre "
                    "would sit on its rim (expected p_g > W/(2 b r) = {:.1f} Pa)",
                    message_prefix(where), p_g, W, p.length_m, 2.0 * r, W / (2.0 * b * r)));
  p.chord_half_angle_rad = std::asin(p.length_m / (2.0 * r));
  if (soil.rigid) return p;  // a rigid surface does not sink: z_0 = 0

  const double k = bekker_modulus(soil, b);
  if (soil.n == 0.0) {
    // σ = k at any depth: p_g < k sinks nothing, p_g ≥ k sinks without bound.
    if (!(p_g < k))
      throw_data(
          fmt::format("{}the ground pressure p_g = {} Pa is not below the pressure k = {} Pa that the soil "
                      "\"{}\" (n = 0) carries at any depth: the tyre would sink without bound",
                      message_prefix(where), p_g, k, soil.id));
    return p;
  }
  p.sinkage_m = std::pow(p_g / k, 1.0 / soil.n);
  if (!(p.sinkage_m < r))
    throw_data(fmt::format(
        "{}the ground pressure p_g = {} Pa sinks the flat patch to z_0 = (p_g/k)^(1/n) = {:.6f} m "
        "in \"{}\", not above the axle (r = {} m)",
        message_prefix(where), p_g, p.sinkage_m, soil.id, r));
  return p;
}

TyreContact solve_tyre_contact(const Soil& soil, const Tyre& tyre, const ContactRequest& request,
                               const std::optional<double>& ground_pressure, const std::string& where) {
  TyreContact c;
  c.rigid = solve_contact(soil, tyre, request, where);
  if (!ground_pressure) return c;
  c.model = TyreModel::flexible;
  c.ground_pressure_Pa = *ground_pressure;
  if (!(std::isfinite(*ground_pressure) && *ground_pressure > 0))
    throw_data(fmt::format("{}ground pressure {} Pa: expected a positive, finite pressure",
                           message_prefix(where), *ground_pressure));
  if (tyre_flattens(c.rigid, *ground_pressure))
    c.flat = solve_flat_patch(soil, tyre, request.wheel_load_N, *ground_pressure, where);
  return c;
}

ContactSolution contact_used(const TyreContact& c) {
  if (!c.flat) return c.rigid;
  ContactSolution s;
  s.wheel_load_N = c.flat->wheel_load_N;
  s.theta_s_rad = c.flat->chord_half_angle_rad;
  s.sinkage_m = c.flat->sinkage_m;
  s.contact_length_m = c.flat->length_m;
  s.pressure_coefficient_Pa = c.flat->ground_pressure_Pa;
  s.exponent_n = 0.0;
  s.peak_pressure_Pa = c.flat->ground_pressure_Pa;
  s.rigid = c.flat->rigid_surface;
  return s;
}

double rectangle_abs_x_integral(double x1, double x2, double y1, double y2) {
  return (y2 - y1) * abs_moment(x1, x2);
}

double rectangle_distance_integral(double x1, double x2, double y1, double y2) {
  return signed_corner_distance_integral(x2, y2) - signed_corner_distance_integral(x1, y2) -
         signed_corner_distance_integral(x2, y1) + signed_corner_distance_integral(x1, y1);
}

TorqueTerms flat_patch_torque_terms(const Soil& soil, const Tractor& tractor, const FlatPatch& p,
                                    const TorqueOptions& options) {
  const bool paper = options.preset == ModelPreset::paper;
  TorqueTerms t;
  t.preset = options.preset;
  t.wheel = options.wheel;
  t.kingpin_angle_rad = tractor.kingpin_angle_rad;
  t.kingpin_ground_offset_m = kingpin_ground_offset_m(tractor, p.sinkage_m);
  const double d = t.kingpin_ground_offset_m, hx = p.length_m / 2.0, hy = p.width_m / 2.0;

  // Uniform pressure, uniform shear limit (Eq. 3.12): the shear torque is τ times the lever's
  // integral over the rectangle.
  const double tau = shear_limit_Pa(soil, p.ground_pressure_Pa);
  double lever = 0.0;
  if (paper)  // Eq. 3.18/3.20's longitudinal arm |x|: b·L_f²/4
    lever = rectangle_abs_x_integral(-hx, hx, -hy, hy);
  else if (options.wheel == WheelFreedom::rolling)  // twist about the contact centre
    lever = rectangle_distance_integral(-hx, hx, -hy, hy);
  else  // locked: scrub about the kingpin's ground point, d inboard of the contact centre
    lever = rectangle_distance_integral(-hx, hx, d - hy, d + hy);
  t.shear_Nm = tau * lever;

  if (!soil.rigid) {
    // Vertical strips at the constant depth z_0, both presets (Eq. 3.19 has no meaning for a flat
    // patch): M_bu = ∫ |x|·R_b(z_0) dx = R_b(z_0)·L_f²/4.
    const HegedusCoefficients hegedus = hegedus_coefficients(soil.friction_angle_rad);
    t.bulldozing_Nm =
        bulldozing_resistance_N_per_m(hegedus, soil.cohesion_Pa, soil.unit_weight_N_per_m3, p.sinkage_m) *
        abs_moment(-hx, hx);
  }
  if (!paper && options.wheel == WheelFreedom::rolling) {
    t.rolling_resistance_N =
        soil.rigid ? soil.rolling_resistance_coefficient * p.wheel_load_N
                   : compaction_resistance_N(p.width_m,
                                             bekker_modulus(soil, p.width_m) * std::pow(p.sinkage_m, soil.n),
                                             p.sinkage_m, soil.n);
    t.rolling_Nm = d * t.rolling_resistance_N;
  }
  t.lift_amplitude_Nm = lift_amplitude_Nm(options.preset, p.wheel_load_N, d, tractor.kingpin_angle_rad);
  return t;
}

TorqueTerms tyre_torque_terms(const Soil& soil, const Tractor& tractor, const TyreContact& c,
                              const TorqueOptions& options) {
  return c.flat ? flat_patch_torque_terms(soil, tractor, *c.flat, options)
                : compute_torque_terms(soil, tractor, c.rigid, options);
}

}  // namespace dutycycle

#include "dutycycle/kinematics/linkage_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"

namespace dutycycle {

double SliderCrank::slider_position(double alpha) const {
  const double q = h - a * std::sin(alpha);
  return a * std::cos(alpha) + std::sqrt(l * l - q * q);
}

double SliderCrank::tie_rod_angle(double alpha) const { return std::acos((h - a * std::sin(alpha)) / l); }

double SliderCrank::ds_dalpha(double alpha) const {
  const double beta = tie_rod_angle(alpha);
  return a * std::cos(alpha + beta) / std::sin(beta);
}

double SliderCrank::d2s_dalpha2(double alpha) const {
  // s = a cos α + D, D = √(l² − q²), q = h − a sin α, q' = −a cos α, D' = a q cos α / D.
  const double q = h - a * std::sin(alpha), c = std::cos(alpha), sn = std::sin(alpha);
  const double D = std::sqrt(l * l - q * q);
  return -a * c - a * (a * c * c + q * sn) / D - a * a * q * q * c * c / (D * D * D);
}

bool SliderCrank::crank_angle(double s, int branch, double& alpha) const {
  const double K = (s * s + h * h + a * a - l * l) / (2.0 * a);
  const double R = std::hypot(s, h);
  if (!(std::abs(K) < R)) return false;
  alpha = std::atan2(h, s) + branch * std::acos(K / R);
  return true;
}

int SliderCrank::branch_through(double alpha) const {
  const double s = slider_position(alpha);
  double plus = 0.0, minus = 0.0;
  crank_angle(s, +1, plus);
  crank_angle(s, -1, minus);
  const auto distance = [&](double x) { return std::abs(std::remainder(x - alpha, 2 * std::numbers::pi)); };
  return distance(plus) <= distance(minus) ? +1 : -1;
}

AxleKinematics::AxleKinematics(const SteeringLinkage& k, double stroke_m, const std::string& where)
    : crank_{k.crank_length_m, k.tie_rod_length_m, k.cylinder_axis_offset_m},
      alpha0_(k.straight_ahead_crank_angle_rad),
      stops_(stroke_m) {
  const double half = stops_.half_stroke_m();
  const std::string at = message_prefix(where);
  const double q0 = crank_.h - crank_.a * std::sin(alpha0_);
  if (!(std::abs(q0) < crank_.l))
    throw_data(fmt::format("{}steering linkage cannot reach the cylinder axis straight ahead", at));
  s0_ = crank_.slider_position(alpha0_);
  branch_ = crank_.branch_through(alpha0_);
  // Both sides must reach every slider position s0 ± u of the stroke on the branch through α0
  // without passing the toggle point (there |K| = R and ds/dα = 0). K/R is smooth in s, so a
  // dense sweep with a margin finds a toggle inside the stroke.
  constexpr int samples = 2000;
  for (int i = 0; i <= samples; ++i) {
    const double s = s0_ - half + 2.0 * half * i / samples;
    double alpha = 0.0;
    if (!crank_.crank_angle(s, branch_, alpha))
      throw_data(
          fmt::format("{}steering linkage (a = {} m, l = {} m, h = {} m) cannot reach the "
                      "slider position s = {:.6f} m inside the {:.3f} m stroke",
                      at, crank_.a, crank_.l, crank_.h, s, stroke_m));
    const double beta = crank_.tie_rod_angle(alpha);
    if (std::abs(std::cos(alpha + beta)) < 1e-6)
      throw_data(
          fmt::format("{}steering linkage toggles inside the stroke (cos(alpha + beta) = 0 "
                      "at s = {:.6f} m): it cannot steer through it",
                      at, s));
  }
}

double AxleKinematics::alpha_at(double s) const {
  double alpha = 0.0;
  if (!crank_.crank_angle(s, branch_, alpha))
    throw_data(fmt::format("slider position {} m is beyond the linkage's reach", s));
  return alpha;
}

AxleKinematicState AxleKinematics::at(double u) const {
  stops_.require(u);
  AxleKinematicState st;
  st.u_m = u;
  st.alpha_R_rad = alpha_at(s0_ - u);
  st.alpha_L_rad = alpha_at(s0_ + u);
  st.gamma_R_rad = st.alpha_R_rad - alpha0_;
  st.gamma_L_rad = -(st.alpha_L_rad - alpha0_);
  st.beta_R_rad = crank_.tie_rod_angle(st.alpha_R_rad);
  st.beta_L_rad = crank_.tie_rod_angle(st.alpha_L_rad);
  const double sp_R = crank_.ds_dalpha(st.alpha_R_rad), sp_L = crank_.ds_dalpha(st.alpha_L_rad);
  st.dgamma_R_du = -1.0 / sp_R;  // ds_R/du = −1
  st.dgamma_L_du = -1.0 / sp_L;  // ds_L/du = +1, γL = −(α_L − α0)
  st.d2gamma_R_du2 = -crank_.d2s_dalpha2(st.alpha_R_rad) / (sp_R * sp_R * sp_R);
  st.d2gamma_L_du2 = crank_.d2s_dalpha2(st.alpha_L_rad) / (sp_L * sp_L * sp_L);
  return st;
}

double AxleKinematics::u_from_gamma_R(double gamma_R) const {
  const double half = stops_.half_stroke_m();
  const double lo = at(-half).gamma_R_rad, hi = at(half).gamma_R_rad;
  // A value printed to 1e-9 degree (axle-kin's columns) and read back is still the end stop.
  constexpr double slack = units::deg_to_rad(1e-9);
  if (!(std::isfinite(gamma_R) && gamma_R >= std::min(lo, hi) - slack && gamma_R <= std::max(lo, hi) + slack))
    throw_data(fmt::format("right hub angle {:.9f} deg is outside the stroke's range [{:.9f}, {:.9f}] deg",
                           units::rad_to_deg(gamma_R), units::rad_to_deg(std::min(lo, hi)),
                           units::rad_to_deg(std::max(lo, hi))));
  // Eq. 3.4 forward gives s_R directly: u = s0 − s(α0 + γR).
  const double u = s0_ - crank_.slider_position(alpha0_ + gamma_R);
  return std::clamp(u, -half, half);
}

}  // namespace dutycycle

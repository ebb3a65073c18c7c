#include "dutycycle/kinematics/trapezoid_axle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/monotone_inverse.hpp"
#include "dutycycle/core/units.hpp"

namespace dutycycle {
namespace {

/// Below this sine the track rod and an arm, or a cylinder and its kingpin, are in one line:
/// the same margin as the through-rod axle's toggle check (linkage_kinematics.cpp).
constexpr double toggle_sine = 1e-6;
/// Samples of the lock range: the sines are smooth in γ, so a sign change between two samples
/// is a toggle, and 2000 samples resolve the cylinder's extreme lengths to ~1e-7 m.
constexpr int sweep_samples = 2000;

double degrees(double rad) { return units::rad_to_deg(rad); }
int sign_of(double x) { return x > 0 ? 1 : -1; }

}  // namespace

TrapezoidAxle::TrapezoidAxle(const SteeringTrapezoid& k, const std::string& where)
    : closure_(k), lock_(k.inner_lock_angle_rad), where_(message_prefix(where)) {}

void TrapezoidAxle::add_cylinder(Side side, const KnuckleCylinderGeometry& g, const std::string& key) {
  const KnucklePoint& arm = closure_.arm(side);
  cylinders_.emplace_back(arm.kingpin, plan_vector(g.base), plan_vector(g.rod_end));
  geometry_.push_back(g);
  sides_.push_back(side);
  keys_.push_back(key);
  chambers_.push_back(cylinder_chambers(g.cylinder, to_string(side)));
  signs_.push_back(sign_of(cylinders_.back().at(0.0).dL));
}

double TrapezoidAxle::other_angle(Side known, double gamma_known) const {
  double other = 0.0;
  if (!closure_.other_angle(known, gamma_known, other))
    throw Error(ExitCode::software,
                fmt::format("track rod cannot reach at {} hub angle {} deg inside the checked lock range",
                            to_string(known), degrees(gamma_known)));
  return other;
}

double TrapezoidAxle::kingpin_spacing() const {
  return std::abs(closure_.arm(Side::right).kingpin.x() - closure_.arm(Side::left).kingpin.x());
}

void TrapezoidAxle::finish() {
  const std::string key = "/steering_linkage";
  double gamma = 0.0;
  // The largest right hub angle (toward `limit`) the track rod still follows, for the messages.
  const auto reach = [&](Side known, double limit) {
    double ok = 0.0, bad = limit, other = 0.0;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (ok + bad);
      (closure_.other_angle(known, mid, other) ? ok : bad) = mid;
    }
    return ok;
  };
  if (!closure_.other_angle(Side::right, lock_, gamma))
    throw_data(fmt::format(
        "{}{}/inner_lock_angle_deg = {:.10g}: the linkage cannot reach the right lock: the left arm and the "
        "track rod line up at a right hub angle of {:.3f} deg",
        where_, key, degrees(lock_), degrees(reach(Side::right, lock_))));
  if (!closure_.other_angle(Side::left, -lock_, gamma_R_min_))
    throw_data(fmt::format(
        "{}{}/inner_lock_angle_deg = {:.10g}: the linkage cannot reach the left lock: the right arm and the "
        "track rod line up at a left hub angle of {:.3f} deg",
        where_, key, degrees(lock_), degrees(reach(Side::left, -lock_))));
  gamma_R_max_ = lock_;

  // Signs straight ahead: the transmission of both arms and each cylinder's lever.
  const TrackRodClosure::Derivatives d0 = closure_.derivatives(0.0, 0.0);
  const int sign_R = sign_of(d0.transmission_R), sign_L = sign_of(d0.transmission_L);
  std::vector<int> lever_sign;
  std::vector<double> L_min, L_max;
  for (const KnuckleCylinder& c : cylinders_) {
    lever_sign.push_back(sign_of(c.lever_sine(0.0)));
    L_min.push_back(std::numeric_limits<double>::infinity());
    L_max.push_back(-std::numeric_limits<double>::infinity());
  }
  for (int i = 0; i <= sweep_samples; ++i) {
    const double gR = gamma_R_min_ + (gamma_R_max_ - gamma_R_min_) * i / sweep_samples;
    double gL = 0.0;
    if (!closure_.other_angle(Side::right, gR, gL))
      throw_data(
          fmt::format("{}{}/arm_L_m: the track rod cannot follow the right knuckle at a right hub angle "
                      "of {:.3f} deg, inside the lock range [{:.3f}, {:.3f}] deg: the linkage toggles",
                      where_, key, degrees(gR), degrees(gamma_R_min_), degrees(gamma_R_max_)));
    const TrackRodClosure::Derivatives d = closure_.derivatives(gR, gL);
    for (const auto& [s, ref, name, side] : {std::tuple{d.transmission_R, sign_R, "arm_R_m", "right"},
                                             std::tuple{d.transmission_L, sign_L, "arm_L_m", "left"}})
      if (!(s * ref > toggle_sine))
        throw_data(fmt::format(
            "{}{}/{}: the track rod lines up with the {} arm at hub angles {:.3f} deg (right) and "
            "{:.3f} deg (left), inside the lock range: the trapezoid toggles there and cannot steer "
            "through it",
            where_, key, name, side, degrees(gR), degrees(gL)));
    for (std::size_t c = 0; c < cylinders_.size(); ++c) {
      const double g = cylinder_gamma(static_cast<int>(c), gR, gL);
      if (!(cylinders_[c].lever_sine(g) * lever_sign[c] > toggle_sine))
        throw_data(fmt::format(
            "{}{}/base_m: the cylinder's axis passes through the {} kingpin at a hub angle of {:.3f} deg, "
            "inside the lock range: it toggles there (no lever to turn the knuckle)",
            where_, keys_[c], to_string(sides_[c]), degrees(g)));
      const double L = cylinders_[c].at(g).L;
      L_min[c] = std::min(L_min[c], L);
      L_max[c] = std::max(L_max[c], L);
    }
  }
  for (std::size_t c = 0; c < cylinders_.size(); ++c) {
    const double retracted = geometry_[c].retracted_length_m, stroke = geometry_[c].cylinder.stroke_m;
    if (L_max[c] > retracted + stroke)
      throw_data(fmt::format(
          "{}{}/stroke_m = {}: between the locks the pins are {:.6f} to {:.6f} m apart, but the "
          "cylinder reaches only {} m (retracted_length_m + stroke_m): its stroke is too short for the "
          "lock range",
          where_, keys_[c], stroke, L_min[c], L_max[c], retracted + stroke));
    if (L_min[c] < retracted)
      throw_data(fmt::format(
          "{}{}/retracted_length_m = {}: between the locks the pins come {:.6f} m close, closer than the "
          "cylinder retracts: it is too long for the lock range",
          where_, keys_[c], retracted, L_min[c]));
  }
  stops_ = EndStops(u_at_gamma_R(gamma_R_min_), u_at_gamma_R(gamma_R_max_));
}

AxleState TrapezoidAxle::at(double u) const {
  stops_.require(u);
  bool beyond = false;
  const double uc = stops_.clamp(u, beyond);  // a rounding hair past a stop is the stop
  AxleState st;
  st.u_m = u;
  st.gamma_R_rad = gamma_R_at(uc);
  st.gamma_L_rad = other_angle(Side::right, st.gamma_R_rad);
  const TrackRodClosure::Derivatives g = closure_.derivatives(st.gamma_R_rad, st.gamma_L_rad);
  right_hub_derivatives(st.gamma_R_rad, st.gamma_L_rad, g, st.dgamma_R_du, st.d2gamma_R_du2);
  st.dgamma_L_du = g.dgL_dgR * st.dgamma_R_du;
  st.d2gamma_L_du2 = g.d2gL_dgR2 * st.dgamma_R_du * st.dgamma_R_du + g.dgL_dgR * st.d2gamma_R_du2;
  st.cylinder_count = static_cast<int>(cylinders_.size());
  for (int i = 0; i < st.cylinder_count; ++i) {
    const bool right = sides_[i] == Side::right;
    const double dg = right ? st.dgamma_R_du : st.dgamma_L_du,
                 d2g = right ? st.d2gamma_R_du2 : st.d2gamma_L_du2;
    const KnuckleCylinder::Length L = cylinders_[i].at(right ? st.gamma_R_rad : st.gamma_L_rad);
    st.cylinders[i] = {L.L - cylinders_[i].straight_ahead_length(), L.dL * dg, L.d2L * dg * dg + L.dL * d2g};
  }
  return st;
}

double TrapezoidAxle::u_from_gamma_R(double gamma_R) const {
  // A value printed to 1e-9 degree and read back is still the end stop (as the through-rod axle).
  constexpr double slack = 1e-9 * units::rad_per_deg;
  if (!(std::isfinite(gamma_R) && gamma_R >= gamma_R_min_ - slack && gamma_R <= gamma_R_max_ + slack))
    throw_data(fmt::format("right hub angle {:.9f} deg is outside the lock range [{:.9f}, {:.9f}] deg",
                           degrees(gamma_R), degrees(gamma_R_min_), degrees(gamma_R_max_)));
  return std::clamp(u_at_gamma_R(std::clamp(gamma_R, gamma_R_min_, gamma_R_max_)), u_min(), u_max());
}

TrapezoidPose TrapezoidAxle::pose(double gamma_R) const {
  TrapezoidPose p;
  p.gamma_R_rad = gamma_R;
  p.gamma_L_rad = other_angle(Side::right, gamma_R);
  const KnucklePoint &R = closure_.arm(Side::right), &L = closure_.arm(Side::left);
  p.kingpin_R = R.kingpin;
  p.kingpin_L = L.kingpin;
  p.arm_R = R.at(p.gamma_R_rad);
  p.arm_L = L.at(p.gamma_L_rad);
  p.cylinder_count = static_cast<int>(cylinders_.size());
  for (int i = 0; i < p.cylinder_count; ++i) {
    p.cylinder_base[i] = cylinders_[i].base();
    p.cylinder_rod_end[i] = cylinders_[i].rod_end().at(cylinder_gamma(i, p.gamma_R_rad, p.gamma_L_rad));
  }
  return p;
}

// ---- single cylinder -------------------------------------------------------------------------

SingleCylinderAxle::SingleCylinderAxle(const SingleCylinderLinkage& k, const std::string& where)
    : TrapezoidAxle(k.trapezoid, where) {
  add_cylinder(k.cylinder_side, k.cylinder, cylinder_key(k));
  finish();
}

double SingleCylinderAxle::u_at_gamma_R(double gamma_R) const {
  const double g = sides_[0] == Side::right ? gamma_R : other_angle(Side::right, gamma_R);
  return signs_[0] * (cylinders_[0].at(g).L - cylinders_[0].straight_ahead_length());
}

double SingleCylinderAxle::gamma_R_at(double u) const {
  // The travel σ·u closes the triangle C–O–D in closed form; the end stops keep it inside.
  double g = 0.0;
  const double L = cylinders_[0].straight_ahead_length() + signs_[0] * u;
  if (!cylinders_[0].angle(L, g))
    throw Error(ExitCode::software, fmt::format("cylinder length {} m out of reach inside the stops", L));
  return sides_[0] == Side::right ? g : other_angle(Side::left, g);
}

void SingleCylinderAxle::right_hub_derivatives(double gamma_R, double gamma_L,
                                               const TrackRodClosure::Derivatives& g, double& dgR,
                                               double& d2gR) const {
  const bool right = sides_[0] == Side::right;
  const KnuckleCylinder::Length L = cylinders_[0].at(right ? gamma_R : gamma_L);
  const double sigma = signs_[0];
  const double dgc = sigma / L.dL;
  const double d2gc = -sigma * L.d2L * dgc * dgc * dgc;
  if (right) {
    dgR = dgc;
    d2gR = d2gc;
  } else {  // γL = g(γR): dγR/du = (dγL/du)/g', d²γR/du² = (d²γL/du² − g''·(dγR/du)²)/g'
    dgR = dgc / g.dgL_dgR;
    d2gR = (d2gc - g.d2gL_dgR2 * dgR * dgR) / g.dgL_dgR;
  }
}

// ---- twin cylinder ---------------------------------------------------------------------------

TwinCylinderAxle::TwinCylinderAxle(const TwinCylinderLinkage& k, const std::string& where)
    : TrapezoidAxle(k.trapezoid, where) {
  add_cylinder(Side::right, k.cylinder_R, cylinder_key(Side::right));
  add_cylinder(Side::left, k.cylinder_L, cylinder_key(Side::left));
  if (signs_[0] == signs_[1])
    throw_data(fmt::format(
        "{}/steering_linkage/cylinders: both cylinders {} while steering right: cross-plumbing (the "
        "bore of one with the annulus of the other) needs one to extend while the other retracts",
        where_, signs_[0] > 0 ? "extend" : "retract"));
  finish();
  tabulate();
}

void TwinCylinderAxle::u_and_slope(double gamma_R, double& u, double& du_dgR) const {
  const double gamma_L = other_angle(Side::right, gamma_R);
  const KnuckleCylinder::Length R = cylinders_[0].at(gamma_R), L = cylinders_[1].at(gamma_L);
  u = 0.5 * (signs_[0] * (R.L - cylinders_[0].straight_ahead_length()) +
             signs_[1] * (L.L - cylinders_[1].straight_ahead_length()));
  du_dgR = 0.5 * (signs_[0] * R.dL + signs_[1] * L.dL * closure_.derivatives(gamma_R, gamma_L).dgL_dgR);
}

double TwinCylinderAxle::u_at_gamma_R(double gamma_R) const {
  double u = 0.0, slope = 0.0;
  u_and_slope(gamma_R, u, slope);
  return u;
}

void TwinCylinderAxle::right_hub_derivatives(double gamma_R, double gamma_L,
                                             const TrackRodClosure::Derivatives& g, double& dgR,
                                             double& d2gR) const {
  const KnuckleCylinder::Length R = cylinders_[0].at(gamma_R), L = cylinders_[1].at(gamma_L);
  const double du = 0.5 * (signs_[0] * R.dL + signs_[1] * L.dL * g.dgL_dgR);
  const double d2u =
      0.5 * (signs_[0] * R.d2L + signs_[1] * (L.d2L * g.dgL_dgR * g.dgL_dgR + L.dL * g.d2gL_dgR2));
  dgR = 1.0 / du;
  d2gR = -d2u / (du * du * du);
}

double TwinCylinderAxle::gamma_R_at(double u) const {
  // u(γR) rises monotonically between the locks (no toggle inside, both travels toward steering
  // right): a one-dimensional root, started from the Hermite table of γR(u).
  const double lo = gamma_R_min_, hi = gamma_R_max_;
  if (u <= u_min()) return lo;
  if (u >= u_max()) return hi;
  const double guess = guess_.empty() ? lo + (u - u_min()) / (u_max() - u_min()) * (hi - lo) : guess_(u);
  return solve_rising([&](double g, double& v, double& slope) { u_and_slope(g, v, slope); }, u, lo, hi, guess,
                      hi - lo);
}

void TwinCylinderAxle::tabulate() {
  // 33 nodes across the stroke: the cubic's error, ~(du)^4 times the fourth derivative over 384,
  // is far inside the bracket, so Newton's method needs one or two steps.
  constexpr int nodes = 33;
  std::vector<double> u(nodes), gamma(nodes), slope(nodes);
  for (int k = 0; k < nodes; ++k) {
    u[k] = k == nodes - 1 ? u_max() : u_min() + (u_max() - u_min()) * k / (nodes - 1);
    gamma[k] = gamma_R_at(u[k]);
    double v = 0.0, du = 0.0;
    u_and_slope(gamma[k], v, du);
    slope[k] = 1.0 / du;
  }
  guess_ = HermiteTable(u, gamma, slope);
}

}  // namespace dutycycle

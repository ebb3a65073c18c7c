#include "dutycycle/kinematics/track_rod_closure.hpp"

#include <cmath>
#include <numbers>

namespace dutycycle {

TrackRodClosure::TrackRodClosure(const SteeringTrapezoid& k)
    : arm_{{plan_vector(k.kingpin_R), plan_vector(k.arm_R)},
           {plan_vector(k.kingpin_L), plan_vector(k.arm_L)}},
      t_(k.track_rod_length_m) {
  // The branch of each unknown side that gives that arm back straight ahead.
  for (int unknown = 0; unknown < 2; ++unknown) {
    double plus = 0.0, minus = 0.0;
    const bool p = solve(1 - unknown, 0.0, +1, plus), m = solve(1 - unknown, 0.0, -1, minus);
    branch_[unknown] = (p && (!m || std::abs(plus) <= std::abs(minus))) ? +1 : -1;
  }
}

bool TrackRodClosure::solve(int known, double gamma_known, int branch, double& gamma_other) const {
  const KnucklePoint& other = arm_[1 - known];
  const PlanVector w = arm_[known].at(gamma_known) - other.kingpin;
  const double W = w.norm(), r = other.radius();
  const double K = (r * r + W * W - t_ * t_) / (2.0 * r);
  if (!(std::abs(K) < W)) return false;
  const double theta = std::atan2(w.y(), w.x()) + branch * std::acos(K / W);
  const PlanVector d0 = other.straight_ahead - other.kingpin;
  // Clockwise by γ: θ = θ0 − γ.
  gamma_other = std::remainder(std::atan2(d0.y(), d0.x()) - theta, 2.0 * std::numbers::pi);
  return true;
}

bool TrackRodClosure::other_angle(Side known, double gamma_known, double& gamma_other) const {
  const int k = static_cast<int>(known);
  return solve(k, gamma_known, branch_[1 - k], gamma_other);
}

TrackRodClosure::Derivatives TrackRodClosure::derivatives(double gamma_R, double gamma_L) const {
  const PlanVector rR = arm_[0].offset(gamma_R), rL = arm_[1].offset(gamma_L);
  const PlanVector n = arm_[0].kingpin + rR - arm_[1].kingpin - rL;
  const PlanVector vR = KnucklePoint::velocity(rR), vL = KnucklePoint::velocity(rL);
  Derivatives d;
  const double nvR = n.dot(vR), nvL = n.dot(vL);
  d.dgL_dgR = nvR / nvL;
  const PlanVector n_prime = vR - d.dgL_dgR * vL;
  // A'' = −(A − O).
  d.d2gL_dgR2 = (n_prime.squaredNorm() - n.dot(rR) + d.dgL_dgR * d.dgL_dgR * n.dot(rL)) / nvL;
  d.transmission_R = nvR / (n.norm() * rR.norm());
  d.transmission_L = nvL / (n.norm() * rL.norm());
  return d;
}

}  // namespace dutycycle

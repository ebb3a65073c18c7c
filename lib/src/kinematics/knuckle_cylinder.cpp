#include "dutycycle/kinematics/knuckle_cylinder.hpp"

#include <cmath>

namespace dutycycle {

KnuckleCylinder::KnuckleCylinder(const PlanVector& kingpin, const PlanVector& base, const PlanVector& rod_end)
    : D_{kingpin, rod_end},
      C_(base),
      rho_((rod_end - kingpin).norm()),
      c_((base - kingpin).norm()),
      psi0_(angle_between(base - kingpin, rod_end - kingpin)),
      L0_((rod_end - base).norm()) {}

KnuckleCylinder::Length KnuckleCylinder::at(double gamma) const {
  const PlanVector r = D_.offset(gamma), n = D_.kingpin + r - C_, v = KnucklePoint::velocity(r);
  Length out;
  out.L = n.norm();
  out.dL = n.dot(v) / out.L;
  out.d2L = (v.squaredNorm() - n.dot(r) - out.dL * out.dL) / out.L;
  return out;
}

double KnuckleCylinder::lever_sine(double gamma) const { return std::sin(psi0_ - gamma); }

bool KnuckleCylinder::angle(double L, double& gamma) const {
  const double cos_psi = (rho_ * rho_ + c_ * c_ - L * L) / (2.0 * rho_ * c_);
  if (!(std::abs(cos_psi) < 1.0)) return false;
  const double psi = std::copysign(std::acos(cos_psi), std::sin(psi0_));
  gamma = psi0_ - psi;
  return true;
}

}  // namespace dutycycle

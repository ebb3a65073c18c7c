#include "dutycycle/kinematics/knuckle_point.hpp"

#include <cmath>

namespace dutycycle {

PlanVector KnucklePoint::offset(double gamma) const {
  const PlanVector d = straight_ahead - kingpin;
  const double c = std::cos(gamma), s = std::sin(gamma);
  return {d.x() * c + d.y() * s, -d.x() * s + d.y() * c};
}

double angle_between(const PlanVector& a, const PlanVector& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

}  // namespace dutycycle

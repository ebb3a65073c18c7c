#pragma once
// The trapezoid axles drawn in plan view (model.md §13; share/doc/axles.md): the linkage's parts
// as line segments in the axle frame at one pose, for a plot.
#include <string>
#include <vector>

#include "dutycycle/kinematics/trapezoid_axle.hpp"
#include "dutycycle/model/tractor.hpp"

namespace dutycycle {

struct PlanSegment {
  std::string
      element;  ///< beam, arm_R, arm_L, knuckle_R, knuckle_L, track_rod, cylinder_<side>, wheel_R, wheel_L
  PlanVector from, to;
};

/// The parts at right hub angle γR: the beam O_L–O_R, each arm O–A, each knuckle's cylinder
/// lever O–D, the track rod, each cylinder C–D, and each wheel's outline (the tyre's width by
/// its diameter, centred the kingpin offset e outboard of its kingpin, turned with its knuckle).
std::vector<PlanSegment> plan_view(const TrapezoidAxle& axle, double gamma_R_rad, const Tractor& tractor);

}  // namespace dutycycle

#include "dutycycle/kinematics/steering_axles.hpp"

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/kinematics/through_rod_axle.hpp"
#include "dutycycle/kinematics/trapezoid_axle.hpp"

namespace dutycycle {

std::unique_ptr<SteeringAxle> make_steering_axle(const Tractor& t, const Bench& bench,
                                                 const std::string& where) {
  switch (t.linkage_type) {
    case LinkageType::single_cylinder: {
      const HydraulicCylinder &b = bench.steering_cylinder, &c = t.single_cylinder->cylinder.cylinder;
      if (!b.through_rod && !(b.bore_m == c.bore_m && b.rod_m == c.rod_m && b.stroke_m == c.stroke_m))
        throw_data(fmt::format(
            "{}: /steering_linkage/cylinder ({} x {} x {} m) is not the bench's differential steering "
            "cylinder ({} x {} x {} m, bench {}): the bench tests another steering system",
            where, c.bore_m, c.rod_m, c.stroke_m, b.bore_m, b.rod_m, b.stroke_m, bench.id));
      return std::make_unique<SingleCylinderAxle>(*t.single_cylinder, where);
    }
    case LinkageType::twin_cylinder: return std::make_unique<TwinCylinderAxle>(*t.twin_cylinder, where);
    case LinkageType::through_rod: break;
  }
  return std::make_unique<ThroughRodAxle>(t.linkage, bench.steering_cylinder, where);
}

}  // namespace dutycycle

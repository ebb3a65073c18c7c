#include "dutycycle/kinematics/plan_view.hpp"

#include <cmath>

namespace dutycycle {

std::vector<PlanSegment> plan_view(const TrapezoidAxle& axle, double gamma_R, const Tractor& tractor) {
  const TrapezoidPose p = axle.pose(gamma_R);
  std::vector<PlanSegment> s = {
      {"beam", p.kingpin_L, p.kingpin_R}, {"arm_R", p.kingpin_R, p.arm_R}, {"arm_L", p.kingpin_L, p.arm_L}};
  for (int i = 0; i < p.cylinder_count; ++i) {
    const bool right = axle.cylinder_sides()[i] == Side::right;
    s.push_back(
        {right ? "knuckle_R" : "knuckle_L", right ? p.kingpin_R : p.kingpin_L, p.cylinder_rod_end[i]});
  }
  s.push_back({"track_rod", p.arm_L, p.arm_R});
  for (int i = 0; i < p.cylinder_count; ++i)
    s.push_back({"cylinder_" + std::string(to_string(axle.cylinder_sides()[i])), p.cylinder_base[i],
                 p.cylinder_rod_end[i]});
  // Each wheel turns with its knuckle: heading h = Rz(−γ)·(0, 1), axle n = Rz(−γ)·(1, 0).
  const double half_width = tractor.tyre.width_m / 2, r = tractor.tyre.radius_m;
  for (int side = 0; side < 2; ++side) {
    const double g = side == 0 ? p.gamma_R_rad : p.gamma_L_rad, out = side == 0 ? 1.0 : -1.0;
    const PlanVector h(std::sin(g), std::cos(g)), n(std::cos(g), -std::sin(g));
    const PlanVector centre = (side == 0 ? p.kingpin_R : p.kingpin_L) + out * tractor.kingpin_offset_m * n;
    const PlanVector corner[4] = {centre + r * h + half_width * n, centre - r * h + half_width * n,
                                  centre - r * h - half_width * n, centre + r * h - half_width * n};
    for (int k = 0; k < 4; ++k)
      s.push_back({side == 0 ? "wheel_R" : "wheel_L", corner[k], corner[(k + 1) % 4]});
  }
  return s;
}

}  // namespace dutycycle

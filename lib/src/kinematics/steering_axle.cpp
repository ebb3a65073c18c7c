#include "dutycycle/kinematics/steering_axle.hpp"

#include <cmath>

namespace dutycycle {

CylinderChambers cylinder_chambers(const HydraulicCylinder& c, const std::string& name) {
  const std::string prefix = name.empty() ? "" : name + " ";
  if (c.through_rod) return {c.annulus_area_m2(), c.annulus_area_m2(), prefix + "+u", prefix + "-u"};
  return {c.bore_area_m2(), c.annulus_area_m2(), prefix + "bore", prefix + "annulus"};
}

double fed_area_m2(const SteeringAxle& axle, const std::array<double, 2>& dtravel_du, int cylinders,
                   int direction) {
  AxleState st;
  st.cylinder_count = cylinders;
  for (int i = 0; i < cylinders; ++i) st.cylinders[i].dtravel_du = dtravel_du[i];
  return fed_chambers(axle, st, direction).fed_area_m2;
}

FedChambers fed_chambers(const SteeringAxle& axle, const AxleState& st, int direction) {
  FedChambers f;
  f.direction = direction > 0 ? 1 : -1;
  const auto& chambers = axle.chambers();
  for (int i = 0; i < st.cylinder_count; ++i) {
    const double rate = st.cylinders[i].dtravel_du;
    f.growing_fed[i] = f.direction * rate > 0;
    f.fed_area_of[i] = f.growing_fed[i] ? chambers[i].growing_area_m2 : chambers[i].shrinking_area_m2;
    f.fed_area_m2 += f.fed_area_of[i] * std::abs(rate);
    const std::string& name = f.growing_fed[i] ? chambers[i].growing_name : chambers[i].shrinking_name;
    f.description += (i == 0 ? "" : " + ") + name;
  }
  return f;
}

LinePressure line_pressure(const SteeringAxle& axle, const AxleState& st, double force_N, int direction) {
  LinePressure p;
  p.fed = fed_chambers(axle, st, direction);
  p.pressure_Pa = p.fed.direction * force_N / p.fed.fed_area_m2;
  for (int i = 0; i < st.cylinder_count; ++i)
    p.cylinder_force_N[i] = (p.fed.growing_fed[i] ? 1.0 : -1.0) * p.pressure_Pa * p.fed.fed_area_of[i];
  return p;
}

double metered_volume_m3(const SteeringAxle& axle, const AxleState& from, const AxleState& to) {
  const auto& chambers = axle.chambers();
  double volume = 0.0;
  for (int i = 0; i < to.cylinder_count; ++i) {
    const double dx = to.cylinders[i].travel_m - from.cylinders[i].travel_m;
    volume += std::abs(dx) * (dx > 0 ? chambers[i].growing_area_m2 : chambers[i].shrinking_area_m2);
  }
  return volume;
}

}  // namespace dutycycle

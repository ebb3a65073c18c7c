#include "dutycycle/kinematics/axle_table.hpp"

#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "dutycycle/core/number_format.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/kinematics/axle_statics.hpp"

namespace dutycycle {

AxleSample closed_form_sample(const AxleKinematics& kinematics, const SteeringUnit& unit, double u,
                              double M_R, double M_L) {
  const AxleKinematicState st = kinematics.at(u);
  return {u,
          units::rad_to_deg(unit.wheel_angle_rad(u)),
          units::rad_to_deg(st.gamma_R_rad),
          units::rad_to_deg(st.gamma_L_rad),
          st.dgamma_R_du,
          st.dgamma_L_du,
          units::rad_to_deg(st.beta_R_rad),
          units::rad_to_deg(st.beta_L_rad),
          actuator_force_N(st, M_R, M_L)};
}

AxleSample multibody_sample(const MultibodyAxle& axle, MultibodyAxle::Data& data, const SteeringUnit& unit,
                            double u, double M_R, double M_L) {
  const MultibodyAxle::Solution s = axle.solve(data, u, M_R, M_L);
  return {u,
          units::rad_to_deg(unit.wheel_angle_rad(u)),
          units::rad_to_deg(s.gamma_R_rad),
          units::rad_to_deg(s.gamma_L_rad),
          s.dgamma_R_du,
          s.dgamma_L_du,
          units::rad_to_deg(s.beta_R_rad),
          units::rad_to_deg(s.beta_L_rad),
          s.force_N};
}

const std::vector<std::string>& axle_columns() {
  static const std::vector<std::string> columns = {"u_m",
                                                   "wheel_angle_deg",
                                                   "gamma_R_deg",
                                                   "gamma_L_deg",
                                                   "dgamma_R_du_rad_per_m",
                                                   "dgamma_L_du_rad_per_m",
                                                   "beta_R_deg",
                                                   "beta_L_deg",
                                                   "force_N"};
  return columns;
}

std::string axle_csv_header() { return fmt::format("{}\n", fmt::join(axle_columns(), ",")); }

double axle_column_value(const AxleSample& s, std::size_t i) {
  const double values[] = {s.u_m,
                           s.wheel_angle_deg,
                           s.gamma_R_deg,
                           s.gamma_L_deg,
                           s.dgamma_R_du_rad_per_m,
                           s.dgamma_L_du_rad_per_m,
                           s.beta_R_deg,
                           s.beta_L_deg,
                           s.force_N};
  return values[i];
}

std::string axle_csv_row(const AxleSample& s) {
  // 1 nm, 1e-9 degree, 1e-9 rad/m, 1 µN: finer than the 1e-9 agreement the tests check.
  return fmt::format("{},{},{},{},{},{},{},{},{}\n", format_fixed(s.u_m, 9),
                     format_fixed(s.wheel_angle_deg, 9), format_fixed(s.gamma_R_deg, 9),
                     format_fixed(s.gamma_L_deg, 9), format_fixed(s.dgamma_R_du_rad_per_m, 9),
                     format_fixed(s.dgamma_L_du_rad_per_m, 9), format_fixed(s.beta_R_deg, 9),
                     format_fixed(s.beta_L_deg, 9), format_fixed(s.force_N, 6));
}

}  // namespace dutycycle

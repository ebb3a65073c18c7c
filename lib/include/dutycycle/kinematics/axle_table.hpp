#pragma once
// axle-kin's rows: the same columns from the closed form and from the multibody model.
#include <string>

#include "dutycycle/kinematics/linkage_kinematics.hpp"
#include "dutycycle/kinematics/multibody_axle.hpp"
#include "dutycycle/kinematics/steering_unit.hpp"

namespace dutycycle {

/// One rod position: kinematics, and the static actuator force for given hub torques.
struct AxleSample {
  double u_m = 0.0;
  double wheel_angle_deg = 0.0;
  double gamma_R_deg = 0.0, gamma_L_deg = 0.0;
  double dgamma_R_du_rad_per_m = 0.0, dgamma_L_du_rad_per_m = 0.0;
  double beta_R_deg = 0.0, beta_L_deg = 0.0;
  double force_N = 0.0;
};

AxleSample closed_form_sample(const AxleKinematics& kinematics, const SteeringUnit& unit, double u_m,
                              double M_R_Nm, double M_L_Nm);
AxleSample multibody_sample(const MultibodyAxle& axle, MultibodyAxle::Data& data, const SteeringUnit& unit,
                            double u_m, double M_R_Nm, double M_L_Nm);

/// The column names, in order, and a row with fixed precision per quantity.
const std::vector<std::string>& axle_columns();
std::string axle_csv_header();
std::string axle_csv_row(const AxleSample& sample);
/// The value of column i of a sample (for --compare).
double axle_column_value(const AxleSample& sample, std::size_t i);

}  // namespace dutycycle

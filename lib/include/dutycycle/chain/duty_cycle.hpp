#pragma once
// The chain of model.md §0 at one sample: steering-wheel angle → rod → hubs → hub torques →
// actuator force → load-generator set-point.
#include <functional>
#include <string>

#include "dutycycle/chain/load_generator.hpp"
#include "dutycycle/kinematics/steering_axle.hpp"
#include "dutycycle/kinematics/steering_unit.hpp"
#include "dutycycle/model/bench.hpp"
#include "dutycycle/terramechanics/hub_torque.hpp"

namespace dutycycle {

struct DutyCycleSample {
  double t_s = 0.0;
  double wheel_angle_deg = 0.0;
  double u_m = 0.0;
  double u_dot_m_per_s = 0.0;
  double gamma_R_deg = 0.0, gamma_L_deg = 0.0;
  double gamma_dot_R_deg_per_s = 0.0, gamma_dot_L_deg_per_s = 0.0;
  double M_R_Nm = 0.0, M_L_Nm = 0.0;
  double force_N = 0.0;  ///< actuator force toward +u (model.md §4)
  LoadSetPoint set_point;
  bool clamped = false;  ///< the wheel asked for a rod position beyond an end stop
};

/// Where the steering wheel puts the rod: u and u̇, on a stop when the wheel asks for more.
struct RodDemand {
  double u_m = 0.0;
  double u_dot_m_per_s = 0.0;
  bool clamped = false;  ///< beyond an end stop: the rod rests on it (u̇ = 0)
};

class DutyCycleChain {
 public:
  /// `omega_eps_rad_per_s` regularises the direction sign: s = tanh(γ̇/ω_ε) (model.md §6).
  /// Any axle of the library (model.md §13); u is its generalised coordinate.
  DutyCycleChain(const SteeringAxle& axle, const SteeringUnit& unit, const Bench& bench,
                 const TorqueTerms& terms, double omega_eps_rad_per_s);

  /// The rod for a wheel angle and rate through the steering unit, within the end stops.
  RodDemand rod_demand(double wheel_angle_rad, double wheel_rate_rad_per_s) const;

  /// One sample from the wheel angle and rate: rod_demand, then at_rod.
  DutyCycleSample at(double t_s, double wheel_angle_rad, double wheel_rate_rad_per_s) const;

  /// Everything downstream of the rod: hub angles and rates, the torque per wheel, the actuator
  /// force and the set-point at rod position u, moving at u̇.
  DutyCycleSample at_rod(double t_s, double wheel_angle_rad, double u_m, double u_dot, bool clamped) const;

  /// The hub torques (M_R, M_L) of a sample from its hubs' state and rates.
  using HubTorques = std::function<void(const AxleState&, const HubRates&, double& M_R, double& M_L)>;
  /// at_rod with the hub torques from `torques` instead of the static terms (the transient
  /// contact of model.md §10, which has a state).
  DutyCycleSample at_rod(double t_s, double wheel_angle_rad, double u_m, double u_dot, bool clamped,
                         const HubTorques& torques) const;

  const SteeringAxle& axle() const { return axle_; }
  const SteeringUnit& steering_unit() const { return unit_; }

 private:
  /// Everything of at_rod but the hub torques, which `torques(st, rates, M_R, M_L)` gives.
  template <class Torques>
  DutyCycleSample assemble(double t_s, double wheel_angle_rad, double u_m, double u_dot, bool clamped,
                           Torques&& torques) const;

  const SteeringAxle& axle_;
  const SteeringUnit& unit_;
  const Bench& bench_;
  TorqueTerms terms_;
  double omega_eps_;
};

/// CSV columns of a duty cycle, and a row with fixed precision per quantity.
std::string duty_cycle_csv_header();
std::string duty_cycle_csv_row(const DutyCycleSample& sample);

}  // namespace dutycycle

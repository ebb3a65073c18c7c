#include "dutycycle/chain/duty_cycle.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include <fmt/format.h>

#include "dutycycle/core/number_format.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/kinematics/axle_statics.hpp"

namespace dutycycle {
DutyCycleChain::DutyCycleChain(const SteeringAxle& axle, const SteeringUnit& unit, const Bench& bench,
                               const TorqueTerms& terms, double omega_eps)
    : axle_(axle), unit_(unit), bench_(bench), terms_(terms), omega_eps_(omega_eps) {}

RodDemand DutyCycleChain::rod_demand(double wheel_angle, double wheel_rate) const {
  RodDemand rod;
  rod.u_m = axle_.end_stops().clamp(unit_.rod_position_m(wheel_angle), rod.clamped);
  // Resting on the stop while the wheel asks for more.
  rod.u_dot_m_per_s = rod.clamped ? 0.0 : unit_.rod_rate(wheel_rate, rod.u_m);
  return rod;
}

DutyCycleSample DutyCycleChain::at(double t, double wheel_angle, double wheel_rate) const {
  const RodDemand rod = rod_demand(wheel_angle, wheel_rate);
  return at_rod(t, wheel_angle, rod.u_m, rod.u_dot_m_per_s, rod.clamped);
}

DutyCycleSample DutyCycleChain::at_rod(double t, double wheel_angle, double u, double u_dot,
                                       bool clamped) const {
  return assemble(t, wheel_angle, u, u_dot, clamped,
                  [this](const AxleState& st, const HubRates& rates, double& M_R, double& M_L) {
                    // Friction-like terms oppose each hub's motion: a regularised sign, so a
                    // reversal never chatters.
                    M_R = hub_torque_Nm(terms_, st.gamma_R_rad, std::tanh(rates.gamma_dot_R / omega_eps_));
                    M_L = hub_torque_Nm(terms_, st.gamma_L_rad, std::tanh(rates.gamma_dot_L / omega_eps_));
                  });
}

DutyCycleSample DutyCycleChain::at_rod(double t, double wheel_angle, double u, double u_dot, bool clamped,
                                       const HubTorques& torques) const {
  return assemble(t, wheel_angle, u, u_dot, clamped, torques);
}

template <class Torques>
DutyCycleSample DutyCycleChain::assemble(double t, double wheel_angle, double u, double u_dot, bool clamped,
                                         Torques&& torques) const {
  const AxleState st = axle_.at(u);
  const HubRates rates = hub_rates(st, u_dot, 0.0);
  DutyCycleSample s;
  s.t_s = t;
  s.wheel_angle_deg = units::rad_to_deg(wheel_angle);
  s.u_m = u;
  s.u_dot_m_per_s = u_dot;
  s.gamma_R_deg = units::rad_to_deg(st.gamma_R_rad);
  s.gamma_L_deg = units::rad_to_deg(st.gamma_L_rad);
  s.gamma_dot_R_deg_per_s = units::rad_to_deg(rates.gamma_dot_R);
  s.gamma_dot_L_deg_per_s = units::rad_to_deg(rates.gamma_dot_L);
  torques(st, rates, s.M_R_Nm, s.M_L_Nm);
  s.force_N = actuator_force_N(st, s.M_R_Nm, s.M_L_Nm);
  s.set_point = load_set_point(bench_, s.force_N, u_dot);
  s.clamped = clamped;
  return s;
}

std::string duty_cycle_csv_header() {
  return "t_s,wheel_angle_deg,u_m,u_dot_m_per_s,gamma_R_deg,gamma_L_deg,gamma_dot_R_deg_per_s,"
         "gamma_dot_L_deg_per_s,M_R_Nm,M_L_Nm,force_N,delta_p_bar,valve,passive_limited,"
         "bench_limited,clamped\n";
}

std::string duty_cycle_csv_row(const DutyCycleSample& s) {
  // 1 µs, 1e-6 deg, 1 nm, 1e-6 N·m, 1 µN, 1e-6 bar: below anything the bench can resolve.
  std::string row;
  row.reserve(192);
  for (const auto& [value, decimals] : {std::pair{s.t_s, 6},
                                        {s.wheel_angle_deg, 6},
                                        {s.u_m, 9},
                                        {s.u_dot_m_per_s, 9},
                                        {s.gamma_R_deg, 6},
                                        {s.gamma_L_deg, 6},
                                        {s.gamma_dot_R_deg_per_s, 6},
                                        {s.gamma_dot_L_deg_per_s, 6},
                                        {s.M_R_Nm, 6},
                                        {s.M_L_Nm, 6},
                                        {s.force_N, 6},
                                        {units::Pa_to_bar(s.set_point.delta_p_Pa), 6}}) {
    append_fixed(row, value, decimals);
    row += ',';
  }
  row += to_string(s.set_point.valve);
  row += s.set_point.passive_limited ? ",1," : ",0,";
  row += s.set_point.bench_limited ? "1," : "0,";
  row += s.clamped ? "1\n" : "0\n";
  return row;
}

}  // namespace dutycycle

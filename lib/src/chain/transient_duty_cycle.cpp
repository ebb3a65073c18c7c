#include "dutycycle/chain/transient_duty_cycle.hpp"

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/number_format.hpp"

namespace dutycycle {

TransientDutyCycle::TransientDutyCycle(const DutyCycleChain& chain, const TransientWheels& wheels)
    : chain_(chain),
      wheels_(wheels),
      right_(make_transient_state(wheels.right)),
      left_(make_transient_state(wheels.left)),
      rest_right_(right_),
      rest_left_(left_) {}

void TransientDutyCycle::reset() {
  // Copy-assigning vectors of the same sizes reuses their storage: no allocation.
  right_ = rest_right_;
  left_ = rest_left_;
  started_ = false;
}

void TransientDutyCycle::save(State& s) const {
  s.right = right_;
  s.left = left_;
  s.started = started_;
  s.previous_t_s = previous_t_s_;
  s.previous_u_m = previous_u_m_;
  s.previous_gamma_R = previous_gamma_R_;
  s.previous_gamma_L = previous_gamma_L_;
}

void TransientDutyCycle::restore(const State& s) {
  right_ = s.right;
  left_ = s.left;
  started_ = s.started;
  previous_t_s_ = s.previous_t_s;
  previous_u_m_ = s.previous_u_m;
  previous_gamma_R_ = s.previous_gamma_R;
  previous_gamma_L_ = s.previous_gamma_L;
}

TransientDutyCycleSample TransientDutyCycle::at(double t, double wheel_angle, double wheel_rate, double V) {
  return at_rod(t, wheel_angle, chain_.rod_demand(wheel_angle, wheel_rate), V);
}

TransientDutyCycleSample TransientDutyCycle::step(double t, double wheel_angle, double V) {
  if (started_ && !(t > previous_t_s_))
    throw_data(fmt::format("t_s = {} does not increase (previous sample {} s): time must go forward", t,
                           previous_t_s_));
  const RodDemand rod = chain_.rod_demand(wheel_angle, 0.0);
  return step_at_rod(t, wheel_angle, rod.u_m, rod.clamped, V);
}

TransientDutyCycleSample TransientDutyCycle::step_at_rod(double t, double wheel_angle, double u, bool clamped,
                                                         double V) {
  RodDemand rod;
  rod.u_m = u;
  rod.clamped = clamped;
  rod.u_dot_m_per_s = started_ ? (u - previous_u_m_) / (t - previous_t_s_) : 0.0;
  return at_rod(t, wheel_angle, rod, V);
}

TransientDutyCycleSample TransientDutyCycle::at_rod(double t, double wheel_angle, const RodDemand& rod,
                                                    double V) {
  const double dt = started_ ? t - previous_t_s_ : 0.0;
  TransientDutyCycleSample out;
  out.v_m_per_s = V;
  // The hub torques' callback captures one pointer, so that std::function keeps it in place:
  // no allocation per sample (the co-simulation step's guarantee, model.md §12).
  struct Context {
    TransientDutyCycle& self;
    TransientDutyCycleSample& out;
    double dt, V;
  } context{*this, out, dt, V};
  out.sample = chain_.at_rod(
      t, wheel_angle, rod.u_m, rod.u_dot_m_per_s, rod.clamped,
      [c = &context](const AxleState& st, const HubRates& rates, double& M_R, double& M_L) {
        TransientDutyCycle& self = c->self;
        TransientDutyCycleSample& out = c->out;
        const double dt = c->dt, V = c->V;
        // Over a sample each field turns with the hub's secant rate, so that it turns through
        // exactly the hub's change of angle: the rate at the sample's end is not the rate over
        // it where the manoeuvre has a kink (a hold begins, the steering reverses).
        const double rate_R = dt > 0.0 ? (st.gamma_R_rad - self.previous_gamma_R_) / dt : rates.gamma_dot_R;
        const double rate_L = dt > 0.0 ? (st.gamma_L_rad - self.previous_gamma_L_) / dt : rates.gamma_dot_L;
        const auto motion =
            axle_wheel_motions(self.wheels_.vehicle, V, st.gamma_R_rad, st.gamma_L_rad, rate_R, rate_L);
        self.previous_gamma_R_ = st.gamma_R_rad;
        self.previous_gamma_L_ = st.gamma_L_rad;
        out.right = dutycycle::step(self.wheels_.right, self.right_, motion[0], dt);
        out.left = dutycycle::step(self.wheels_.left, self.left_, motion[1], dt);
        M_R = out.right.hub_torque_Nm;
        M_L = out.left.hub_torque_Nm;
      });
  started_ = true;
  previous_t_s_ = t;
  previous_u_m_ = out.sample.u_m;
  return out;
}

std::string transient_duty_cycle_csv_header() {
  std::string header = duty_cycle_csv_header();
  header.pop_back();  // the newline
  return header +
         ",v_m_per_s,M_sh_R_Nm,M_sh_L_Nm,mobilised_R,mobilised_L,sinkage_R_m,sinkage_L_m,M_roll_R_Nm,M_roll_"
         "L_Nm,"
         "M_bu_R_Nm,M_bu_L_Nm\n";
}

std::string transient_duty_cycle_csv_row(const TransientDutyCycleSample& s) {
  std::string row = duty_cycle_csv_row(s.sample);
  row.pop_back();  // the newline
  // 1 µm/s, 1e-6 N·m as the other torques, 1e-9 of the available shear, 1 nm of sinkage (as u_m).
  return row + fmt::format(",{},{},{},{},{},{},{},{},{},{},{}\n", format_fixed(s.v_m_per_s, 6),
                           format_fixed(s.right.shear_Nm, 6), format_fixed(s.left.shear_Nm, 6),
                           format_fixed(s.right.mobilised_fraction, 9),
                           format_fixed(s.left.mobilised_fraction, 9), format_fixed(s.right.sinkage_m, 9),
                           format_fixed(s.left.sinkage_m, 9), format_fixed(s.right.rolling_Nm, 6),
                           format_fixed(s.left.rolling_Nm, 6), format_fixed(s.right.bulldozing_Nm, 6),
                           format_fixed(s.left.bulldozing_Nm, 6));
}

}  // namespace dutycycle

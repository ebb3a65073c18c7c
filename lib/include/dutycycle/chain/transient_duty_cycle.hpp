#pragma once
// The duty-cycle chain with the transient contact (model.md §0, §10): the rod, hubs, actuator
// force and load generator of DutyCycleChain, each hub torque from its wheel's shear-displacement
// field, advanced sample by sample while the tractor drives at V.
#include <string>

#include "dutycycle/chain/duty_cycle.hpp"
#include "dutycycle/terramechanics/transient/transient_contact.hpp"

namespace dutycycle {

/// Both front wheels' models and the vehicle that carries them.
struct TransientWheels {
  TransientModel right, left;
  VehicleGeometry vehicle;
};

struct TransientDutyCycleSample {
  DutyCycleSample sample;
  double v_m_per_s = 0.0;
  TransientOutputs right, left;
};

class TransientDutyCycle {
 public:
  /// Both wheels start at rest on their static patches.
  TransientDutyCycle(const DutyCycleChain& chain, const TransientWheels& wheels);

  /// A sample of a manoeuvre that gives the steering wheel's rate (the analytic and the logged
  /// manoeuvres); the fields advance over the time since the previous sample (none for the first)
  /// at the hubs' secant rates, the sample's rates stay those of the chain.
  TransientDutyCycleSample at(double t_s, double wheel_angle_rad, double wheel_rate_rad_per_s,
                              double v_m_per_s);
  /// A co-simulation sample: the rod's rate by backward difference (as DutyCycleStream).
  /// Error(data) unless t_s exceeds the previous sample's.
  TransientDutyCycleSample step(double t_s, double wheel_angle_rad, double v_m_per_s);
  /// The same for a rod position measured directly (within the end stops); precondition:
  /// follows(t_s). Allocates nothing; throws what the wheels' step throws (model.md §10).
  TransientDutyCycleSample step_at_rod(double t_s, double wheel_angle_rad, double u_m, bool clamped,
                                       double v_m_per_s);
  /// Whether a sample at t_s may follow: time must go forward (any time for the first sample).
  bool follows(double t_s) const { return !started_ || t_s > previous_t_s_; }
  /// Both wheels back at rest on their static patches, unsheared; the next sample is the first.
  /// Allocates nothing.
  void reset();

  /// What the next sample depends on (an FMU's state, model.md §12): both wheels' fields and
  /// the previous sample. save() and restore() copy into storage of the same sizes (a State
  /// saved once from this chain): no allocation after the first.
  struct State {
    TransientState right, left;
    bool started = false;
    double previous_t_s = 0.0, previous_u_m = 0.0, previous_gamma_R = 0.0, previous_gamma_L = 0.0;
  };
  void save(State& s) const;
  void restore(const State& s);

 private:
  TransientDutyCycleSample at_rod(double t_s, double wheel_angle_rad, const RodDemand& rod, double v_m_per_s);

  const DutyCycleChain& chain_;
  const TransientWheels& wheels_;
  TransientState right_, left_;
  TransientState rest_right_, rest_left_;  ///< the states at rest, for reset()
  bool started_ = false;
  double previous_t_s_ = 0.0, previous_u_m_ = 0.0, previous_gamma_R_ = 0.0, previous_gamma_L_ = 0.0;
};

/// duty_cycle_csv_header()'s columns followed by the transient preset's: the speed, each wheel's
/// shear moment and mobilised fraction, sinkage s, rolling-resistance moment and bulldozing moment
/// (model.md §10, §14: M = cos δ·(M_sh + M_roll + M_bu) + M_lift); and a row of them.
std::string transient_duty_cycle_csv_header();
std::string transient_duty_cycle_csv_row(const TransientDutyCycleSample& sample);

}  // namespace dutycycle

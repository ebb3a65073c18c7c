#pragma once
// The chain driven one sample at a time, as a co-simulation sees it (model.md §0, §12): the
// steering-wheel angle arrives with its time, the rod's rate is the backward difference to the
// previous sample (causal; 0 for the first), and the chain is evaluated once per sample.
#include "dutycycle/chain/duty_cycle.hpp"

namespace dutycycle {

class DutyCycleStream {
 public:
  explicit DutyCycleStream(const DutyCycleChain& chain) : chain_(chain) {}

  /// Whether a sample at t_s may follow: time must go forward (any time for the first sample).
  bool follows(double t_s) const { return !started_ || t_s > previous_t_s_; }
  /// The sample at time t_s; t_s must exceed the previous sample's (Error(data) otherwise).
  DutyCycleSample step(double t_s, double wheel_angle_rad);
  /// The same for a rod position measured directly (within the end stops, which the caller
  /// checks: EndStops::reach); `wheel_angle_rad` is the steering-wheel angle reported with it.
  /// Precondition: follows(t_s). Allocates nothing and throws nothing for such input.
  DutyCycleSample step_at_rod(double t_s, double wheel_angle_rad, double u_m, bool clamped);
  /// Forgets the previous sample: the next one starts at rest.
  void reset() { started_ = false; }

  /// What the next sample depends on (an FMU's state, model.md §12): the previous sample.
  struct State {
    bool started = false;
    double previous_t_s = 0.0, previous_u_m = 0.0;
  };
  State state() const { return {started_, previous_t_s_, previous_u_m_}; }
  void restore(const State& s) {
    started_ = s.started;
    previous_t_s_ = s.previous_t_s;
    previous_u_m_ = s.previous_u_m;
  }

 private:
  const DutyCycleChain& chain_;
  bool started_ = false;
  double previous_t_s_ = 0.0, previous_u_m_ = 0.0;
};

}  // namespace dutycycle

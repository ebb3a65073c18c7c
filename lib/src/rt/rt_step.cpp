#include "dutycycle/rt/rt_step.hpp"

#include <cmath>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/rt/rt_status.hpp"

namespace dutycycle {
namespace {

DutyCycleRequest stream_request(DutyCycleRequest request) {
  request.stream = true;
  return request;
}

std::uint32_t status_of(const DutyCycleSample& s) {
  std::uint32_t status = 0;
  if (s.clamped) status |= rt_status::end_stop_clamp;
  if (s.set_point.passive_limited) status |= rt_status::passive_limited;
  if (s.set_point.bench_limited) status |= rt_status::bench_limited;
  if (s.set_point.valve == Valve::B) status |= rt_status::valve_B_active;
  return status;
}

}  // namespace

RtOutput rt_fail_safe_output(std::uint32_t status) {
  RtOutput out;
  out.status = status;
  return out;
}

RtStep::RtStep(const DutyCycleRequest& request)
    : run_(std::make_unique<DutyCycleRun>(stream_request(request))),
      stream_(run_->chain()),
      limits_(run_->chain()) {
  if (run_->transient_wheels()) transient_.emplace(run_->chain(), *run_->transient_wheels());
}

void RtStep::reset() {
  stream_.reset();
  if (transient_) transient_->reset();
  last_ = RtOutput{};
  last_integrated_ = false;
}

void RtStep::save(RtStepState& s) const {
  s.stream = stream_.state();
  if (transient_) transient_->save(s.transient);
  s.last = last_;
  s.last_integrated = last_integrated_;
  s.last_t_s = last_t_s_;
}

bool RtStep::fits(const RtStepState& s) const {
  if (!transient_) return s.transient.right.jx.empty() && s.transient.left.jx.empty();
  const auto cells = [](const TransientModel& m) { return std::size_t(m.nx) * std::size_t(m.ny); };
  const TransientWheels& wheels = *run_->transient_wheels();
  return s.transient.right.jx.size() == cells(wheels.right) &&
         s.transient.left.jx.size() == cells(wheels.left) &&
         s.transient.right.col_capacity.size() == std::size_t(wheels.right.nx) &&
         s.transient.left.col_capacity.size() == std::size_t(wheels.left.nx);
}

void RtStep::restore(const RtStepState& s) {
  stream_.restore(s.stream);
  if (transient_) transient_->restore(s.transient);
  last_ = s.last;
  last_integrated_ = s.last_integrated;
  last_t_s_ = s.last_t_s;
}

SampleVerdict RtStep::check(const RtInput& in) const {
  return check_sample(
      limits_, in.t_s, in.value,
      in.kind == RtInputKind::rod_position_m ? SampleInput::rod_position_m : SampleInput::wheel_angle_deg,
      in.v_m_per_s);
}

RtOutput RtStep::step(const RtInput& in) {
  const DutyCycleChain& chain = run_->chain();
  const bool rod_input = in.kind == RtInputKind::rod_position_m;
  // model.md §12: a value that is not a number, or out of range, is never integrated.
  refusal_ = check(in);
  if (!refusal_.ok()) return rt_fail_safe_output(rt_status::input_error | rt_status::not_integrated);
  if (!(transient_ ? transient_->follows(in.t_s) : stream_.follows(in.t_s))) {
    // stale, duplicate or out of order: the last outputs hold
    RtOutput held = last_;
    held.status |= rt_status::not_integrated;
    return held;
  }
  // The speed: the static presets (paper, extended) do not depend on it (model.md §12); the
  // transient preset (model.md §10) drives at in.v_m_per_s, except a locked wheel, which cannot.
  if (transient_ && in.v_m_per_s != 0.0 && run_->transient_wheels()->right.wheel == WheelFreedom::locked) {
    refusal_ = {"v_m_per_s", in.v_m_per_s, 0.0,
                0.0,         "m/s",        "a locked wheel cannot drive: it only steers standing"};
    return rt_fail_safe_output(rt_status::input_error | rt_status::not_integrated);
  }
  DutyCycleSample s;
  double u = 0.0;
  if (rod_input) {
    bool beyond = false;  // reach() passed: at most a rounding hair past a stop, which is the stop
    u = chain.axle().end_stops().clamp(in.value, beyond);
  }
  // A long gap (the DAQ paused) restarts the transient wheels at rest, as the watchdog does:
  // the field cannot be advanced over it within a real-time step (its sub-steps grow with the
  // distance the soil moves, model.md §10).
  if (transient_ && last_integrated_ && in.t_s - last_t_s_ > RtInputLimits::transient_gap_s) reset();
  if (transient_) {
    // The transient step refuses a sample that moves the soil beyond its sub-step bound (a
    // long gap at speed): an input error, after which the wheels start again at rest. Only
    // that path throws (and so allocates).
    try {
      s = rod_input
              ? transient_
                    ->step_at_rod(in.t_s, chain.steering_unit().wheel_angle_rad(u), u, false, in.v_m_per_s)
                    .sample
              : transient_->step(in.t_s, units::deg_to_rad(in.value), in.v_m_per_s).sample;
    } catch (const Error&) {
      reset();
      refusal_ = {"v_m_per_s",
                  in.v_m_per_s,
                  std::nan(""),
                  std::nan(""),
                  "m/s",
                  "since the last sample the soil would move beyond the transient step's sub-step bound; "
                  "the wheels restart at rest"};
      return rt_fail_safe_output(rt_status::input_error | rt_status::not_integrated);
    }
  } else if (rod_input) {
    s = stream_.step_at_rod(in.t_s, chain.steering_unit().wheel_angle_rad(u), u, false);
  } else {
    s = stream_.step(in.t_s, units::deg_to_rad(in.value));
  }
  RtOutput out;
  out.t_s = s.t_s;
  out.wheel_angle_deg = s.wheel_angle_deg;
  out.u_m = s.u_m;
  out.gamma_R_deg = s.gamma_R_deg;
  out.gamma_L_deg = s.gamma_L_deg;
  out.force_N = s.force_N;
  const double p_bar = units::Pa_to_bar(s.set_point.delta_p_Pa);
  out.p_A_bar = s.set_point.valve == Valve::A ? p_bar : 0.0;
  out.p_B_bar = s.set_point.valve == Valve::B ? p_bar : 0.0;
  out.valve = s.set_point.valve;
  out.v_m_per_s = in.v_m_per_s;
  out.status = status_of(s);
  last_ = out;
  last_integrated_ = true;
  last_t_s_ = in.t_s;
  return out;
}

}  // namespace dutycycle

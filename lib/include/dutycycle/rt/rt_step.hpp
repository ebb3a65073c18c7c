#pragma once
// The co-simulation step (model.md §12): the chain advanced by one measured sample, as the
// bench's DAQ sends it every scan. Built once from the catalogs and options (allocates, reads
// files, may throw); then step() allocates nothing, performs no I/O, throws nothing for any
// input (NaN, infinity, out of range are flagged, never thrown) and is deterministic: the same
// sequence of inputs gives the same bits.
#include <cstdint>
#include <memory>
#include <optional>

#include "dutycycle/chain/duty_cycle_stream.hpp"
#include "dutycycle/chain/sample_check.hpp"
#include "dutycycle/chain/transient_duty_cycle.hpp"
#include "dutycycle/usecases/duty_cycle_run.hpp"

namespace dutycycle {

/// What the measured input is (the C API's input_kind, the request datagram's flag bit 0).
enum class RtInputKind : std::int32_t { wheel_angle_deg = 0, rod_position_m = 1 };

struct RtInput {
  double t_s = 0.0;    ///< the DAQ's time of the sample; must increase from sample to sample
  double value = 0.0;  ///< steering-wheel angle in deg, or rod position in m (per `kind`)
  RtInputKind kind = RtInputKind::wheel_angle_deg;
  double v_m_per_s = 0.0;  ///< vehicle speed (signed); the static presets do not use it
};

struct RtOutput {
  double t_s = 0.0;
  double wheel_angle_deg = 0.0;
  double u_m = 0.0;
  double gamma_R_deg = 0.0, gamma_L_deg = 0.0;
  double force_N = 0.0;  ///< actuator force toward +u (model.md §4)
  double p_A_bar = 0.0;  ///< set-point of valve A; 0 unless A is active
  double p_B_bar = 0.0;  ///< set-point of valve B; 0 unless B is active
  Valve valve = Valve::none;
  double v_m_per_s = 0.0;    ///< the speed the sample came with
  std::uint32_t status = 0;  ///< rt_status bits
};

/// The step's own limit; the ranges of a sample are chain/sample_check.hpp's, shared with the
/// server and dutycycle-gen --stream.
struct RtInputLimits {
  /// The transient preset (model.md §10): a sample more than this after the last integrated one
  /// restarts both wheels at rest (100 samples at 1 kHz; the server's watchdog trips at 50 ms).
  static constexpr double transient_gap_s = 0.1;
};

/// Everything the next step depends on (an FMU's state, model.md §12): the previous sample of
/// the stream or of the transient chain (with both wheels' fields), and the last outputs.
struct RtStepState {
  DutyCycleStream::State stream;
  TransientDutyCycle::State transient;  ///< empty fields for the static presets
  RtOutput last;
  bool last_integrated = false;
  double last_t_s = 0.0;
};

class RtStep {
 public:
  /// Reads and checks the catalogs and the contact as dutycycle-gen --stream does (Error with
  /// its exit code otherwise); `request.stream` is implied.
  explicit RtStep(const DutyCycleRequest& request);
  RtStep(const RtStep&) = delete;
  RtStep& operator=(const RtStep&) = delete;

  /// Whether the input is numbers within the ranges of model.md §12 (else: an input error):
  /// check_sample's verdict on it.
  SampleVerdict check(const RtInput& input) const;
  bool accepts(const RtInput& input) const { return check(input).ok(); }
  /// Advances by one sample. The rod's rate is the backward difference to the last integrated
  /// sample (0 for the first after construction or reset), as in dutycycle-gen --stream.
  RtOutput step(const RtInput& input);
  /// Forgets the previous sample: the next one starts at rest (u̇ = 0, both set-points 0).
  void reset();

  /// Copies the state into `s`; once `s` holds a state of this step (same preset, same grid),
  /// again without allocating.
  void save(RtStepState& s) const;
  /// Whether `s` is a state of a step like this one (the same preset and grids).
  bool fits(const RtStepState& s) const;
  /// Continues from `s` (precondition: fits(s)); allocates nothing.
  void restore(const RtStepState& s);

  /// Why the last step() flagged an input error (ok() if it did not).
  const SampleVerdict& refusal() const { return refusal_; }
  /// The outputs of the last integrated sample (all 0 before the first).
  const RtOutput& last() const { return last_; }
  const DutyCycleRun& run() const { return *run_; }

 private:
  std::unique_ptr<DutyCycleRun> run_;
  DutyCycleStream stream_;
  std::optional<TransientDutyCycle> transient_;  ///< the transient preset's chain (model.md §10)
  SampleLimits limits_;
  SampleVerdict refusal_;
  RtOutput last_;
  bool last_integrated_ = false;
  double last_t_s_ = 0.0;
};

/// The fail-safe outputs (everything 0, both set-points 0 bar) with `status`.
RtOutput rt_fail_safe_output(std::uint32_t status);

}  // namespace dutycycle

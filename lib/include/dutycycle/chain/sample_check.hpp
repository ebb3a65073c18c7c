#pragma once
// One check of a co-simulation sample (model.md §12), the same wherever a sample comes in: the
// C library's step, the UDP server, dutycycle-gen --stream (and the FMU on the C library). A
// sample is accepted or refused the same way at every door; a refusal names the field, the
// value and the range. No allocation: the step uses it on every call.
#include <cstddef>

#include "dutycycle/chain/duty_cycle.hpp"

namespace dutycycle {

/// What a sample's input is: the steering-wheel angle in deg, or the rod position in m.
enum class SampleInput { wheel_angle_deg, rod_position_m };

/// Why a sample is refused; `field` is null for an accepted one. Static strings only.
struct SampleVerdict {
  const char* field = nullptr;  ///< "t_s", "wheel_angle_deg", "u_m", "v_m_per_s"
  double value = 0.0;
  double min = 0.0, max = 0.0;  ///< the accepted range
  const char* unit = "";
  const char* note = "";  ///< what the range is
  bool ok() const { return field == nullptr; }
};

struct SampleLimits {
  /// Beyond the steering unit's travel to an end stop the rod rests on the stop (flagged): a
  /// hydrostatic steering unit slips at the stop, so the wheel can turn on. More than one whole
  /// lock-to-lock travel beyond a stop is no steering wheel's reading but a sensor fault or a
  /// unit error (deg for rad, a wrong gain): refused. The margin, in lock-to-lock travels:
  static constexpr double wheel_margin_travels = 1.0;
  /// |t_s| up to 1e10 s holds a LabVIEW time stamp in seconds since 1904 (3.9e9 s in 2025).
  static constexpr double time_s = 1e10;

  /// The chain's limits: its locks' wheel angles and its end stops.
  explicit SampleLimits(const DutyCycleChain& chain);

  double wheel_min_deg = 0.0, wheel_max_deg = 0.0;  ///< the locks' wheel angles, margin included
  double u_min_m = 0.0, u_max_m = 0.0;              ///< the end stops
  const DutyCycleChain* chain = nullptr;
};

/// The verdict on one sample. The speed's range is the manoeuvres' (max_vehicle_speed_m_per_s).
SampleVerdict check_sample(const SampleLimits& limits, double t_s, double value, SampleInput input,
                           double v_m_per_s);

/// "field = value: expected within [min, max] unit (note)" into `buffer` (snprintf only: no
/// allocation); returns `buffer`.
const char* format_verdict(const SampleVerdict& verdict, char* buffer, std::size_t size);

}  // namespace dutycycle

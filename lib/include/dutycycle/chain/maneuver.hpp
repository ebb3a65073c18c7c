#pragma once
// Steering manoeuvres: the steering-wheel angle θw(t) and its rate, sampled at the output rate.
#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <string>

#include "dutycycle/chain/maneuver_log.hpp"

namespace dutycycle {

struct ManeuverSample {
  double t_s = 0.0;
  double wheel_angle_rad = 0.0;
  double wheel_rate_rad_per_s = 0.0;
  double v_m_per_s = 0.0;  ///< the tractor's speed (model.md §10; only the transient preset uses it)
};

/// A sequence of samples at a fixed rate; next() returns false after the last one.
class Maneuver {
 public:
  virtual ~Maneuver() = default;
  virtual bool next(ManeuverSample& sample) = 0;
};

/// The steering-wheel angles of the end stops: the left lock (< 0) and the right lock (> 0); not
/// symmetric for every axle (model.md §13).
struct WheelLocks {
  double left_rad = 0.0, right_rad = 0.0;
};

/// Lock to lock at a constant wheel rate: from the left lock to the right one (or the reverse
/// when `start_positive`), and back again with `return_trip`. The rate is adjusted (by less than
/// half a sample over the sweep) so that the sweep lasts a whole number of sample periods: the
/// end stops and the turning point fall on samples.
std::unique_ptr<Maneuver> lock_to_lock(const WheelLocks& locks, double rate_rad_per_s, bool return_trip,
                                       bool start_positive, double sample_rate_hz);
/// The same between ±θ_lock.
std::unique_ptr<Maneuver> lock_to_lock(double lock_angle_rad, double rate_rad_per_s, bool return_trip,
                                       bool start_positive, double sample_rate_hz);
/// θw = A·sin(2π f t) for `cycles` periods.
std::unique_ptr<Maneuver> sine(double amplitude_rad, double frequency_hz, double cycles,
                               double sample_rate_hz);
/// From 0 to the target at a constant rate (adjusted like lock_to_lock's so the ramp ends on a
/// sample), then hold for hold_s.
std::unique_ptr<Maneuver> ramp_hold(double target_rad, double rate_rad_per_s, double hold_s,
                                    double sample_rate_hz);
/// Drive through a headland turn: from straight ahead to a lock at a constant rate, hold for
/// hold_s, and back to straight ahead at the same rate (each ramp adjusted like lock_to_lock's so
/// that it ends on a sample). `lock_angle_rad` is signed: > 0 the right lock (the +u end stop),
/// < 0 the left one; a left turn to −θ is the right turn to θ negated, sample by sample.
std::unique_ptr<Maneuver> headland(double lock_angle_rad, double rate_rad_per_s, double hold_s,
                                   double sample_rate_hz);
/// The unit of a log's t_s column: unconfirmed (seconds, unless it looks like milliseconds),
/// seconds (confirmed) or milliseconds (converted).
enum class LogTimeUnit { unconfirmed, seconds, milliseconds };

/// How a file manoeuvre's log is read, and what its first pass found.
struct LogReading {
  LogTimeUnit time_unit = LogTimeUnit::unconfirmed;
  /// Called for every row in the first pass, before a sample is made (a preset that stands
  /// still refuses a speed there); `where` names the row.
  std::function<void(const ManeuverLogRow& row, const std::string& where)> check_row;
};

/// A logged CSV with columns t_s, wheel_angle_deg (strictly increasing time) and optionally
/// v_m_per_s, linearly interpolated onto the output rate from its first sample to its last; the
/// rate is the slope of the segment a sample falls in; without a v_m_per_s column the speed is
/// `speed_m_per_s`. The log is read and checked whole first (every row, the number of samples it
/// makes, a t_s that looks like milliseconds), then again row by row from the start: `in` must
/// be seekable (a file, or a log read into memory). Only two input rows are held.
std::unique_ptr<Maneuver> from_log(std::istream& in, const std::string& source, double sample_rate_hz,
                                   double speed_m_per_s = 0.0, const LogReading& reading = {});

/// The most samples a manoeuvre may make: 28 hours at 1 kHz; anything longer is a typo.
inline constexpr double max_maneuver_samples = 1e8;

/// A manoeuvre as a duty cycle asks for it; angles and rates at the steering wheel.
struct ManeuverSpec {
  std::string kind = "lock-to-lock";    ///< lock-to-lock, sine, ramp-hold, headland or file
  bool return_trip = false;             ///< lock-to-lock: back to the first stop
  bool from_right = false;              ///< lock-to-lock: start at the +u stop
  bool to_left = false;                 ///< headland: turn to the left (−u) stop, not the right
  double wheel_rate_deg_per_s = 180.0;  ///< lock-to-lock, ramp-hold
  double amplitude_deg = 360.0;         ///< sine
  double frequency_hz = 0.25;           ///< sine
  double cycles = 2.0;                  ///< sine
  double target_deg = 360.0;            ///< ramp-hold
  double hold_s = 2.0;                  ///< ramp-hold, headland
  /// The tractor's speed, m/s, signed (model.md §10): every analytic manoeuvre drives at it; a
  /// file manoeuvre takes its log's v_m_per_s column instead where it has one (not both).
  std::optional<double> speed_m_per_s;
  LogTimeUnit time_unit = LogTimeUnit::unconfirmed;  ///< file: the log's t_s unit
};

/// The manoeuvre of a spec, sampled at `sample_rate_hz`; `locks` are the steering-wheel angles
/// of the end stops. A `file` manoeuvre reads its log from `log` (named `log_name`);
/// ParameterError(speed_m_per_s) when the spec gives a speed and the log a v_m_per_s column.
/// `check_row` as in LogReading. A file manoeuvre's log format is then log_dialect(maneuver).
std::unique_ptr<Maneuver> make_maneuver(
    const ManeuverSpec& spec, const WheelLocks& locks, double sample_rate_hz, std::istream& log,
    const std::string& log_name,
    const std::function<void(const ManeuverLogRow&, const std::string&)>& check_row = {});

/// The delimiter of a file manoeuvre's log (comma for every other manoeuvre).
CsvDialect log_dialect(const Maneuver& maneuver);

}  // namespace dutycycle

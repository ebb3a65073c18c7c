#include "dutycycle/chain/maneuver.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "dutycycle/chain/maneuver_log.hpp"
#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"

namespace dutycycle {
namespace {

/// A manoeuvre given in closed form θw(t), θ̇w(t) on [0, duration], sampled at k/rate.
class AnalyticManeuver : public Maneuver {
 public:
  using Angle = std::function<void(double t, double& angle, double& rate)>;
  AnalyticManeuver(double duration_s, double sample_rate_hz, Angle angle)
      : rate_hz_(sample_rate_hz), angle_(std::move(angle)) {
    // 10^8 samples is 28 hours at 1 kHz: anything longer is a typo, not a bench run.
    const double samples = std::floor(duration_s * sample_rate_hz + 1e-9) + 1;
    if (!(samples <= max_maneuver_samples))
      throw_parameter("maneuver",
                      fmt::format("the manoeuvre lasts {} s: {} samples at {} Hz (at most 1e8; shorten it)",
                                  duration_s, samples, sample_rate_hz));
    samples_ = static_cast<long long>(samples);
  }
  bool next(ManeuverSample& s) override {
    if (index_ >= samples_) return false;
    s.t_s = static_cast<double>(index_) / rate_hz_;  // k/rate, never accumulated: no drift
    angle_(s.t_s, s.wheel_angle_rad, s.wheel_rate_rad_per_s);
    ++index_;
    return true;
  }

 private:
  long long samples_ = 0, index_ = 0;
  double rate_hz_;
  Angle angle_;
};

void require_resolved(double segment_s, double sample_rate_hz, const char* what) {
  // Ten samples per segment at least: fewer cannot show the shape of the manoeuvre.
  if (segment_s * sample_rate_hz < 10)
    throw_parameter("sample_rate_hz",
                    fmt::format("{} Hz cannot resolve the {} of {} s (needs at least 10 samples: raise the "
                                "sample rate or lower the wheel rate)",
                                sample_rate_hz, what, segment_s));
}

/// The sweep time rounded to whole sample periods, so that its ends fall on samples: the end
/// stops and the turning point are sampled exactly (the rate changes by less than half a
/// sample over the sweep).
double whole_periods(double duration_s, double sample_rate_hz) {
  return std::max(1.0, std::round(duration_s * sample_rate_hz)) / sample_rate_hz;
}

}  // namespace

std::unique_ptr<Maneuver> lock_to_lock(const WheelLocks& locks, double rate, bool return_trip,
                                       bool start_positive, double sample_rate_hz) {
  const double span = locks.right_rad - locks.left_rad;  // 2·θ_lock exactly when symmetric
  require_resolved(span / rate, sample_rate_hz, "lock-to-lock sweep");
  const double sweep_s = whole_periods(span / rate, sample_rate_hz);
  rate = span / sweep_s;
  const double from = start_positive ? locks.right_rad : locks.left_rad,
               to = start_positive ? locks.left_rad : locks.right_rad,
               direction = start_positive ? -1.0 : 1.0;
  const double duration = return_trip ? 2.0 * sweep_s : sweep_s;
  return std::make_unique<AnalyticManeuver>(duration, sample_rate_hz, [=](double t, double& a, double& w) {
    if (t < sweep_s) {
      a = from + direction * rate * t;
      w = direction * rate;
    } else if (std::abs(t - sweep_s) * sample_rate_hz < 1e-6) {
      a = to;  // on the far stop: at rest for an instant (the turning point, or the end)
      w = 0.0;
    } else {
      a = to - direction * rate * (t - sweep_s);
      w = -direction * rate;
    }
  });
}

std::unique_ptr<Maneuver> lock_to_lock(double lock, double rate, bool return_trip, bool start_positive,
                                       double sample_rate_hz) {
  return lock_to_lock(WheelLocks{-lock, lock}, rate, return_trip, start_positive, sample_rate_hz);
}

std::unique_ptr<Maneuver> sine(double amplitude, double frequency, double cycles, double sample_rate_hz) {
  // Twenty samples per period at least.
  if (sample_rate_hz < 20.0 * frequency)
    throw_parameter("sample_rate_hz",
                    fmt::format("{} Hz cannot resolve a sine of {} Hz (needs at least 20 samples per period: "
                                "a sample rate >= {} Hz)",
                                sample_rate_hz, frequency, 20.0 * frequency));
  const double omega = 2.0 * std::numbers::pi * frequency;
  return std::make_unique<AnalyticManeuver>(cycles / frequency, sample_rate_hz,
                                            [=](double t, double& a, double& w) {
                                              a = amplitude * std::sin(omega * t);
                                              w = amplitude * omega * std::cos(omega * t);
                                            });
}

std::unique_ptr<Maneuver> ramp_hold(double target, double rate, double hold_s, double sample_rate_hz) {
  if (target == 0.0)  // no ramp: a hold at straight ahead
    return std::make_unique<AnalyticManeuver>(hold_s, sample_rate_hz,
                                              [](double, double& a, double& w) { a = w = 0.0; });
  require_resolved(std::abs(target) / rate, sample_rate_hz, "ramp");
  const double ramp_s = whole_periods(std::abs(target) / rate, sample_rate_hz);
  rate = std::abs(target) / ramp_s;
  const double direction = target >= 0 ? 1.0 : -1.0;
  return std::make_unique<AnalyticManeuver>(ramp_s + hold_s, sample_rate_hz,
                                            [=](double t, double& a, double& w) {
                                              if (t < ramp_s && (ramp_s - t) * sample_rate_hz > 1e-6) {
                                                a = direction * rate * t;
                                                w = direction * rate;
                                              } else {
                                                a = target;
                                                w = 0.0;
                                              }
                                            });
}

std::unique_ptr<Maneuver> headland(double lock, double rate, double hold_s, double sample_rate_hz) {
  require_resolved(std::abs(lock) / rate, sample_rate_hz, "headland ramp");
  const double ramp_s = whole_periods(std::abs(lock) / rate, sample_rate_hz);
  rate = lock / ramp_s;  // signed: negative toward the left lock, so every sample is the mirror's
  return std::make_unique<AnalyticManeuver>(
      2.0 * ramp_s + hold_s, sample_rate_hz, [=](double t, double& a, double& w) {
        const auto at = [&](double edge) { return std::abs(t - edge) * sample_rate_hz < 1e-6; };
        if (t < ramp_s && !at(ramp_s)) {  // into the turn
          a = rate * t;
          w = rate;
        } else if (t < ramp_s + hold_s || at(ramp_s + hold_s)) {
          a = lock;  // on the stop: held
          w = 0.0;
        } else {  // out of it
          a = lock - rate * (t - ramp_s - hold_s);
          w = -rate;
        }
      });
}

namespace {

/// A manoeuvre at a constant speed: the analytic ones drive at the spec's.
class AtSpeed : public Maneuver {
 public:
  AtSpeed(std::unique_ptr<Maneuver> maneuver, double speed) : maneuver_(std::move(maneuver)), speed_(speed) {}
  bool next(ManeuverSample& s) override {
    if (!maneuver_->next(s)) return false;
    s.v_m_per_s = speed_;
    return true;
  }

 private:
  std::unique_ptr<Maneuver> maneuver_;
  double speed_;
};

/// What the first pass over a log found.
struct LogSpan {
  double first_t = 0, last_t = 0;
  long long rows = 0;
  bool whole_steps = true;  ///< every t_s a whole number: steps of 1 or more
};

/// Linear interpolation of a logged (t, θw[, V]) series onto k/rate: checked whole first, then
/// read again from the start, streaming.
class LoggedManeuver : public Maneuver {
 public:
  LoggedManeuver(std::istream& in, std::string source, double rate_hz, double speed,
                 const LogReading& reading)
      : in_(in),
        source_(std::move(source)),
        rate_hz_(rate_hz),
        speed_(speed),
        scale_(reading.time_unit == LogTimeUnit::milliseconds ? 1e-3 : 1.0) {
    const LogSpan span = check_whole(reading);
    const double seconds = (span.last_t - span.first_t) * scale_;
    const double samples = std::floor(seconds * rate_hz_ + 1e-9) + 1;
    // Looks like milliseconds: whole-number steps over what would be 1000 s or more (a million
    // samples at 1 kHz); a bench logs in seconds with fractions (1 kHz: steps of 0.001).
    if (reading.time_unit == LogTimeUnit::unconfirmed && span.whole_steps && seconds >= 1000)
      throw_data(fmt::format(
          "{}: t_s looks like milliseconds: every step is a whole number and the log spans {} s ({} to {}), "
          "{} samples at {} Hz; give --time-unit ms to read t_s in milliseconds, or --time-unit s to "
          "confirm seconds",
          source_, seconds, span.first_t, span.last_t, samples, rate_hz_));
    if (!(samples <= max_maneuver_samples))
      throw_data(fmt::format(
          "{}: the log spans {} s (t_s {} to {}): {} samples at {} Hz, more than {:.0f} (shorten it or lower "
          "--sample-rate-hz)",
          source_, seconds, span.first_t * scale_, span.last_t * scale_, samples, rate_hz_,
          max_maneuver_samples));
    samples_ = static_cast<long long>(samples);
    // The second pass, from the start: every row was checked already.
    in_.clear();
    in_.seekg(0);
    if (!in_) throw Error(ExitCode::software, fmt::format("{}: cannot read the log a second time", source_));
    log_.emplace(in_, source_);
    next_row(p1_);
    p0_ = p1_;
    first_t_ = p1_.t_s;
    next_row(p1_);
  }

  bool next(ManeuverSample& s) override {
    // Ends past the last row, as the interpolation sees it; samples_ (counted in the first pass,
    // within a rounding of it) only bounds what a damaged second pass could make.
    if (index_ > samples_) return false;
    const double t = first_t_ + static_cast<double>(index_) / rate_hz_;
    while (t > p1_.t_s) {  // advance to the segment [t0, t1] holding t
      p0_ = p1_;
      if (!next_row(p1_)) return false;  // past the last sample
    }
    // The rate is the slope of the segment a sample falls in.
    const double slope = (p1_.wheel_angle_deg - p0_.wheel_angle_deg) / (p1_.t_s - p0_.t_s);
    s.t_s = t - first_t_;
    s.wheel_angle_rad = units::deg_to_rad(p0_.wheel_angle_deg + slope * (t - p0_.t_s));
    s.wheel_rate_rad_per_s = units::deg_to_rad(slope);
    const double share = (t - p0_.t_s) / (p1_.t_s - p0_.t_s);
    s.v_m_per_s = log_->has_speed() ? p0_.v_m_per_s + share * (p1_.v_m_per_s - p0_.v_m_per_s) : speed_;
    ++index_;
    return true;
  }

  bool has_speed() const { return log_->has_speed(); }
  CsvDialect dialect() const { return log_->dialect(); }

 private:
  /// The first pass: every row parsed and checked, the span and its steps measured.
  LogSpan check_whole(const LogReading& reading) {
    ManeuverLogReader log(in_, source_);
    LogSpan span;
    ManeuverLogRow row;
    while (log.next(row)) {
      if (reading.check_row) reading.check_row(row, log.where());
      if (span.rows == 0) span.first_t = row.t_s;
      span.last_t = row.t_s;
      span.whole_steps = span.whole_steps && row.t_s == std::floor(row.t_s);
      ++span.rows;
    }
    if (span.rows == 0) throw_data(fmt::format("{}: no samples after the header", log.where()));
    if (span.rows == 1)
      throw_data(fmt::format("{}: one sample is not a manoeuvre (need at least two)", log.where()));
    return span;
  }

  bool next_row(ManeuverLogRow& row) {
    if (!log_->next(row)) return false;
    row.t_s *= scale_;
    return true;
  }

  std::istream& in_;
  std::string source_;
  std::optional<ManeuverLogReader> log_;
  double rate_hz_, speed_, scale_;
  ManeuverLogRow p0_, p1_;
  double first_t_ = 0;
  long long index_ = 0, samples_ = 0;
};

}  // namespace

std::unique_ptr<Maneuver> from_log(std::istream& in, const std::string& source, double sample_rate_hz,
                                   double speed_m_per_s, const LogReading& reading) {
  return std::make_unique<LoggedManeuver>(in, source, sample_rate_hz, speed_m_per_s, reading);
}

CsvDialect log_dialect(const Maneuver& maneuver) {
  const auto* logged = dynamic_cast<const LoggedManeuver*>(&maneuver);
  return logged ? logged->dialect() : CsvDialect::comma;
}

std::unique_ptr<Maneuver> make_maneuver(
    const ManeuverSpec& spec, const WheelLocks& locks, double sample_rate_hz, std::istream& log,
    const std::string& log_name,
    const std::function<void(const ManeuverLogRow&, const std::string&)>& check_row) {
  const double rate = units::deg_to_rad(spec.wheel_rate_deg_per_s);
  const double speed = spec.speed_m_per_s.value_or(0.0);
  if (!(std::abs(speed) <= max_vehicle_speed_m_per_s))
    throw_parameter("speed_m_per_s", fmt::format("{}: expected a tractor speed within +-{} m/s", speed,
                                                 max_vehicle_speed_m_per_s));
  if (spec.kind == "file") {
    auto logged = std::make_unique<LoggedManeuver>(log, log_name, sample_rate_hz, speed,
                                                   LogReading{spec.time_unit, check_row});
    if (spec.speed_m_per_s && logged->has_speed())
      throw_parameter("speed_m_per_s",
                      fmt::format("{} has a v_m_per_s column: give the speed either there or as a parameter, "
                                  "not both",
                                  log_name));
    return logged;
  }
  std::unique_ptr<Maneuver> m;
  if (spec.kind == "lock-to-lock")
    m = lock_to_lock(locks, rate, spec.return_trip, spec.from_right, sample_rate_hz);
  else if (spec.kind == "sine")
    m = sine(units::deg_to_rad(spec.amplitude_deg), spec.frequency_hz, spec.cycles, sample_rate_hz);
  else if (spec.kind == "ramp-hold")
    m = ramp_hold(units::deg_to_rad(spec.target_deg), rate, spec.hold_s, sample_rate_hz);
  else if (spec.kind == "headland")
    m = headland(spec.to_left ? locks.left_rad : locks.right_rad, rate, spec.hold_s, sample_rate_hz);
  else
    throw_parameter(
        "maneuver",
        fmt::format("unknown manoeuvre \"{}\" (expected lock-to-lock, sine, ramp-hold, headland or file)",
                    spec.kind));
  return std::make_unique<AtSpeed>(std::move(m), speed);
}

}  // namespace dutycycle

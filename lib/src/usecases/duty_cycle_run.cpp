#include "dutycycle/usecases/duty_cycle_run.hpp"

#include <fmt/format.h>

#include "dutycycle/chain/duty_cycle_stream.hpp"
#include "dutycycle/chain/maneuver_log.hpp"
#include "dutycycle/chain/sample_check.hpp"
#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/core/version.hpp"
#include "dutycycle/io/catalog_path.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/io/provenance.hpp"
#include "dutycycle/kinematics/steering_axles.hpp"

namespace dutycycle {
namespace {

using oj = nlohmann::ordered_json;

/// The transient preset's wheels (model.md §10) on the contact of `c`: K_s from the soil's catalog,
/// wheelbase and track from the tractor's, which are optional there and needed here.
TransientWheels transient_wheels(const ContactCase& c, const TransientRequest& t, double omega_eps,
                                 const std::string& soil_source) {
  if (!c.soil.shear_deformation_modulus_m)
    throw_data(
        fmt::format("{}: /shear_deformation_modulus_m: missing; the transient preset needs the soil's "
                    "shear-deformation modulus K_s (share/doc/model.md section 10)",
                    soil_source));
  for (const auto& [key, value] :
       {std::pair{"wheelbase_m", c.tractor.wheelbase_m}, std::pair{"front_track_m", c.tractor.front_track_m}})
    if (!value)
      throw_data(
          fmt::format("{}: /{}: missing; the transient preset needs the tractor's wheelbase and front "
                      "track (share/doc/model.md section 10)",
                      c.tractor_source, key));
  if (c.tyre_pressures)
    throw_parameter("tyre",
                    "the transient preset models the rigid wheel (share/doc/model.md section 10 leaves "
                    "tyre deflection out); the flexible tyre is a static preset's option");
  TransientOptions o;
  o.wheel = c.torque_options.wheel;
  o.shear_deformation_modulus_m = *c.soil.shear_deformation_modulus_m;
  o.grid = t.grid;
  o.omega_eps_rad_per_s = omega_eps;
  return {make_transient_model(c.soil, c.tractor, c.contact, WheelSide::right, o, c.tractor_source),
          make_transient_model(c.soil, c.tractor, c.contact, WheelSide::left, o, c.tractor_source),
          {*c.tractor.wheelbase_m, *c.tractor.front_track_m}};
}

/// The contact from soil-sinkage's document, or solved here by the same code soil-sinkage runs;
/// for the transient preset also its wheels.
ContactReport contact_of(const DutyCycleRequest& r, const JsonDocument& tractor_document,
                         std::optional<TransientWheels>& transient) {
  if (r.transient && r.contact)
    throw_parameter("model",
                    "the transient preset solves its own contact from the soil's catalog (its K_s is not in "
                    "soil-sinkage's document): give the soil instead");
  if (r.transient && r.contact_options.preset != ModelPreset::extended)
    throw_parameter("model", "the transient preset takes the extended preset's contact (internal)");
  if (!r.contact) {
    const JsonDocument soil_document = read_json_document(resolve_catalog(r.soil, "soils"));
    ContactCase c = solve_contact_case(soil_document, tractor_document, r.contact_options);
    if (r.transient)
      transient =
          transient_wheels(c, *r.transient, units::deg_to_rad(r.omega_eps_deg_per_s), soil_document.source);
    return {std::move(c.report), c.terms};
  }
  ContactReport report = read_contact_report(r.contact->text, r.contact->source);
  require_contact_of_tractor(report, tractor_document, r.contact->source);
  return report;
}

/// The transient preset's hub torque (model.md §10), in place of the static contact's formula.
constexpr const char* transient_hub_torque =
    "M = cos(delta) * (M_sh + M_roll + M_bu) + M_lift, M_sh about the kingpin's ground point from each "
    "wheel's "
    "shear-displacement field (model.md section 10)";

}  // namespace

void DutyCycleRun::check_speed(double v_m_per_s, const std::function<std::string()>& where) const {
  if (v_m_per_s == 0.0 || (transient_ && transient_->right.wheel == WheelFreedom::rolling)) return;
  if (!transient_)
    throw_parameter("model",
                    fmt::format("{}: v_m_per_s = {}: the paper and extended presets stand the tractor "
                                "still; the transient preset drives (model.md section 10)",
                                where(), v_m_per_s));
  if (transient_->right.wheel == WheelFreedom::locked)
    throw_parameter("wheel", fmt::format("{}: v_m_per_s = {}: a locked wheel cannot drive (it only steers "
                                         "standing, model.md section 10)",
                                         where(), v_m_per_s));
}

DutyCycleRun::DutyCycleRun(const DutyCycleRequest& r)
    : request_(r),
      tractor_document_(read_json_document(resolve_catalog(r.tractor, "tractors"))),
      bench_document_(read_json_document(resolve_catalog(r.bench, "bench"))),
      tractor_(tractor_from_catalog(tractor_document_)),
      bench_(bench_from_catalog(bench_document_)),
      axle_(make_steering_axle(tractor_, bench_, tractor_document_.source)),
      unit_(bench_, *axle_),
      contact_(contact_of(r, tractor_document_, transient_)),
      chain_(*axle_, unit_, bench_, contact_.terms, units::deg_to_rad(r.omega_eps_deg_per_s)) {
  const oj& upstream = contact_.document["provenance"];
  Provenance provenance = downstream_provenance("dutycycle-gen", upstream);
  provenance.inputs.push_back({"bench", bench_.id, bench_document_.sha256, bench_document_.path});
  provenance.parameters = {
      {"contact", upstream["parameters"]},
      {"hub_torque", transient_ ? oj(transient_hub_torque) : contact_.document["model"]["hub_torque"]},
      {"maneuver", maneuver_parameters()},
      {"sample_rate_hz", r.stream ? oj(nullptr) : oj(r.sample_rate_hz)},
      {"omega_eps_deg_per_s", r.omega_eps_deg_per_s}};
  // The transient preset (model.md §10) on the extended contact; the static presets add nothing.
  if (transient_) {
    const TransientModel& m = transient_->right;
    provenance.parameters["transient"] = {{"model", "transient"},
                                          {"wheel", to_string(m.wheel)},
                                          {"shear_deformation_modulus_m", m.shear_modulus_m},
                                          {"grid", fmt::format("{}x{}", m.nx, m.ny)},
                                          {"wheelbase_m", transient_->vehicle.wheelbase_m},
                                          {"front_track_m", transient_->vehicle.front_track_m}};
  }
  // The flexible tyre's outcome (model.md §11) travels on to the table; the rigid tyre, the
  // paper's and the default, adds nothing, so its duty cycles stay as they were.
  const oj& contact = contact_.document;
  if (contact["model"]["tyre"] == "flexible")
    provenance.parameters["tyre_contact"] = {{"tyre_mode", contact["tyre_mode"]},
                                             {"ground_pressure_Pa", contact["ground_pressure_Pa"]},
                                             {"rigid_peak_pressure_Pa", contact["rigid_peak_pressure_Pa"]},
                                             {"flat_patch_length_m", contact["flat_patch_length_m"]}};
  provenance_ = provenance_json(provenance);
}

oj DutyCycleRun::maneuver_parameters() const {
  const ManeuverSpec& m = request_.maneuver;
  oj parameters = {{"kind", request_.stream ? "stream" : m.kind}};
  if (request_.stream) return parameters;
  if (m.kind == "lock-to-lock")
    parameters.update({{"return", m.return_trip},
                       {"from_lock", m.from_right ? "right" : "left"},
                       {"wheel_rate_deg_per_s", m.wheel_rate_deg_per_s}});
  if (m.kind == "sine")
    parameters.update(
        {{"amplitude_deg", m.amplitude_deg}, {"frequency_hz", m.frequency_hz}, {"cycles", m.cycles}});
  if (m.kind == "ramp-hold")
    parameters.update({{"target_deg", m.target_deg},
                       {"wheel_rate_deg_per_s", m.wheel_rate_deg_per_s},
                       {"hold_s", m.hold_s}});
  if (m.kind == "headland") {
    parameters.update({{"wheel_rate_deg_per_s", m.wheel_rate_deg_per_s}, {"hold_s", m.hold_s}});
    // The right lock, the default, is named by nothing: its duty cycles stay as they were.
    if (m.to_left) parameters["to_lock"] = "left";
  }
  if (m.kind == "file") parameters["input"] = request_.log_name;
  // Only a unit given on the command line is recorded: the logs in seconds stay as they were.
  if (m.kind == "file" && m.time_unit != LogTimeUnit::unconfirmed)
    parameters["time_unit"] = m.time_unit == LogTimeUnit::milliseconds ? "ms" : "s";
  if (request_.transient && m.kind != "file") parameters["speed_m_per_s"] = m.speed_m_per_s.value_or(0.0);
  return parameters;
}

std::unique_ptr<Maneuver> DutyCycleRun::maneuver(std::istream& log) const {
  const WheelLocks locks{unit_.wheel_angle_rad(axle_->u_min()), unit_.wheel_angle_rad(axle_->u_max())};
  // Every row of a log is checked before the first sample is made: a speed the preset cannot
  // drive at is refused before anything is written.
  return make_maneuver(request_.maneuver, locks, request_.sample_rate_hz, log, request_.log_name,
                       [this](const ManeuverLogRow& row, const std::string& where) {
                         check_speed(row.v_m_per_s, [&] { return where; });
                       });
}

std::string DutyCycleRun::preamble(CsvDialect log_dialect) const {
  std::string provenance = provenance_.dump();
  if (log_dialect != CsvDialect::comma) {  // a log's delimiter other than the tools' own is stated
    oj p = provenance_;
    p["parameters"]["maneuver"]["log_format"] = to_string(log_dialect);
    provenance = p.dump();
  }
  return fmt::format("# dutycycle-gen {}: steering-cylinder duty cycle (README: reading the CSV)\n",
                     version) +
         "# provenance: " + provenance + "\n" +
         (transient_ ? transient_duty_cycle_csv_header() : duty_cycle_csv_header());
}

void DutyCycleRun::write_rows(Maneuver& maneuver, TextSink& out) const {
  ManeuverSample sample;
  long long rows = 0;
  // The preamble and the first row wait for the second: a manoeuvre of one sample writes nothing.
  std::string first;
  const auto emit = [&](std::string_view row) {
    if (rows == 0) {
      first = row;
    } else if (rows == 1) {
      out.write(preamble(log_dialect(maneuver)));
      out.write(first);
      out.write(row);
    } else {
      out.write(row);
    }
  };
  std::optional<TransientDutyCycle> transient;
  if (transient_) transient.emplace(chain_, *transient_);
  while (maneuver.next(sample)) {
    check_speed(sample.v_m_per_s, [&] {
      const std::string what = request_.maneuver.kind == "file"
                                   ? request_.log_name
                                   : "the " + request_.maneuver.kind + " manoeuvre";
      return fmt::format("{} at t = {} s", what, sample.t_s);
    });
    if (transient)
      emit(transient_duty_cycle_csv_row(
          transient->at(sample.t_s, sample.wheel_angle_rad, sample.wheel_rate_rad_per_s, sample.v_m_per_s)));
    else
      emit(duty_cycle_csv_row(chain_.at(sample.t_s, sample.wheel_angle_rad, sample.wheel_rate_rad_per_s)));
    ++rows;
  }
  if (rows < 2) {
    const std::string what =
        request_.maneuver.kind == "file" ? request_.log_name : "the " + request_.maneuver.kind + " manoeuvre";
    throw_data(
        fmt::format("{}: the manoeuvre gives {} sample(s) at a sample rate of {} Hz; at least 2 are needed",
                    what, rows, request_.sample_rate_hz));
  }
}

namespace {
/// A stream's sample is checked as the C library's step checks it (chain/sample_check.hpp): the
/// same input is refused at every door; here with the line it came from (Error data).
void check_stream_sample(const SampleLimits& limits, double t_s, double wheel_angle_deg, double v_m_per_s,
                         const std::string& where) {
  const SampleVerdict verdict =
      check_sample(limits, t_s, wheel_angle_deg, SampleInput::wheel_angle_deg, v_m_per_s);
  if (verdict.ok()) return;
  char text[384];
  throw_data(where + ": " + format_verdict(verdict, text, sizeof text));
}
}  // namespace

void DutyCycleRun::write_stream(std::istream& in, const std::string& source, TextSink& out) const {
  ManeuverLogReader log(in, source);
  // Each row goes out before the reader waits for the next sample, so a co-simulation that
  // waits for each answer gets it at once; samples already buffered are answered in one write.
  log.on_wait([&out] { out.flush(); });
  ManeuverLogRow row;
  const SampleLimits limits(chain_);
  // The preamble goes out with the first row: an empty or bad first sample leaves stdout empty
  // (a header without samples answers with the preamble alone, as before).
  PrefixedSink answer(out, preamble(log.dialect()));
  const auto emit = [&](std::string_view text) { answer.write(text); };
  const auto finish = [&] {
    answer.finish();
    out.flush();
  };
  if (transient_) {
    // The speed: the stream's v_m_per_s column, or the request's constant (not both).
    const std::optional<double>& speed = request_.maneuver.speed_m_per_s;
    if (speed && log.has_speed())
      throw_parameter("speed_m_per_s",
                      fmt::format("{} has a v_m_per_s column: give the speed either there or "
                                  "as a parameter, not both",
                                  source));
    TransientDutyCycle transient(chain_, *transient_);
    while (log.next(row)) {
      const double V = log.has_speed() ? row.v_m_per_s : speed.value_or(0.0);
      check_stream_sample(limits, row.t_s, row.wheel_angle_deg, V, log.where());
      check_speed(V, [&] { return log.where(); });
      emit(transient_duty_cycle_csv_row(transient.step(row.t_s, units::deg_to_rad(row.wheel_angle_deg), V)));
    }
    finish();
    return;
  }
  DutyCycleStream stream(chain_);
  while (log.next(row)) {
    check_stream_sample(limits, row.t_s, row.wheel_angle_deg, row.v_m_per_s, log.where());
    check_speed(row.v_m_per_s, [&] { return log.where(); });
    emit(duty_cycle_csv_row(stream.step(row.t_s, units::deg_to_rad(row.wheel_angle_deg))));
  }
  finish();
}

}  // namespace dutycycle

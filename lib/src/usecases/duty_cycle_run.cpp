#include "dutycycle/usecases/duty_cycle_run.hpp"

#include <fmt/format.h>

#include "dutycycle/chain/duty_cycle_stream.hpp"
#include "dutycycle/chain/maneuver_log.hpp"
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

/// The contact from soil-sinkage's document, or solved here by the same code soil-sinkage runs.
ContactReport contact_of(const DutyCycleRequest& r, const JsonDocument& tractor_document) {
  if (!r.contact) {
    const JsonDocument soil_document = read_json_document(resolve_catalog(r.soil, "soils"));
    ContactCase c = solve_contact_case(soil_document, tractor_document, r.contact_options);
    return {std::move(c.report), c.terms};
  }
  ContactReport report = read_contact_report(r.contact->text, r.contact->source);
  require_contact_of_tractor(report, tractor_document, r.contact->source);
  return report;
}

}  // namespace

DutyCycleRun::DutyCycleRun(const DutyCycleRequest& r)
    : request_(r),
      tractor_document_(read_json_document(resolve_catalog(r.tractor, "tractors"))),
      bench_document_(read_json_document(resolve_catalog(r.bench, "bench"))),
      tractor_(tractor_from_catalog(tractor_document_)),
      bench_(bench_from_catalog(bench_document_)),
      axle_(make_steering_axle(tractor_, bench_, tractor_document_.source)),
      unit_(bench_, *axle_),
      contact_(contact_of(r, tractor_document_)),
      chain_(*axle_, unit_, bench_, contact_.terms, units::deg_to_rad(r.omega_eps_deg_per_s)) {
  const oj& upstream = contact_.document["provenance"];
  Provenance provenance = downstream_provenance("dutycycle-gen", upstream);
  provenance.inputs.push_back({"bench", bench_.id, bench_document_.sha256});
  provenance.parameters = {{"contact", upstream["parameters"]},
                           {"hub_torque", contact_.document["model"]["hub_torque"]},
                           {"maneuver", maneuver_parameters()},
                           {"sample_rate_hz", r.stream ? oj(nullptr) : oj(r.sample_rate_hz)},
                           {"omega_eps_deg_per_s", r.omega_eps_deg_per_s}};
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
  if (m.kind == "file") parameters["input"] = request_.log_name;
  return parameters;
}

std::unique_ptr<Maneuver> DutyCycleRun::maneuver(std::istream& log) const {
  const WheelLocks locks{unit_.wheel_angle_rad(axle_->u_min()), unit_.wheel_angle_rad(axle_->u_max())};
  return make_maneuver(request_.maneuver, locks, request_.sample_rate_hz, log, request_.log_name);
}

std::string DutyCycleRun::preamble() const {
  return fmt::format("# dutycycle-gen {}: steering-cylinder duty cycle (README: reading the CSV)\n",
                     version) +
         "# provenance: " + provenance_.dump() + "\n" + duty_cycle_csv_header();
}

void DutyCycleRun::write_rows(Maneuver& maneuver, TextSink& out) const {
  ManeuverSample sample;
  long long rows = 0;
  while (maneuver.next(sample)) {
    out.write(duty_cycle_csv_row(chain_.at(sample.t_s, sample.wheel_angle_rad, sample.wheel_rate_rad_per_s)));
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

void DutyCycleRun::write_stream(std::istream& in, const std::string& source, TextSink& out) const {
  ManeuverLogReader log(in, source);
  // Each row goes out before the reader waits for the next sample, so a co-simulation that
  // waits for each answer gets it at once; samples already buffered are answered in one write.
  log.on_wait([&out] { out.flush(); });
  DutyCycleStream stream(chain_);
  ManeuverLogRow row;
  while (log.next(row))
    out.write(duty_cycle_csv_row(stream.step(row.t_s, units::deg_to_rad(row.wheel_angle_deg))));
  out.flush();
}

}  // namespace dutycycle

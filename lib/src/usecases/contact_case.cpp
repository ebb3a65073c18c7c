#include "dutycycle/usecases/contact_case.hpp"

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/usecases/contact_report.hpp"

namespace dutycycle {

namespace {
std::string missing_tyre_key(const std::string& tractor_source, const char* key, const char* what) {
  return fmt::format(
      "{}: /tyre/{}: missing; the flexible tyre needs the tyre's {} (share/doc/model.md section 11)",
      tractor_source, key, what);
}
}  // namespace

double carcass_stiffness_pressure_Pa(const Tyre& tyre, const std::string& tractor_source) {
  if (!tyre.carcass_stiffness_pressure_Pa)
    throw_data(
        missing_tyre_key(tractor_source, "carcass_stiffness_pressure_Pa", "carcass stiffness pressure p_c"));
  return *tyre.carcass_stiffness_pressure_Pa;
}

TyrePressures flexible_tyre_pressures(const Tyre& tyre, const std::optional<double>& inflation_pressure_Pa,
                                      const std::string& tractor_source) {
  TyrePressures p;
  if (inflation_pressure_Pa)
    p.inflation_Pa = *inflation_pressure_Pa;
  else if (tyre.inflation_pressure_Pa)
    p.inflation_Pa = *tyre.inflation_pressure_Pa;
  else
    throw_data(missing_tyre_key(tractor_source, "inflation_pressure_Pa",
                                "inflation pressure p_i, unless one is given as a parameter"));
  p.carcass_stiffness_Pa = carcass_stiffness_pressure_Pa(tyre, tractor_source);
  return p;
}

ContactCase solve_contact_case(const JsonDocument& soil_document, const JsonDocument& tractor_document,
                               const ContactCaseOptions& o) {
  ContactCase c;
  if (o.preset == ModelPreset::paper && o.wheel)
    throw_parameter("wheel",
                    "the wheel's freedom (rolling or locked) applies to the extended preset only (the "
                    "paper preset has no wheel freedom)");
  if (o.tyre == TyreModel::rigid && o.inflation_pressure_Pa)
    throw_parameter("inflation_pressure_Pa",
                    "an inflation pressure applies to the flexible tyre only (the tyre model was set to "
                    "rigid)");
  if (o.inflation_pressure_Pa) {
    const std::string problem = tyre_pressure_problem("inflation_pressure_Pa", *o.inflation_pressure_Pa);
    if (!problem.empty())
      throw_parameter("inflation_pressure_Pa",
                      fmt::format("inflation pressure {} Pa: {}", *o.inflation_pressure_Pa, problem));
  }
  c.soil = soil_from_catalog(soil_document);
  c.tractor = tractor_from_catalog(tractor_document);
  c.tractor_source = tractor_document.source;
  c.options = o;
  if (c.soil.rigid && o.sinkage_m)
    throw_parameter("sinkage_m", fmt::format("the rigid surface \"{}\" does not sink", c.soil.id));
  c.torque_options = {o.preset, o.wheel.value_or(WheelFreedom::rolling)};
  c.wheel_load_fraction = o.wheel_load_fraction.value_or(default_wheel_load_fraction(o.preset));
  const double W = o.wheel_load_N.value_or(c.wheel_load_fraction * c.tractor.front_axle_load_N);
  const TyreModel tyre = o.tyre.value_or(o.inflation_pressure_Pa ? TyreModel::flexible : TyreModel::rigid);
  if (tyre == TyreModel::flexible)
    c.tyre_pressures = flexible_tyre_pressures(c.tractor.tyre, o.inflation_pressure_Pa, c.tractor_source);
  const std::optional<double> p_g =
      c.tyre_pressures ? std::optional<double>(c.tyre_pressures->ground_Pa()) : std::nullopt;
  c.tyre_contact = solve_tyre_contact(c.soil, c.tractor.tyre, {W, o.sinkage_m}, p_g);
  c.contact = contact_used(c.tyre_contact);
  c.terms = tyre_torque_terms(c.soil, c.tractor, c.tyre_contact, c.torque_options);

  Provenance provenance;
  provenance.tool = "soil-sinkage";
  provenance.inputs = {{"soil", c.soil.id, soil_document.sha256, soil_document.path},
                       {"tractor", c.tractor.id, tractor_document.sha256, tractor_document.path}};
  const bool paper = o.preset == ModelPreset::paper;
  using oj = nlohmann::ordered_json;
  provenance.parameters = {{"model", to_string(o.preset)},
                           {"wheel", paper ? oj(nullptr) : oj(to_string(c.torque_options.wheel))},
                           {"wheel_load_fraction", o.wheel_load_N ? oj(nullptr) : oj(c.wheel_load_fraction)},
                           {"wheel_load_N", W},
                           {"forced_sinkage_m", o.sinkage_m ? oj(*o.sinkage_m) : oj(nullptr)}};
  // The rigid tyre (the paper's, the default) adds nothing, so its provenance stays as it was.
  if (c.tyre_pressures)
    provenance.parameters.update({{"tyre", to_string(tyre)},
                                  {"inflation_pressure_Pa", c.tyre_pressures->inflation_Pa},
                                  {"carcass_stiffness_pressure_Pa", c.tyre_pressures->carcass_stiffness_Pa}});
  c.report = contact_report_json(c.soil, c.tractor, c.tyre_contact, c.terms, provenance);
  return c;
}

}  // namespace dutycycle

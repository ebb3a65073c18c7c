#include "dutycycle/usecases/contact_case.hpp"

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/usecases/contact_report.hpp"

namespace dutycycle {

ContactCase solve_contact_case(const JsonDocument& soil_document, const JsonDocument& tractor_document,
                               const ContactCaseOptions& o) {
  ContactCase c;
  if (o.preset == ModelPreset::paper && o.wheel)
    throw_parameter("wheel",
                    "the wheel's freedom (rolling or locked) applies to the extended preset only (the "
                    "paper preset has no wheel freedom)");
  c.soil = soil_from_catalog(soil_document);
  c.tractor = tractor_from_catalog(tractor_document);
  if (c.soil.rigid && o.sinkage_m)
    throw_parameter("sinkage_m", fmt::format("the rigid surface \"{}\" does not sink", c.soil.id));
  c.torque_options = {o.preset, o.wheel.value_or(WheelFreedom::rolling)};
  c.wheel_load_fraction = o.wheel_load_fraction.value_or(default_wheel_load_fraction(o.preset));
  const double W = o.wheel_load_N.value_or(c.wheel_load_fraction * c.tractor.front_axle_load_N);
  c.contact = solve_contact(c.soil, c.tractor.tyre, {W, o.sinkage_m});
  c.terms = compute_torque_terms(c.soil, c.tractor, c.contact, c.torque_options);

  Provenance provenance;
  provenance.tool = "soil-sinkage";
  provenance.inputs = {{"soil", c.soil.id, soil_document.sha256},
                       {"tractor", c.tractor.id, tractor_document.sha256}};
  const bool paper = o.preset == ModelPreset::paper;
  using oj = nlohmann::ordered_json;
  provenance.parameters = {{"model", to_string(o.preset)},
                           {"wheel", paper ? oj(nullptr) : oj(to_string(c.torque_options.wheel))},
                           {"wheel_load_fraction", o.wheel_load_N ? oj(nullptr) : oj(c.wheel_load_fraction)},
                           {"wheel_load_N", W},
                           {"forced_sinkage_m", o.sinkage_m ? oj(*o.sinkage_m) : oj(nullptr)}};
  c.report = contact_report_json(c.soil, c.tractor, c.contact, c.terms, provenance);
  return c;
}

}  // namespace dutycycle

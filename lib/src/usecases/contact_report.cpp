#include "dutycycle/usecases/contact_report.hpp"

#include <optional>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/number_format.hpp"
#include "dutycycle/io/json_document.hpp"

namespace dutycycle {

namespace {

/// The flexible tyre's entry of changes_from_paper (model.md §11); none for the rigid tyre.
std::optional<std::string> tyre_change(const TyreContact& c) {
  if (c.model == TyreModel::rigid) return std::nullopt;
  if (!c.flat)
    return "flexible tyre (share/doc/model.md section 11): p_g = p_i + p_c is not below the rigid "
           "wheel's peak pressure (Bekker's criterion), so the tyre behaves as rigid: contact and torque "
           "terms as share/doc/model.md sections 5-6";
  return "flexible tyre (share/doc/model.md section 11): p_g = p_i + p_c is below the rigid wheel's peak "
         "pressure (Bekker's criterion; on a rigid surface always), so the tyre flattens to a b x L_f patch "
         "at uniform p_g, L_f = W/(b p_g), sunk to z_0 = (p_g/k)^(1/n) (0 on a rigid surface); every lever "
         "over that rectangle (x in place of r sin(theta)), bulldozing in vertical strips at the constant "
         "depth z_0, R_b(z_0) L_f^2/4 (for the paper preset too: Eq. 3.19 has no meaning for a flat "
         "patch), d and R_c with z_0";
}

nlohmann::ordered_json changes_from_paper(const TorqueTerms& t, const TyreContact& contact) {
  nlohmann::ordered_json changes = nlohmann::ordered_json::array();
  const std::optional<std::string> tyre = tyre_change(contact);
  if (t.preset == ModelPreset::paper) {
    if (!contact.flat)
      changes.push_back("none in the torque terms: Eq. 3.17-3.20 as printed (share/doc/model.md section 6)");
    if (tyre) changes.push_back(*tyre);
    return changes;
  }
  changes.push_back(t.wheel == WheelFreedom::rolling
                        ? "shear lever: wheel rolls along its arc and twists about the contact "
                          "centre, lever sqrt((r sin theta)^2 + y^2); rolling costs M_roll = d*R_c"
                        : "shear lever: locked wheel scrubs about the kingpin's ground point, "
                          "lever sqrt((r sin theta)^2 + (y + d)^2); M_roll = 0");
  changes.push_back(
      "bulldozing in vertical strips: 2*int r sin(theta) R_b(z(theta)) r cos(theta) "
      "dtheta instead of Eq. 3.19");
  changes.push_back(
      "exact lift (W d/2) sin(2 delta) sin(gamma) about the kingpin axis instead of "
      "Eq. 3.17's sin(gamma/2), not projected again");
  if (tyre) changes.push_back(*tyre);
  return changes;
}

}  // namespace

nlohmann::ordered_json contact_report_json(const Soil& soil, const Tractor& tractor, const TyreContact& tyre,
                                           const TorqueTerms& t, const Provenance& provenance) {
  const bool paper = t.preset == ModelPreset::paper;
  const ContactSolution c = contact_used(tyre);
  using oj = nlohmann::ordered_json;
  nlohmann::ordered_json model = {
      {"preset", to_string(t.preset)},
      {"wheel", paper ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(to_string(t.wheel))},
      {"hub_torque",
       paper ? "M = cos(delta) * (s * (shear_Nm + bulldozing_Nm) + lift_amplitude_Nm * sin(gamma/2))"
             : "M = s * cos(delta) * (shear_Nm + bulldozing_Nm + rolling_Nm) + lift_amplitude_Nm * "
               "sin(gamma)"},
      {"lift_law", paper ? "sin(gamma/2)" : "sin(gamma)"},
      {"changes_from_paper", changes_from_paper(t, tyre)},
      {"tyre", to_string(tyre.model)}};
  return {{"$schema", "soil-sinkage.schema.json"},
          {"soil", {{"id", soil.id}, {"name", soil.name}, {"surface", soil.rigid ? "rigid" : "deformable"}}},
          {"tractor", {{"id", tractor.id}, {"name", tractor.name}}},
          {"model", model},
          {"wheel_load_N", c.wheel_load_N},
          {"theta_s_rad", c.theta_s_rad},
          {"sinkage_m", c.sinkage_m},
          {"contact_length_m", c.contact_length_m},
          {"minimal_imprint", c.minimal_imprint},
          {"forced_sinkage", c.forced_sinkage},
          {"rigid_surface", c.rigid},
          {"pressure_coefficient_Pa", c.pressure_coefficient_Pa},
          {"sinkage_exponent", c.exponent_n},
          {"peak_pressure_Pa", c.peak_pressure_Pa},
          {"kingpin_ground_offset_m", t.kingpin_ground_offset_m},
          {"kingpin_angle_rad", t.kingpin_angle_rad},
          {"torque",
           {{"shear_Nm", t.shear_Nm},
            {"bulldozing_Nm", t.bulldozing_Nm},
            {"rolling_Nm", t.rolling_Nm},
            {"rolling_resistance_N", t.rolling_resistance_N},
            {"lift_amplitude_Nm", t.lift_amplitude_Nm}}},
          {"provenance", provenance_json(provenance)},
          // model.md §11, after the keys that were there before the flexible tyre.
          {"tyre_mode", tyre.flat ? "flexible" : "rigid"},
          {"ground_pressure_Pa", tyre.ground_pressure_Pa ? oj(*tyre.ground_pressure_Pa) : oj(nullptr)},
          {"rigid_peak_pressure_Pa", tyre.rigid.peak_pressure_Pa},
          {"flat_patch_length_m", tyre.flat ? oj(tyre.flat->length_m) : oj(nullptr)}};
}

TorqueTerms torque_terms_from_report(const nlohmann::json& report, const std::string& source) {
  validate_json(report, "soil-sinkage.schema.json", source);
  TorqueTerms t;
  const nlohmann::json& model = report.at("model");
  t.preset = model.at("preset") == "paper" ? ModelPreset::paper : ModelPreset::extended;
  t.wheel = model.at("wheel") == "locked" ? WheelFreedom::locked : WheelFreedom::rolling;
  t.kingpin_ground_offset_m = report.at("kingpin_ground_offset_m").get<double>();
  t.kingpin_angle_rad = report.at("kingpin_angle_rad").get<double>();
  const nlohmann::json& torque = report.at("torque");
  t.shear_Nm = torque.at("shear_Nm").get<double>();
  t.bulldozing_Nm = torque.at("bulldozing_Nm").get<double>();
  t.rolling_Nm = torque.at("rolling_Nm").get<double>();
  t.rolling_resistance_N = torque.at("rolling_resistance_N").get<double>();
  t.lift_amplitude_Nm = torque.at("lift_amplitude_Nm").get<double>();
  return t;
}

ContactReport read_contact_report(const std::string& text, const std::string& source) {
  ContactReport report;
  report.document = parse_ordered_json_text(text, source);
  report.terms = torque_terms_from_report(nlohmann::json(report.document), source);
  return report;
}

void require_contact_of_tractor(const ContactReport& report, const JsonDocument& tractor,
                                const std::string& source) {
  const std::string tractor_id = tractor.value["id"].get<std::string>();
  bool same = false;
  for (const auto& input : report.document["provenance"]["inputs"])
    if (input["role"] == "tractor")
      same = input["id"].get<std::string>() == tractor_id &&
             input["sha256"].get<std::string>() == tractor.sha256;
  if (!same)
    throw_data(
        fmt::format("{}: the contact was computed for tractor \"{}\", not for {} (\"{}\" with these "
                    "bytes); pass the same tractor catalog to both tools",
                    source, report.document["tractor"]["id"].get<std::string>(), tractor.source, tractor_id));
}

std::string contact_csv_header() {
  return "wheel_load_N,theta_s_rad,sinkage_m,contact_length_m,minimal_imprint,"
         "pressure_coefficient_Pa,kingpin_ground_offset_m,shear_Nm,bulldozing_Nm,rolling_Nm,"
         "lift_amplitude_Nm,tyre_mode,ground_pressure_Pa,rigid_peak_pressure_Pa,flat_patch_length_m\n";
}

std::string contact_csv_row(const TyreContact& tyre, const TorqueTerms& t) {
  // Precision per quantity: 1e-12 rad, 1 nm, 1 mPa, 1 µN·m — below any physical meaning,
  // so rounding never hides a difference the model makes. An empty field is the JSON's null.
  const ContactSolution c = contact_used(tyre);
  std::string row;
  row.reserve(224);
  const auto field = [&row](double value, int decimals) {
    append_fixed(row, value, decimals);
    row += ',';
  };
  field(c.wheel_load_N, 6);
  field(c.theta_s_rad, 12);
  field(c.sinkage_m, 9);
  field(c.contact_length_m, 9);
  row += c.minimal_imprint ? "1," : "0,";
  field(c.pressure_coefficient_Pa, 3);
  field(t.kingpin_ground_offset_m, 9);
  field(t.shear_Nm, 6);
  field(t.bulldozing_Nm, 6);
  field(t.rolling_Nm, 6);
  field(t.lift_amplitude_Nm, 6);
  row += tyre.flat ? "flexible," : "rigid,";
  if (tyre.ground_pressure_Pa) append_fixed(row, *tyre.ground_pressure_Pa, 3);
  row += ',';
  field(tyre.rigid.peak_pressure_Pa, 3);
  if (tyre.flat) append_fixed(row, tyre.flat->length_m, 9);
  row += '\n';
  return row;
}

}  // namespace dutycycle

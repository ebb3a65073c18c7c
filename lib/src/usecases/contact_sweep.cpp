#include "dutycycle/usecases/contact_sweep.hpp"

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/io/csv_reader.hpp"
#include "dutycycle/usecases/contact_report.hpp"

namespace dutycycle {

void write_contact_sweep(const ContactCase& base, const std::optional<double>& forced_sinkage_m,
                         std::istream& in, const std::string& source, TextSink& out) {
  const Soil& catalog_soil = base.soil;
  CsvReader reader(in, source);
  const auto& header = reader.read_header();
  int wheel_load_column = -1, sinkage_column = -1, inflation_column = -1;
  std::vector<std::pair<int, std::string>> soil_columns;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string& name = header[i];
    if (name == "wheel_load_N") {
      wheel_load_column = static_cast<int>(i);
    } else if (name == "sinkage_m") {
      if (catalog_soil.rigid)
        throw_data(fmt::format("{}:{}: column \"sinkage_m\": the rigid surface \"{}\" does not sink", source,
                               reader.line_number(), catalog_soil.id));
      sinkage_column = static_cast<int>(i);
    } else if (name == "inflation_pressure_Pa") {
      // model.md §11: a varying inflation pressure implies the flexible tyre, as the option does.
      if (base.options.tyre == TyreModel::rigid)
        throw_data(
            fmt::format("{}:{}: column \"inflation_pressure_Pa\": the tyre model was set to rigid, "
                        "which has no inflation pressure",
                        source, reader.line_number()));
      carcass_stiffness_pressure_Pa(base.tractor.tyre, base.tractor_source);  // the rows give only p_i
      inflation_column = static_cast<int>(i);
    } else {
      bool known = false;
      for (const char* key : soil_parameter_keys) known = known || name == key;
      if (!known)
        throw_data(fmt::format(
            "{}:{}: unknown column \"{}\" (expected wheel_load_N, sinkage_m, inflation_pressure_Pa, "
            "friction_coefficient, n, k_c, k_phi, cohesion_Pa, "
            "friction_angle_deg, unit_weight_N_per_m3)",
            source, reader.line_number(), name));
      if (catalog_soil.rigid && name != "friction_coefficient")
        throw_data(
            fmt::format("{}:{}: column \"{}\": the rigid surface \"{}\" has no soil "
                        "parameters",
                        source, reader.line_number(), name, catalog_soil.id));
      soil_columns.emplace_back(static_cast<int>(i), name);
    }
  }
  PrefixedSink sink(out, contact_csv_header());  // the header goes out with the first valid row
  // Answers go out when the input runs dry (and in buffer-sized pieces otherwise): a client
  // that waits for each row gets it at once, bulk input costs one write per buffer.
  reader.on_wait([&sink] { sink.flush(); });
  std::vector<std::string> fields;
  Soil soil = catalog_soil;  // every row sets every column it varies
  while (reader.next(fields)) {
    const std::string where = reader.where();
    for (const auto& [index, key] : soil_columns) set_soil_parameter(soil, key, reader.number(fields, index));
    check_soil(soil, where);
    const double W =
        wheel_load_column >= 0 ? reader.number(fields, wheel_load_column) : base.contact.wheel_load_N;
    std::optional<double> sinkage = forced_sinkage_m;
    if (sinkage_column >= 0) sinkage = reader.number(fields, sinkage_column);
    std::optional<double> ground_pressure = base.tyre_contact.ground_pressure_Pa;
    if (inflation_column >= 0) {
      const double p_i = reader.number(fields, inflation_column);
      check_tyre_pressure("inflation_pressure_Pa", p_i, where);
      ground_pressure = flexible_tyre_pressures(base.tractor.tyre, p_i, base.tractor_source).ground_Pa();
    }
    const TyreContact contact =
        solve_tyre_contact(soil, base.tractor.tyre, {W, sinkage}, ground_pressure, where);
    sink.write(contact_csv_row(contact, tyre_torque_terms(soil, base.tractor, contact, base.torque_options)));
  }
  sink.finish();
}

}  // namespace dutycycle

#pragma once
// soil-sinkage's filter mode: a parameter sweep, one contact + torque solve per input row.
#include <istream>
#include <optional>
#include <string>

#include "dutycycle/io/text_sink.hpp"
#include "dutycycle/usecases/contact_case.hpp"

namespace dutycycle {

/// Reads CSV rows whose header names the parameters that vary (wheel_load_N, sinkage_m,
/// inflation_pressure_Pa (the flexible tyre, model.md §11) and the soil's catalog keys,
/// soil_parameter_keys) and writes one contact_csv_row per row, streamed;
/// the catalog case `base` supplies everything a row does not vary, `sinkage_m` the forced
/// sinkage when no column gives one. Error(data) naming source:line for an unknown column or a
/// bad row (the rows before it are written).
void write_contact_sweep(const ContactCase& base, const std::optional<double>& sinkage_m, std::istream& in,
                         const std::string& source, TextSink& out);

}  // namespace dutycycle

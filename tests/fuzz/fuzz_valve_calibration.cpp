// Valve calibrations: schema, monotonic branches, and the inverse for set-points.
#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/model/valve_calibration.hpp"
#include "fuzz_support.hpp"

DUTYCYCLE_FUZZ_TARGET(valve_calibration) {
  try {
    dutycycle::JsonDocument document;
    document.source = "fuzz.json";
    document.value =
        dutycycle::parse_json_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    const dutycycle::ValveCalibration c = dutycycle::valve_calibration_from_document(document);
    bool below = false;
    for (double p : {0.0, 1e5, 5e6, 2.1e7}) {
      try {
        c.A_rising.command_for(p, below);
        c.B_falling.command_for(p, below);
      } catch (const dutycycle::Error&) {
      }
    }
  } catch (const dutycycle::Error&) {
  }
  return 0;
}

// Catalog JSON: parsing (duplicate keys, depth), schema validation and the physical-sense checks
// of every catalog kind, on arbitrary bytes.
#include "dutycycle/core/error.hpp"
#include "dutycycle/io/catalogs.hpp"
#include "dutycycle/model/bench.hpp"
#include "dutycycle/model/soil.hpp"
#include "dutycycle/model/tractor.hpp"
#include "dutycycle/model/valve_calibration.hpp"
#include "fuzz_support.hpp"

DUTYCYCLE_FUZZ_TARGET(catalog_json) {
  dutycycle::JsonDocument document;
  document.source = "fuzz.json";
  try {
    document.value =
        dutycycle::parse_json_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const dutycycle::Error&) {
    return 0;
  }
  const auto attempt = [&](auto&& load) {
    try {
      load();
    } catch (const dutycycle::Error&) {
    }
  };
  attempt([&] { dutycycle::soil_from_catalog(document); });
  attempt([&] { dutycycle::tractor_from_catalog(document); });
  attempt([&] { dutycycle::bench_from_catalog(document); });
  return 0;
}

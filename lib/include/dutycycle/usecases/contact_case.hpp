#pragma once
// One contact + torque case from its catalogs and options: what soil-sinkage prints and what
// dutycycle-gen computes directly, by the same code, so the two give identical bytes.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "dutycycle/io/json_document.hpp"
#include "dutycycle/terramechanics/flexible_tyre.hpp"
#include "dutycycle/terramechanics/hub_torque.hpp"

namespace dutycycle {

struct ContactCaseOptions {
  ModelPreset preset = ModelPreset::paper;
  std::optional<WheelFreedom> wheel;  ///< extended only; rolling if not given
  std::optional<double> wheel_load_N;
  std::optional<double> wheel_load_fraction;
  std::optional<double> sinkage_m;
  /// rigid if not given, flexible when an inflation pressure is (model.md §11).
  std::optional<TyreModel> tyre;
  std::optional<double> inflation_pressure_Pa;  ///< overrides the catalog's; implies flexible
};

/// The flexible tyre's pressures as used (model.md §11).
struct TyrePressures {
  double inflation_Pa = 0.0;          ///< p_i
  double carcass_stiffness_Pa = 0.0;  ///< p_c
  double ground_Pa() const { return ground_pressure_Pa(inflation_Pa, carcass_stiffness_Pa); }
};

/// p_c from the tyre catalog; Error(data) "TRACTOR_SOURCE: /tyre/carcass_stiffness_pressure_Pa:
/// missing; ..." when it lacks the key.
double carcass_stiffness_pressure_Pa(const Tyre& tyre, const std::string& tractor_source);

/// p_i from `inflation_pressure_Pa` when given, else from the tyre catalog; p_c from the catalog.
/// Error(data) "TRACTOR_SOURCE: /tyre/KEY: missing; ..." when the catalog lacks a key it needs.
TyrePressures flexible_tyre_pressures(const Tyre& tyre, const std::optional<double>& inflation_pressure_Pa,
                                      const std::string& tractor_source);

struct ContactCase {
  Soil soil;
  Tractor tractor;
  std::string tractor_source;  ///< the tractor catalog as named in messages
  ContactCaseOptions options;  ///< as requested
  TorqueOptions torque_options;
  double wheel_load_fraction = 1.0;             ///< as used (NaN-free: the default when W was not given)
  std::optional<TyrePressures> tyre_pressures;  ///< the flexible tyre's; none for the rigid one
  TyreContact tyre_contact;
  ContactSolution contact;  ///< the contact used: contact_used(tyre_contact)
  TorqueTerms terms;
  nlohmann::ordered_json report;  ///< the soil-sinkage document (schemas/soil-sinkage.schema.json)
};

/// Validates the catalogs, checks the options against them (Error(usage) for a forced sinkage
/// on a rigid surface, --wheel with the paper preset, or an inflation pressure with the rigid
/// tyre), solves and builds the report.
ContactCase solve_contact_case(const JsonDocument& soil_document, const JsonDocument& tractor_document,
                               const ContactCaseOptions& options);

}  // namespace dutycycle

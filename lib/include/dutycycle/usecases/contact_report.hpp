#pragma once
// soil-sinkage's documents: the JSON result (schemas/soil-sinkage.schema.json) and CSV rows.
#include <string>

#include <nlohmann/json.hpp>

#include "dutycycle/io/json_document.hpp"
#include "dutycycle/io/provenance.hpp"
#include "dutycycle/terramechanics/flexible_tyre.hpp"
#include "dutycycle/terramechanics/hub_torque.hpp"

namespace dutycycle {

/// The JSON result of one contact + torque solve: the contact used (contact_used), then the
/// flexible tyre's keys (model.md §11) after the rigid model's.
nlohmann::ordered_json contact_report_json(const Soil& soil, const Tractor& tractor,
                                           const TyreContact& contact, const TorqueTerms& terms,
                                           const Provenance& provenance);

/// Rebuilds the torque terms from a soil-sinkage result (validated against its schema first).
/// Throws Error(data) naming `source` if the document is not a valid result.
TorqueTerms torque_terms_from_report(const nlohmann::json& report, const std::string& source);

/// A soil-sinkage document read back by the next tool: the document in its own key order (its
/// provenance is copied on) and the torque terms it carries.
struct ContactReport {
  nlohmann::ordered_json document;
  TorqueTerms terms;
};

/// Parses the text once, validates it against soil-sinkage.schema.json and rebuilds the terms;
/// Error(data) naming `source` otherwise.
ContactReport read_contact_report(const std::string& text, const std::string& source);

/// Error(data) unless the report was computed for this tractor catalog (its id and the SHA-256
/// of its bytes): the linkage that turns the hubs must be the one whose tyres made the contact.
void require_contact_of_tractor(const ContactReport& report, const JsonDocument& tractor,
                                const std::string& source);

/// CSV columns of a contact + torque solve, fixed precision per quantity.
std::string contact_csv_header();
std::string contact_csv_row(const TyreContact& contact, const TorqueTerms& terms);

}  // namespace dutycycle

#pragma once
// dutycycle-gen's use case: the duty cycle of the steering cylinder for a steering manoeuvre,
// sample by sample (model.md §0, §6, §7), from the catalogs and the contact.
#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "dutycycle/chain/duty_cycle.hpp"
#include "dutycycle/chain/maneuver.hpp"
#include "dutycycle/chain/transient_duty_cycle.hpp"
#include "dutycycle/io/json_document.hpp"
#include "dutycycle/io/text_sink.hpp"
#include "dutycycle/terramechanics/transient/contact_conventions.hpp"
#include "dutycycle/usecases/contact_case.hpp"
#include "dutycycle/usecases/contact_report.hpp"

namespace dutycycle {

/// Soil-sinkage's JSON result as the next tool reads it: its text and its name in messages.
struct ContactDocumentText {
  std::string text;
  std::string source;
};

/// The transient preset's own parameters (model.md §10, §14); its contact is the extended preset's.
struct TransientRequest {
  TransientGrid grid;
  /// `scm` for a like-for-like comparison with Chrono SCM only (model.md §14).
  ContactConventions conventions = ContactConventions::paper;
};

struct DutyCycleRequest {
  std::string tractor = "t4-75-4rm";     ///< catalog file or id
  std::string bench = "paper-platform";  ///< catalog file or id
  /// The contact: soil-sinkage's document, or (when absent) solved directly from `soil`.
  std::optional<ContactDocumentText> contact;
  std::string soil;                    ///< catalog file or id, for the direct form
  ContactCaseOptions contact_options;  ///< the direct form's options
  ManeuverSpec maneuver;
  bool stream = false;   ///< samples arrive one by one (write_stream) instead
  std::string log_name;  ///< a file manoeuvre's log, as named in messages and provenance
  double sample_rate_hz = 1000.0;
  double omega_eps_deg_per_s = 0.5;  ///< regularises the direction sign tanh(γ̇/ω_ε) (model.md §6)
  /// The transient preset (model.md §10): the hub torques from each wheel's shear field, with the
  /// extended preset's contact (contact_options.preset must be extended), computed from `soil`.
  std::optional<TransientRequest> transient;
};

class DutyCycleRun {
 public:
  /// Reads and checks the catalogs and the contact (which must belong to the tractor), and
  /// builds the chain and the provenance.
  explicit DutyCycleRun(const DutyCycleRequest& request);
  DutyCycleRun(const DutyCycleRun&) = delete;
  DutyCycleRun& operator=(const DutyCycleRun&) = delete;

  /// The manoeuvre, checked against the sample rate before anything is written; a file
  /// manoeuvre reads its log from `log` (seekable: it is checked whole first, every row's speed
  /// against the preset too).
  std::unique_ptr<Maneuver> maneuver(std::istream& log) const;
  /// The '#' lines (title, provenance) and the column header; a log's delimiter other than a
  /// comma is stated in the provenance (parameters.maneuver.log_format).
  std::string preamble(CsvDialect log_dialect = CsvDialect::comma) const;
  /// The preamble and one row per sample of the manoeuvre; Error(data), with nothing written,
  /// when it gives fewer than two.
  void write_rows(Maneuver& maneuver, TextSink& out) const;
  /// Co-simulation: answers each t_s,wheel_angle_deg line of `in` with its row at once, the
  /// preamble with the first; Error(data), with nothing written, when no sample comes.
  void write_stream(std::istream& in, const std::string& source, TextSink& out) const;

  const DutyCycleChain& chain() const { return chain_; }
  /// Both wheels of the transient preset (model.md §10); empty for the static presets.
  const std::optional<TransientWheels>& transient_wheels() const { return transient_; }
  const nlohmann::ordered_json& provenance() const { return provenance_; }

 private:
  nlohmann::ordered_json maneuver_parameters() const;
  /// ParameterError unless the preset can drive at v (a static preset or a locked wheel stands
  /// still); `where` names the sample.
  void check_speed(double v_m_per_s, const std::function<std::string()>& where) const;

  DutyCycleRequest request_;
  std::optional<TransientWheels> transient_;
  JsonDocument tractor_document_, bench_document_;
  Tractor tractor_;
  Bench bench_;
  std::unique_ptr<SteeringAxle> axle_;  ///< the tractor's layout (model.md §13)
  SteeringUnit unit_;
  ContactReport contact_;
  DutyCycleChain chain_;
  nlohmann::ordered_json provenance_;
};

}  // namespace dutycycle

#pragma once
// axle-kin's use case: the linkage's kinematics and statics between the end stops, from the
// closed form (model.md §3–4, §13) or the independent multibody model, for any axle type.
#include <istream>
#include <memory>
#include <optional>
#include <string>

#include "dutycycle/io/text_sink.hpp"
#include "dutycycle/kinematics/axle_table.hpp"
#include "dutycycle/model/bench.hpp"
#include "dutycycle/model/tractor.hpp"

namespace dutycycle {

struct AxleKinRequest {
  std::string tractor = "t4-75-4rm";        ///< catalog file or id
  std::string bench = "paper-platform";     ///< catalog file or id
  bool multibody = false;                   ///< the multibody model instead of the closed form
  std::optional<double> kingpin_angle_deg;  ///< overrides the catalog's δ (0 compares in the plane)
  double hub_torque_Nm = 1000.0;            ///< M on each hub for force_N, unless rows carry their own
  /// Appends each hub's share of force_N and the hub angles' second derivatives (closed form
  /// only): force_R_N, force_L_N, d2gamma_R_du2_rad_per_m2, d2gamma_L_du2_rad_per_m2. Opt-in, so
  /// that the default rows stay as they were.
  bool per_hub = false;
};

class AxleKinRun {
 public:
  /// Reads and checks the catalogs; Error(data) for a linkage that cannot sweep its stroke.
  explicit AxleKinRun(const AxleKinRequest& request);

  /// `points` rows evenly spaced between the end stops, both included.
  void write_sweep(int points, TextSink& out);
  /// The largest deviation of each column between the closed form and the multibody model over
  /// that sweep (force relative), and where it occurs.
  void write_comparison(int points, TextSink& out);
  /// A trapezoid axle's plan view (kinematics/plan_view.hpp) at the left lock, straight ahead
  /// and the right lock: CSV pose,element,x1_m,y1_m,x2_m,y2_m. Error(data) for a through-rod
  /// axle, whose catalog does not place its kingpins.
  void write_plan_view(TextSink& out);
  /// One row per input row: bare values, one per line, or a CSV with `column` (u_m,
  /// wheel_angle_deg or gamma_R_deg); a CSV with M_R_Nm and M_L_Nm gives each row its torques.
  void write_filter(std::istream& in, const std::string& source, const std::string& column, TextSink& out);

 private:
  AxleRow sample(bool multibody, double u, double M_R, double M_L);
  /// The table's header, and a row, with the per-hub columns when asked for.
  std::string table_header() const;
  std::string table_row(double u, double M_R, double M_L);
  double u_from(const std::string& column, double value, const std::string& where);
  /// The k-th of `points` positions evenly across [u_min, u_max]; the last is the stop exactly.
  double sweep_u(int k, int points) const;

  AxleKinRequest request_;
  std::string tractor_source_;
  Tractor tractor_;
  Bench bench_;
  std::unique_ptr<SteeringAxle> axle_;  ///< the tractor's layout (model.md §13)
  SteeringUnit unit_;
  std::unique_ptr<AxleTable> table_;  ///< its closed form and multibody model, row by row
};

}  // namespace dutycycle

#pragma once
// axle-kin's rows for any axle of the library (model.md §3–4, §13): the same columns from the
// closed form and from the independent multibody model.
//  - through-rod: u_m, wheel_angle_deg, gamma_R_deg, gamma_L_deg, dgamma_R_du_rad_per_m,
//    dgamma_L_du_rad_per_m, beta_R_deg, beta_L_deg (the tie rods), force_N.
//  - trapezoid: u_m, wheel_angle_deg, gamma_R_deg, gamma_L_deg, dgamma_R_du_rad_per_m,
//    dgamma_L_du_rad_per_m, cylinder_<side>_length_m (pin to pin, each cylinder), force_N,
//    p_plus_u_bar, p_minus_u_bar: the static pressure of the line whose chambers push toward
//    +u, and of the one pushing toward −u, that holds force_N with the other line at tank.
#include <memory>
#include <string>
#include <vector>

#include "dutycycle/kinematics/steering_axle.hpp"
#include "dutycycle/kinematics/steering_unit.hpp"
#include "dutycycle/model/bench.hpp"
#include "dutycycle/model/tractor.hpp"

namespace dutycycle {

struct AxleColumn {
  std::string name;
  int decimals = 9;  ///< fixed decimals in the CSV
  std::string unit;  ///< how --compare reports a deviation: "deg", "rad/m", "m" or "relative"
};
using AxleRow = std::vector<double>;

/// Both models of one axle, row by row.
class AxleTable {
 public:
  virtual ~AxleTable() = default;
  const std::vector<AxleColumn>& columns() const { return columns_; }
  std::string csv_header() const;
  std::string csv_row(const AxleRow& row) const;

  virtual AxleRow closed_form(double u_m, double M_R_Nm, double M_L_Nm) const = 0;
  /// The multibody model's row; it continues from its last solution (its workspace).
  virtual AxleRow multibody(double u_m, double M_R_Nm, double M_L_Nm) = 0;
  /// The u at which the multibody model's right hub stands at γR (TOMS 748 between the stops).
  virtual double multibody_u_from_gamma_R(double gamma_R_rad) = 0;

 protected:
  std::vector<AxleColumn> columns_;
};

/// The table of the tractor's axle (`axle` made from the same tractor and bench, model.md §13);
/// the multibody model takes the tractor's kingpin angle. `axle` and `unit` must outlive it.
std::unique_ptr<AxleTable> make_axle_table(const Tractor& tractor, const Bench& bench,
                                           const SteeringAxle& axle, const SteeringUnit& unit);

}  // namespace dutycycle

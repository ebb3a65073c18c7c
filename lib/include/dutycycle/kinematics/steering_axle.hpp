#pragma once
// One interface for every steering axle of the library (model.md §13): the state at the
// generalised coordinate u, the end stops, the inverse from a hub angle, and the cylinders'
// chambers, so that the duty-cycle chain and the tools work with any layout.
//
// u is the actuator's travel from straight ahead, m, > 0 steering right: the rod position for
// the through-rod axle (model.md §3), the cylinder's travel toward steering right for the
// single-cylinder trapezoid, the mean of the two cylinders' travels toward steering right for
// the twin-cylinder trapezoid (model.md §13). The generalised force along u is
// F = M_R dγR/du + M_L dγL/du (axle_statics.hpp).
//
// Hydraulics (model.md §13): moving in one direction the steering unit meters oil into the
// chambers that grow and the others return to tank (0 gauge). The fed volume per metre of u is
// A_fed = Σ a_i·|dx_i/du| over the cylinders (x_i a cylinder's travel, a_i the area of its
// growing chamber); by virtual work the fed line carries p = s·F/A_fed (s = sgn u̇), and
// cylinder i pushes along its travel with sgn(s·dx_i/du)·p·a_i. A differential cylinder's
// chambers differ (bore π/4·D² as it extends, annulus π/4·(D² − d²) as it retracts), so the
// fed volume, and with it the steering-wheel turn per metre of u, differs by direction.
#include <array>
#include <string>
#include <vector>

#include "dutycycle/kinematics/end_stops.hpp"
#include "dutycycle/kinematics/hub_kinematics.hpp"
#include "dutycycle/model/bench.hpp"
#include "dutycycle/model/trapezoid_linkages.hpp"

namespace dutycycle {

/// A cylinder's travel from straight ahead (> 0 extending; the through rod: its position u).
struct CylinderTravel {
  double travel_m = 0.0;
  double dtravel_du = 0.0;    ///< dimensionless; its sign never changes between the end stops
  double d2travel_du2 = 0.0;  ///< 1/m
};

/// The hubs at u, and each cylinder's travel (in the order of SteeringAxle::chambers()).
struct AxleState : HubKinematics {
  int cylinder_count = 0;
  std::array<CylinderTravel, 2> cylinders{};
};

/// A cylinder's two chambers: the one that fills while its travel grows and the one that fills
/// while it shrinks, with their areas and names for the tables.
struct CylinderChambers {
  double growing_area_m2 = 0.0, shrinking_area_m2 = 0.0;
  std::string growing_name, shrinking_name;
};
/// A cylinder's chambers, named after the cylinder (e.g. "right" gives "right bore", "right
/// annulus"; a through rod's chambers are "+u" and "-u" by the direction they push).
CylinderChambers cylinder_chambers(const HydraulicCylinder& cylinder, const std::string& name);

class SteeringAxle {
 public:
  virtual ~SteeringAxle() = default;
  virtual LinkageType type() const = 0;
  /// The end stops: u at the left lock (< 0) and at the right lock (> 0).
  virtual const EndStops& end_stops() const = 0;
  double u_min() const { return end_stops().u_min_m(); }
  double u_max() const { return end_stops().u_max_m(); }
  /// The state at u; throws Error(data) naming u beyond the end stops (a rounding hair, 1e-12
  /// relative, past a stop is the stop).
  virtual AxleState at(double u_m) const = 0;
  /// u for a right-hub angle; throws Error(data) outside the angles between the end stops.
  virtual double u_from_gamma_R(double gamma_R_rad) const = 0;
  /// The cylinders' chambers, in the order of AxleState::cylinders.
  const std::vector<CylinderChambers>& chambers() const { return chambers_; }

 protected:
  std::vector<CylinderChambers> chambers_;
};

/// Which chamber of each cylinder the steering unit feeds moving in `direction` (+1: u grows,
/// −1: u shrinks), and the fed volume per metre of u.
struct FedChambers {
  int direction = 0;
  double fed_area_m2 = 0.0;             ///< A_fed = Σ a_i·|dx_i/du|, m³ per m of u
  std::array<bool, 2> growing_fed{};    ///< per cylinder: its growing chamber is fed (else its shrinking one)
  std::array<double, 2> fed_area_of{};  ///< per cylinder: the fed chamber's area a_i
  std::string description;              ///< e.g. "right annulus + left bore"
};
FedChambers fed_chambers(const SteeringAxle& axle, const AxleState& state, int direction);
/// A_fed from the cylinders' travel rates dx_i/du alone (for a model that has its own rates).
double fed_area_m2(const SteeringAxle& axle, const std::array<double, 2>& dtravel_du, int cylinders,
                   int direction);

/// The fed line's pressure for the generalised force F (toward +u) while moving in `direction`,
/// and each cylinder's force along its travel. p < 0 means the load assists the motion.
struct LinePressure {
  FedChambers fed;
  double pressure_Pa = 0.0;
  std::array<double, 2> cylinder_force_N{};
};
LinePressure line_pressure(const SteeringAxle& axle, const AxleState& state, double force_N, int direction);

/// The oil the steering unit meters between two states reached by moving in one direction (each
/// travel is monotone in u between the stops, so this is exact): Σ a_i·|x_i(to) − x_i(from)|.
double metered_volume_m3(const SteeringAxle& axle, const AxleState& from, const AxleState& to);

}  // namespace dutycycle

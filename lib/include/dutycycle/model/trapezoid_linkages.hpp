#pragma once
// The steering trapezoid and its two actuations (model.md §13): a single cylinder on one
// knuckle, or one differential cylinder per knuckle, cross-plumbed. Geometry as points in the
// axle's plan view, straight ahead.
//
// Axle frame: origin midway between the kingpins, X lateral toward the right wheel, Y forward
// (the direction of travel), Z up; the linkage lies in the plane Z = 0. Each knuckle turns
// about its kingpin O; the hub angle γ > 0 turns both knuckles clockwise seen from above
// ("steering right", model.md §3), so a point P0 of a knuckle moves to O + Rz(−γ)(P0 − O).
#include <string>

#include "dutycycle/model/bench.hpp"

namespace dutycycle {

/// The catalog's `steering_linkage.type` (model.md §13); `through-rod` (model.md §3) when absent.
enum class LinkageType { through_rod, single_cylinder, twin_cylinder };
const char* to_string(LinkageType type);  ///< "through-rod", "single-cylinder", "twin-cylinder"

/// A point of the axle's plan view, m.
struct PlanPoint {
  double x_m = 0.0;  ///< lateral, toward the right wheel
  double y_m = 0.0;  ///< longitudinal, forward
};

enum class Side { right = 0, left = 1 };
const char* to_string(Side side);  ///< "right" or "left"

/// The four-bar of the front axle: two knuckle arms joined by one track rod (all straight ahead).
struct SteeringTrapezoid {
  PlanPoint kingpin_R, kingpin_L;     ///< O_R, O_L: where each kingpin axis meets the linkage plane
  PlanPoint arm_R, arm_L;             ///< A_R, A_L: the track rod's ball joints on the knuckle arms
  double track_rod_length_m = 0.0;    ///< |A_R A_L|; must equal the points' distance (a typo guard)
  double inner_lock_angle_rad = 0.0;  ///< the steering stops: the inner wheel's hub angle at each lock
};

/// A steering cylinder between the axle beam and a knuckle: the barrel pivots on the beam at
/// `base`, the rod's eye on the knuckle at `rod_end` (straight ahead). Ball joints at both ends.
struct KnuckleCylinderGeometry {
  HydraulicCylinder cylinder;       ///< bore, rod, stroke; a differential cylinder (through_rod false)
  double retracted_length_m = 0.0;  ///< pin-to-pin length fully retracted; + stroke fully extended
  PlanPoint base;                   ///< C, fixed to the axle beam
  PlanPoint rod_end;                ///< D, on the knuckle, straight ahead
};

/// `single-cylinder`: the trapezoid driven by one cylinder on one knuckle.
struct SingleCylinderLinkage {
  SteeringTrapezoid trapezoid;
  Side cylinder_side = Side::right;  ///< the knuckle the cylinder's rod acts on
  KnuckleCylinderGeometry cylinder;
  bool representative = true;
};

/// `twin-cylinder`: the trapezoid driven by one differential cylinder per knuckle,
/// cross-plumbed (the bore side of one with the annulus side of the other, model.md §13).
struct TwinCylinderLinkage {
  SteeringTrapezoid trapezoid;
  KnuckleCylinderGeometry cylinder_R, cylinder_L;
  bool representative = true;
};

/// Physical-sense checks that need no kinematics (the sweeps over the lock range live with the
/// kinematics, kinematics/trapezoid_axle.hpp). Messages start with `where` and name the key
/// as a JSON pointer under `/steering_linkage`.
void check_trapezoid(const SteeringTrapezoid& trapezoid, const std::string& where);
void check_knuckle_cylinder(const KnuckleCylinderGeometry& cylinder, const PlanPoint& kingpin,
                            const std::string& where, const std::string& key);
void check_single_cylinder_linkage(const SingleCylinderLinkage& linkage, const std::string& where);
void check_twin_cylinder_linkage(const TwinCylinderLinkage& linkage, const std::string& where);

/// The JSON pointer of a cylinder's object in the catalog (for messages).
std::string cylinder_key(const SingleCylinderLinkage& linkage);
std::string cylinder_key(Side side);  ///< twin-cylinder: /steering_linkage/cylinders/<side>

}  // namespace dutycycle

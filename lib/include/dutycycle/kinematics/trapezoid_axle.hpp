#pragma once
// The steering trapezoid's axles (model.md §13) behind the SteeringAxle interface.
//
// Both knuckles are joined by the track rod (track_rod_closure.hpp), so either hub angle fixes
// the other. The end stops are the axle's steering stops: the right lock where the right (inner)
// wheel reaches the lock angle, the left lock where the left one does. Construction sweeps the
// lock range and rejects, naming the key, a linkage that cannot reach a lock, one whose track
// rod lines up with an arm (a toggle) or whose cylinder's axis passes its kingpin inside the
// range, and a cylinder whose stroke does not cover the range.
//
//  - single-cylinder: one cylinder of travel x = L − L0 on one knuckle; u = σ·x with σ = ±1 the
//    sign that makes u > 0 steer right. Forward closed form: L → that knuckle's γ
//    (knuckle_cylinder.hpp) → the other's by the track rod. dγ_c/du = σ/L', d²γ_c/du² =
//    −σ·L''·(dγ_c/du)³.
//  - twin-cylinder: one cylinder per knuckle; u = (σ_R·x_R + σ_L·x_L)/2, the mean travel toward
//    steering right. u(γR) is closed form; γR(u) is a one-dimensional root (safeguarded
//    Newton), then du/dγR = (σ_R L_R' + σ_L L_L' g')/2, d²u/dγR² = (σ_R L_R'' + σ_L(L_L'' g'² +
//    L_L' g''))/2, dγR/du = 1/u', d²γR/du² = −u''/u'³. Cross-plumbing needs σ_R = −σ_L.
#include <memory>
#include <string>

#include "dutycycle/core/monotone_inverse.hpp"
#include "dutycycle/kinematics/knuckle_cylinder.hpp"
#include "dutycycle/kinematics/steering_axle.hpp"
#include "dutycycle/kinematics/track_rod_closure.hpp"

namespace dutycycle {

/// Where the linkage's points are at one pose (for drawings and checks), axle frame, m.
struct TrapezoidPose {
  double gamma_R_rad = 0.0, gamma_L_rad = 0.0;
  PlanVector kingpin_R, kingpin_L, arm_R, arm_L;
  int cylinder_count = 0;
  std::array<PlanVector, 2> cylinder_base{}, cylinder_rod_end{};
};

class TrapezoidAxle : public SteeringAxle {
 public:
  const EndStops& end_stops() const override { return stops_; }
  AxleState at(double u_m) const override;
  double u_from_gamma_R(double gamma_R_rad) const override;

  /// u as a function of the right hub angle, closed form (no range check).
  virtual double u_at_gamma_R(double gamma_R_rad) const = 0;
  /// The hub-angle range: γR at the left lock (the right wheel outer) and at the right lock.
  double gamma_R_min() const { return gamma_R_min_; }
  double gamma_R_max() const { return gamma_R_max_; }
  double lock_angle() const { return lock_; }
  const TrackRodClosure& closure() const { return closure_; }
  /// The kingpin spacing t for the Ackermann condition (ackermann.hpp): |x_R − x_L|.
  double kingpin_spacing() const;
  /// The linkage's points at right hub angle γR.
  TrapezoidPose pose(double gamma_R_rad) const;
  /// The cylinders, in the order of chambers().
  const std::vector<KnuckleCylinder>& cylinders() const { return cylinders_; }
  const std::vector<Side>& cylinder_sides() const { return sides_; }
  /// σ_i: +1 if cylinder i extends while steering right, −1 if it retracts.
  int cylinder_sign(int i) const { return signs_[i]; }

 protected:
  TrapezoidAxle(const SteeringTrapezoid& trapezoid, const std::string& where);
  /// Adds a cylinder (its knuckle, geometry and catalog key) before finish().
  void add_cylinder(Side side, const KnuckleCylinderGeometry& geometry, const std::string& key);
  /// Sweeps the lock range (the checks above), then sets the end stops in u.
  void finish();
  /// The right hub angle at u (inside the stops).
  virtual double gamma_R_at(double u_m) const = 0;
  /// dγR/du and d²γR/du² at a pose, with g' and g'' of the track rod.
  virtual void right_hub_derivatives(double gamma_R, double gamma_L, const TrackRodClosure::Derivatives& g,
                                     double& dgR, double& d2gR) const = 0;
  /// The other knuckle's hub angle; throws Error(internal) if the track rod cannot reach
  /// (the sweep excludes that inside the stops).
  double other_angle(Side known, double gamma_known) const;
  /// The hub angle of cylinder i's knuckle at a pose.
  double cylinder_gamma(int i, double gamma_R, double gamma_L) const {
    return sides_[i] == Side::right ? gamma_R : gamma_L;
  }

  TrackRodClosure closure_;
  double lock_ = 0.0;
  double gamma_R_min_ = 0.0, gamma_R_max_ = 0.0;
  EndStops stops_{0.0};
  std::string where_;
  std::vector<KnuckleCylinder> cylinders_;
  std::vector<KnuckleCylinderGeometry> geometry_;
  std::vector<Side> sides_;
  std::vector<std::string> keys_;
  std::vector<int> signs_;
};

class SingleCylinderAxle final : public TrapezoidAxle {
 public:
  SingleCylinderAxle(const SingleCylinderLinkage& linkage, const std::string& where = "");
  LinkageType type() const override { return LinkageType::single_cylinder; }
  double u_at_gamma_R(double gamma_R_rad) const override;

 private:
  double gamma_R_at(double u_m) const override;
  void right_hub_derivatives(double gamma_R, double gamma_L, const TrackRodClosure::Derivatives& g,
                             double& dgR, double& d2gR) const override;
};

class TwinCylinderAxle final : public TrapezoidAxle {
 public:
  TwinCylinderAxle(const TwinCylinderLinkage& linkage, const std::string& where = "");
  LinkageType type() const override { return LinkageType::twin_cylinder; }
  double u_at_gamma_R(double gamma_R_rad) const override;

 private:
  void u_and_slope(double gamma_R, double& u, double& du_dgR) const;
  void tabulate();
  HermiteTable guess_;  ///< γR(u), the root's start
  double gamma_R_at(double u_m) const override;
  void right_hub_derivatives(double gamma_R, double gamma_L, const TrackRodClosure::Derivatives& g,
                             double& dgR, double& d2gR) const override;
};

}  // namespace dutycycle

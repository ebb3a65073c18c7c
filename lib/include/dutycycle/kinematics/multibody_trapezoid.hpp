#pragma once
// The independent multibody model of the trapezoid axles (model.md §13), on the constraint
// formulation of constraint_model.hpp: rigid bodies, joints as constraint equations,
// Newton–Raphson on the positions, velocities from the constraint Jacobian, forces from the
// Lagrange multipliers. It shares only the geometry input with the closed form
// (trapezoid_axle.hpp), none of its formulas: no triangle is solved in closed form, and the
// generalised coordinate's sign is found from its own velocity solve.
//
// Placement (global frame = the axle frame of model.md §13, the linkage plane Z = 0):
//  - Knuckles R and L: revolute to ground at the kingpin points O with axes tilted by δ about
//    the longitudinal axis, top inboard (k = (∓sin δ, 0, cos δ) for the right and left one, as
//    in multibody_axle.hpp); the hub angle γ is the knuckle's rotation about −k. With δ > 0 the
//    arm points leave the plane Z = 0; with δ = 0 the model is planar and equals the closed form.
//  - Track rod: one body, spherical to each knuckle at its arm point.
//  - Each cylinder: a barrel (spherical to ground at its base C) and a rod (spherical to its
//    knuckle at D), joined by a prismatic joint along C→D.
//  - Driver: single-cylinder σ·s = u; twin-cylinder (σ_R·s_R + σ_L·s_L)/2 = u (s a cylinder's
//    travel, σ = ±1 so that u > 0 steers right).
// single: 5 bodies, 30 coordinates, 28 equations (2 free spins: the track rod's and the
// cylinder's about their own axes); twin: 7 bodies, 42 coordinates, 39 equations (3 spins).
#include <array>

#include "dutycycle/kinematics/constraint_model.hpp"
#include "dutycycle/model/trapezoid_linkages.hpp"

namespace dutycycle {

class MultibodyTrapezoid {
 public:
  MultibodyTrapezoid(const SingleCylinderLinkage& linkage, double kingpin_angle_rad);
  MultibodyTrapezoid(const TwinCylinderLinkage& linkage, double kingpin_angle_rad);

  using Workspace = ConstraintWorkspace;
  Workspace workspace() const { return make_workspace(model_); }

  struct Solution {
    double u_m = 0.0;
    double gamma_R_rad = 0.0, gamma_L_rad = 0.0;
    double dgamma_R_du = 0.0, dgamma_L_du = 0.0;  ///< from the velocity solve with u̇ = 1
    double force_N = 0.0;  ///< generalised force along u from the driver's Lagrange multiplier
    int cylinder_count = 0;
    std::array<double, 2> travel_m{}, dtravel_du{};  ///< per cylinder (single: one; twin: right, left)
    double constraint_residual = 0.0;                ///< max |Φ| at the solution, m
    int iterations = 0;
  };

  /// Positions at u (continuing from the workspace's last solution), velocities, and the static
  /// generalised force that balances hub torques M_R, M_L (applied by the linkage in the +γ
  /// sense, model.md §4) together with forces along the cylinders (> 0 extending; e.g. those
  /// the hydraulics give, which then leave the driver nothing to carry). Throws Error(data) if
  /// Newton's method does not converge. The end stops belong to the closed form.
  Solution solve(Workspace& ws, double u_m, double M_R_Nm, double M_L_Nm,
                 const std::array<double, 2>& cylinder_force_N = {}) const;

  int cylinder_count() const { return static_cast<int>(barrel_.size()); }

 private:
  enum Body { knuckle_R = 0, knuckle_L = 1, track_rod = 2 };
  void build(const SteeringTrapezoid& trapezoid, double delta);
  void add_cylinder(int knuckle, const KnuckleCylinderGeometry& cylinder);
  /// Sets the driver's weights σ_i from a velocity solve at straight ahead.
  void orient_driver();
  double hub_angle(const ConstraintModel::Configuration& x, int side) const;

  ConstraintModel model_;
  Eigen::Vector3d k_[2];
  std::vector<int> barrel_, rod_, prismatic_;
};

}  // namespace dutycycle

#pragma once
// An independent multibody model of the steering axle, as the paper's ADAMS model builds it
// (§4.1): rigid bodies, joints as constraint equations, Newton–Raphson on the positions,
// velocities from the constraint Jacobian, forces from the Lagrange multipliers. It shares
// only the geometry input with the closed form (linkage_kinematics.hpp), none of its formulas.
//
// Placement of the 3-D points (global frame: X lateral toward the right wheel, the +u
// direction; Y longitudinal, the planar y axis of both sides; Z up; the linkage plane is Z = 0).
//  - Kingpin points O_R = (+c, 0, 0), O_L = (−c, 0, 0); c is arbitrary (it sets the rod length).
//  - Straight ahead, each side's planar frame has its x axis along the cylinder axis pointing
//    inboard: on the right x = −X, on the left x = +X; y = Y. So the crank ends are
//    A_R = O_R + (−a cos α0, a sin α0, 0) and A_L = O_L + (a cos α0, a sin α0, 0), and the tie
//    rods end on the cylinder axis (Y = h, Z = 0) at B, found by closing |AB| = l with Newton's
//    method on the inboard side.
//  - δ tilts each kingpin axis about the longitudinal axis through its O, top inboard:
//    k_R = (−sin δ, 0, cos δ), k_L = (sin δ, 0, cos δ). The knuckles turn about these axes, so
//    with δ > 0 the crank ends leave the plane Z = 0 and the 3-D result departs slightly from
//    the planar one; with δ = 0 the two coincide. The hub angle γ is the knuckle's rotation
//    about −k (that sign makes γ > 0 for u > 0, as model.md §3 defines it).
//  - Bodies: knuckle R, knuckle L, tie rod R, tie rod L, the through rod. Joints: revolute
//    knuckle–ground (5 equations each), spherical knuckle–tie rod and tie rod–rod (3 each),
//    prismatic rod–ground (5), and the rod's driven position X = u (1): 28 equations on 30
//    coordinates; the two left over are the tie rods' spins about their own axes, which carry
//    no load. Newton steps and velocities are the minimum-norm solutions, which keep the spins
//    at rest.
#include <array>
#include <string>

#include <Eigen/Core>

#include "dutycycle/kinematics/end_stops.hpp"
#include "dutycycle/model/tractor.hpp"

namespace dutycycle {

/// The multibody model of the axle: a constant description (no solve modifies it), as in
/// Pinocchio's Model/Data split; every solve takes a Data that holds its warm start.
class MultibodyAxle {
  static constexpr int bodies = 5, coordinates = 6 * bodies, equations = 28;
  struct Pose {
    Eigen::Vector3d r;
    Eigen::Matrix3d R;
  };
  using Configuration = std::array<Pose, bodies>;

 public:
  MultibodyAxle(const SteeringLinkage& linkage, double kingpin_angle_rad, double stroke_m);

  /// A solve's workspace: the poses of the last solution, where Newton's method starts next.
  class Data {
    friend class MultibodyAxle;
    Configuration last_;
  };
  /// A workspace starting straight ahead.
  Data make_data() const;

  struct Solution {
    double u_m = 0.0;
    double gamma_R_rad = 0.0, gamma_L_rad = 0.0;
    double beta_R_rad = 0.0, beta_L_rad = 0.0;    ///< tie rod against the Y axis
    double dgamma_R_du = 0.0, dgamma_L_du = 0.0;  ///< from the velocity solve with u̇ = 1
    double force_N = 0.0;                         ///< actuator force from the driver's Lagrange multiplier
    double constraint_residual = 0.0;             ///< max |Φ| at the solution, m
    int iterations = 0;
  };

  /// Solves the positions at rod position u (Newton's method from data's last solution), the
  /// velocities, and the static actuator force that balances hub torques M_R, M_L (applied by
  /// the linkage in the +γ sense, model.md §4). Throws Error(data) beyond the end stops or if
  /// Newton's method does not converge.
  Solution solve(Data& data, double u_m, double M_R_Nm, double M_L_Nm) const;

  /// The rod position at which the right hub stands at γR (TOMS 748 on γR(u) over the stroke).
  /// Throws Error(data) if the stroke does not reach γR.
  double u_from_gamma_R(Data& data, double gamma_R_rad) const;

  const EndStops& end_stops() const { return stops_; }

 private:
  void evaluate(const Configuration& q, double u, Eigen::VectorXd& phi, Eigen::MatrixXd& J) const;
  bool newton(Configuration& q, double u, int& iterations, double& residual) const;
  double hub_angle(const Configuration& q, int side) const;

  EndStops stops_;
  Eigen::Vector3d O_[2], k_[2], e1_[2], e2_[2];  // per side: 0 right, 1 left
  Eigen::Vector3d crank_local_[2], tie_rod_B_local_[2], rod_ball_local_[2];
  double h_;
  Configuration reference_;
};

}  // namespace dutycycle

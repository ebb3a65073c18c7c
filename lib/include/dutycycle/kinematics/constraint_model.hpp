#pragma once
// Rigid bodies joined by joints written as constraint equations Φ(x, u) = 0: the formulation of
// the paper's ADAMS model (§4.1) that multibody_axle.hpp uses, for any linkage built of
// revolute, spherical and prismatic joints and one driver (model.md §4, §13). The model is
// constant once built; everything a solve changes (the configuration, its warm start, the
// Jacobian) lives in a ConstraintWorkspace (Pinocchio's Model/Data habit), so one model serves
// several independent solves.
//
// Coordinates: per body its origin r and a small rotation δθ in world axes (R ← exp([δθ]×)·R),
// six per body. A point p_l of a body is at p = r + R·p_l, δp = δr − [R p_l]×·δθ. Newton steps
// and velocities are minimum-norm solutions of J·x = b, which keep the spins a joint layout
// leaves free (a rod between two ball joints turning about its own axis) at rest.
// Statics: the applied loads Q (force on δr, torque on δθ, world axes) and the constraint forces
// Jᵀλ balance, Q + Jᵀλ = 0; the driver's multiplier is the generalised force along u.
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace dutycycle {

class ConstraintModel {
 public:
  static constexpr int ground = -1;
  struct Pose {
    Eigen::Vector3d r;
    Eigen::Matrix3d R;
  };
  using Configuration = std::vector<Pose>;

  /// A body whose frame sits at `origin`, with the world's axes, in the reference configuration.
  int add_body(const Eigen::Vector3d& origin);
  /// Revolute joint to ground: the body's point at `point` stays, the body turns only about
  /// `axis` (a unit vector). Five equations.
  void add_revolute(int body, const Eigen::Vector3d& point, const Eigen::Vector3d& axis);
  /// Spherical joint: bodies a and b (either may be ground) keep the point at `point` (reference
  /// configuration) in common. Three equations.
  void add_spherical(int a, int b, const Eigen::Vector3d& point);
  /// Prismatic joint: b's origin slides along the line through it parallel to `axis` (a unit
  /// vector, reference) fixed in a, and b does not turn relative to a. Five equations. Returns
  /// the joint's index for travel() and the driver; its travel is zero in the reference.
  int add_prismatic(int a, int b, const Eigen::Vector3d& axis);
  /// The driver, the last equation: Σ w_j·s_j = u over the prismatic joints' travels s_j.
  void set_driver(std::vector<std::pair<int, double>> weighted_travels);

  int bodies() const { return static_cast<int>(reference_.size()); }
  int coordinates() const { return 6 * bodies(); }
  int equations() const;
  const Configuration& reference() const { return reference_; }

  /// Φ and its Jacobian at configuration x and driver value u.
  void evaluate(const Configuration& x, double u, Eigen::VectorXd& phi, Eigen::MatrixXd& J) const;
  /// A prismatic joint's travel, and its row of partial derivatives.
  double travel(const Configuration& x, int prismatic) const;
  Eigen::RowVectorXd travel_jacobian(const Configuration& x, int prismatic) const;

 private:
  struct Revolute {
    int body;
    Eigen::Vector3d point, local_point, axis, e1, e2;
  };
  struct Spherical {
    int a, b;
    Eigen::Vector3d local_a, local_b;  ///< in a's and b's frames (world point for ground)
  };
  struct Prismatic {
    int a, b;
    Eigen::Vector3d local_point_a;  ///< b's origin in a's frame, reference
    Eigen::Vector3d axis, f1, f2;   ///< in a's frame (and in b's: no relative turn)
  };
  Configuration reference_;
  std::vector<Revolute> revolutes_;
  std::vector<Spherical> sphericals_;
  std::vector<Prismatic> prismatics_;
  std::vector<std::pair<int, double>> driver_;
};

/// What one solve changes: the configuration (the next solve's warm start) and its Jacobian.
struct ConstraintWorkspace {
  ConstraintModel::Configuration x;
  double u = 0.0;
  Eigen::VectorXd phi;
  Eigen::MatrixXd J;
  int iterations = 0;
  double residual = 0.0;  ///< max |Φ| at the solution, m
};
ConstraintWorkspace make_workspace(const ConstraintModel& model);

/// Newton–Raphson on the positions at u, marching from the workspace's configuration in steps
/// of at most 5 mm of u (so the solve stays on its assembly branch); if that fails, the same
/// from the reference. Leaves Φ and J of the solution in the workspace. Throws Error(data) if
/// Newton's method does not converge.
void solve_positions(const ConstraintModel& model, ConstraintWorkspace& ws, double u);
/// The coordinates' rates for u̇ = 1 at the solved configuration: J·v = ∂Φ/∂u·(−1).
Eigen::VectorXd velocities_per_u(const ConstraintModel& model, const ConstraintWorkspace& ws);
/// The multipliers λ with Q + Jᵀλ = 0 at the solved configuration; the last is the driver's.
Eigen::VectorXd multipliers(const ConstraintModel& model, const ConstraintWorkspace& ws,
                            const Eigen::VectorXd& Q);

}  // namespace dutycycle

#pragma once
// The two pieces of linear algebra both constraint formulations share (the paper's five-body
// axle, multibody_axle.hpp, and the general ConstraintModel, constraint_model.hpp).
#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace dutycycle {

/// The cross-product matrix [v]×: [v]×·w = v × w.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// Minimum-norm solution of J x = b for a full-row-rank J: x = Jᵀ (J Jᵀ)⁻¹ b, which leaves the
/// motions J does not constrain (a rod's spin about its own axis) at rest.
inline Eigen::VectorXd minimum_norm(const Eigen::MatrixXd& J, const Eigen::VectorXd& b) {
  return J.transpose() * (J * J.transpose()).ldlt().solve(b);
}

}  // namespace dutycycle

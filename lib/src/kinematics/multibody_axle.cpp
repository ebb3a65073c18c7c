#include "dutycycle/kinematics/multibody_axle.hpp"

#include <cmath>

#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <boost/math/tools/roots.hpp>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/kinematics/rigid_body_algebra.hpp"

namespace dutycycle {
namespace {

enum Body { knuckle_R = 0, knuckle_L = 1, tie_rod_R = 2, tie_rod_L = 3, rod = 4 };

}  // namespace

MultibodyAxle::MultibodyAxle(const SteeringLinkage& k, double delta, double stroke_m)
    : stops_(stroke_m), h_(k.cylinder_axis_offset_m) {
  const double a = k.crank_length_m, l = k.tie_rod_length_m, alpha0 = k.straight_ahead_crank_angle_rad;
  const double c = a + l + 0.25;  // half the kingpin spacing: any value leaves a rod between the B's
  // Close the tie rod straight ahead: the inboard distance x_B from O along the cylinder axis
  // with |A0 B0| = l, by Newton's method on f(x) = (x − a cos α0)² + (h − a sin α0)² − l².
  const double Ax = a * std::cos(alpha0), Ay = a * std::sin(alpha0);
  double xB = Ax + l;
  for (int i = 0; i < 100; ++i) {
    const double f = (xB - Ax) * (xB - Ax) + (h_ - Ay) * (h_ - Ay) - l * l;
    const double step = f / (2.0 * (xB - Ax));
    xB -= step;
    if (std::abs(step) < 1e-16) break;
  }
  for (int side = 0; side < 2; ++side) {
    const double inboard = side == 0 ? -1.0 : 1.0;  // the planar x axis in global X
    O_[side] = Eigen::Vector3d(side == 0 ? c : -c, 0, 0);
    k_[side] = Eigen::Vector3d(inboard * std::sin(delta), 0, std::cos(delta));
    e1_[side] = Eigen::Vector3d::UnitY();  // ⟂ k
    e2_[side] = k_[side].cross(e1_[side]).normalized();
    crank_local_[side] = Eigen::Vector3d(inboard * Ax, Ay, 0);
    const Eigen::Vector3d B = O_[side] + Eigen::Vector3d(inboard * xB, h_, 0);
    const Eigen::Vector3d A = O_[side] + crank_local_[side];
    tie_rod_B_local_[side] = B - A;
    rod_ball_local_[side] = B - Eigen::Vector3d(0, h_, 0);
    reference_[knuckle_R + side] = {O_[side], Eigen::Matrix3d::Identity()};
    reference_[tie_rod_R + side] = {A, Eigen::Matrix3d::Identity()};
  }
  reference_[rod] = {Eigen::Vector3d(0, h_, 0), Eigen::Matrix3d::Identity()};
}

MultibodyAxle::Data MultibodyAxle::make_data() const {
  Data data;
  data.last_ = reference_;
  return data;
}

void MultibodyAxle::evaluate(const Configuration& q, double u, Eigen::VectorXd& phi,
                             Eigen::MatrixXd& J) const {
  phi.setZero(equations);
  J.setZero(equations, coordinates);
  int row = 0;
  const auto col_r = [](int body) { return 6 * body; };
  const auto col_theta = [](int body) { return 6 * body + 3; };
  // A point p_local on a body: p = r + R p_local, δp = δr − [R p_local]× δθ.
  const auto point = [&](int body, const Eigen::Vector3d& local, double sign) {
    const Eigen::Vector3d arm = q[body].R * local;
    J.block<3, 3>(row, col_r(body)) += sign * Eigen::Matrix3d::Identity();
    J.block<3, 3>(row, col_theta(body)) += -sign * skew(arm);
    return Eigen::Vector3d(q[body].r + arm);
  };
  // (R v_local)·e = 0 for a fixed world direction e: row (R v × e)ᵀ on δθ.
  const auto perpendicular = [&](int body, const Eigen::Vector3d& v_local, const Eigen::Vector3d& e) {
    const Eigen::Vector3d v = q[body].R * v_local;
    J.block<1, 3>(row, col_theta(body)) = v.cross(e).transpose();
    phi(row++) = v.dot(e);
  };
  for (int side = 0; side < 2; ++side) {
    const int knuckle = knuckle_R + side, tie_rod = tie_rod_R + side;
    // Revolute joint at the kingpin: the point O stays, the axis k stays.
    phi.segment<3>(row) = point(knuckle, Eigen::Vector3d::Zero(), 1.0) - O_[side];
    row += 3;
    perpendicular(knuckle, k_[side], e1_[side]);
    perpendicular(knuckle, k_[side], e2_[side]);
    // Spherical joint knuckle–tie rod at A.
    phi.segment<3>(row) =
        point(knuckle, crank_local_[side], 1.0) - point(tie_rod, Eigen::Vector3d::Zero(), -1.0);
    row += 3;
    // Spherical joint tie rod–rod at B.
    phi.segment<3>(row) =
        point(tie_rod, tie_rod_B_local_[side], 1.0) - point(rod, rod_ball_local_[side], -1.0);
    row += 3;
  }
  // Prismatic joint rod–ground along X on the cylinder axis, and the driven rod position.
  J(row, col_r(rod) + 1) = 1.0;
  phi(row++) = q[rod].r.y() - h_;
  J(row, col_r(rod) + 2) = 1.0;
  phi(row++) = q[rod].r.z();
  perpendicular(rod, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  perpendicular(rod, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
  perpendicular(rod, Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  J(row, col_r(rod)) = 1.0;
  phi(row++) = q[rod].r.x() - u;
}

bool MultibodyAxle::newton(Configuration& q, double u, int& iterations, double& residual) const {
  Eigen::VectorXd phi;
  Eigen::MatrixXd J;
  for (iterations = 0; iterations < 40; ++iterations) {
    evaluate(q, u, phi, J);
    residual = phi.cwiseAbs().maxCoeff();
    if (residual < 1e-15) return true;
    const Eigen::VectorXd step = minimum_norm(J, -phi);
    for (int body = 0; body < bodies; ++body) {
      q[body].r += step.segment<3>(6 * body);
      const Eigen::Vector3d dtheta = step.segment<3>(6 * body + 3);
      const double angle = dtheta.norm();
      if (angle > 0) q[body].R = Eigen::AngleAxisd(angle, dtheta / angle).toRotationMatrix() * q[body].R;
    }
    if (step.cwiseAbs().maxCoeff() < 1e-16) {
      evaluate(q, u, phi, J);
      residual = phi.cwiseAbs().maxCoeff();
      return residual < 1e-12;
    }
  }
  return false;
}

double MultibodyAxle::hub_angle(const Configuration& q, int side) const {
  // The knuckle is a rotation about k; its angle from the image of a vector ⟂ k. γ is about −k.
  const Eigen::Vector3d v = e1_[side], w = q[knuckle_R + side].R * v;
  return -std::atan2(v.cross(w).dot(k_[side]), v.dot(w));
}

MultibodyAxle::Solution MultibodyAxle::solve(Data& data, double u, double M_R, double M_L) const {
  stops_.require(u);
  Solution s;
  s.u_m = u;
  Configuration q = data.last_;
  if (!newton(q, u, s.iterations, s.constraint_residual)) {
    // Continue from straight ahead in small steps: each Newton start is then close.
    q = reference_;
    const int steps = 1 + static_cast<int>(std::ceil(std::abs(u) / 0.005));
    for (int i = 1; i <= steps; ++i)
      if (!newton(q, u * i / steps, s.iterations, s.constraint_residual))
        throw_data(
            fmt::format("multibody axle: Newton's method did not converge at u = {} m "
                        "(residual {} m)",
                        u * i / steps, s.constraint_residual));
  }
  data.last_ = q;
  s.gamma_R_rad = hub_angle(q, 0);
  s.gamma_L_rad = hub_angle(q, 1);
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d AB = q[tie_rod_R + side].R * tie_rod_B_local_[side];
    (side == 0 ? s.beta_R_rad : s.beta_L_rad) = std::acos(AB.y() / AB.norm());
  }

  Eigen::VectorXd phi;
  Eigen::MatrixXd J;
  evaluate(q, u, phi, J);
  // Velocities: J v = ∂Φ/∂u·(−u̇) with only the driver depending on u; u̇ = 1 gives dγ/du.
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(equations);
  rhs(equations - 1) = 1.0;
  const Eigen::VectorXd v = minimum_norm(J, rhs);
  s.dgamma_R_du = -v.segment<3>(6 * knuckle_R + 3).dot(k_[0]);
  s.dgamma_L_du = -v.segment<3>(6 * knuckle_L + 3).dot(k_[1]);

  // Statics: applied loads Q plus constraint forces Jᵀλ vanish. The soil's load on a knuckle
  // is the torque −M about the +γ axis (−k), i.e. +M·k; the driver's multiplier is the
  // actuator force on the rod along X.
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(coordinates);
  Q.segment<3>(6 * knuckle_R + 3) = M_R * k_[0];
  Q.segment<3>(6 * knuckle_L + 3) = M_L * k_[1];
  const Eigen::VectorXd lambda = (J * J.transpose()).ldlt().solve(-J * Q);
  s.force_N = lambda(equations - 1);
  return s;
}

double MultibodyAxle::u_from_gamma_R(Data& data, double gamma_R) const {
  const double h = stops_.half_stroke_m();
  const auto f = [&](double u) { return solve(data, u, 0, 0).gamma_R_rad - gamma_R; };
  const double lo = f(-h), hi = f(h);
  if (lo * hi > 0)
    throw_data(
        fmt::format("right hub angle {:.6f} deg is outside the stroke's range", units::rad_to_deg(gamma_R)));
  std::uintmax_t iterations = 100;
  const auto [a, b] = boost::math::tools::toms748_solve(
      f, -h, h, lo, hi, boost::math::tools::eps_tolerance<double>(50), iterations);
  return 0.5 * (a + b);
}

}  // namespace dutycycle

#include "dutycycle/kinematics/constraint_model.hpp"

#include <cmath>

#include <fmt/format.h>
#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "dutycycle/core/error.hpp"
#include "dutycycle/kinematics/rigid_body_algebra.hpp"

namespace dutycycle {
namespace {

/// Two unit vectors completing `axis` to an orthonormal frame.
void perpendiculars(const Eigen::Vector3d& axis, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  const Eigen::Vector3d helper =
      std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  e1 = axis.cross(helper).normalized();
  e2 = axis.cross(e1);
}

/// Fills rows of Φ and J, one equation at a time.
class Rows {
 public:
  Rows(const ConstraintModel::Configuration& x, Eigen::VectorXd& phi, Eigen::MatrixXd& J)
      : x_(x), phi_(phi), J_(J) {}
  /// A point of a body (ground: the local point is the world point), its rows added with `sign`
  /// into the next three rows; returns its position.
  Eigen::Vector3d point(int body, const Eigen::Vector3d& local, double sign) {
    if (body == ConstraintModel::ground) return local;
    const Eigen::Vector3d arm = x_[body].R * local;
    J_.block<3, 3>(row_, 6 * body) += sign * Eigen::Matrix3d::Identity();
    J_.block<3, 3>(row_, 6 * body + 3) += -sign * skew(arm);
    return x_[body].r + arm;
  }
  void close_vector(const Eigen::Vector3d& value) {
    phi_.segment<3>(row_) = value;
    row_ += 3;
  }
  /// (R_a u)·(R_b w) = 0 for directions fixed in bodies a and b (b may be ground).
  void perpendicular(int a, const Eigen::Vector3d& u_local, int b, const Eigen::Vector3d& w_local) {
    const Eigen::Vector3d u = x_[a].R * u_local;
    const Eigen::Vector3d w = b == ConstraintModel::ground ? w_local : Eigen::Vector3d(x_[b].R * w_local);
    J_.block<1, 3>(row_, 6 * a + 3) += u.cross(w).transpose();
    if (b != ConstraintModel::ground) J_.block<1, 3>(row_, 6 * b + 3) += w.cross(u).transpose();
    phi_(row_++) = u.dot(w);
  }
  /// Adds w·(d·v) to the current row, d = r_b − (r_a + R_a p_a), v = R_a v_local: the offset of
  /// b's origin from a's line, along a direction fixed in a.
  double offset_along(int a, int b, const Eigen::Vector3d& p_local, const Eigen::Vector3d& v_local,
                      double w) {
    const Eigen::Vector3d v = x_[a].R * v_local, d = x_[b].r - x_[a].r - x_[a].R * p_local;
    J_.block<1, 3>(row_, 6 * b) += w * v.transpose();
    J_.block<1, 3>(row_, 6 * a) += -w * v.transpose();
    J_.block<1, 3>(row_, 6 * a + 3) += w * v.cross(x_[b].r - x_[a].r).transpose();
    return w * d.dot(v);
  }
  void close_scalar(double value) { phi_(row_++) = value; }

 private:
  const ConstraintModel::Configuration& x_;
  Eigen::VectorXd& phi_;
  Eigen::MatrixXd& J_;
  int row_ = 0;
};

}  // namespace

int ConstraintModel::add_body(const Eigen::Vector3d& origin) {
  reference_.push_back({origin, Eigen::Matrix3d::Identity()});
  return bodies() - 1;
}

void ConstraintModel::add_revolute(int body, const Eigen::Vector3d& point, const Eigen::Vector3d& axis) {
  Revolute j{body, point, point - reference_[body].r, axis, {}, {}};
  perpendiculars(axis, j.e1, j.e2);
  revolutes_.push_back(j);
}

void ConstraintModel::add_spherical(int a, int b, const Eigen::Vector3d& point) {
  const auto local = [&](int body) {
    return body == ground ? point : Eigen::Vector3d(point - reference_[body].r);
  };
  sphericals_.push_back({a, b, local(a), local(b)});
}

int ConstraintModel::add_prismatic(int a, int b, const Eigen::Vector3d& axis) {
  Prismatic j{a, b, reference_[b].r - reference_[a].r, axis, {}, {}};
  perpendiculars(axis, j.f1, j.f2);
  prismatics_.push_back(j);
  return static_cast<int>(prismatics_.size()) - 1;
}

void ConstraintModel::set_driver(std::vector<std::pair<int, double>> weighted_travels) {
  driver_ = std::move(weighted_travels);
}

int ConstraintModel::equations() const {
  return 5 * static_cast<int>(revolutes_.size()) + 3 * static_cast<int>(sphericals_.size()) +
         5 * static_cast<int>(prismatics_.size()) + 1;
}

void ConstraintModel::evaluate(const Configuration& x, double u, Eigen::VectorXd& phi,
                               Eigen::MatrixXd& J) const {
  phi.setZero(equations());
  J.setZero(equations(), coordinates());
  Rows rows(x, phi, J);
  for (const Revolute& j : revolutes_) {
    rows.close_vector(rows.point(j.body, j.local_point, 1.0) - j.point);
    rows.perpendicular(j.body, j.axis, ground, j.e1);
    rows.perpendicular(j.body, j.axis, ground, j.e2);
  }
  for (const Spherical& j : sphericals_)
    rows.close_vector(rows.point(j.a, j.local_a, 1.0) - rows.point(j.b, j.local_b, -1.0));
  for (const Prismatic& j : prismatics_) {
    rows.close_scalar(rows.offset_along(j.a, j.b, j.local_point_a, j.f1, 1.0));
    rows.close_scalar(rows.offset_along(j.a, j.b, j.local_point_a, j.f2, 1.0));
    rows.perpendicular(j.a, j.axis, j.b, j.f1);
    rows.perpendicular(j.a, j.axis, j.b, j.f2);
    rows.perpendicular(j.a, j.f1, j.b, j.f2);
  }
  double drive = -u;
  for (const auto& [index, weight] : driver_) {
    const Prismatic& j = prismatics_[index];
    drive += rows.offset_along(j.a, j.b, j.local_point_a, j.axis, weight);
  }
  rows.close_scalar(drive);
}

double ConstraintModel::travel(const Configuration& x, int index) const {
  const Prismatic& j = prismatics_[index];
  return (x[j.b].r - x[j.a].r - x[j.a].R * j.local_point_a).dot(x[j.a].R * j.axis);
}

Eigen::RowVectorXd ConstraintModel::travel_jacobian(const Configuration& x, int index) const {
  const Prismatic& j = prismatics_[index];
  Eigen::VectorXd phi(1);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(1, coordinates());
  Rows rows(x, phi, J);
  rows.close_scalar(rows.offset_along(j.a, j.b, j.local_point_a, j.axis, 1.0));
  return J.row(0);
}

ConstraintWorkspace make_workspace(const ConstraintModel& model) {
  ConstraintWorkspace ws;
  ws.x = model.reference();
  return ws;
}

namespace {

bool newton(const ConstraintModel& model, ConstraintWorkspace& ws, double u) {
  for (ws.iterations = 0; ws.iterations < 40; ++ws.iterations) {
    model.evaluate(ws.x, u, ws.phi, ws.J);
    ws.residual = ws.phi.cwiseAbs().maxCoeff();
    if (ws.residual < 1e-15) return true;
    const Eigen::VectorXd step = minimum_norm(ws.J, -ws.phi);
    for (int body = 0; body < model.bodies(); ++body) {
      ws.x[body].r += step.segment<3>(6 * body);
      const Eigen::Vector3d dtheta = step.segment<3>(6 * body + 3);
      const double angle = dtheta.norm();
      if (angle > 0)
        ws.x[body].R = Eigen::AngleAxisd(angle, dtheta / angle).toRotationMatrix() * ws.x[body].R;
    }
    if (step.cwiseAbs().maxCoeff() < 1e-16) {
      model.evaluate(ws.x, u, ws.phi, ws.J);
      ws.residual = ws.phi.cwiseAbs().maxCoeff();
      return ws.residual < 1e-12;
    }
  }
  return false;
}

}  // namespace

namespace {

/// From the configuration at `from` to u in steps of at most 5 mm: each Newton start is then
/// close, so the solve stays on the assembly branch it started on (a far jump can converge to
/// another way of assembling the same joints, e.g. a knuckle turned half round).
bool march(const ConstraintModel& model, ConstraintWorkspace& ws, double from, double u) {
  const int steps = 1 + static_cast<int>(std::floor(std::abs(u - from) / 0.005));
  for (int i = 1; i <= steps; ++i)
    if (!newton(model, ws, i == steps ? u : from + (u - from) * i / steps)) return false;
  return true;
}

}  // namespace

void solve_positions(const ConstraintModel& model, ConstraintWorkspace& ws, double u) {
  // Ten metres is beyond any axle's stroke, and keeps the number of 5 mm steps small.
  if (!(std::abs(u) <= 10.0))
    throw_data(
        fmt::format("multibody linkage: driver value u = {} m is not a position of a steering actuator", u));
  const double from = ws.u;
  ws.u = u;
  if (march(model, ws, from, u)) return;
  // Start again from the reference (u = 0).
  ws.x = model.reference();
  if (!march(model, ws, 0.0, u))
    throw_data(fmt::format("multibody linkage: Newton's method did not converge at u = {} m (residual {} m)",
                           u, ws.residual));
}

Eigen::VectorXd velocities_per_u(const ConstraintModel& model, const ConstraintWorkspace& ws) {
  // Only the driver row depends on u, with ∂Φ/∂u = −1.
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(model.equations());
  rhs(model.equations() - 1) = 1.0;
  return minimum_norm(ws.J, rhs);
}

Eigen::VectorXd multipliers(const ConstraintModel&, const ConstraintWorkspace& ws, const Eigen::VectorXd& Q) {
  return (ws.J * ws.J.transpose()).ldlt().solve(-ws.J * Q);
}

}  // namespace dutycycle

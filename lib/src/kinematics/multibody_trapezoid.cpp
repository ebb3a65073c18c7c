#include "dutycycle/kinematics/multibody_trapezoid.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace dutycycle {
namespace {

Eigen::Vector3d in_plane(const PlanPoint& p) { return {p.x_m, p.y_m, 0.0}; }

}  // namespace

MultibodyTrapezoid::MultibodyTrapezoid(const SingleCylinderLinkage& k, double delta) {
  build(k.trapezoid, delta);
  add_cylinder(k.cylinder_side == Side::right ? knuckle_R : knuckle_L, k.cylinder);
  orient_driver();
}

MultibodyTrapezoid::MultibodyTrapezoid(const TwinCylinderLinkage& k, double delta) {
  build(k.trapezoid, delta);
  add_cylinder(knuckle_R, k.cylinder_R);
  add_cylinder(knuckle_L, k.cylinder_L);
  orient_driver();
}

void MultibodyTrapezoid::build(const SteeringTrapezoid& t, double delta) {
  const PlanPoint kingpins[2] = {t.kingpin_R, t.kingpin_L};
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d O = in_plane(kingpins[side]);
    const double inboard = O.x() > 0 ? -1.0 : 1.0;  // toward the axle's middle
    k_[side] = Eigen::Vector3d(inboard * std::sin(delta), 0, std::cos(delta));
    model_.add_body(O);
    model_.add_revolute(side, O, k_[side]);
  }
  model_.add_body(in_plane(t.arm_R));
  model_.add_spherical(knuckle_R, track_rod, in_plane(t.arm_R));
  model_.add_spherical(knuckle_L, track_rod, in_plane(t.arm_L));
}

void MultibodyTrapezoid::add_cylinder(int knuckle, const KnuckleCylinderGeometry& c) {
  const Eigen::Vector3d C = in_plane(c.base), D = in_plane(c.rod_end);
  const int barrel = model_.add_body(C), rod = model_.add_body(D);
  model_.add_spherical(ConstraintModel::ground, barrel, C);
  model_.add_spherical(knuckle, rod, D);
  prismatic_.push_back(model_.add_prismatic(barrel, rod, (D - C).normalized()));
  barrel_.push_back(barrel);
  rod_.push_back(rod);
}

void MultibodyTrapezoid::orient_driver() {
  // Drive the first cylinder's travel, and read at straight ahead which way each travel goes
  // while the right hub turns toward +γ (steering right).
  model_.set_driver({{prismatic_[0], 1.0}});
  Workspace ws = workspace();
  solve_positions(model_, ws, 0.0);
  const Eigen::VectorXd v = velocities_per_u(model_, ws);
  const double dgR = -v.segment<3>(6 * knuckle_R + 3).dot(k_[0]);
  std::vector<std::pair<int, double>> weights;
  for (int i = 0; i < cylinder_count(); ++i) {
    const double rate = model_.travel_jacobian(ws.x, prismatic_[i]).dot(v);  // ds_i per ds_0
    const double sigma = (rate > 0) == (dgR > 0) ? 1.0 : -1.0;
    weights.emplace_back(prismatic_[i], sigma / cylinder_count());
  }
  model_.set_driver(weights);
}

double MultibodyTrapezoid::hub_angle(const ConstraintModel::Configuration& x, int side) const {
  // The knuckle turns about k; its angle from the image of a vector ⟂ k; γ is about −k.
  const Eigen::Vector3d v = Eigen::Vector3d::UnitY(), w = x[side].R * v;
  return -std::atan2(v.cross(w).dot(k_[side]), v.dot(w));
}

MultibodyTrapezoid::Solution MultibodyTrapezoid::solve(Workspace& ws, double u, double M_R, double M_L,
                                                       const std::array<double, 2>& cylinder_force) const {
  solve_positions(model_, ws, u);
  Solution s;
  s.u_m = u;
  s.iterations = ws.iterations;
  s.constraint_residual = ws.residual;
  s.gamma_R_rad = hub_angle(ws.x, knuckle_R);
  s.gamma_L_rad = hub_angle(ws.x, knuckle_L);
  const Eigen::VectorXd v = velocities_per_u(model_, ws);
  s.dgamma_R_du = -v.segment<3>(6 * knuckle_R + 3).dot(k_[0]);
  s.dgamma_L_du = -v.segment<3>(6 * knuckle_L + 3).dot(k_[1]);
  s.cylinder_count = cylinder_count();

  // Statics: the soil's load on a knuckle is the torque −M about the +γ axis (−k), i.e. +M·k;
  // a cylinder pushing with F drives its rod along the barrel's axis and the barrel back.
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(model_.coordinates());
  Q.segment<3>(6 * knuckle_R + 3) = M_R * k_[0];
  Q.segment<3>(6 * knuckle_L + 3) = M_L * k_[1];
  for (int i = 0; i < s.cylinder_count; ++i) {
    s.travel_m[i] = model_.travel(ws.x, prismatic_[i]);
    s.dtravel_du[i] = model_.travel_jacobian(ws.x, prismatic_[i]).dot(v);
    const Eigen::Vector3d axis = (ws.x[rod_[i]].r - ws.x[barrel_[i]].r).normalized();
    Q.segment<3>(6 * rod_[i]) += cylinder_force[i] * axis;
    Q.segment<3>(6 * barrel_[i]) -= cylinder_force[i] * axis;
  }
  s.force_N = multipliers(model_, ws, Q)(model_.equations() - 1);
  return s;
}

}  // namespace dutycycle

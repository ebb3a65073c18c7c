#include "dutycycle/kinematics/axle_table.hpp"

#include <fmt/format.h>
#include <boost/math/tools/roots.hpp>

#include "dutycycle/core/error.hpp"
#include "dutycycle/core/number_format.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/kinematics/axle_statics.hpp"
#include "dutycycle/kinematics/multibody_axle.hpp"
#include "dutycycle/kinematics/multibody_trapezoid.hpp"
#include "dutycycle/kinematics/through_rod_axle.hpp"
#include "dutycycle/kinematics/trapezoid_axle.hpp"

namespace dutycycle {

std::string AxleTable::csv_header() const {
  std::string header;
  for (const AxleColumn& c : columns_) header += (header.empty() ? "" : ",") + c.name;
  return header + "\n";
}

std::string AxleTable::csv_row(const AxleRow& row) const {
  // 1 nm, 1e-9 degree, 1e-9 rad/m, 1 µN, 1e-6 bar: finer than the 1e-9 agreement the tests check.
  std::string line;
  for (std::size_t i = 0; i < row.size(); ++i)
    line += (i ? "," : "") + format_fixed(row[i], columns_[i].decimals);
  return line + "\n";
}

namespace {

/// The paper's axle: the closed form of model.md §3 and MultibodyAxle.
class ThroughRodTable final : public AxleTable {
 public:
  ThroughRodTable(const Tractor& t, const Bench& b, const ThroughRodAxle& axle, const SteeringUnit& unit)
      : axle_(axle),
        unit_(unit),
        multibody_(t.linkage, t.kingpin_angle_rad, b.steering_cylinder.stroke_m),
        data_(multibody_.make_data()) {
    columns_ = {{"u_m", 9, ""},
                {"wheel_angle_deg", 9, "deg"},
                {"gamma_R_deg", 9, "deg"},
                {"gamma_L_deg", 9, "deg"},
                {"dgamma_R_du_rad_per_m", 9, "rad/m"},
                {"dgamma_L_du_rad_per_m", 9, "rad/m"},
                {"beta_R_deg", 9, "deg"},
                {"beta_L_deg", 9, "deg"},
                {"force_N", 6, "relative"}};
  }
  AxleRow closed_form(double u, double M_R, double M_L) const override {
    const AxleKinematicState st = axle_.kinematics().at(u);
    return {u,
            units::rad_to_deg(unit_.wheel_angle_rad(u)),
            units::rad_to_deg(st.gamma_R_rad),
            units::rad_to_deg(st.gamma_L_rad),
            st.dgamma_R_du,
            st.dgamma_L_du,
            units::rad_to_deg(st.beta_R_rad),
            units::rad_to_deg(st.beta_L_rad),
            actuator_force_N(st, M_R, M_L)};
  }
  AxleRow multibody(double u, double M_R, double M_L) override {
    const MultibodyAxle::Solution s = multibody_.solve(data_, u, M_R, M_L);
    return {u,
            units::rad_to_deg(unit_.wheel_angle_rad(u)),
            units::rad_to_deg(s.gamma_R_rad),
            units::rad_to_deg(s.gamma_L_rad),
            s.dgamma_R_du,
            s.dgamma_L_du,
            units::rad_to_deg(s.beta_R_rad),
            units::rad_to_deg(s.beta_L_rad),
            s.force_N};
  }
  double multibody_u_from_gamma_R(double gamma_R) override {
    return multibody_.u_from_gamma_R(data_, gamma_R);
  }

 private:
  const ThroughRodAxle& axle_;
  const SteeringUnit& unit_;
  MultibodyAxle multibody_;
  MultibodyAxle::Data data_;
};

/// The trapezoid axles: their closed form and MultibodyTrapezoid.
class TrapezoidTable final : public AxleTable {
 public:
  TrapezoidTable(const Tractor& t, const TrapezoidAxle& axle, const SteeringUnit& unit)
      : axle_(axle),
        unit_(unit),
        multibody_(t.linkage_type == LinkageType::twin_cylinder
                       ? MultibodyTrapezoid(*t.twin_cylinder, t.kingpin_angle_rad)
                       : MultibodyTrapezoid(*t.single_cylinder, t.kingpin_angle_rad)),
        workspace_(multibody_.workspace()) {
    columns_ = {{"u_m", 9, ""},
                {"wheel_angle_deg", 9, "deg"},
                {"gamma_R_deg", 9, "deg"},
                {"gamma_L_deg", 9, "deg"},
                {"dgamma_R_du_rad_per_m", 9, "rad/m"},
                {"dgamma_L_du_rad_per_m", 9, "rad/m"}};
    for (Side side : axle.cylinder_sides())
      columns_.push_back({fmt::format("cylinder_{}_length_m", to_string(side)), 9, "m"});
    columns_.push_back({"force_N", 6, "relative"});
    columns_.push_back({"p_plus_u_bar", 6, "relative"});
    columns_.push_back({"p_minus_u_bar", 6, "relative"});
  }
  AxleRow closed_form(double u, double M_R, double M_L) const override {
    const AxleState st = axle_.at(u);
    std::array<double, 2> length{}, rate{};
    for (int i = 0; i < st.cylinder_count; ++i) {
      length[i] = axle_.cylinders()[i].straight_ahead_length() + st.cylinders[i].travel_m;
      rate[i] = st.cylinders[i].dtravel_du;
    }
    return row(u, st.gamma_R_rad, st.gamma_L_rad, st.dgamma_R_du, st.dgamma_L_du, length, rate,
               actuator_force_N(st, M_R, M_L));
  }
  AxleRow multibody(double u, double M_R, double M_L) override {
    const MultibodyTrapezoid::Solution s = multibody_.solve(workspace_, u, M_R, M_L);
    std::array<double, 2> length{};
    for (int i = 0; i < s.cylinder_count; ++i)
      length[i] = axle_.cylinders()[i].straight_ahead_length() + s.travel_m[i];
    return row(u, s.gamma_R_rad, s.gamma_L_rad, s.dgamma_R_du, s.dgamma_L_du, length, s.dtravel_du,
               s.force_N);
  }
  double multibody_u_from_gamma_R(double gamma_R) override {
    const auto f = [&](double u) { return multibody_.solve(workspace_, u, 0, 0).gamma_R_rad - gamma_R; };
    const double lo = axle_.u_min(), hi = axle_.u_max(), f_lo = f(lo), f_hi = f(hi);
    // A value printed to 1e-9 degree and read back is still the end stop (as the closed form).
    constexpr double slack = 1e-9 * units::rad_per_deg;
    if (std::abs(f_hi) <= slack) return hi;
    if (std::abs(f_lo) <= slack) return lo;
    if (f_lo * f_hi > 0)
      throw_data(
          fmt::format("right hub angle {:.6f} deg is outside the lock range", units::rad_to_deg(gamma_R)));
    std::uintmax_t iterations = 100;
    const auto [a, b] = boost::math::tools::toms748_solve(
        f, lo, hi, f_lo, f_hi, boost::math::tools::eps_tolerance<double>(50), iterations);
    return 0.5 * (a + b);
  }

 private:
  /// The row from a pose's angles, rates and the cylinders' lengths and travel rates; the
  /// pressures from the fed area these rates give (each model its own).
  AxleRow row(double u, double gR, double gL, double dgR, double dgL, const std::array<double, 2>& length,
              const std::array<double, 2>& rate, double force) const {
    AxleRow r = {
        u,  units::rad_to_deg(unit_.wheel_angle_rad(u)), units::rad_to_deg(gR), units::rad_to_deg(gL), dgR,
        dgL};
    const int n = static_cast<int>(axle_.cylinders().size());
    for (int i = 0; i < n; ++i) r.push_back(length[i]);
    r.push_back(force);
    const int line = force >= 0 ? 1 : -1;  // the line that pushes the way the force does
    const double p = units::Pa_to_bar(std::abs(force) / fed_area_m2(axle_, rate, n, line));
    r.push_back(line > 0 ? p : 0.0);
    r.push_back(line > 0 ? 0.0 : p);
    return r;
  }

  const TrapezoidAxle& axle_;
  const SteeringUnit& unit_;
  MultibodyTrapezoid multibody_;
  MultibodyTrapezoid::Workspace workspace_;
};

}  // namespace

std::unique_ptr<AxleTable> make_axle_table(const Tractor& tractor, const Bench& bench,
                                           const SteeringAxle& axle, const SteeringUnit& unit) {
  if (axle.type() == LinkageType::through_rod)
    return std::make_unique<ThroughRodTable>(tractor, bench, static_cast<const ThroughRodAxle&>(axle), unit);
  return std::make_unique<TrapezoidTable>(tractor, static_cast<const TrapezoidAxle&>(axle), unit);
}

}  // namespace dutycycle

#include "dutycycle/terramechanics/transient/wheel_sinkage.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/rolling_arc.hpp"
#include "dutycycle/terramechanics/transient/tread_depth.hpp"

namespace dutycycle {
namespace {

/// The sinkage of the one-sided arc with this wheel's k (model.md §10's rolling arc, where the
/// minimal imprint's rescaled C stands for Bekker's); r when even θ_f = 90° cannot carry W.
double one_sided_arc_sinkage(const ContactSolution& contact, double r, double b) {
  const std::optional<double> theta_f = load_balance_angle(
      contact.pressure_coefficient_Pa, contact.exponent_n, b, r, contact.wheel_load_N, 1.0);
  return theta_f ? r * (1.0 - std::cos(*theta_f)) : r;
}

void check_sinkage_input(double value, const char* what) {
  if (!std::isfinite(value))
    throw_data(fmt::format("sinkage field: {} is {}: expected a finite value", what, value));
}

/// z_p at the lattice's nodes from the memory, as the balance asks for them.
class MemoryAtLattice final : public LatticePlasticSource {
 public:
  MemoryAtLattice(const WheelSinkageModel& m, SinkageMemory& memory) : m_(m), memory_(memory) {}
  void fill(int begin, int end, std::vector<double>& plastic) override {
    memory_values_on_lattice(m_.grid, memory_, m_.lattice, begin, end, plastic);
  }

 private:
  const WheelSinkageModel& m_;
  SinkageMemory& memory_;
};

/// One balance: the soil moved by the motion over dt, the crossings pressed on the way, the
/// balance solved from the last sinkage (advanced by its last rate: Newton then starts within
/// the step's change of the rate), the state accepted.
SinkageOutputs balance_substep(const WheelSinkageModel& m, WheelSinkageState& st, const SoilMotion& motion,
                               double W, double dt) {
  SinkageOutputs out;
  out.remapped = follow_wheel(m.grid, st.memory, motion, dt, st.sinkage_m);
  press(m.grid, st.memory, st.sinkage_m, st.sinkage_m, true);
  const TreadLattice& t = m.lattice;
  SoilLoadingLaw law = m.law;
  if (st.modulus > 0.0) law.modulus = st.modulus;
  MemoryAtLattice source(m, st.memory);
  const BalanceResult balance = solve_vertical_balance(t, law, source, plastic_bound(st.memory), W,
                                                       st.sinkage_m + st.sinkage_rate_m_per_s * dt,
                                                       m.max_sinkage_m, st.balance, st.stress_Pa);
  const double before = st.sinkage_m;
  st.sinkage_m = balance.sinkage_m;
  st.sinkage_rate_m_per_s = dt > 0.0 ? (st.sinkage_m - before) / dt : 0.0;
  press(m.grid, st.memory, st.sinkage_m, before);
  const NormalStressResistance resistance =
      normal_stress_resistance(t, st.stress_Pa, balance.first_interval, balance.end_interval);
  out.sinkage_m = st.sinkage_m;
  out.vertical_force_N = balance.vertical_force_N;
  out.rolling_resistance_N = resistance.force_N;
  out.rolling_resistance_y_moment_Nm = resistance.y_moment_Nm;
  out.evaluations = balance.evaluations;
  return out;
}

}  // namespace

WheelSinkageModel make_wheel_sinkage_model(const Soil& soil, const Tyre& tyre, const ContactSolution& contact,
                                           const SinkageFieldOptions& o, const std::string& where) {
  const std::string prefix = message_prefix(where);
  if (soil.rigid)
    throw_data(
        fmt::format("{}the rigid surface \"{}\" has no sinkage field: a tyre on it keeps the static "
                    "patch (model.md §14)",
                    prefix, soil.id));
  const double Ke = o.unloading_modulus_Pa_per_m;
  if (!(std::isfinite(Ke) && Ke > 0))
    throw_data(
        fmt::format("{}elastic unloading modulus {} Pa/m: expected a positive, finite value", prefix, Ke));
  if (o.subdivisions < 1 || o.subdivisions > 64)
    throw_data(fmt::format("{}sinkage field: {} lattice intervals per cell: expected [1, 64]", prefix,
                           o.subdivisions));
  if (o.lattice_rows < 1 || o.lattice_rows > 1000)
    throw_data(fmt::format("{}sinkage field: {} lattice rows across the tyre: expected [1, 1000]", prefix,
                           o.lattice_rows));
  WheelSinkageModel m;
  m.radius_m = tyre.radius_m;
  m.width_m = tyre.width_m;
  const double r = m.radius_m, b = m.width_m;
  // k = C/r^n of §5 for this wheel (Bekker's, or rescaled by the minimal imprint or a forced
  // sinkage), so that the wheel at rest is §5's wheel.
  m.law = {contact.pressure_coefficient_Pa / std::pow(r, contact.exponent_n), contact.exponent_n, Ke};
  m.static_sinkage_m = contact.sinkage_m;
  m.static_half_length_m = r * std::sin(contact.theta_s_rad);
  m.max_sinkage_m = std::min(r, 1.5 * std::max(contact.sinkage_m, one_sided_arc_sinkage(contact, r, b)));
  const double reach = tread_half_length_m(r, m.max_sinkage_m);
  m.grid = make_sinkage_memory_grid(r, b, reach, o.margin_along_m.value_or(contact.contact_length_m),
                                    o.margin_across_m.value_or(b), o.cells_across);
  m.lattice = make_tread_lattice(r, b, reach, m.grid.cell_m / o.subdivisions, o.lattice_rows);
  return m;
}

WheelSinkageState make_wheel_sinkage_state(const WheelSinkageModel& m) {
  WheelSinkageState st;
  st.memory = make_sinkage_memory(m.grid);
  start_in_pit(m.grid, st.memory, m.static_sinkage_m, m.static_half_length_m);
  st.sinkage_m = m.static_sinkage_m;
  st.balance = make_balance_workspace(m.lattice);
  st.stress_Pa.assign(std::size_t(m.lattice.nodes - 1) * m.lattice.rows, 0.0);
  return st;
}

SinkageOutputs step_sinkage(const WheelSinkageModel& m, WheelSinkageState& st, const SoilMotion& motion,
                            double W, double dt) {
  check_sinkage_input(motion.centre_velocity_x_m_per_s, "the contact centre's forward velocity (m/s)");
  check_sinkage_input(motion.centre_velocity_y_m_per_s, "the contact centre's lateral velocity (m/s)");
  check_sinkage_input(motion.yaw_rate_rad_per_s, "the wheel's yaw rate (rad/s)");
  if (!(std::isfinite(dt) && dt >= 0))
    throw_data(fmt::format("sinkage field: time step {} s: expected a finite value >= 0", dt));
  if (!(std::isfinite(W) && W > 0))
    throw_data(fmt::format("sinkage field: wheel load {} N: expected a positive, finite value", W));
  // Sub-steps: the tread may move no more than one lattice interval per balance. A longer step
  // leaves the soil that passed under the lowest point between two balances pressed to the
  // depths of two poses a step apart, a crease inside one interval that the interval's linear
  // z_p rounds off, and the rounded strip carries k·s^n behind the axle: measured, a K_e → ∞ roll
  // on fertile loam stops 1.6 % (1 cm per balance) and 3.2 % (2 cm) short of the arc, and reaches
  // it to 1e-5 at 5 mm.
  const double corner = std::hypot(tread_half_length_m(m.radius_m, m.max_sinkage_m), m.width_m / 2.0);
  const double travel = dt * (std::hypot(motion.centre_velocity_x_m_per_s, motion.centre_velocity_y_m_per_s) +
                              std::abs(motion.yaw_rate_rad_per_s) * corner);
  const double pieces = std::ceil(travel / m.lattice.spacing_m);
  if (!(pieces <= 1e6))
    throw_data(
        fmt::format("sinkage field: a time step of {} s moves the tread {} m, more than a million "
                    "lattice intervals: expected a shorter step",
                    dt, travel));
  const int n = std::max(1, int(pieces));
  SinkageOutputs out;
  for (int i = 0; i < n; ++i) {
    out = balance_substep(m, st, motion, W, dt / n);
    out.substeps = n;
  }
  return out;
}

}  // namespace dutycycle

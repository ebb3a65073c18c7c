#include "dutycycle/terramechanics/transient/transient_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/transient/free_wheel_balance.hpp"
#include "dutycycle/terramechanics/transient/shear_field.hpp"

namespace dutycycle {
namespace {

constexpr int max_cells = 4096;
/// A sample that would need more sub-steps than this is an input error, not a workload.
constexpr int max_substeps = 1000000;

// The model's tables are integrated once, when it is built (never per sample), with adaptive
// rules: tanh-sinh for integrands with endpoint singularities. The contact model itself runs on
// fixed rules (model.md §8).
constexpr double tanh_sinh_tolerance = 1e-10;

template <class F>
double integrate_endpoint_singular(const F& f, double a, double b) {
  // Not const in Boost 1.74 (abscissas are extended lazily): one rule per thread.
  static thread_local boost::math::quadrature::tanh_sinh<double> rule;
  if (!(b > a)) return 0.0;
  return rule.integrate(f, a, b, tanh_sinh_tolerance);
}

/// ∫_a^b f over the pieces between the sorted breakpoints inside (a, b): every integrand here has
/// its singular points (pressure edges, the arc's jump at θ = 0, kinks of τ) at breakpoints, where
/// tanh-sinh absorbs them.
template <class F>
double integrate_pieces(const F& f, double a, double b, std::vector<double> breaks) {
  breaks.push_back(a);
  breaks.push_back(b);
  std::sort(breaks.begin(), breaks.end());
  double sum = 0.0;
  for (std::size_t p = 0; p + 1 < breaks.size(); ++p) {
    const double lo = std::max(a, breaks[p]), hi = std::min(b, breaks[p + 1]);
    if (hi > lo) sum += integrate_endpoint_singular(f, lo, hi);
  }
  return sum;
}

void check_positive(double value, const std::string& what, const std::string& where) {
  if (!(std::isfinite(value) && value > 0))
    throw_data(fmt::format("{}{} {}: expected a positive, finite value", message_prefix(where), what, value));
}

void check_transient_options(const TransientOptions& options, const std::string& where) {
  check_positive(options.shear_deformation_modulus_m, "shear deformation modulus K_s (m)", where);
  check_positive(options.omega_eps_rad_per_s, "direction regularisation omega_eps (rad/s)", where);
  const TransientGrid grid = options.grid;
  if (grid.cells_x < 2 || grid.cells_x > max_cells || grid.cells_x % 2 != 0)
    throw_data(
        fmt::format("{}transient grid of {} cells along the heading: expected an even number in [2, {}]",
                    message_prefix(where), grid.cells_x, max_cells));
  if (grid.cells_y < 1 || grid.cells_y > max_cells)
    throw_data(fmt::format("{}transient grid of {} cells across the tyre: expected [1, {}]",
                           message_prefix(where), grid.cells_y, max_cells));
  if (options.kingpin_ground_offset_m &&
      !(std::isfinite(*options.kingpin_ground_offset_m) && *options.kingpin_ground_offset_m >= 0))
    throw_data(fmt::format("{}kingpin ground offset {} m: expected a finite value >= 0",
                           message_prefix(where), *options.kingpin_ground_offset_m));
}

/// Per column the largest capacity and axle moment of its cells, per cell the ratios to them
/// (exactly 1 where a column's cells are alike, so that a rigid surface's sums are today's). A
/// cell below 1e-12 of the largest capacity is out of contact: the tread's edge touching the
/// soil to round-off (a stress of 1e-16·k) must not decide whether a cell's j advances, or the
/// two wheels of a mirrored manoeuvre would part at the first cell that round-off touches.
void normalise_columns(const TransientModel& m, TransientState& st) {
  const double largest = *std::max_element(st.cell_capacity.begin(), st.cell_capacity.end());
  for (std::size_t c = 0; c < st.cell_capacity.size(); ++c)
    if (st.cell_capacity[c] < 1e-12 * largest)
      st.cell_capacity[c] = st.cell_moment[c] = st.cell_axle[c] = 0.0;
  for (int i = 0; i < m.nx; ++i) {
    const int c0 = field_index(m, i, 0);
    double T = 0.0, A = 0.0;
    for (int k = 0; k < m.ny; ++k) {
      T = std::max(T, st.cell_capacity[c0 + k]);
      A = std::max(A, st.cell_axle[c0 + k]);
    }
    st.col_capacity[i] = T;
    st.col_axle[i] = A;
    for (int k = 0; k < m.ny; ++k) {
      st.capacity_ratio[c0 + k] = T > 0.0 ? st.cell_capacity[c0 + k] / T : 0.0;
      st.axle_ratio[c0 + k] = A > 0.0 ? st.cell_axle[c0 + k] / A : 0.0;
    }
  }
}

/// The shear grid: nx uniform cells over |x| ≤ x_b, ny across the width b; centres, gaps and the
/// curvature weights of the interpolation.
void build_shear_grid(TransientModel& m, int nx, int ny, double half_length) {
  m.nx = nx;
  m.ny = ny;
  m.half_length_m = m.inner_half_length_m = half_length;
  const int half = m.nx / 2;
  m.outer_cells = 0;
  m.inner_cells = half;
  m.inner_width_m = m.outer_width_m = half_length / half;
  m.hy = m.width_m / m.ny;
  m.x_faces.resize(m.nx + 1);
  for (int f = 0; f <= half; ++f) {
    const double xf = f * m.inner_width_m;
    m.x_faces[half + f] = xf;
    m.x_faces[half - f] = -xf;
  }
  m.x_faces[m.nx] = half_length;  // exactly
  m.x_faces[0] = -half_length;
  for (int i = 0; i < m.nx; ++i) m.x.push_back(0.5 * (m.x_faces[i] + m.x_faces[i + 1]));
  for (int k = 0; k < m.ny; ++k) m.y.push_back(-m.width_m / 2.0 + (k + 0.5) * m.hy);
  for (int i = 0; i + 1 < m.nx; ++i) m.inv_centre_gap.push_back(1.0 / (m.x[i + 1] - m.x[i]));
  m.curvature_weights.assign(3 * m.nx, 0.0);
  for (int i = 1; i + 1 < m.nx; ++i) {
    const double h0 = m.x[i] - m.x[i - 1], h1 = m.x[i + 1] - m.x[i], span = h0 + h1;
    m.curvature_weights[3 * i] = 1.0 / (h0 * span);
    m.curvature_weights[3 * i + 1] = -(1.0 / h0 + 1.0 / h1) / span;
    m.curvature_weights[3 * i + 2] = 1.0 / (h1 * span);
  }
}

/// A rigid surface: the static patch's per-column integrals over the tread area r dθ dy of τ = μσ
/// (model.md §6), tanh-sinh between the patch edges and θ = 0.
void rigid_patch_tables(TransientModel& m, const Soil& soil) {
  const double r = m.radius_m, theta_s = m.contact.theta_s_rad;
  const int half = m.nx / 2;
  std::vector<double> theta_edge(m.nx + 1);
  for (int i = 0; i <= m.nx; ++i) theta_edge[i] = std::asin(std::clamp(m.x_faces[i] / r, -1.0, 1.0));
  theta_edge[half] = 0.0;
  theta_edge[m.nx] = theta_s;
  theta_edge[0] = -theta_s;
  const std::vector<double> breaks{-theta_s, theta_s, 0.0};
  const auto tau = [&](double theta) { return shear_limit_Pa(soil, contact_pressure_Pa(m.contact, theta)); };
  m.capacity_N.assign(m.nx, 0.0);
  m.first_moment_Nm.assign(m.nx, 0.0);
  m.axle_moment_N.assign(m.nx, 0.0);
  const double area = r * m.hy;  // the tread's area element r dθ dy, the column's width h_y
  for (int i = 0; i < m.nx; ++i) {
    const double a = theta_edge[i], z = theta_edge[i + 1];
    m.capacity_N[i] = area * integrate_pieces(tau, a, z, breaks);
    m.first_moment_Nm[i] =
        area * integrate_pieces([&](double t) { return tau(t) * r * std::sin(t); }, a, z, breaks);
    m.axle_moment_N[i] =
        area * integrate_pieces([&](double t) { return tau(t) * std::cos(t); }, a, z, breaks);
  }
  m.rolling_resistance_rigid_N = soil.rolling_resistance_coefficient * m.contact.wheel_load_N;
}

/// On soil: the sinkage field from §5's pit with the soil's K_e, the shear grid over the
/// lattice's reach and the map of its stresses onto the shear cells.
void soil_fields(TransientModel& m, const Soil& soil, const Tractor& tractor, const TransientOptions& options,
                 const std::string& where) {
  // Named by the soil's id, not `where` (the caller's tractor file): the use case names the
  // soil's catalog file.
  if (!soil.elastic_unloading_modulus_Pa_per_m)
    throw_data(
        fmt::format("soil \"{}\": the elastic unloading modulus K_e (elastic_unloading_modulus_Pa_per_m) "
                    "is missing: the transient preset needs it on a deformable soil (model.md §14)",
                    soil.id));
  SinkageFieldOptions field = options.sinkage_field;
  field.unloading_modulus_Pa_per_m = *soil.elastic_unloading_modulus_Pa_per_m;
  m.sinkage = make_wheel_sinkage_model(soil, tractor.tyre, m.contact, field, where);
  const TreadLattice& lattice = m.sinkage->lattice;
  build_shear_grid(m, options.grid.cells_x, options.grid.cells_y, lattice.x.back());
  m.capacity_map = make_shear_capacity_map(lattice, m.radius_m, m.x_faces, m.ny, m.width_m,
                                           shear_limit(soil, options.conventions));
  m.bulldozing = make_tread_bulldozing(soil, m.radius_m);
  m.bulldozes = options.conventions == ContactConventions::paper;
}

}  // namespace

TransientModel make_transient_model(const Soil& soil, const Tractor& tractor, const ContactSolution& contact,
                                    WheelSide side, const TransientOptions& options,
                                    const std::string& where) {
  check_transient_options(options, where);
  TransientModel m;
  m.side = side;
  m.wheel = options.wheel;
  m.conventions = options.conventions;
  m.rigid = soil.rigid;
  m.radius_m = tractor.tyre.radius_m;
  m.width_m = tractor.tyre.width_m;
  m.shear_modulus_m = options.shear_deformation_modulus_m;
  m.omega_eps_rad_per_s = options.omega_eps_rad_per_s;
  // The scm conventions start in §5's rigid pit without the minimal imprint, with SCM's k.
  m.contact = soil.rigid || options.conventions == ContactConventions::paper
                  ? contact
                  : scm_start_contact(soil, tractor.tyre, contact.wheel_load_N, where);
  m.static_terms =
      compute_torque_terms(soil, tractor, m.contact, {ModelPreset::extended, WheelFreedom::rolling});
  m.kingpin_ground_offset_m =
      options.kingpin_ground_offset_m.value_or(m.static_terms.kingpin_ground_offset_m);
  m.kingpin_y_m = -side_sign(side) * m.kingpin_ground_offset_m;
  m.cos_delta = std::cos(tractor.kingpin_angle_rad);
  m.k_c = soil.k_c;
  m.k_phi = soil.k_phi;
  if (soil.rigid) {
    build_shear_grid(m, options.grid.cells_x, options.grid.cells_y,
                     m.radius_m * std::sin(m.contact.theta_s_rad));
    rigid_patch_tables(m, soil);
  } else {
    soil_fields(m, soil, tractor, options, where);
  }
  return m;
}

TransientState make_transient_state(const TransientModel& m) {
  TransientState st;
  const std::size_t cells = std::size_t(m.nx) * std::size_t(m.ny);
  for (auto* v : {&st.jx, &st.jy, &st.jx_next, &st.jy_next, &st.bx, &st.by, &st.layer, &st.layer_toward,
                  &st.xx_jx, &st.xx_jy, &st.yy_jx, &st.yy_jy, &st.cell_capacity, &st.cell_moment,
                  &st.cell_axle, &st.capacity_ratio, &st.axle_ratio})
    v->assign(cells, 0.0);
  for (auto* v :
       {&st.shear_ux, &st.shear_uy, &st.shear_q, &st.shear_dq, &st.shear_inv_q, &st.shear_G, &st.shear_dG})
    v->assign(cells, 0.0);
  st.layer_inner.assign(cells, 0);
  for (auto* v : {&st.col_capacity, &st.col_axle, &st.col_bulldozing}) v->assign(m.nx, 0.0);
  if (m.sinkage) {
    st.sinkage = make_wheel_sinkage_state(*m.sinkage);
    st.capacity_scratch.assign(3 * std::size_t(m.nx) + std::size_t(m.capacity_map.intervals), 0.0);
  } else {  // the static patch: every cell of a column alike
    for (int i = 0; i < m.nx; ++i)
      for (int k = 0; k < m.ny; ++k) {
        const int c = field_index(m, i, k);
        st.cell_capacity[c] = m.capacity_N[i];
        st.cell_moment[c] = m.first_moment_Nm[i];
        st.cell_axle[c] = m.axle_moment_N[i];
      }
    normalise_columns(m, st);
  }
  return st;
}

namespace {

void check_finite(double value, const char* what) {
  if (!std::isfinite(value))
    throw_data(fmt::format("transient contact: {} is {}: expected a finite value", what, value));
}

/// Bulldozing (§6's side faces at the tread's depth): each face pushes the soil it moves into; its
/// lateral velocity over ground is v_K,y + ψ̇ x, its sign regularised per unit lever so that a
/// twist gives tanh(ψ̇/ω_ε) (§6).
double bulldozing_moment(const TransientModel& m, const TransientState& st, const WheelFrameMotion& w) {
  double bulldozing = 0.0;
  if (m.sinkage && m.bulldozes)
    for (int i = 0; i < m.nx; ++i)
      if (st.col_bulldozing[i] != 0.0)
        bulldozing += std::tanh((w.vky + w.yaw_rate * m.x[i]) / (m.omega_eps_rad_per_s * std::abs(m.x[i]))) *
                      st.col_bulldozing[i];
  return bulldozing;
}

/// Rolling resistance and the linkage's moment of it about K. On soil the horizontal part of the
/// normal stress (model.md §14), along −x̂ per lattice row: its moment about K is Σ(y − y_K)·dR for
/// the soil, the linkage's the opposite. On a rigid surface f_r·W at C against the rolling
/// direction, its sign's scale ω_ε·d making a pivot's tanh(ψ̇/ω_ε) of the extended preset (§10).
void rolling_resistance(const TransientModel& m, const SinkageOutputs& sinkage, double omega,
                        TransientOutputs& out) {
  const double Ky = m.kingpin_y_m;
  if (m.sinkage && m.conventions == ContactConventions::scm) {  // a vertical normal stress: none
    out.rolling_resistance_N = out.rolling_Nm = 0.0;
  } else if (m.sinkage) {
    out.rolling_resistance_N = sinkage.rolling_resistance_N;
    out.rolling_Nm = Ky * out.rolling_resistance_N - sinkage.rolling_resistance_y_moment_Nm;
  } else {
    out.rolling_resistance_N = m.rolling_resistance_rigid_N;
    out.rolling_Nm = 0.0;
    if (omega != 0.0 && m.kingpin_ground_offset_m > 0.0)
      out.rolling_Nm = Ky * out.rolling_resistance_N *
                       std::tanh(omega * m.radius_m / (m.omega_eps_rad_per_s * m.kingpin_ground_offset_m));
  }
}

/// What the free wheel balances besides the shear. §10's radial normal stress passes through the
/// axle; the scm conventions' vertical one has the moment Σσ·x·ΔA about it (model.md §14), and
/// where the shear cannot balance it the wheel skids at the edge of the ω it may take: between
/// locked and twice the rolling rate ω_roll = v_C·x̂/r, widened by the ω that slips the tread
/// K_s in one step (a pivot about C has ω_roll = 0).
FreeWheelLimits free_wheel_limits(const TransientModel& m, const TransientState& st,
                                  const WheelFrameMotion& w, double dt) {
  FreeWheelLimits limits;
  if (!m.sinkage || m.conventions != ContactConventions::scm) return limits;
  const double r = m.radius_m, roll = w.vcx / r, slack = m.shear_modulus_m / (r * dt);
  limits.offset_N = vertical_stress_axle_moment(m.sinkage->lattice, st.sinkage.stress_Pa) / r;
  limits.lowest_rad_per_s = std::min(0.0, 2.0 * roll) - slack;
  limits.highest_rad_per_s = std::max(0.0, 2.0 * roll) + slack;
  return limits;
}

/// One sub-step of length dt at constant inputs; γ is the hub angle at its end. On soil the
/// sinkage field first (model.md §14): its balance at the sub-step's end gives the stresses, and
/// with them each shear cell's capacity and the tread's depth for bulldozing; then the shear field
/// on them and the free wheel, which turns at the ω for which the tread's shear has no moment
/// about the axle.
TransientOutputs substep(const TransientModel& m, TransientState& st, const WheelMotion& motion, double gamma,
                         double dt) {
  const WheelFrameMotion w = wheel_frame_motion(m, motion, gamma, dt);
  SinkageOutputs sinkage;
  if (m.sinkage) {
    sinkage = step_sinkage(*m.sinkage, st.sinkage, SoilMotion{w.vcx, w.vcy, w.yaw_rate},
                           m.contact.wheel_load_N, dt);
    shear_capacity(m.capacity_map, st.sinkage.stress_Pa, st.cell_capacity, st.cell_moment, st.cell_axle,
                   st.capacity_scratch);
    normalise_columns(m, st);
    if (m.bulldozes) tread_bulldozing_columns(m.bulldozing, sinkage.sinkage_m, m.x_faces, st.col_bulldozing);
  }
  const double total_axle = advect_shear_field(m, st, w, dt);
  double omega = 0.0;
  bool skidding = false;
  ShearBalance e;
  if (m.wheel == WheelFreedom::rolling && total_axle > 0.0 && dt > 0.0) {
    omega = st.wheel_speed_rad_per_s;
    const double r = m.radius_m;
    const double scale = std::max({std::abs(w.vcx) / r, m.shear_modulus_m / (r * dt), 1e-6});
    e = solve_free_wheel(m, st, omega, scale, total_axle, r * dt, free_wheel_limits(m, st, w, dt), skidding);
  } else {
    if (m.wheel == WheelFreedom::rolling) omega = st.wheel_speed_rad_per_s;  // dt = 0: unchanged
    e = evaluate_shear(m, st, omega);
  }
  settle_shear_field(m, st, omega);
  st.wheel_speed_rad_per_s = omega;

  TransientOutputs out;
  out.shear_Nm = e.shear_Nm;
  out.shear_force_x_N = e.force_x_N;
  rolling_resistance(m, sinkage, omega, out);
  out.bulldozing_Nm = bulldozing_moment(m, st, w);
  out.lift_Nm = lift_torque_Nm(m.static_terms, gamma);
  out.hub_torque_Nm = m.cos_delta * (e.shear_Nm + out.rolling_Nm + out.bulldozing_Nm) + out.lift_Nm;
  out.mobilised_fraction = e.capacity_N > 0.0 ? e.mobilised_N / e.capacity_N : 0.0;
  out.wheel_speed_rad_per_s = omega;
  out.skidding = skidding;
  out.sinkage_m = m.sinkage ? st.sinkage.sinkage_m : m.contact.sinkage_m;
  return out;
}

}  // namespace

TransientOutputs step(const TransientModel& m, TransientState& st, const WheelMotion& motion, double dt) {
  check_finite(motion.hub_angle_rad, "the hub angle (rad)");
  check_finite(motion.hub_rate_rad_per_s, "the hub rate (rad/s)");
  check_finite(motion.kingpin_velocity_x_m_per_s, "the kingpin's forward velocity (m/s)");
  check_finite(motion.kingpin_velocity_y_m_per_s, "the kingpin's lateral velocity (m/s)");
  check_finite(motion.vehicle_yaw_rate_rad_per_s, "the vehicle yaw rate (rad/s)");
  check_finite(motion.vehicle_speed_m_per_s, "the vehicle speed (m/s)");
  if (!(std::isfinite(dt) && dt >= 0))
    throw_data(fmt::format("transient contact: time step {} s: expected a finite value >= 0", dt));
  if (m.wheel == WheelFreedom::locked &&
      (motion.vehicle_speed_m_per_s != 0.0 || motion.kingpin_velocity_x_m_per_s != 0.0 ||
       motion.kingpin_velocity_y_m_per_s != 0.0))
    throw_parameter("wheel", fmt::format("a locked wheel cannot drive: vehicle speed {} m/s needs a wheel "
                                         "free to roll (model.md §10)",
                                         motion.vehicle_speed_m_per_s));

  // Sub-steps: no soil element may cross more than one cell per sub-step.
  const double yaw_rate = motion.vehicle_yaw_rate_rad_per_s + motion.hub_rate_rad_per_s;
  const double reach = std::hypot(m.half_length_m, m.width_m / 2.0) + m.kingpin_ground_offset_m;  // |p − K|
  const double speed = std::hypot(motion.kingpin_velocity_x_m_per_s, motion.kingpin_velocity_y_m_per_s) +
                       std::abs(yaw_rate) * reach;
  const double cells = speed * dt / std::min({m.inner_width_m, m.outer_width_m, m.hy});
  if (!(cells < max_substeps))
    throw_data(
        fmt::format("transient contact: a time step of {} s at {} m/s moves the soil {:.0f} cells: "
                    "expected a shorter step",
                    dt, speed, cells));
  const int n = std::max(1, int(std::ceil(cells)));
  TransientOutputs out;
  bool skidded = false;
  for (int s = 1; s <= n; ++s) {
    const double gamma = motion.hub_angle_rad - motion.hub_rate_rad_per_s * dt * double(n - s) / n;
    out = substep(m, st, motion, gamma, dt / n);
    skidded = skidded || out.skidding;
  }
  out.substeps = n;
  out.skidding = skidded;
  // The scm conventions' k_c/b_eff for the next sample from this one's loaded patch (a
  // one-sample lag, model.md §14).
  if (m.sinkage && m.conventions == ContactConventions::scm) {
    const double b_eff = loaded_patch_effective_width(m.sinkage->lattice, st.sinkage.stress_Pa);
    if (b_eff > 0.0) st.sinkage.modulus = scm_modulus(m.k_c, m.k_phi, b_eff);
  }
  return out;
}

double field_energy_J(const TransientModel& m, const TransientState& st) {
  double energy = 0.0;
  for (int i = 0; i < m.nx; ++i) {
    if (st.col_capacity[i] == 0.0) continue;
    for (int k = 0; k < m.ny; ++k) {
      const int p = field_index(m, i, k);
      const double T = st.cell_capacity[p];
      const double q = std::hypot(st.jx[p], st.jy[p]);
      energy += T * (q + m.shear_modulus_m * std::expm1(-q / m.shear_modulus_m));
    }
  }
  return energy;
}

}  // namespace dutycycle

#include "dutycycle/terramechanics/transient_shear.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/transient/soil_trace.hpp"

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

/// G(q) = (1 − e^{−q/K})/q (so that g·ĵ = G·j) and dG/dq, with the series where q ≪ K.
inline void mobilisation(double q, double inv_K, double& G, double& dG) {
  const double s = q * inv_K;
  if (s < 1e-4) {
    G = inv_K * (1.0 - s / 2.0 + s * s / 6.0);
    dG = inv_K * inv_K * (-0.5 + s / 3.0);
  } else {
    const double e = s < 745.0 ? std::exp(-s) : 0.0;  // below e^−745 a double is 0 (and glibc slow)
    const double inv_q = 1.0 / q;
    G = (1.0 - e) * inv_q;
    dG = (e * inv_K - G) * inv_q;
  }
}

/// For the face-side half of a cell next to a face where soil enters, the mean of g over the
/// profile OldField reconstructs: a fresh layer j = κ s of width w and the older soil beyond,
/// (1 − 2w/h)·g(q) + (2w/h)·ḡ(q), with ḡ(q) = 1 − K·g(q)/q the mean of g over a ramp from 0 to q
/// (w ≥ h/2: the whole half is the ramp). As G = mean/q and dG/dq; the layer's share w/h is
/// fixed over a step, so the mean rises with q like g.
inline void layer_mobilisation(double q, double inv_K, double share, double& G, double& dG) {
  mobilisation(q, inv_K, G, dG);
  if (q == 0.0) return;  // G → 1/K for both: a ramp mobilises like its end in the linear range
  const double f = std::min(2.0 * share, 1.0), K = 1.0 / inv_K;
  const double g = G * q, dg = dG * q + G, mean = 1.0 - K * G, dmean = -K * dG;
  const double face = (1.0 - f) * g + f * mean, dface = (1.0 - f) * dg + f * dmean;
  G = face / q;
  dG = (dface - G) / q;
}

/// One evaluation of the field at a trial ω: j = a + ω·b per cell (a in the next field's buffer),
/// the balance about the axle F = Σ T_cosθ·(−G u_x) (the tread's shear moment about the axle,
/// divided by r), its derivative in ω, and the shear moment and mobilisation that go with it.
struct Evaluation {
  double F = 0.0, dF = 0.0;
  double shear_Nm = 0.0, mobilised_N = 0.0, capacity_N = 0.0;
  double d_shear = 0.0, d_mobilised = 0.0;  ///< ω-derivatives, to follow a last Newton step
};

Evaluation evaluate(const TransientModel& m, const TransientState& st, double omega) {
  const double inv_K = 1.0 / m.shear_modulus_m, Ky = m.kingpin_y_m;
  Evaluation e;
  for (int i = st.field_lo; i <= st.field_hi; ++i) {
    double F = 0.0, dF = 0.0, shear = 0.0, mobilised = 0.0, d_shear = 0.0, d_mobilised = 0.0, cells = 0.0;
    const int c0 = field_index(m, i, 0);
    for (int k = 0; k < m.ny; ++k) {
      const int c = c0 + k;
      const double bx = st.bx[c], by = st.by[c];
      const double ux = st.jx_next[c] + omega * bx, uy = st.jy_next[c] + omega * by;
      // The cell's stress is −T·g·ĵ = −T·G·u; F collects −G u_x, dF its ω-derivative, each cell
      // weighted by its share of the column's largest axle moment (and the mobilisation by its
      // share of the largest capacity). A cell with a fresh layer along a face is two halves: the
      // face side over its profile, the inner one at its midpoint, a quarter of the way to the
      // next centre inward, each along its own j.
      const double X = st.cell_moment[c], lever_y = st.cell_capacity[c] * (m.y[k] - Ky);
      const double ra = st.axle_ratio[c], rt = st.capacity_ratio[c];
      cells += rt;
      const auto add = [&](double weight, double gx, double gy, double hx, double hy, bool layer_half) {
        const double qq = std::sqrt(gx * gx + gy * gy);
        double G, dG;
        if (layer_half)
          layer_mobilisation(qq, inv_K, st.layer[c], G, dG);
        else
          mobilisation(qq, inv_K, G, dG);
        const double dq = qq > 0.0 ? (gx * hx + gy * hy) / qq : 0.0, dG_domega = dG * dq;
        const double wa = weight * ra, wt = weight * rt;
        F -= wa * G * gx;
        dF -= wa * (G * hx + gx * dG_domega);
        shear += weight * G * (X * gy - lever_y * gx);
        d_shear += weight * (dG_domega * (X * gy - lever_y * gx) + G * (X * hy - lever_y * hx));
        mobilised += wt * G * qq;
        d_mobilised += wt * (dG_domega * qq + G * dq);
      };
      if (st.layer[c] == 0.0) {
        add(1.0, ux, uy, bx, by, false);
      } else {
        const int n = st.layer_inner[c];
        const double t = st.layer_toward[c];
        add(0.5, ux, uy, bx, by, true);
        add(0.5, ux + t * (st.jx_next[n] + omega * st.bx[n] - ux),
            uy + t * (st.jy_next[n] + omega * st.by[n] - uy), bx + t * (st.bx[n] - bx),
            by + t * (st.by[n] - by), false);
      }
    }
    const double T = st.col_capacity[i];
    e.F += st.col_axle[i] * F;
    e.dF += st.col_axle[i] * dF;
    e.shear_Nm += shear;
    e.d_shear += d_shear;
    e.mobilised_N += T * mobilised;
    e.d_mobilised += T * d_mobilised;
    e.capacity_N += T * cells;
  }
  return e;
}

/// The free wheel's ω: the root of the monotone increasing balance F(ω) (Newton from the last
/// step's ω, kept inside the bracket it learns, bisection where Newton leaves it). Returns the
/// evaluation at the root.
Evaluation free_wheel(const TransientModel& m, const TransientState& st, double& omega, double scale,
                      double total_weight, double displacement_per_omega) {
  const double tol_F = 1e-10 * total_weight;
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  double step = scale;
  Evaluation e;
  bool last = false;
  for (int iteration = 0; iteration < 200; ++iteration) {
    e = evaluate(m, st, omega);
    if (last || std::abs(e.F) <= tol_F) break;
    if (e.F < 0.0)
      lo = omega;
    else
      hi = omega;
    double next = e.dF > 0.0 ? omega - e.F / e.dF : std::numeric_limits<double>::quiet_NaN();
    // A Newton step that moves no cell's j by more than 1e-3·K_s changes G by a relative 1e-3 at
    // most, and the linear model by 1e-6: follow it linearly instead of evaluating again.
    if (iteration == 0 && std::isfinite(next) &&
        std::abs(next - omega) * displacement_per_omega <= 1e-3 * m.shear_modulus_m) {
      const double d = next - omega;
      e.shear_Nm += e.d_shear * d;
      e.mobilised_N += e.d_mobilised * d;
      e.F = 0.0;
      omega = next;
      return e;
    }
    if (!(next > lo && next < hi)) {
      if (std::isfinite(lo) && std::isfinite(hi)) {
        next = 0.5 * (lo + hi);
      } else {  // no bracket yet: walk outward, doubling
        next = e.F < 0.0 ? omega + step : omega - step;
        step *= 2.0;
      }
    }
    last = std::abs(next - omega) <= 1e-14 * (std::abs(omega) + scale);  // at round-off: one more
    omega = next;
  }
  return e;
}

}  // namespace

namespace {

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
  if (!soil.elastic_unloading_modulus_Pa_per_m)
    throw_data(
        fmt::format("{}soil \"{}\": the elastic unloading modulus K_e (elastic_unloading_modulus_Pa_per_m) "
                    "is missing: the transient preset needs it on a deformable soil (model.md §14)",
                    message_prefix(where), soil.id));
  SinkageFieldOptions field;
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
  m.static_terms =
      compute_torque_terms(soil, tractor, contact, {ModelPreset::extended, WheelFreedom::rolling});
  m.kingpin_ground_offset_m =
      options.kingpin_ground_offset_m.value_or(m.static_terms.kingpin_ground_offset_m);
  m.kingpin_y_m = -side_sign(side) * m.kingpin_ground_offset_m;
  m.cos_delta = std::cos(tractor.kingpin_angle_rad);
  m.contact = contact;
  if (soil.rigid) {
    build_shear_grid(m, options.grid.cells_x, options.grid.cells_y,
                     m.radius_m * std::sin(contact.theta_s_rad));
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
  st.layer_inner.assign(cells, 0);
  for (auto* v : {&st.col_capacity, &st.col_axle, &st.col_bulldozing}) v->assign(m.nx, 0.0);
  if (m.sinkage) {
    st.sinkage = make_wheel_sinkage_state(*m.sinkage);
    st.capacity_scratch.assign(3 * std::size_t(m.nx), 0.0);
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

/// The face coordinate of x: faces at the integers, linear inside each cell.
inline double face_coordinate(const TransientModel& m, double x) {
  const double xa = m.inner_half_length_m;
  if (x < -xa) return (x + m.half_length_m) / m.outer_width_m;
  if (x <= xa) return m.outer_cells + (x + xa) / m.inner_width_m;
  return m.outer_cells + 2 * m.inner_cells + (x - xa) / m.outer_width_m;
}

/// The divided second differences of the old field over its region, along x and along y; at the
/// region's first and last column (row) the neighbour's, where there is one.
void curvatures(const TransientModel& m, TransientState& st) {
  const int lo = st.field_lo, hi = st.field_hi, ny = m.ny;
  if (lo > hi) return;
  const double inv_2h2 = 0.5 / (m.hy * m.hy);
  for (int i = lo; i <= hi; ++i) {
    const int c0 = field_index(m, i, 0);
    // along x: at the region's ends the next column's (none with fewer than three columns)
    const int ic = std::clamp(i, lo + 1, hi - 1);
    const bool has_x = hi - lo >= 2;
    const double* w = &m.curvature_weights[3 * ic];
    const int a = field_index(m, ic - 1, 0), b = field_index(m, ic, 0), cc = field_index(m, ic + 1, 0);
    for (int k = 0; k < ny; ++k) {
      st.xx_jx[c0 + k] = has_x ? w[0] * st.jx[a + k] + w[1] * st.jx[b + k] + w[2] * st.jx[cc + k] : 0.0;
      st.xx_jy[c0 + k] = has_x ? w[0] * st.jy[a + k] + w[1] * st.jy[b + k] + w[2] * st.jy[cc + k] : 0.0;
      const int kc = std::clamp(k, 1, ny - 2);
      const bool has_y = ny >= 3;
      const int p = c0 + kc;
      st.yy_jx[c0 + k] = has_y ? (st.jx[p - 1] - 2.0 * st.jx[p] + st.jx[p + 1]) * inv_2h2 : 0.0;
      st.yy_jy[c0 + k] = has_y ? (st.jy[p - 1] - 2.0 * st.jy[p] + st.jy[p + 1]) * inv_2h2 : 0.0;
    }
  }
}

/// The field of the last step, sampled where a soil element was a step ago. It lives on the
/// columns [lo, hi] that were in contact; a trace that ends outside them (or outside the width)
/// starts from fresh soil, j = 0.
///
/// Between centres: bilinear. In the half cell between a boundary centre and a face where soil
/// enters, the field falls to 0 at the face, and over a layer that can be thinner than the cell:
/// soil that entered a distance s ago carries j = κ·s, κ = |v_s|/v_n (slip per unit distance
/// travelled inward), up to the value j₁ of the older soil at the centre. So the profile is
/// j₁·min(1, κ s/|j₁|) while the layer is thinner than the half cell (κ h/2 > |j₁|), and the
/// linear j₁·s/(h/2) once it is resolved. A plain zero beyond the face would move the entry
/// out by half a cell, a linear profile alone would erase thin layers: both are first order.
/// Where soil leaves or slides along a face the field keeps its boundary value up to it.
class OldField {
 public:
  OldField(const TransientModel& m, const TransientState& st, double yaw_rate, double vkx, double vky,
           double vcx, double vcy)
      : m_(m),
        st_(st),
        lo_(st.field_lo),
        hi_(st.field_hi),
        yaw_rate_(yaw_rate),
        vkx_(vkx),
        vky_(vky),
        vcx_(vcx),
        vcy_(vcy),
        rolling_(st.wheel_speed_rad_per_s * m.radius_m),
        oy_(m.width_m / 2.0),
        inv_hy_(1.0 / m.hy) {
    if (lo_ <= hi_) {
      x_lo_ = m.x_faces[lo_];
      x_hi_ = m.x_faces[hi_ + 1];
    }
  }

  /// j at (x0, y0) if that point is in the old contact.
  bool sample(double x0, double y0, double& jx, double& jy) const {
    if (!(lo_ <= hi_ && x0 >= x_lo_ && x0 <= x_hi_ && y0 >= -oy_ && y0 <= oy_)) return false;
    const int i0 = int(face_coordinate(m_, x0) + 0.5) - 1;  // floor(ξ − ½), ξ >= 0
    const double vk = (y0 + oy_) * inv_hy_ - 0.5;
    const int k0 = int(vk + 1.0) - 1;
    if (i0 >= lo_ && i0 < hi_ && k0 >= 0 && k0 < m_.ny - 1) {
      // Between four centres: bilinear, plus the curvature terms (x − x_i)(x − x_{i+1})·f[x_{i−1},
      // x_i, x_{i+1}] along each axis, so that a quadratic field is carried exactly (bilinear
      // alone at these small displacements per step diffuses like first-order upwind, and the
      // field of a turning, rolling wheel is quadratic along x). Clamped to the four values: no
      // new extrema where the field has kinks (quasi-monotone).
      const double wx = (x0 - m_.x[i0]) * m_.inv_centre_gap[i0], wy = vk - k0;
      const int c = field_index(m_, i0, k0), d = c + m_.ny;
      const double w00 = (1.0 - wx) * (1.0 - wy), w01 = (1.0 - wx) * wy, w10 = wx * (1.0 - wy), w11 = wx * wy;
      const double gap = m_.x[i0 + 1] - m_.x[i0];
      const double px = -wx * (1.0 - wx) * gap * gap, py = -wy * (1.0 - wy) * m_.hy * m_.hy;
      const auto at = [&](const std::vector<double>& f) {
        return w00 * f[c] + w01 * f[c + 1] + w10 * f[d] + w11 * f[d + 1];
      };
      const auto clamp4 = [&](const std::vector<double>& f, double v) {
        return std::clamp(v, std::min({f[c], f[c + 1], f[d], f[d + 1]}),
                          std::max({f[c], f[c + 1], f[d], f[d + 1]}));
      };
      // the curvature (itself a correction of order h²) at the nearest of the four centres
      const int n = (wx < 0.5 ? c : d) + (wy < 0.5 ? 0 : 1);
      jx = clamp4(st_.jx, at(st_.jx) + px * st_.xx_jx[n] + py * st_.yy_jx[n]);
      jy = clamp4(st_.jy, at(st_.jy) + px * st_.xx_jy[n] + py * st_.yy_jy[n]);
      return true;
    }
    // Nodes and weights along x and y; a boundary half cell has one node and a face.
    int ia = i0, ka = k0, nodes_x = 2, nodes_y = 2;
    double wx = 0.0, wy = vk - k0;
    Face fx, fy;
    if (i0 < lo_) {
      ia = lo_, nodes_x = 1, fx = {x0 - x_lo_, m_.x[lo_] - x_lo_, -vcx_ + yaw_rate_ * y0};
    } else if (i0 >= hi_) {
      ia = hi_, nodes_x = 1, fx = {x_hi_ - x0, x_hi_ - m_.x[hi_], vcx_ - yaw_rate_ * y0};
    } else {
      wx = (x0 - m_.x[i0]) * m_.inv_centre_gap[i0];
    }
    if (k0 < 0) {
      ka = 0, nodes_y = 1, fy = {y0 + oy_, m_.hy / 2.0, -vcy_ - yaw_rate_ * x0};
    } else if (k0 >= m_.ny - 1) {
      ka = m_.ny - 1, nodes_y = 1, fy = {oy_ - y0, m_.hy / 2.0, vcy_ + yaw_rate_ * x0};
    }
    double kappa = 0.0;  // slip per unit distance into the patch, only needed at an inflow face
    if ((nodes_x == 1 && fx.inflow > 0.0) || (nodes_y == 1 && fy.inflow > 0.0)) {
      const double cos_theta = std::sqrt(std::max(0.0, 1.0 - x0 * x0 / (m_.radius_m * m_.radius_m)));
      const double sx = vkx_ - yaw_rate_ * (y0 - m_.kingpin_y_m) - rolling_ * cos_theta,
                   sy = vky_ + yaw_rate_ * x0;
      kappa = std::sqrt(sx * sx + sy * sy);
    }
    jx = jy = 0.0;
    for (int a = 0; a < nodes_x; ++a) {
      const double wa = nodes_x == 1 ? 1.0 : a == 0 ? 1.0 - wx : wx;
      for (int b = 0; b < nodes_y; ++b) {
        const double wb = nodes_y == 1 ? 1.0 : b == 0 ? 1.0 - wy : wy;
        const int c = field_index(m_, ia + a, ka + b);
        double w = wa * wb;
        if (kappa > 0.0) {
          const double j = std::sqrt(st_.jx[c] * st_.jx[c] + st_.jy[c] * st_.jy[c]);
          if (nodes_x == 1) w *= fx.profile(j, kappa);
          if (nodes_y == 1) w *= fy.profile(j, kappa);
        }
        jx += w * st_.jx[c];
        jy += w * st_.jy[c];
      }
    }
    return true;
  }

  /// The share of the straight segment from p (now) back to p0 (a step ago) inside the old
  /// contact: how long the soil element now at p has been in it.
  double share_inside(double px, double py, double x0, double y0) const {
    if (!(lo_ <= hi_)) return 1.0;  // the first step: everything under the patch is in contact
    if (px < x_lo_ || px > x_hi_ || py < -oy_ || py > oy_) return 0.0;
    double t = 1.0;
    if (x0 < x_lo_) t = std::min(t, (px - x_lo_) / (px - x0));
    if (x0 > x_hi_) t = std::min(t, (x_hi_ - px) / (x0 - px));
    if (y0 < -oy_) t = std::min(t, (py + oy_) / (py - y0));
    if (y0 > oy_) t = std::min(t, (oy_ - py) / (y0 - py));
    return t;
  }

 private:
  /// A boundary half cell: the point's distance s from the face, the centre's h/2, and the soil's
  /// velocity into the patch through this face (> 0 where it enters).
  struct Face {
    double s = 0.0, half = 1.0, inflow = 0.0;
    double profile(double j, double kappa) const {
      if (!(inflow > 0.0)) return 1.0;
      const double k = kappa / inflow;
      if (k * half > j) return j > 0.0 ? std::min(1.0, k * s / j) : 1.0;  // a thin layer
      return s / half;
    }
  };

  const TransientModel& m_;
  const TransientState& st_;
  int lo_, hi_;
  double yaw_rate_, vkx_, vky_, vcx_, vcy_, rolling_, oy_, inv_hy_;
  double x_lo_ = 0.0, x_hi_ = 0.0;
};

/// One sub-step of length dt at constant inputs; γ is the hub angle at its end.
TransientOutputs substep(const TransientModel& m, TransientState& st, const WheelMotion& motion, double gamma,
                         double dt) {
  const double r = m.radius_m, Ky = m.kingpin_y_m;
  const double yaw_rate = motion.vehicle_yaw_rate_rad_per_s + motion.hub_rate_rad_per_s;  // ψ̇ = Ω + γ̇
  // v_K in the wheel frame at mid-step: R(−γ)·v_K.
  const double gamma_mid = gamma - motion.hub_rate_rad_per_s * dt / 2.0;
  const double cg = std::cos(gamma_mid), sg = std::sin(gamma_mid);
  const double vkx = cg * motion.kingpin_velocity_x_m_per_s + sg * motion.kingpin_velocity_y_m_per_s;
  const double vky = -sg * motion.kingpin_velocity_x_m_per_s + cg * motion.kingpin_velocity_y_m_per_s;
  // v_C = v_K + ψ̇ ẑ × (C − K), C − K = (0, −Ky); ẑ × (a, b) = (−b, a).
  const double vcx = vkx + yaw_rate * Ky, vcy = vky;
  // Nothing moves over the ground (V = 0, the hub still): no soil enters, the field stands, and its
  // fresh layers keep the profiles they had, so that a wheel that stops keeps its torque (model.md
  // §10, standing still) instead of falling back to the cells' midpoint rule.
  const bool at_rest = yaw_rate == 0.0 && vkx == 0.0 && vky == 0.0;

  // Where the soil now at p was dt (and dt/2) ago: the exact trace of transient/soil_trace.hpp.
  const SoilMotion soil{vcx, vcy, yaw_rate};
  // On soil the sinkage field first: its balance at the sub-step's end gives the stresses, and
  // with them each shear cell's capacity and the tread's depth for bulldozing (model.md §14).
  SinkageOutputs sinkage;
  if (m.sinkage) {
    sinkage = step_sinkage(*m.sinkage, st.sinkage, soil, m.contact.wheel_load_N, dt);
    shear_capacity(m.capacity_map, st.sinkage.stress_Pa, st.cell_capacity, st.cell_moment, st.cell_axle,
                   st.capacity_scratch);
    normalise_columns(m, st);
    if (m.bulldozes) tread_bulldozing_columns(m.bulldozing, sinkage.sinkage_m, m.x_faces, st.col_bulldozing);
  }
  const RigidMap back = soil_trace_back(soil, dt), half = soil_trace_back(soil, dt / 2.0);
  // Field components rotate by −ψ̇dt into the new frame; the source v_s·dt from mid-step by −ψ̇dt/2.
  const double c1 = back.c, s1 = back.s, ch = half.c, sh = half.s;
  curvatures(m, st);
  const OldField old(m, st, yaw_rate, vkx, vky, vcx, vcy);
  double total_axle = 0.0;
  int new_lo = m.nx, new_hi = -1;
  for (int i = 0; i < m.nx; ++i)
    if (st.col_capacity[i] != 0.0) new_lo = std::min(new_lo, i), new_hi = i;
  // The share of a boundary cell its fresh layer fills enters the root: it takes the tread at the
  // centre's speed (ω r = v_C·x̂, free rolling), since the last step's ω would feed back from step
  // to step through F (the profile of OldField, which only shapes the transported field, takes
  // the last step's ω).
  const double rolling_guess = m.wheel == WheelFreedom::rolling ? vcx : 0.0;
  for (int i = 0; i < m.nx; ++i) {
    const int c0 = field_index(m, i, 0);
    if (st.col_capacity[i] == 0.0) {  // no contact: the soil here is unsheared
      std::fill_n(st.jx_next.begin() + c0, m.ny, 0.0);
      std::fill_n(st.jy_next.begin() + c0, m.ny, 0.0);
      continue;
    }
    total_axle += st.col_axle[i];
    const bool edge_column = i == new_lo || i == new_hi;
    const double px = m.x[i];
    for (int k = 0; k < m.ny; ++k) {
      const double py = m.y[k];
      const double x0 = back.x(px, py), y0 = back.y(px, py);
      double jox = 0.0, joy = 0.0, inside = 1.0;
      if (!old.sample(x0, y0, jox, joy)) inside = old.share_inside(px, py, x0, y0);
      // Slip of the tread over the soil at mid-step: v_s = v_K + ψ̇ ẑ × (p − K) − ω r cos θ x̂.
      const double mx = half.x(px, py), my = half.y(px, py);
      const double sx = vkx - yaw_rate * (my - Ky), sy = vky + yaw_rate * mx;
      // Every cell of the columns in contact takes the tread's slip, also one whose σ is zero (a
      // pivot's corner lifted out of its pit): its j carries no stress until it touches again
      // (model.md §14, the wiring, says why not SCM's rule of keeping j where σ = 0).
      const int c = c0 + k;
      const double xr = mx / r;
      const double rolling = -r * std::sqrt(std::max(0.0, 1.0 - xr * xr)) * dt * inside;  // ∂(v_s dt)/∂ω
      const double sdt = dt * inside;
      st.jx_next[c] = c1 * jox + s1 * joy + (ch * sx + sh * sy) * sdt;
      st.jy_next[c] = -s1 * jox + c1 * joy + (-sh * sx + ch * sy) * sdt;
      st.bx[c] = ch * rolling;
      st.by[c] = -sh * rolling;
      if (at_rest) continue;
      // Cells along a face where soil enters: the share of the cell its fresh layer fills.
      double layer = 0.0, toward = 0.0;
      int inner = c;
      if (edge_column || k == 0 || k == m.ny - 1) {
        const double flow_x = -vcx + yaw_rate * py, flow_y = -vcy - yaw_rate * px;  // ṗ
        const double cos_theta = std::sqrt(std::max(0.0, 1.0 - px * px / (r * r)));
        const double sx0 = vkx - yaw_rate * (py - Ky) - rolling_guess * cos_theta, sy0 = vky + yaw_rate * px;
        const double slip = std::sqrt(sx0 * sx0 + sy0 * sy0);
        const double width_x = m.x_faces[i + 1] - m.x_faces[i];
        // The face with the thicker layer; the inner half's midpoint lies a quarter cell inside the
        // centre, on the way to the next centre inward (if the contact has one that way).
        const auto share = [&](double inflow, double width, int next, double width_next) {
          if (!(inflow > 0.0)) return;
          const double l = std::min(inflow / (slip * width), 1e300);
          if (l <= layer) return;
          layer = l;
          inner = next >= 0 ? next : c;
          toward = next >= 0 ? (width / 4.0) / ((width + width_next) / 2.0) : 0.0;
        };
        const auto column_width = [&](int j) { return m.x_faces[j + 1] - m.x_faces[j]; };
        if (i == new_lo)
          share(flow_x, width_x, i < new_hi ? c + m.ny : -1, i < new_hi ? column_width(i + 1) : 0.0);
        if (i == new_hi)
          share(-flow_x, width_x, i > new_lo ? c - m.ny : -1, i > new_lo ? column_width(i - 1) : 0.0);
        if (k == 0) share(flow_y, m.hy, m.ny > 1 ? c + 1 : -1, m.hy);
        if (k == m.ny - 1) share(-flow_y, m.hy, m.ny > 1 ? c - 1 : -1, m.hy);
      }
      // The layer's share of the cell, w/h = |j|·v_n/(|v_s| h), from j at the last step's ω.
      const double jx_pred = st.jx_next[c] + rolling_guess / r * st.bx[c];
      const double jy_pred = st.jy_next[c] + rolling_guess / r * st.by[c];
      st.layer[c] =
          layer > 0.0 ? std::max(1e-300, layer * std::sqrt(jx_pred * jx_pred + jy_pred * jy_pred)) : 0.0;
      st.layer_toward[c] = toward;
      st.layer_inner[c] = inner;
    }
  }
  st.field_lo = new_lo;
  st.field_hi = new_hi;

  // The free wheel turns at the ω for which the tread's shear has no moment about the axle; the
  // evaluation at that ω is the new field and its moments.
  double omega = 0.0;
  Evaluation e;
  if (m.wheel == WheelFreedom::rolling && total_axle > 0.0 && dt > 0.0) {
    omega = st.wheel_speed_rad_per_s;
    const double scale = std::max({std::abs(vcx) / r, m.shear_modulus_m / (r * dt), 1e-6});
    e = free_wheel(m, st, omega, scale, total_axle, r * dt);
  } else {
    if (m.wheel == WheelFreedom::rolling) omega = st.wheel_speed_rad_per_s;  // dt = 0: unchanged
    e = evaluate(m, st, omega);
  }
  for (int c = field_index(m, new_lo, 0); c < field_index(m, new_hi + 1, 0); ++c) {
    st.jx_next[c] += omega * st.bx[c];
    st.jy_next[c] += omega * st.by[c];
  }
  st.jx.swap(st.jx_next);
  st.jy.swap(st.jy_next);

  // Bulldozing: each side face pushes the soil it moves into; its lateral velocity over ground is
  // v_K,y + ψ̇ x, its sign regularised per unit lever so that a twist gives tanh(ψ̇/ω_ε) (§6).
  double bulldozing = 0.0;
  if (m.sinkage && m.bulldozes)
    for (int i = 0; i < m.nx; ++i)
      if (st.col_bulldozing[i] != 0.0)
        bulldozing += std::tanh((vky + yaw_rate * m.x[i]) / (m.omega_eps_rad_per_s * std::abs(m.x[i]))) *
                      st.col_bulldozing[i];

  // Rolling resistance. On soil the horizontal part of the normal stress (model.md §14), along
  // −x̂ per lattice row: its moment about K is Σ(y − y_K)·dR for the soil, the linkage's the
  // opposite. On a rigid surface f_r·W at C against the rolling direction, its sign's scale ω_ε·d
  // making a pivot's tanh(ψ̇/ω_ε) of the extended preset (model.md §10).
  double Rc = 0.0, rolling_moment = 0.0;
  if (m.sinkage) {
    Rc = sinkage.rolling_resistance_N;
    rolling_moment = Ky * Rc - sinkage.rolling_resistance_y_moment_Nm;
  } else {
    Rc = m.rolling_resistance_rigid_N;
    if (omega != 0.0 && m.kingpin_ground_offset_m > 0.0)
      rolling_moment = Ky * Rc * std::tanh(omega * r / (m.omega_eps_rad_per_s * m.kingpin_ground_offset_m));
  }
  st.wheel_speed_rad_per_s = omega;

  TransientOutputs out;
  out.shear_Nm = e.shear_Nm;
  out.rolling_Nm = rolling_moment;
  out.bulldozing_Nm = bulldozing;
  out.lift_Nm = lift_torque_Nm(m.static_terms, gamma);
  out.hub_torque_Nm = m.cos_delta * (e.shear_Nm + rolling_moment + bulldozing) + out.lift_Nm;
  out.rolling_resistance_N = Rc;
  out.mobilised_fraction = e.capacity_N > 0.0 ? e.mobilised_N / e.capacity_N : 0.0;
  out.wheel_speed_rad_per_s = omega;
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
  for (int s = 1; s <= n; ++s) {
    const double gamma = motion.hub_angle_rad - motion.hub_rate_rad_per_s * dt * double(n - s) / n;
    out = substep(m, st, motion, gamma, dt / n);
  }
  out.substeps = n;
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

#include "dutycycle/terramechanics/transient/shear_field.hpp"

#include <algorithm>
#include <cmath>

#include "dutycycle/terramechanics/transient/soil_trace.hpp"

namespace dutycycle {
namespace {

/// The face coordinate of x: faces at the integers. build_shear_grid makes one uniform segment
/// (no outer cells, the inner half-length the grid's), so it is linear over the whole grid.
inline double face_coordinate(const TransientModel& m, double x) {
  return m.outer_cells + (x + m.inner_half_length_m) / m.inner_width_m;
}

/// The divided second differences of the old field over the columns [lo, hi] whose centres lie in
/// its stretch, along x and along y; at the first and last column (row) the neighbour's, where
/// there is one.
void curvatures(const TransientModel& m, TransientState& st, int lo, int hi) {
  const int ny = m.ny;
  if (lo > hi) return;
  const double inv_2h2 = 0.5 / (m.hy * m.hy);
  const bool has_x = hi - lo >= 2, has_y = ny >= 3;
  const double* __restrict jx = st.jx.data();
  const double* __restrict jy = st.jy.data();
  double* __restrict xx_jx = st.xx_jx.data();
  double* __restrict xx_jy = st.xx_jy.data();
  double* __restrict yy_jx = st.yy_jx.data();
  double* __restrict yy_jy = st.yy_jy.data();
  for (int i = lo; i <= hi; ++i) {
    const int c0 = field_index(m, i, 0);
    if (has_x) {
      // along x: at the region's ends the next column's (none with fewer than three columns)
      const int ic = std::clamp(i, lo + 1, hi - 1);
      const double w0 = m.curvature_weights[3 * ic], w1 = m.curvature_weights[3 * ic + 1],
                   w2 = m.curvature_weights[3 * ic + 2];
      const double *a = jx + field_index(m, ic - 1, 0), *b = a + ny, *cc = b + ny;
      const double *ay = jy + field_index(m, ic - 1, 0), *by = ay + ny, *cy = by + ny;
      for (int k = 0; k < ny; ++k) {
        xx_jx[c0 + k] = w0 * a[k] + w1 * b[k] + w2 * cc[k];
        xx_jy[c0 + k] = w0 * ay[k] + w1 * by[k] + w2 * cy[k];
      }
    } else {
      std::fill_n(xx_jx + c0, ny, 0.0);
      std::fill_n(xx_jy + c0, ny, 0.0);
    }
    if (has_y) {
      // along y: at the first and last row the neighbour's
      const double *fx = jx + c0, *fy = jy + c0;
      yy_jx[c0] = (fx[0] - 2.0 * fx[1] + fx[2]) * inv_2h2;
      yy_jy[c0] = (fy[0] - 2.0 * fy[1] + fy[2]) * inv_2h2;
      for (int k = 1; k < ny - 1; ++k) {
        yy_jx[c0 + k] = (fx[k - 1] - 2.0 * fx[k] + fx[k + 1]) * inv_2h2;
        yy_jy[c0 + k] = (fy[k - 1] - 2.0 * fy[k] + fy[k + 1]) * inv_2h2;
      }
      yy_jx[c0 + ny - 1] = yy_jx[c0 + ny - 2];
      yy_jy[c0 + ny - 1] = yy_jy[c0 + ny - 2];
    } else {
      std::fill_n(yy_jx + c0, ny, 0.0);
      std::fill_n(yy_jy + c0, ny, 0.0);
    }
  }
}

/// The columns [lo, hi] whose centres lie inside the stretch [a, b] (lo > hi: none).
void centres_inside(const TransientModel& m, double a, double b, int& lo, int& hi) {
  lo = m.nx, hi = -1;
  for (int i = 0; i < m.nx; ++i)
    if (m.x[i] >= a && m.x[i] <= b) lo = std::min(lo, i), hi = i;
}

/// The columns [lo, hi] that lie wholly inside the stretch [a, b] (lo > hi: none): the new
/// field's interior. A column an end crosses is an edge column (edge_column) whether its centre
/// lies beyond the end or inside it (on a rigid surface the ends are faces: there are none).
void columns_inside(const TransientModel& m, double a, double b, int& lo, int& hi) {
  lo = m.nx, hi = -1;
  for (int i = 0; i < m.nx; ++i)
    if (m.x_faces[i] >= a && m.x_faces[i + 1] <= b) lo = std::min(lo, i), hi = i;
}

/// The contact's stretch along the heading over the columns [lo, hi] in contact. On a rigid
/// surface their faces (the static patch's). On soil the lattice intervals under stress in any
/// row, each end capped by the tread's reach into the undisturbed surface, ±√(s(2r − s)): the
/// front arc meets virgin soil inside an interval, and the capacity map spreads that interval's
/// stress over the whole of it.
struct Stretch {
  double lo = 0.0, hi = 0.0;  ///< its ends
};

Stretch contact_stretch(const TransientModel& m, const TransientState& st, int lo, int hi) {
  Stretch e{m.x_faces[lo], m.x_faces[hi + 1]};
  if (!m.sinkage) return e;
  const TreadLattice& t = m.sinkage->lattice;
  const int intervals = t.nodes - 1;
  // as the capacity's cut (normalise_columns): a stress below 1e-12 of the largest is the tread
  // touching the soil to round-off, which must not move an end (the mirrored wheels)
  const double cut = 1e-12 * *std::max_element(st.sinkage.stress_Pa.begin(), st.sinkage.stress_Pa.end());
  int first = intervals, last = -1;
  for (int row = 0; row < t.rows; ++row) {
    const double* sigma = &st.sinkage.stress_Pa[std::size_t(row) * intervals];
    for (int j = 0; j < first; ++j)
      if (sigma[j] > cut) first = j;
    for (int j = intervals - 1; j > last; --j)
      if (sigma[j] > cut) last = j;
  }
  if (first > last) return e;
  const double s = st.sinkage.sinkage_m, r = m.radius_m;
  const double reach = std::sqrt(std::max(0.0, s * (2.0 * r - s)));
  e.lo = std::max({e.lo, t.x[first], -reach});
  e.hi = std::min({e.hi, t.x[last + 1], reach});
  return e;
}

/// The field of the last step, sampled where a soil element was a step ago. It lives on the
/// contact's stretch of that step, on the centres inside it; a trace that ends outside the
/// stretch (or outside the width) starts from fresh soil, j = 0.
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
  OldField(const TransientModel& m, const TransientState& st, const WheelFrameMotion& w)
      : m_(m),
        st_(st),
        started_(st.field_lo <= st.field_hi),
        yaw_rate_(w.yaw_rate),
        vkx_(w.vkx),
        vky_(w.vky),
        vcx_(w.vcx),
        vcy_(w.vcy),
        rolling_(st.wheel_speed_rad_per_s * m.radius_m),
        oy_(m.width_m / 2.0),
        inv_hy_(1.0 / m.hy) {
    if (started_) {
      x_lo_ = st.stretch_lo_m;
      x_hi_ = st.stretch_hi_m;
      centres_inside(m, x_lo_, x_hi_, lo_, hi_);
    }
  }

  /// The columns whose centres lie inside the old stretch (first > last: none).
  int first_column() const { return lo_; }
  int last_column() const { return hi_; }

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
      // (min and max pairwise, the first of equal values as std::min({..}) and std::max({..}))
      const auto clamp4 = [&](const std::vector<double>& f, double v) {
        const double a = f[c], b = f[c + 1], e = f[d], g = f[d + 1];
        return std::clamp(v, std::min(std::min(a, b), std::min(e, g)),
                          std::max(std::max(a, b), std::max(e, g)));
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
    if (!started_) return 1.0;  // the first step: everything under the patch is in contact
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
  bool started_;
  int lo_ = 0, hi_ = -1;  // the columns whose centres lie inside the old stretch
  double yaw_rate_, vkx_, vky_, vcx_, vcy_, rolling_, oy_, inv_hy_;
  double x_lo_ = 0.0, x_hi_ = 0.0;
};

/// One cell's transported field and slip: where the soil now at its centre was dt ago (the
/// exact trace), the old field there rotated by −ψ̇dt into the new frame, plus v_s·dt from
/// mid-step rotated by −ψ̇dt/2, for ω = 0 (j_next) and per unit ω (b).
void advect_cell(const TransientModel& m, TransientState& st, const OldField& old, const WheelFrameMotion& w,
                 const RigidMap& back, const RigidMap& half, int i, int k, double dt) {
  const double r = m.radius_m, Ky = m.kingpin_y_m;
  const double c1 = back.c, s1 = back.s, ch = half.c, sh = half.s;
  const double px = m.x[i], py = m.y[k];
  const double x0 = back.x(px, py), y0 = back.y(px, py);
  double jox = 0.0, joy = 0.0, inside = 1.0;
  if (!old.sample(x0, y0, jox, joy)) inside = old.share_inside(px, py, x0, y0);
  // Slip of the tread over the soil at mid-step: v_s = v_K + ψ̇ ẑ × (p − K) − ω r cos θ x̂.
  const double mx = half.x(px, py), my = half.y(px, py);
  const double sx = w.vkx - w.yaw_rate * (my - Ky), sy = w.vky + w.yaw_rate * mx;
  // Every cell of the columns in contact takes the tread's slip, also one whose σ is zero (a
  // pivot's corner lifted out of its pit): its j carries no stress until it touches again
  // (model.md §14, the wiring, says why not SCM's rule of keeping j where σ = 0).
  const int c = field_index(m, i, k);
  const double xr = mx / r;
  const double rolling = -r * std::sqrt(std::max(0.0, 1.0 - xr * xr)) * dt * inside;  // ∂(v_s dt)/∂ω
  const double sdt = dt * inside;
  st.jx_next[c] = c1 * jox + s1 * joy + (ch * sx + sh * sy) * sdt;
  st.jy_next[c] = -s1 * jox + c1 * joy + (-sh * sx + ch * sy) * sdt;
  st.bx[c] = ch * rolling;
  st.by[c] = -sh * rolling;
}

/// A cell along a face where soil enters: the share of the cell its fresh layer fills, w/h =
/// |j|·v_n/(|v_s| h) from j at the rolling guess's ω, and where its inner half has its midpoint
/// (0 elsewhere). `rolling_guess` is the tread at the centre's speed (ω r = v_C·x̂, free rolling):
/// the last step's ω would feed back from step to step through F.
void fresh_layer(const TransientModel& m, TransientState& st, const WheelFrameMotion& w, int i, int k,
                 int new_lo, int new_hi, const Stretch& stretch, double rolling_guess) {
  const double r = m.radius_m, Ky = m.kingpin_y_m;
  const int c = field_index(m, i, k);
  double layer = 0.0, toward = 0.0;
  int inner = c;
  if (i == new_lo || i == new_hi || k == 0 || k == m.ny - 1) {
    const double px = m.x[i], py = m.y[k];
    const double flow_x = -w.vcx + w.yaw_rate * py, flow_y = -w.vcy - w.yaw_rate * px;  // ṗ
    const double cos_theta = std::sqrt(std::max(0.0, 1.0 - px * px / (r * r)));
    const double sx0 = w.vkx - w.yaw_rate * (py - Ky) - rolling_guess * cos_theta;
    const double sy0 = w.vky + w.yaw_rate * px;
    const double slip = std::sqrt(sx0 * sx0 + sy0 * sy0);
    const double width_x = m.x_faces[i + 1] - m.x_faces[i];
    // The face with the thicker layer; the inner half's midpoint lies a quarter cell inside the
    // centre, on the way to the next centre inward (if the contact has one that way). Along x the
    // face is the stretch's end, which on soil lies inside the cell: the face-side "half" is the
    // part from the centre to it (face_width twice its length).
    const auto share = [&](double inflow, double width, int next, double width_next, double face_width) {
      if (!(inflow > 0.0)) return;
      const double l = std::min(inflow / (slip * face_width), 1e300);
      if (l <= layer) return;
      layer = l;
      inner = next >= 0 ? next : c;
      toward = next >= 0 ? (width / 4.0) / ((width + width_next) / 2.0) : 0.0;
    };
    const auto column_width = [&](int j) { return m.x_faces[j + 1] - m.x_faces[j]; };
    if (i == new_lo)
      share(flow_x, width_x, i < new_hi ? c + m.ny : -1, i < new_hi ? column_width(i + 1) : 0.0,
            m.sinkage ? 2.0 * (px - stretch.lo) : width_x);
    if (i == new_hi)
      share(-flow_x, width_x, i > new_lo ? c - m.ny : -1, i > new_lo ? column_width(i - 1) : 0.0,
            m.sinkage ? 2.0 * (stretch.hi - px) : width_x);
    if (k == 0) share(flow_y, m.hy, m.ny > 1 ? c + 1 : -1, m.hy, m.hy);
    if (k == m.ny - 1) share(-flow_y, m.hy, m.ny > 1 ? c - 1 : -1, m.hy, m.hy);
  }
  const double jx_pred = st.jx_next[c] + rolling_guess / r * st.bx[c];
  const double jy_pred = st.jy_next[c] + rolling_guess / r * st.by[c];
  st.layer[c] =
      layer > 0.0 ? std::max(1e-300, layer * std::sqrt(jx_pred * jx_pred + jy_pred * jy_pred)) : 0.0;
  st.layer_toward[c] = toward;
  st.layer_inner[c] = inner;
}

/// A column in contact that the stretch's end crosses or lies beyond (on soil): its soil entered
/// over the covered part, of length `covered`, and carries j = κ u at the distance u from the
/// end, up to the older soil's j₁ at the centre `inner` inward; taken at the covered part's
/// midpoint, min(1, κ u/|j₁|)·j₁ (b alike; κ = |v_s|/v_n from the rolling guess's ω), v_n =
/// inflow_at_centre + yaw_sign·ψ̇·y the soil's speed in through the end. Once the end has passed
/// the column's centre, the share `advected` of it is the soil's own j at the centre (advect_cell,
/// already in the cell), growing linearly to 1 as the end reaches the column's outer face: so the
/// cell's j is continuous where the end passes its centre (the covered part's mean on both sides;
/// re-read at the centre alone, which is fresh soil there, it fell to zero: a clay pivot's M_sh
/// dropped 2.7 % in one sample and took 0.1 s to recover, model.md §14, the wiring) and where the
/// column joins the interior (its own j at the centre on both sides). The sides' fresh layers
/// as in the interior.
void edge_column(const TransientModel& m, TransientState& st, const WheelFrameMotion& w, int i, int inner,
                 double covered, double inflow_at_centre, double yaw_sign, double rolling_guess,
                 double advected) {
  const double r = m.radius_m, Ky = m.kingpin_y_m, px = m.x[i];
  const double cos_theta = std::sqrt(std::max(0.0, 1.0 - px * px / (r * r)));
  for (int k = 0; k < m.ny; ++k) {
    const int c = field_index(m, i, k), n = field_index(m, inner, k);
    const double py = m.y[k];
    const double inflow = inflow_at_centre + yaw_sign * w.yaw_rate * py;
    const double sx = w.vkx - w.yaw_rate * (py - Ky) - rolling_guess * cos_theta,
                 sy = w.vky + w.yaw_rate * px;
    const double jx = st.jx_next[n] + rolling_guess / r * st.bx[n],
                 jy = st.jy_next[n] + rolling_guess / r * st.by[n];
    const double j1 = std::sqrt(jx * jx + jy * jy);
    double f = covered > 0.0 ? 1.0 : 0.0;
    if (covered > 0.0 && inflow > 0.0 && j1 > 0.0)
      f = std::min(1.0, std::hypot(sx, sy) / inflow * covered / 2.0 / j1);
    const double g = 1.0 - advected;
    st.jx_next[c] = g * f * st.jx_next[n] + advected * st.jx_next[c];
    st.jy_next[c] = g * f * st.jy_next[n] + advected * st.jy_next[c];
    st.bx[c] = g * f * st.bx[n] + advected * st.bx[c];
    st.by[c] = g * f * st.by[n] + advected * st.by[c];
    st.layer[c] = 0.0;
    fresh_layer(m, st, w, i, k, -1, -1, Stretch{}, rolling_guess);  // the sides' layers
  }
}

}  // namespace

WheelFrameMotion wheel_frame_motion(const TransientModel& m, const WheelMotion& motion, double gamma,
                                    double dt) {
  WheelFrameMotion w;
  w.yaw_rate = motion.vehicle_yaw_rate_rad_per_s + motion.hub_rate_rad_per_s;  // ψ̇ = Ω + γ̇
  // v_K in the wheel frame at mid-step: R(−γ)·v_K.
  const double gamma_mid = gamma - motion.hub_rate_rad_per_s * dt / 2.0;
  const double cg = std::cos(gamma_mid), sg = std::sin(gamma_mid);
  w.vkx = cg * motion.kingpin_velocity_x_m_per_s + sg * motion.kingpin_velocity_y_m_per_s;
  w.vky = -sg * motion.kingpin_velocity_x_m_per_s + cg * motion.kingpin_velocity_y_m_per_s;
  // v_C = v_K + ψ̇ ẑ × (C − K), C − K = (0, −Ky); ẑ × (a, b) = (−b, a).
  w.vcx = w.vkx + w.yaw_rate * m.kingpin_y_m;
  w.vcy = w.vky;
  w.at_rest = w.yaw_rate == 0.0 && w.vkx == 0.0 && w.vky == 0.0;
  return w;
}

double advect_shear_field(const TransientModel& m, TransientState& st, const WheelFrameMotion& w, double dt) {
  // Where the soil now at p was dt (and dt/2) ago: the exact trace of transient/soil_trace.hpp.
  const SoilMotion soil{w.vcx, w.vcy, w.yaw_rate};
  const RigidMap back = soil_trace_back(soil, dt), half = soil_trace_back(soil, dt / 2.0);
  const OldField old(m, st, w);
  curvatures(m, st, old.first_column(), old.last_column());
  int new_lo = m.nx, new_hi = -1;
  for (int i = 0; i < m.nx; ++i)
    if (st.col_capacity[i] != 0.0) new_lo = std::min(new_lo, i), new_hi = i;
  Stretch stretch;
  int centre_lo = m.nx, centre_hi = -1;
  if (new_lo <= new_hi) {
    stretch = contact_stretch(m, st, new_lo, new_hi);
    columns_inside(m, stretch.lo, stretch.hi, centre_lo, centre_hi);
  }
  const double rolling_guess = m.wheel == WheelFreedom::rolling ? w.vcx : 0.0;
  double total_axle = 0.0;
  for (int i = 0; i < m.nx; ++i) {
    const int c0 = field_index(m, i, 0);
    if (st.col_capacity[i] != 0.0) total_axle += st.col_axle[i];
    // no contact, or an edge column (edge_column below): the soil here is unsheared so far; at
    // rest an edge column keeps its sides' layers, as the interior does (model.md §10, standing still)
    if (st.col_capacity[i] == 0.0 || i < centre_lo || i > centre_hi) {
      for (auto* f : {&st.jx_next, &st.jy_next, &st.bx, &st.by}) std::fill_n(f->begin() + c0, m.ny, 0.0);
      if (!(w.at_rest && st.col_capacity[i] != 0.0)) std::fill_n(st.layer.begin() + c0, m.ny, 0.0);
      // an edge column whose centre the end has passed: its soil's own j there, for edge_column
      if (st.col_capacity[i] != 0.0 && !w.at_rest && m.x[i] >= stretch.lo && m.x[i] <= stretch.hi)
        for (int k = 0; k < m.ny; ++k) advect_cell(m, st, old, w, back, half, i, k, dt);
      continue;
    }
    // fresh_layer() only on the contact's boundary cells; it leaves an inner cell without a layer
    const bool boundary = i == centre_lo || i == centre_hi;
    for (int k = 0; k < m.ny; ++k) {
      advect_cell(m, st, old, w, back, half, i, k, dt);
      if (w.at_rest) continue;
      if (boundary || k == 0 || k == m.ny - 1) {
        fresh_layer(m, st, w, i, k, centre_lo, centre_hi, stretch, rolling_guess);
      } else {
        const int c = c0 + k;
        st.layer[c] = 0.0;
        st.layer_toward[c] = 0.0;
        st.layer_inner[c] = c;
      }
    }
  }
  if (w.at_rest) {  // nothing moves: the edge columns keep their soil's j (model.md §10, standing still)
    for (int i = new_lo; i <= new_hi; ++i)
      if (st.col_capacity[i] != 0.0 && (i < centre_lo || i > centre_hi))
        for (int k = 0; k < m.ny; ++k) {
          const int c = field_index(m, i, k);
          st.jx_next[c] = st.jx[c];
          st.jy_next[c] = st.jy[c];
        }
  } else if (centre_lo <= centre_hi) {
    // the share of the soil's own j in an edge column (edge_column): how far the end has passed
    // its centre, of the half column
    const auto advected = [](double past_centre, double half_width) {
      return std::clamp(past_centre / half_width, 0.0, 1.0);
    };
    for (int i = new_lo; i < centre_lo; ++i)
      if (st.col_capacity[i] != 0.0)
        edge_column(m, st, w, i, centre_lo, m.x_faces[i + 1] - stretch.lo, -w.vcx, 1.0, rolling_guess,
                    advected(m.x[i] - stretch.lo, m.x[i] - m.x_faces[i]));
    for (int i = centre_hi + 1; i <= new_hi; ++i)
      if (st.col_capacity[i] != 0.0)
        edge_column(m, st, w, i, centre_hi, stretch.hi - m.x_faces[i], w.vcx, -1.0, rolling_guess,
                    advected(stretch.hi - m.x[i], m.x_faces[i + 1] - m.x[i]));
  }
  st.field_lo = new_lo;
  st.field_hi = new_hi;
  st.stretch_lo_m = stretch.lo;
  st.stretch_hi_m = stretch.hi;
  return total_axle;
}

void settle_shear_field(const TransientModel& m, TransientState& st, double omega) {
  for (int c = field_index(m, st.field_lo, 0); c < field_index(m, st.field_hi + 1, 0); ++c) {
    st.jx_next[c] += omega * st.bx[c];
    st.jy_next[c] += omega * st.by[c];
  }
  st.jx.swap(st.jx_next);
  st.jy.swap(st.jy_next);
}

}  // namespace dutycycle

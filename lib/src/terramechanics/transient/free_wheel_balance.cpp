#include "dutycycle/terramechanics/transient/free_wheel_balance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dutycycle {
namespace {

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
/// (w ≥ h/2: the whole half is the ramp). As G = mean/q and dG/dq, from mobilisation()'s G and
/// dG on entry; the layer's share w/h is fixed over a step, so the mean rises with q like g.
inline void layer_mobilisation(double q, double inv_K, double share, double& G, double& dG) {
  if (q == 0.0) return;  // G → 1/K for both: a ramp mobilises like its end in the linear range
  const double f = std::min(2.0 * share, 1.0), K = 1.0 / inv_K;
  const double g = G * q, dg = dG * q + G, mean = 1.0 - K * G, dmean = -K * dG;
  const double face = (1.0 - f) * g + f * mean, dface = (1.0 - f) * dg + f * dmean;
  G = face / q;
  dG = (dface - G) / q;
}

/// j = j_next + ω·b per cell of [begin, end), |j|, d|j|/dω and 1/|j| (d|j|/dω = 0 where j = 0:
/// there the max gives the least double, elsewhere it leaves |j| as it is).
void trial_displacements(const double* __restrict jxn, const double* __restrict jyn,
                         const double* __restrict bx, const double* __restrict by, double* __restrict ux,
                         double* __restrict uy, double* __restrict q, double* __restrict dq,
                         double* __restrict inv_q, int begin, int end, double omega) {
  for (int c = begin; c < end; ++c) {
    const double gx = jxn[c] + omega * bx[c], gy = jyn[c] + omega * by[c];
    const double qq = std::sqrt(gx * gx + gy * gy);
    ux[c] = gx;
    uy[c] = gy;
    q[c] = qq;
    const double divisor = std::max(qq, std::numeric_limits<double>::denorm_min());
    dq[c] = (gx * bx[c] + gy * by[c]) / divisor;
    inv_q[c] = 1.0 / divisor;  // unused where j = 0 (the series)
  }
}

/// mobilisation() per cell from e = e^{−q/K} (`G` holds it on entry) and 1/q: both branches
/// computed and one taken.
void mobilisations(const double* __restrict q, const double* __restrict inv_q, double* __restrict G,
                   double* __restrict dG, int begin, int end, double inv_K) {
  for (int c = begin; c < end; ++c) {
    const double s = q[c] * inv_K, e = G[c];
    const double G_series = inv_K * (1.0 - s / 2.0 + s * s / 6.0),
                 dG_series = inv_K * inv_K * (-0.5 + s / 3.0);
    const double G_closed = (1.0 - e) * inv_q[c], dG_closed = (e * inv_K - G_closed) * inv_q[c];
    G[c] = s < 1e-4 ? G_series : G_closed;
    dG[c] = s < 1e-4 ? dG_series : dG_closed;
  }
}

}  // namespace

ShearBalance evaluate_shear(const TransientModel& m, TransientState& st, double omega) {
  const double inv_K = 1.0 / m.shear_modulus_m, Ky = m.kingpin_y_m;
  ShearBalance e;
  if (st.field_lo > st.field_hi) return e;
  // In passes over the columns in contact: j = j_next + ω·b, |j|, d|j|/dω and 1/|j| per cell; the
  // exponentials (a loop of exp alone); G and dG/dq; the fresh layers' profiles; then the sums,
  // cell by cell in the order of one loop. The first and third have no call, no branch and no
  // aliasing: they vectorise. Interleaved in one loop, the chain sqrt → exp → division of one
  // cell stalled the next; the formulas are the same, so are the bits.
  const int begin = field_index(m, st.field_lo, 0), end = field_index(m, st.field_hi + 1, 0);
  const double *jxn = st.jx_next.data(), *jyn = st.jy_next.data(), *bx = st.bx.data(), *by = st.by.data();
  double *ux = st.shear_ux.data(), *uy = st.shear_uy.data(), *q = st.shear_q.data(), *dq = st.shear_dq.data();
  double *G = st.shear_G.data(), *dG = st.shear_dG.data(), *inv_q = st.shear_inv_q.data();
  trial_displacements(jxn, jyn, bx, by, ux, uy, q, dq, inv_q, begin, end, omega);
  // A cell that carries no stress (capacity, moments and ratios 0, out of contact or a corner
  // lifted from its pit) adds exact zeros: skipped.
  const auto idle = [&](int c) {
    return st.cell_capacity[c] == 0.0 && st.cell_moment[c] == 0.0 && st.axle_ratio[c] == 0.0;
  };
  for (int c = begin; c < end; ++c) {
    const double s = q[c] * inv_K;
    G[c] = !idle(c) && s < 745.0 ? std::exp(-s) : 0.0;  // below e^−745 a double is 0 (and glibc slow)
  }
  mobilisations(q, inv_q, G, dG, begin, end, inv_K);
  for (int c = begin; c < end; ++c)
    if (st.layer[c] != 0.0) layer_mobilisation(q[c], inv_K, st.layer[c], G[c], dG[c]);
  for (int i = st.field_lo; i <= st.field_hi; ++i) {
    double F = 0.0, dF = 0.0, shear = 0.0, mobilised = 0.0, d_shear = 0.0, d_mobilised = 0.0, cells = 0.0;
    double force = 0.0, d_force = 0.0;
    const int c0 = field_index(m, i, 0);
    for (int k = 0; k < m.ny; ++k) {
      const int c = c0 + k;
      const double ra = st.axle_ratio[c], rt = st.capacity_ratio[c];
      cells += rt;
      if (idle(c)) continue;
      // The cell's stress is −T·g·ĵ = −T·G·u; F collects −G u_x, dF its ω-derivative, each cell
      // weighted by its share of the column's largest axle moment (and the mobilisation and the
      // force by its share of the largest capacity). A cell with a fresh layer along a face is
      // two halves: the face side over its profile, the inner one at its midpoint, a quarter of
      // the way to the next centre inward, each along its own j.
      const double X = st.cell_moment[c], lever_y = st.cell_capacity[c] * (m.y[k] - Ky);
      const auto add = [&](double weight, double gx, double gy, double hx, double hy, double qq, double Gc,
                           double dGc, double dqc) {
        const double dG_domega = dGc * dqc;
        const double wa = weight * ra, wt = weight * rt;
        F -= wa * Gc * gx;
        dF -= wa * (Gc * hx + gx * dG_domega);
        shear += weight * Gc * (X * gy - lever_y * gx);
        d_shear += weight * (dG_domega * (X * gy - lever_y * gx) + Gc * (X * hy - lever_y * hx));
        mobilised += wt * Gc * qq;
        d_mobilised += wt * (dG_domega * qq + Gc * dqc);
        force -= wt * Gc * gx;
        d_force -= wt * (Gc * hx + gx * dG_domega);
      };
      if (st.layer[c] == 0.0) {
        add(1.0, ux[c], uy[c], bx[c], by[c], q[c], G[c], dG[c], dq[c]);
      } else {
        add(0.5, ux[c], uy[c], bx[c], by[c], q[c], G[c], dG[c], dq[c]);
        const int n = st.layer_inner[c];
        const double t = st.layer_toward[c];
        const double gx = ux[c] + t * (jxn[n] + omega * bx[n] - ux[c]),
                     gy = uy[c] + t * (jyn[n] + omega * by[n] - uy[c]);
        const double hx = bx[c] + t * (bx[n] - bx[c]), hy = by[c] + t * (by[n] - by[c]);
        const double qq = std::sqrt(gx * gx + gy * gy);
        double Gi, dGi;
        mobilisation(qq, inv_K, Gi, dGi);
        add(0.5, gx, gy, hx, hy, qq, Gi, dGi, qq > 0.0 ? (gx * hx + gy * hy) / qq : 0.0);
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
    e.force_x_N += T * force;
    e.d_force_x += T * d_force;
  }
  return e;
}

ShearBalance solve_free_wheel(const TransientModel& m, TransientState& st, double& omega, double scale,
                              double total_weight, double displacement_per_omega,
                              const FreeWheelLimits& limits, bool& skidding) {
  const double tol_F = 1e-10 * total_weight;
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  double step = scale;
  ShearBalance e;
  bool last = false;
  skidding = false;
  omega = std::clamp(omega, limits.lowest_rad_per_s, limits.highest_rad_per_s);
  for (int iteration = 0; iteration < 200; ++iteration) {
    e = evaluate_shear(m, st, omega);
    const double F = e.F + limits.offset_N;
    if (last || std::abs(F) <= tol_F) break;
    if (F < 0.0)
      lo = omega;
    else
      hi = omega;
    double next = e.dF > 0.0 ? omega - F / e.dF : std::numeric_limits<double>::quiet_NaN();
    // A Newton step that moves no cell's j by more than 1e-3·K_s changes G by a relative 1e-3 at
    // most, and the linear model by 1e-6: follow it linearly instead of evaluating again.
    if (iteration == 0 && std::isfinite(next) && next >= limits.lowest_rad_per_s &&
        next <= limits.highest_rad_per_s &&
        std::abs(next - omega) * displacement_per_omega <= 1e-3 * m.shear_modulus_m) {
      const double d = next - omega;
      e.shear_Nm += e.d_shear * d;
      e.mobilised_N += e.d_mobilised * d;
      e.force_x_N += e.d_force_x * d;
      e.F = -limits.offset_N;
      omega = next;
      return e;
    }
    if (!(next > lo && next < hi)) {
      if (std::isfinite(lo) && std::isfinite(hi)) {
        next = 0.5 * (lo + hi);
      } else {  // no bracket yet: walk outward, doubling
        next = F < 0.0 ? omega + step : omega - step;
        step *= 2.0;
      }
    }
    // Beyond the limits no ω balances the axle: the wheel skids at the limit, the ω of least
    // moment (F is monotone).
    const double within = std::clamp(next, limits.lowest_rad_per_s, limits.highest_rad_per_s);
    if (within != next && within == omega) {
      skidding = true;
      break;
    }
    next = within;
    last = std::abs(next - omega) <= 1e-14 * (std::abs(omega) + scale);  // at round-off: one more
    omega = next;
  }
  return e;
}

}  // namespace dutycycle

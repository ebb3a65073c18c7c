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

}  // namespace

ShearBalance evaluate_shear(const TransientModel& m, const TransientState& st, double omega) {
  const double inv_K = 1.0 / m.shear_modulus_m, Ky = m.kingpin_y_m;
  ShearBalance e;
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

ShearBalance solve_free_wheel(const TransientModel& m, const TransientState& st, double& omega, double scale,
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

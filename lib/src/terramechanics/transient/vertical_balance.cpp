#include "dutycycle/terramechanics/transient/vertical_balance.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/transient/tread_depth.hpp"

namespace dutycycle {
namespace {

struct BalanceEvaluation {
  double force = 0.0, slope = 0.0;
};

/// Σ σ̄·ΔA over the lattice at sinkage s and its s-derivative; the intervals' σ̄ into `stress`.
BalanceEvaluation evaluate_balance(const TreadLattice& t, const SoilLoadingLaw& law,
                                   const std::vector<double>& plastic, double s,
                                   std::vector<double>& stress) {
  const int intervals = t.nodes - 1;
  const double area = t.spacing_m * t.row_width_m;
  BalanceEvaluation e;
  for (int row = 0; row < t.rows; ++row) {
    const double* zp = &plastic[std::size_t(row) * t.nodes];
    double* out = &stress[std::size_t(row) * intervals];
    double force = 0.0, slope = 0.0;
    for (int j = 0; j < intervals; ++j) {
      const double za = tread_depth_m(s, t.rise[j]), zb = tread_depth_m(s, t.rise[j + 1]);
      if (za <= 0.0 && zb <= 0.0 && zp[j] <= 0.0 && zp[j + 1] <= 0.0) {
        out[j] = 0.0;  // above undisturbed soil
        continue;
      }
      const IntervalStress st = interval_stress(law, za, zb, zp[j], zp[j + 1]);
      out[j] = st.sigma_Pa;
      force += st.sigma_Pa;
      slope += st.dsigma_ds;
    }
    e.force += force * area;
    e.slope += slope * area;
  }
  return e;
}

}  // namespace

TreadLattice make_tread_lattice(double r, double b, double half_length, double spacing, int rows) {
  if (!(std::isfinite(half_length) && half_length > 0 && half_length <= r && std::isfinite(spacing) &&
        spacing > 0 && rows >= 1 && rows <= 1000))
    throw_data(
        fmt::format("tread lattice: half-length {} m (expected (0, r = {}]), spacing {} m, {} rows "
                    "(expected [1, 1000])",
                    half_length, r, spacing, rows));
  const double half_intervals = std::ceil(half_length / spacing - 1e-9);
  if (!(2.0 * half_intervals * rows <= 1e6))
    throw_data(fmt::format("tread lattice: {:.0f} x {} intervals: expected at most a million",
                           2.0 * half_intervals, rows));
  TreadLattice t;
  const int half = int(half_intervals);
  t.nodes = 2 * half + 1;
  t.rows = rows;
  t.spacing_m = half_length / half;
  t.row_width_m = b / rows;
  for (int j = 0; j < t.nodes; ++j) {
    const double x = j == half ? 0.0 : (j - half) * t.spacing_m;  // symmetric, x = 0 exactly
    t.x.push_back(x);
    t.rise.push_back(tread_rise_m(r, x));
  }
  for (int k = 0; k < rows; ++k) t.row_y.push_back(-b / 2.0 + (k + 0.5) * t.row_width_m);
  return t;
}

BalanceResult solve_vertical_balance(const TreadLattice& t, const SoilLoadingLaw& law,
                                     const std::vector<double>& plastic, double W, double start,
                                     double max_sinkage, std::vector<double>& stress) {
  // Bracket: Σσ·ΔA < W at lo, > W at hi. lo = 0 holds unless the soil's elastic rebound alone
  // carries W (never for a soil: K_e·z_p ≫ k·z_p^n), which the first evaluation below shows.
  double lo = 0.0, hi = max_sinkage;
  bool hi_checked = false;
  double s = std::clamp(start, 0.0, max_sinkage);
  const double tol_force = 1e-12 * W, tol_s = 1e-13 * max_sinkage;
  BalanceResult result;
  double step = 1e-3 * max_sinkage;  // outward walk until a bracket is known
  for (int iteration = 0; iteration < 200; ++iteration) {
    const BalanceEvaluation e = evaluate_balance(t, law, plastic, s, stress);
    ++result.evaluations;
    const double f = e.force - W;
    result.sinkage_m = s;
    result.vertical_force_N = e.force;
    if (std::abs(f) <= tol_force) return result;
    if (f < 0.0) {
      lo = s;
      if (s >= max_sinkage)
        throw_data(
            fmt::format("sinkage field: the tread cannot carry {} N at the field's deepest sinkage {} m "
                        "(it carries {} N there): the wheel would sink beyond the field's reach",
                        W, max_sinkage, e.force));
    } else {
      hi = s;
      hi_checked = true;
    }
    if (hi - lo <= tol_s) return result;
    double next = e.slope > 0.0 ? s - f / e.slope : (f < 0.0 ? s + step : s - step);
    if (!(next > lo && next < hi)) {
      if (hi_checked) {
        next = 0.5 * (lo + hi);
      } else {  // no upper bound seen yet: try the field's deepest sinkage at once
        next = max_sinkage;
      }
    }
    step *= 2.0;
    s = next;
  }
  return result;
}

}  // namespace dutycycle

#include "dutycycle/terramechanics/transient/vertical_balance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/transient/tread_depth.hpp"

namespace dutycycle {
namespace {

constexpr double unknown = std::numeric_limits<double>::quiet_NaN();

struct BalanceEvaluation {
  double force = 0.0, slope = 0.0;
};

/// The half-count m of intervals that can carry stress at sinkage s: intervals [half − m, half + m)
/// (nodes x_j = (j − half)δ), those whose lower node's rise is below s + reach (the rise is
/// symmetric and grows with |x|).
int active_half_count(const TreadLattice& t, double depth_m) {
  const int half = (t.nodes - 1) / 2;
  const auto first = t.rise.begin() + half;
  return int(std::min<std::ptrdiff_t>(half, std::lower_bound(first, t.rise.end() - 1, depth_m) - first));
}

/// Makes z_p known at nodes [begin, end) of every row (asking the source for the missing ones), with
/// the intervals' mean z_p and their powers marked as not yet computed.
void know_nodes(const TreadLattice& t, LatticePlasticSource& source, BalanceWorkspace& w, int begin,
                int end) {
  if (w.known_begin < w.known_end) {
    begin = std::min(begin, w.known_begin);
    end = std::max(end, w.known_end);
  }
  const int intervals = t.nodes - 1;
  const auto add = [&](int b, int e) {  // nodes [b, e) are new
    if (b >= e) return;
    source.fill(b, e, w.plastic);
    double largest = w.largest_plastic;  // (a local: the vectors' stores could alias a member)
    for (int row = 0; row < t.rows; ++row) {
      const std::size_t first = std::size_t(row) * t.nodes;
      for (int j = b; j < e; ++j) largest = std::max(largest, w.plastic[first + j]);
      std::fill(w.plastic_power.begin() + std::ptrdiff_t(first + b),
                w.plastic_power.begin() + std::ptrdiff_t(first + e), unknown);
    }
    w.largest_plastic = largest;
  };
  if (w.known_begin < w.known_end) {
    add(begin, w.known_begin);
    add(w.known_end, end);
  } else {
    add(begin, end);
  }
  // The intervals whose two nodes became known.
  const int old_first = w.known_begin, old_end = w.known_end - 1;  // intervals known before
  for (int row = 0; row < t.rows; ++row)
    for (int j = begin; j < end - 1; ++j) {
      if (old_first < old_end + 1 && j >= old_first && j < old_end) continue;
      const std::size_t node = std::size_t(row) * t.nodes + j, cell = std::size_t(row) * intervals + j;
      w.plastic_mean[cell] = 0.5 * (w.plastic[node] + w.plastic[node + 1]);
      w.held[cell] = unknown;
    }
  w.known_begin = begin;
  w.known_end = end;
}

double plastic_power_at(const SoilLoadingLaw& law, BalanceWorkspace& w, std::size_t node) {
  double& p = w.plastic_power[node];
  if (std::isnan(p)) p = positive_power(w.plastic[node], law.exponent_n);
  return p;
}

/// The mean of k·z_p^n over an interval (the stress its soil holds), computed on first use.
double held_stress(const TreadLattice& t, const SoilLoadingLaw& law, BalanceWorkspace& w, int row, int j) {
  double& held = w.held[std::size_t(row) * (t.nodes - 1) + j];
  if (std::isnan(held)) {
    const std::size_t node = std::size_t(row) * t.nodes + j;
    double unused;
    power_mean(law.modulus, law.exponent_n, w.plastic[node], w.plastic[node + 1],
               plastic_power_at(law, w, node), plastic_power_at(law, w, node + 1), held, unused);
  }
  return held;
}

/// Σ σ̄·ΔA over intervals [a, b) of every row at sinkage s, and its s-derivative; the intervals'
/// σ̄ into `stress`. Each interval's σ̄ is interval_stress()'s: the virgin mean where the tread
/// loads (z̄_t > z̄_p, or virgin soil), else the mean of k·z_p^n less K_e times the mean gap,
/// clipped at 0 — which it is without computing the mean wherever K_e·gap exceeds `held_bound`.
BalanceEvaluation evaluate_balance(const TreadLattice& t, const SoilLoadingLaw& law, BalanceWorkspace& w,
                                   double s, int a, int b, double held_bound, std::vector<double>& stress) {
  const int intervals = t.nodes - 1;
  const double k = law.modulus, n = law.exponent_n, Ke = law.unloading_modulus_Pa_per_m;
  for (int j = a; j <= b && a < b; ++j) w.node_power[j] = positive_power(tread_depth_m(s, t.rise[j]), n);
  for (int j = a; j < b; ++j) {
    const double za = tread_depth_m(s, t.rise[j]), zb = tread_depth_m(s, t.rise[j + 1]);
    w.tread_mean[j] = 0.5 * (za + zb);
    power_mean(k, n, za, zb, w.node_power[j], w.node_power[j + 1], w.loading_mean[j], w.loading_slope[j]);
  }
  const double area = t.spacing_m * t.row_width_m;
  BalanceEvaluation e;
  for (int row = 0; row < t.rows; ++row) {
    const double* pm = &w.plastic_mean[std::size_t(row) * intervals];
    double* out = &stress[std::size_t(row) * intervals];
    double force = 0.0, slope = 0.0;
    for (int j = a; j < b; ++j) {
      const double zm = w.tread_mean[j];
      if (zm > pm[j] || !(pm[j] > 0.0)) {  // loading
        out[j] = w.loading_mean[j];
        force += w.loading_mean[j];
        slope += w.loading_slope[j];
        continue;
      }
      const double rebound = Ke * (pm[j] - zm);
      const double sigma = rebound >= held_bound ? 0.0 : held_stress(t, law, w, row, j) - rebound;
      if (sigma > 0.0) {
        out[j] = sigma;
        force += sigma;
        slope += Ke;
      } else {
        out[j] = 0.0;
      }
    }
    e.force += force * area;
    e.slope += slope * area;
  }
  return e;
}

/// Zeroes intervals [from, to) of every row.
void clear_intervals(const TreadLattice& t, std::vector<double>& stress, int from, int to) {
  const int intervals = t.nodes - 1;
  for (int row = 0; row < t.rows && from < to; ++row)
    std::fill(stress.begin() + std::ptrdiff_t(row) * intervals + from,
              stress.begin() + std::ptrdiff_t(row) * intervals + to, 0.0);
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

BalanceWorkspace make_balance_workspace(const TreadLattice& t) {
  BalanceWorkspace w;
  const std::size_t nodes = std::size_t(t.nodes) * t.rows, cells = std::size_t(t.nodes - 1) * t.rows;
  w.plastic.assign(nodes, 0.0);
  w.plastic_power.assign(nodes, unknown);
  w.node_power.assign(t.nodes, 0.0);
  w.tread_mean.assign(t.nodes - 1, 0.0);
  w.loading_mean.assign(t.nodes - 1, 0.0);
  w.loading_slope.assign(t.nodes - 1, 0.0);
  w.plastic_mean.assign(cells, 0.0);
  w.held.assign(cells, unknown);
  return w;
}

BalanceResult solve_vertical_balance(const TreadLattice& t, const SoilLoadingLaw& law,
                                     LatticePlasticSource& source, double plastic_bound, double W,
                                     double start, double max_sinkage, BalanceWorkspace& w,
                                     std::vector<double>& stress) {
  // Bracket: Σσ·ΔA < W at lo, > W at hi. lo = 0 holds unless the soil's elastic rebound alone
  // carries W (never for a soil: K_e·z_p ≫ k·z_p^n), which the first evaluation below shows.
  double lo = 0.0, hi = max_sinkage;
  bool hi_checked = false;
  double s = std::clamp(start, 0.0, max_sinkage);
  const double tol_force = 1e-12 * W, tol_s = 1e-13 * max_sinkage;
  // How far above pressed soil the tread can still be pushed by its elastic rebound.
  const double reach =
      law.modulus * positive_power(plastic_bound, law.exponent_n) / law.unloading_modulus_Pa_per_m;
  const int half = (t.nodes - 1) / 2;
  w.known_begin = w.known_end = 0;
  w.largest_plastic = 0.0;
  BalanceResult result;
  double step = 1e-3 * max_sinkage;  // outward walk until a bracket is known
  for (int iteration = 0; iteration < 200; ++iteration) {
    const int m = active_half_count(t, s + reach), a = half - m, b = half + m;
    know_nodes(t, source, w, a, b + 1);
    const double held_bound = law.modulus * positive_power(w.largest_plastic, law.exponent_n);
    const BalanceEvaluation e = evaluate_balance(t, law, w, s, a, b, held_bound, stress);
    result.first_interval = a;
    result.end_interval = b;
    ++result.evaluations;
    const double f = e.force - W;
    result.sinkage_m = s;
    result.vertical_force_N = e.force;
    if (std::abs(f) <= tol_force) break;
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
    if (hi - lo <= tol_s) break;
    // Newton's own estimate of the distance to the root, within the bracket's tolerance: done.
    if (e.slope > 0.0 && std::abs(f) <= tol_s * e.slope) break;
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
  // The stress is the last evaluation's; beyond its intervals none (whatever an earlier evaluation
  // or a state read back left there).
  clear_intervals(t, stress, 0, result.first_interval);
  clear_intervals(t, stress, result.end_interval, t.nodes - 1);
  return result;
}

}  // namespace dutycycle

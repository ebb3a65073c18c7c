#include "dutycycle/tables/lookup_table.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dutycycle/chain/load_generator.hpp"
#include "dutycycle/core/error.hpp"
#include "dutycycle/core/interpolation.hpp"
#include "dutycycle/core/units.hpp"
#include "dutycycle/io/csv_reader.hpp"
#include "dutycycle/io/provenance.hpp"

namespace dutycycle {

std::string index_column_name(TableIndex index) {
  switch (index) {
    case TableIndex::rod_position: return "u_mm";
    case TableIndex::hub_angle: return "hub_angle_deg";
    case TableIndex::wheel_angle: break;
  }
  return "wheel_angle_deg";
}

void TableBranch::normalise() {
  std::vector<std::size_t> order(x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> xs, fs;
  for (std::size_t k = 0; k < order.size();) {
    std::size_t j = k;
    double sum = 0.0;
    while (j < order.size() && x[order[j]] == x[order[k]]) sum += force_N[order[j++]];
    xs.push_back(x[order[k]]);
    fs.push_back(sum / static_cast<double>(j - k));
    k = j;
  }
  x.swap(xs);
  force_N.swap(fs);
}

double TableBranch::at(double q) const {
  if (x.empty() || q < x.front() || q > x.back())
    throw_data(
        fmt::format("{} is not covered by the source (which covers [{}, {}]): a table is never "
                    "extrapolated",
                    q, x.empty() ? 0.0 : x.front(), x.empty() ? 0.0 : x.back()));
  const auto upper = std::upper_bound(x.begin(), x.end(), q);
  if (upper == x.end()) return force_N.back();
  const std::size_t i = static_cast<std::size_t>(upper - x.begin());
  if (i == 0) return force_N.front();
  return interpolate_linear(x[i - 1], force_N[i - 1], x[i], force_N[i], q);
}

namespace {}  // namespace

DutyCycleBranches read_duty_cycle(std::istream& in, const std::string& source, TableIndex index) {
  CsvReader reader(in, source);
  reader.read_header();
  const std::string index_source = index == TableIndex::rod_position ? "u_m"
                                   : index == TableIndex::hub_angle  ? "gamma_R_deg"
                                                                     : "wheel_angle_deg";
  const int x_col = reader.column(index_source), v_col = reader.column("u_dot_m_per_s"),
            f_col = reader.column("force_N");
  if (x_col < 0 || v_col < 0 || f_col < 0)
    throw_data(
        fmt::format("{}: a duty cycle needs the columns {}, u_dot_m_per_s and force_N (found {}); "
                    "is this dutycycle-gen's output?",
                    reader.where(), index_source, fmt::join(reader.header(), ",")));
  DutyCycleBranches b;
  for (const std::string& comment : reader.leading_comments()) {
    static const std::string tag = " provenance: ";
    if (comment.starts_with(tag)) {
      try {
        b.upstream_provenance = nlohmann::ordered_json::parse(comment.substr(tag.size()));
      } catch (const nlohmann::json::exception&) {
        throw_data(fmt::format("{}: the '# provenance:' line is not valid JSON", source));
      }
      check_provenance_shape(b.upstream_provenance, source);
    }
  }
  const double scale = index == TableIndex::rod_position ? 1000.0 : 1.0;  // m → mm
  std::vector<std::string> fields;
  while (reader.next(fields)) {
    ++b.rows;
    const double x = reader.number(fields, static_cast<std::size_t>(x_col)) * scale;
    const double u_dot = reader.number(fields, static_cast<std::size_t>(v_col));
    const double F = reader.number(fields, static_cast<std::size_t>(f_col));
    if (u_dot > 0) {
      b.positive.x.push_back(x);
      b.positive.force_N.push_back(F);  // moving +u: F itself resists
    } else if (u_dot < 0) {
      b.negative.x.push_back(x);
      b.negative.force_N.push_back(-F);
    }
  }
  if (b.rows == 0) throw_data(fmt::format("{}: no duty-cycle rows after the header", source));
  if (b.positive.x.size() < 2 || b.negative.x.size() < 2)
    throw_data(
        fmt::format("{}: the duty cycle moves the rod {} rows toward +u and {} toward -u; a table "
                    "needs both directions (a lock-to-lock manoeuvre with its return trip)",
                    source, b.positive.x.size(), b.negative.x.size()));
  b.positive.normalise();
  b.negative.normalise();
  return b;
}

namespace {

struct Grid {
  double x0, dx;
  int n;
  double end;  ///< the last point exactly, not x0 + (n − 1)·dx rounded
  double at(int k) const { return k == n - 1 ? end : x0 + dx * k; }
};

/// Largest |grid interpolation − source| over the branch's samples inside the grid.
void measure_error(const Grid& g, const std::vector<double>& grid_force, const TableBranch& branch,
                   double& worst, double& where) {
  const double end = g.at(g.n - 1);
  for (std::size_t i = 0; i < branch.x.size(); ++i) {
    const double x = branch.x[i];
    if (x < g.x0 || x > end) continue;
    const int k = std::min(g.n - 2, static_cast<int>(std::floor((x - g.x0) / g.dx)));
    const double w = (x - g.at(k)) / g.dx;
    const double table = grid_force[k] + w * (grid_force[k + 1] - grid_force[k]);
    const double error = std::abs(table - std::max(0.0, branch.force_N[i]));
    if (error > worst) {
      worst = error;
      where = x;
    }
  }
}

std::vector<double> sample_branch(const Grid& g, const TableBranch& branch) {
  std::vector<double> f(static_cast<std::size_t>(g.n));
  for (int k = 0; k < g.n; ++k) f[k] = std::max(0.0, branch.at(g.at(k)));
  return f;
}

void fill_set_points(LookupTable& t, const Bench& bench) {
  // Each direction's own chamber of the load cylinder (a differential one's differ, model.md §13).
  const double area_A = bench.load_area_m2(+1), area_B = bench.load_area_m2(-1),
               limit_bar = units::Pa_to_bar(bench.pressure_limit_Pa);
  const auto set_point = [&](double force, double area, std::vector<double>& p, std::vector<int>& limited) {
    const double bar = units::Pa_to_bar(load_pressure_Pa(force, area));
    limited.push_back(bar > limit_bar ? 1 : 0);
    p.push_back(std::min(bar, limit_bar));
  };
  for (std::size_t k = 0; k < t.x.size(); ++k) {
    set_point(t.force_pos_N[k], area_A, t.p_A_bar, t.limited_A);
    set_point(t.force_neg_N[k], area_B, t.p_B_bar, t.limited_B);
  }
}

}  // namespace

LookupTable build_table(const DutyCycleBranches& source, const Bench& bench, const TableOptions& o) {
  const TableBranch &pos = source.positive, &neg = source.negative;
  const double lo = o.from.value_or(std::max(pos.x.front(), neg.x.front()));
  const double hi = o.to.value_or(std::min(pos.x.back(), neg.x.back()));
  const std::string column = index_column_name(o.index);
  if (!(hi > lo))
    throw_data(fmt::format("the two directions of the duty cycle overlap on no range of {} ([{}, {}])",
                           column, lo, hi));
  for (const auto& [branch, name] : {std::pair{&pos, "+u"}, std::pair{&neg, "-u"}})
    if (lo < branch->x.front() || hi > branch->x.back())
      throw_data(
          fmt::format("grid [{}, {}] {} is not covered by the {} branch of the duty cycle, which "
                      "covers [{}, {}]: a table is never extrapolated",
                      lo, hi, column, name, branch->x.front(), branch->x.back()));

  const auto grid_of = [&](int n) { return Grid{lo, (hi - lo) / (n - 1), n, hi}; };
  LookupTable t;
  t.index = o.index;
  int n = o.points.value_or(0);
  if (o.points) {
    t.grid_rule = "points";
  } else {
    t.grid_rule = "tolerance";
    t.tolerance_N = *o.tolerance_N;
    constexpr int max_points = 100000;
    for (n = 2; n <= max_points; ++n) {
      const Grid g = grid_of(n);
      double worst = 0.0, where = 0.0;
      measure_error(g, sample_branch(g, pos), pos, worst, where);
      measure_error(g, sample_branch(g, neg), neg, worst, where);
      if (worst <= *o.tolerance_N) break;
    }
    if (n > max_points)
      throw_data(fmt::format("no even grid of up to {} points reproduces the duty cycle within {} N",
                             max_points, *o.tolerance_N));
  }
  const Grid g = grid_of(n);
  t.x0 = g.x0;
  t.dx = g.dx;
  for (int k = 0; k < n; ++k) {
    t.x.push_back(g.at(k));
    t.passive_pos.push_back(pos.at(g.at(k)) < 0 ? 1 : 0);
    t.passive_neg.push_back(neg.at(g.at(k)) < 0 ? 1 : 0);
  }
  t.force_pos_N = sample_branch(g, pos);
  t.force_neg_N = sample_branch(g, neg);
  measure_error(g, t.force_pos_N, pos, t.max_error_N, t.max_error_at);
  measure_error(g, t.force_neg_N, neg, t.max_error_N, t.max_error_at);
  fill_set_points(t, bench);
  return t;
}

LookupTable constant_pressure_table(const Bench& bench, TableIndex index, double from, double to, int points,
                                    double bar) {
  LookupTable t;
  t.index = index;
  t.grid_rule = "constant-pressure";
  const Grid g{from, (to - from) / (points - 1), points, to};
  t.x0 = g.x0;
  t.dx = g.dx;
  const double force_A = load_force_N(units::bar_to_Pa(bar), bench.load_area_m2(+1)),
               force_B = load_force_N(units::bar_to_Pa(bar), bench.load_area_m2(-1));
  for (int k = 0; k < points; ++k) {
    t.x.push_back(g.at(k));
    t.force_pos_N.push_back(force_A);
    t.force_neg_N.push_back(force_B);
    t.passive_pos.push_back(0);
    t.passive_neg.push_back(0);
  }
  fill_set_points(t, bench);
  return t;
}

void apply_valve_calibration(LookupTable& t, const ValveCalibration& c) {
  t.command_unit = c.command_unit;
  const std::size_t n = t.x.size();
  for (std::size_t k = 0; k < n; ++k) {
    bool below = false;
    // Valve A is traversed toward +u (k → k+1), valve B toward −u (k → k−1).
    const bool A_rises = k + 1 < n ? t.p_A_bar[k + 1] >= t.p_A_bar[k] : t.p_A_bar[k] >= t.p_A_bar[k - 1];
    const bool B_rises = k > 0 ? t.p_B_bar[k - 1] >= t.p_B_bar[k] : t.p_B_bar[k] >= t.p_B_bar[k + 1];
    const auto command = [&](const CalibrationBranch& branch, double bar, const char* valve) {
      try {
        return branch.command_for(units::bar_to_Pa(bar), below);
      } catch (const Error& e) {
        throw_data(fmt::format("valve calibration \"{}\", valve {}, at {} = {:.6f}: {}", c.id, valve,
                               index_column_name(t.index), t.x[k], e.what()));
      }
    };
    t.cmd_A.push_back(command(A_rises ? c.A_rising : c.A_falling, t.p_A_bar[k], "A"));
    t.below_A.push_back(below ? 1 : 0);
    t.cmd_B.push_back(command(B_rises ? c.B_rising : c.B_falling, t.p_B_bar[k], "B"));
    t.below_B.push_back(below ? 1 : 0);
  }
}

std::vector<std::string> table_columns(const LookupTable& t) {
  std::vector<std::string> c = {index_column_name(t.index), "force_pos_N", "force_neg_N", "p_A_bar",
                                "p_B_bar"};
  if (t.command_unit) {
    c.push_back("cmd_A_" + *t.command_unit);
    c.push_back("cmd_B_" + *t.command_unit);
  }
  for (const char* flag : {"passive_pos", "passive_neg", "limited_A", "limited_B"}) c.push_back(flag);
  if (t.command_unit) {
    c.push_back("below_calibration_A");
    c.push_back("below_calibration_B");
  }
  return c;
}

std::vector<std::vector<double>> table_values(const LookupTable& t) {
  const auto as_double = [](const std::vector<int>& v) { return std::vector<double>(v.begin(), v.end()); };
  std::vector<std::vector<double>> v = {t.x, t.force_pos_N, t.force_neg_N, t.p_A_bar, t.p_B_bar};
  if (t.command_unit) {
    v.push_back(t.cmd_A);
    v.push_back(t.cmd_B);
  }
  for (const auto* flags : {&t.passive_pos, &t.passive_neg, &t.limited_A, &t.limited_B})
    v.push_back(as_double(*flags));
  if (t.command_unit) {
    v.push_back(as_double(t.below_A));
    v.push_back(as_double(t.below_B));
  }
  return v;
}

int column_decimals(const std::string& column) {
  if (column.ends_with("_mm") || column.ends_with("_deg")) return 6;
  if (column.ends_with("_N")) return 3;
  if (column.ends_with("_bar") || column.starts_with("cmd_")) return 4;
  return 0;  // flags
}

}  // namespace dutycycle

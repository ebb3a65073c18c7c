#include "dutycycle/terramechanics/transient/sinkage_memory.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "dutycycle/core/error.hpp"
#include "dutycycle/terramechanics/transient/tread_depth.hpp"

namespace dutycycle {
namespace {

constexpr double max_memory_cells = 1e6;
/// The band, in cells, around the pressed region's edge over which the level set and the depth's
/// extension are kept: the bilinear interpolation between two centres needs one, a second keeps
/// a trace that moved by up to a cell since the last press inside it.
constexpr double band_cells = 2.0;

void check_grid_size(double value, const char* what) {
  if (!(std::isfinite(value) && value > 0))
    throw_data(fmt::format("sinkage field: {} {}: expected a positive, finite value", what, value));
}

double band(const SinkageMemoryGrid& g) { return band_cells * g.cell_m; }

double centre_x(const SinkageMemoryGrid& g, int i) { return -g.half_length_m + (i + 0.5) * g.cell_m; }
double centre_y(const SinkageMemoryGrid& g, int k) { return -g.half_width_m + (k + 0.5) * g.cell_m; }

/// Bilinear between the four centres around (qx, qy) of the grid's frame; `outside` beyond them.
double bilinear_at(const SinkageMemoryGrid& g, const std::vector<double>& field, double qx, double qy,
                   double outside) {
  const double u = (qx + g.half_length_m) / g.cell_m - 0.5, v = (qy + g.half_width_m) / g.cell_m - 0.5;
  if (!(u > -1.0 && u < g.nx && v > -1.0 && v < g.ny)) return outside;
  const int i0 = int(std::floor(u)), k0 = int(std::floor(v));
  const double wu = u - i0, wv = v - k0;
  const auto at = [&](int i, int k) {
    return i < 0 || i >= g.nx || k < 0 || k >= g.ny ? outside : field[std::size_t(i) * g.ny + k];
  };
  return (1.0 - wu) * ((1.0 - wv) * at(i0, k0) + wv * at(i0, k0 + 1)) +
         wu * ((1.0 - wv) * at(i0 + 1, k0) + wv * at(i0 + 1, k0 + 1));
}

/// The signed distance (positive inside) of wheel-frame point p from the edge of a contact
/// footprint |x| ≤ x_c, |y| ≤ b/2, clipped to the band.
double footprint_distance(const SinkageMemoryGrid& g, double x_c, double px, double py) {
  return std::clamp(std::min(g.tread_half_width_m - std::abs(py), x_c - std::abs(px)), -band(g), band(g));
}

/// One node under or beside a tread s deep whose contact reaches x_c: the level set takes the
/// union with the footprint (the max of the signed distances), the depth the deepest press inside
/// the pressed region and, outside it, the tread's deepest extension.
/// An element whose path over the step crossed under the axle (x_before and px on either side)
/// was pressed deepest there, to the sinkage interpolated to the crossing (from s_before): a press
/// at the sample's pose only would miss up to rise(VΔt/2) — 75 µm at 2 cm per sample, 15 kPa
/// through K_e — in a pattern set by how the nodes fall between the samples. Elsewhere on the
/// path the depth is monotone, and the ends are this press and the last.
///
/// Returns |depth| where it wrote the node, else 0 (the caller's running bound of |depth|: by value,
/// so that the bound stays in a register through the caller's loop).
double press_node(const SinkageMemoryGrid& g, double s, double s_before, double x_c, double px, double py,
                  double x_before, bool crossings_only, double& depth, double& inside) {
  if (std::abs(px) >= std::min(g.radius_m, x_c + band(g)) || std::abs(py) > g.tread_half_width_m + band(g))
    return 0.0;
  const bool crossed = (px > 0.0) != (x_before > 0.0) && px != x_before;
  if (crossings_only && !crossed) return 0.0;
  // Nothing to change where the node is inside the pressed region by the whole band and already
  // deeper than the tread reaches (at most max(s, s_before)): most of a rut, a pit at rest.
  if (inside >= band(g) && depth >= std::max(s, s_before)) return 0.0;
  double zt = tread_depth_m(s, tread_rise_m(g.radius_m, px));
  if (crossed) zt = std::max(zt, s_before + (s - s_before) * x_before / (x_before - px));
  const double d = footprint_distance(g, x_c, px, py);
  // Undisturbed soil holds exactly 0 until the band first reaches it; after that the deepest
  // extension, like the pressed soil (so that unloading at rest leaves the rim as it was).
  const bool pressed = inside > 0.0, unset = !pressed && depth == 0.0;
  if (unset || (pressed ? d > 0.0 : true)) depth = unset ? zt : std::max(depth, zt);
  inside = std::max(inside, d);
  return std::abs(depth);
}

}  // namespace

SinkageMemoryGrid make_sinkage_memory_grid(double r, double b, double x_f, double margin_along,
                                           double margin_across, int cells_across) {
  check_grid_size(r, "tyre radius (m)");
  check_grid_size(b, "tyre width (m)");
  check_grid_size(x_f, "footprint half-length (m)");
  check_grid_size(margin_along, "margin along the heading (m)");
  check_grid_size(margin_across, "margin across the tyre (m)");
  if (cells_across < 1 || cells_across > 1000)
    throw_data(fmt::format("sinkage field: {} cells across the tyre: expected [1, 1000]", cells_across));
  SinkageMemoryGrid g;
  g.cell_m = b / cells_across;
  g.radius_m = r;
  g.tread_half_width_m = b / 2.0;
  g.footprint_half_length_m = x_f;
  // the reach, the band beyond it and the margin: a contact at the reach is covered on a fresh grid
  const double half_cells_x = std::ceil((x_f + margin_along) / g.cell_m - 1e-9) + band_cells;
  const double side_cells = std::ceil(margin_across / g.cell_m - 1e-9);
  if (!(2.0 * half_cells_x * (cells_across + 2.0 * side_cells) <= max_memory_cells))
    throw_data(fmt::format("sinkage field: a grid of {:.0f} x {:.0f} cells: expected at most {:.0f} cells",
                           2.0 * half_cells_x, cells_across + 2.0 * side_cells, max_memory_cells));
  g.nx = 2 * int(half_cells_x);
  g.ny = cells_across + 2 * int(side_cells);
  g.half_length_m = half_cells_x * g.cell_m;
  g.half_width_m = g.ny * g.cell_m / 2.0;
  g.margin_along_m = margin_along;
  g.margin_across_m = margin_across;
  return g;
}

SinkageMemory make_sinkage_memory(const SinkageMemoryGrid& g) {
  SinkageMemory m;
  const std::size_t cells = std::size_t(g.nx) * std::size_t(g.ny);
  m.depth_m.assign(cells, 0.0);
  m.inside_m.assign(cells, -band(g));
  m.next_depth.assign(cells, 0.0);
  m.next_inside.assign(cells, 0.0);
  m.profile.assign(cells, 0.0);
  m.profile_stamp.assign(cells, 0);
  return m;
}

void start_in_pit(const SinkageMemoryGrid& g, SinkageMemory& m, double zs, double x_s) {
  m.wheel_to_grid = {};
  m.last_trace = {};
  ++m.stamp;
  m.depth_bound_m = 0.0;
  std::fill(m.depth_m.begin(), m.depth_m.end(), 0.0);
  std::fill(m.inside_m.begin(), m.inside_m.end(), -band(g));
  for (int i = 0; i < g.nx; ++i)
    for (int k = 0; k < g.ny; ++k) {
      const std::size_t c = std::size_t(i) * g.ny + k;
      m.depth_bound_m =
          std::max(m.depth_bound_m, press_node(g, zs, zs, x_s, centre_x(g, i), centre_y(g, k), centre_x(g, i),
                                               false, m.depth_m[c], m.inside_m[c]));
    }
}

namespace {

/// The quadratic along the grid's x through three centres a, b, c (at t = −1, 0, 1), evaluated at
/// t; concave_only drops the curvature where it is positive (profile_depth()'s depth).
struct Quadratic {
  double centre = 0.0, difference = 0.0, curvature = 0.0;  ///< b, c − a, c − 2b + a
  double at(double t) const { return centre + 0.5 * t * difference + 0.5 * t * t * curvature; }
};
Quadratic quadratic_through(double a, double b, double c, bool concave_only) {
  const double d2 = c - 2.0 * b + a;
  return {b, c - a, concave_only && d2 > 0.0 ? 0.0 : d2};
}

/// The depth at wheel-frame point (x, y), whose place in the grid is (qx, qy): G = depth +
/// rise(x_n) interpolated, x_n each centre's place along the wheel's heading now, less rise(x);
/// G quadratic along the grid's x through the nearest centre and its two neighbours, linear
/// between the two rows. Why both: where the soil holds the tread's profile pressed at the tread's
/// present place (a pit at rest, the ground under a rolling tread) G is flat; where it holds a
/// flat rut (behind a rolling tread's lowest point) the depth is, and G follows the circle. A
/// quadratic carries both to third order; linear interpolation of the depth would lie h²/(8r)
/// below a pressed profile (75 µm on 2 cm cells, which the unloading law turns into K_e·75 µm =
/// 15 kPa: a fifth of the elastic rebound of a pit unloaded to half its load), and of G above a
/// flat rut by as much; and a wheel at rest finds its pit exactly as it left it (z_t = z_p), where
/// any interpolation that exceeded the profile in places would make it creep down sample after
/// sample.
///
/// (u, v) is the point's place in centres (grid_coordinates); `profile` gives G at a centre,
/// `rise_x` is rise(x).
template <class Profile>
double profile_depth(const SinkageMemoryGrid& g, const std::vector<double>& field, double u, double v,
                     double rise_x, const Profile& profile) {
  if (!(u > -1.0 && u < g.nx && v > -1.0 && v < g.ny)) return 0.0;
  const int ic = int(std::lround(u)), k0 = int(std::floor(v));
  const double t = u - ic, wv = v - k0;
  const auto E = [&](int i, int k) {
    return i >= 0 && i < g.nx && k >= 0 && k < g.ny ? field[std::size_t(i) * g.ny + k] : 0.0;
  };
  const auto row_G = [&](int k) {
    return quadratic_through(profile(ic - 1, k), profile(ic, k), profile(ic + 1, k), false).at(t);
  };
  const auto row_E = [&](int k) {
    return quadratic_through(E(ic - 1, k), E(ic, k), E(ic + 1, k), true).at(t);
  };
  const double via_G = (1.0 - wv) * row_G(k0) + wv * row_G(k0 + 1) - rise_x;
  const double via_E = (1.0 - wv) * row_E(k0) + wv * row_E(k0 + 1);
  return std::min(via_G, via_E);
}

/// G = depth + rise(x_n) at centre (i, k), x_n its place along the wheel's heading now; the depth is
/// undisturbed (0) beyond the grid.
double profile_at(const SinkageMemoryGrid& g, const std::vector<double>& field, const RigidMap& map, int i,
                  int k) {
  const bool in = i >= 0 && i < g.nx && k >= 0 && k < g.ny;
  return (in ? field[std::size_t(i) * g.ny + k] : 0.0) +
         tread_rise_m(g.radius_m, map.inverse_x(centre_x(g, i), centre_y(g, k)));
}

/// A grid-frame point's place in centres: u = i at centre x_i, v = k at centre y_k.
double grid_u(const SinkageMemoryGrid& g, double qx) { return (qx + g.half_length_m) / g.cell_m - 0.5; }
double grid_v(const SinkageMemoryGrid& g, double qy) { return (qy + g.half_width_m) / g.cell_m - 0.5; }

/// memory_value_at with the profile G from `profile`.
template <class Profile>
double memory_value(const SinkageMemoryGrid& g, const SinkageMemory& m, double x, double y, double rise_x,
                    const Profile& profile) {
  const double qx = m.wheel_to_grid.x(x, y), qy = m.wheel_to_grid.y(x, y);
  const double depth = profile_depth(g, m.depth_m, grid_u(g, qx), grid_v(g, qy), rise_x, profile);
  return bilinear_at(g, m.inside_m, qx, qy, -band(g)) > 0.0 ? depth : std::min(depth, 0.0);
}

}  // namespace

double memory_value_at(const SinkageMemoryGrid& g, const SinkageMemory& m, double x, double y) {
  return memory_value(g, m, x, y, tread_rise_m(g.radius_m, x),
                      [&](int i, int k) { return profile_at(g, m.depth_m, m.wheel_to_grid, i, k); });
}

namespace {

/// What memory_value() reads around a point whose stencil lies inside the grid: the quadratics of
/// G and of the depth in rows k0 and k0 + 1 through centres ic − 1..ic + 1, and the level set at
/// the cell's four corners (i0, k0)..(i0 + 1, k0 + 1). Consecutive lattice nodes mostly share
/// them (two intervals per cell along the heading).
struct Stencil {
  int ic = -2, i0 = -2, k0 = -2;
  Quadratic G0, G1, E0, E1;
  double in00 = 0.0, in01 = 0.0, in10 = 0.0, in11 = 0.0;
};

}  // namespace

void memory_values_on_lattice(const SinkageMemoryGrid& g, SinkageMemory& m, const TreadLattice& t, int begin,
                              int end, std::vector<double>& out) {
  // Local copies of the grid and the map, and the fields' raw pointers: the cache's stores could
  // otherwise alias them, and every one would be loaded again after each store.
  const SinkageMemoryGrid grid = g;
  const RigidMap w = m.wheel_to_grid;
  const std::uint64_t stamp = m.stamp;
  const double* const depth = m.depth_m.data();
  const double* const level = m.inside_m.data();
  double* const cache = m.profile.data();
  std::uint64_t* const cached = m.profile_stamp.data();
  const auto profile = [&](int i, int k) {
    if (i < 0 || i >= grid.nx || k < 0 || k >= grid.ny) return profile_at(grid, m.depth_m, w, i, k);
    const std::size_t c = std::size_t(i) * grid.ny + k;
    if (cached[c] != stamp) {  // profile_at() inside the grid
      cache[c] = depth[c] + tread_rise_m(grid.radius_m, w.inverse_x(centre_x(grid, i), centre_y(grid, k)));
      cached[c] = stamp;
    }
    return cache[c];
  };
  const auto at = [&](const double* f, int i, int k) { return f[std::size_t(i) * grid.ny + k]; };
  // The quadratics of G and of the depth along the grid's x through centres i − 1..i + 1 of row k
  // (1 ≤ i ≤ nx − 2), for the stencil, which consecutive nodes of a row share.
  const auto quadratics = [&](int i, int k, Quadratic& G, Quadratic& E) {
    G = quadratic_through(profile(i - 1, k), profile(i, k), profile(i + 1, k), false);
    E = quadratic_through(at(depth, i - 1, k), at(depth, i, k), at(depth, i + 1, k), true);
  };
  Stencil st;
  for (int row = 0; row < t.rows; ++row) {
    const double y = t.row_y[row];
    double* o = &out[std::size_t(row) * t.nodes];
    // The node's place in centres, linear in x along the row: u = u_0 + x·du, v = v_0 + x·dv.
    const double u0 = grid_u(grid, w.x(0.0, y)), du = w.c / grid.cell_m;
    const double v0 = grid_v(grid, w.y(0.0, y)), dv = w.s / grid.cell_m;
    for (int j = begin; j < end; ++j) {
      // memory_value(), with the stencil's values reused while it stays the same
      const double x = t.x[j], u = u0 + x * du, v = v0 + x * dv;
      if (!(u > 0.5 && u < grid.nx - 1.5 && v >= 0.0 && v < grid.ny - 1.0)) {
        o[j] = memory_value(g, m, x, y, t.rise[j], profile);  // near the grid's edge
        continue;
      }
      // floor and round-half-up, u, v ≥ 0
      const int i0 = int(u), ic = int(u + 0.5), k0 = int(v);
      if (ic != st.ic || k0 != st.k0) {
        quadratics(ic, k0, st.G0, st.E0);
        quadratics(ic, k0 + 1, st.G1, st.E1);
      }
      if (i0 != st.i0 || k0 != st.k0) {
        st.in00 = at(level, i0, k0), st.in01 = at(level, i0, k0 + 1);
        st.in10 = at(level, i0 + 1, k0), st.in11 = at(level, i0 + 1, k0 + 1);
      }
      st.ic = ic, st.i0 = i0, st.k0 = k0;
      const double tt = u - ic, wv = v - k0, wu = u - i0;
      const double via_G = (1.0 - wv) * st.G0.at(tt) + wv * st.G1.at(tt) - t.rise[j];
      const double via_E = (1.0 - wv) * st.E0.at(tt) + wv * st.E1.at(tt);
      const double depth = std::min(via_G, via_E);
      const double inside =
          (1.0 - wu) * ((1.0 - wv) * st.in00 + wv * st.in01) + wu * ((1.0 - wv) * st.in10 + wv * st.in11);
      o[j] = inside > 0.0 ? depth : std::min(depth, 0.0);
    }
  }
}

double plastic_sinkage_at(const SinkageMemoryGrid& g, const SinkageMemory& m, double x, double y) {
  return std::max(0.0, memory_value_at(g, m, x, y));
}

namespace {

/// True while the contact (half-length x_c, plus the band) lies inside the grid with at least half
/// of each margin to spare.
bool covered(const SinkageMemoryGrid& g, const RigidMap& map, double x_c) {
  const double ax = g.half_length_m - g.margin_along_m / 2.0, ay = g.half_width_m - g.margin_across_m / 2.0;
  const double x = std::min(g.radius_m, x_c + band(g)), y = g.tread_half_width_m;
  for (const double sx : {-x, x})
    for (const double sy : {-y, y})
      if (!(std::abs(map.x(sx, sy)) <= ax && std::abs(map.y(sx, sy)) <= ay)) return false;
  return true;
}

}  // namespace

bool follow_wheel(const SinkageMemoryGrid& g, SinkageMemory& m, const SoilMotion& motion, double dt,
                  double sinkage_m) {
  // A wheel-frame point now was at trace(p) in the previous wheel frame, which the old map takes
  // into the grid.
  m.last_trace = soil_trace_back(motion, dt);
  m.wheel_to_grid = compose(m.wheel_to_grid, m.last_trace);
  ++m.stamp;
  const double x_c = tread_half_length_m(g.radius_m, sinkage_m);
  if (covered(g, m.wheel_to_grid, x_c)) return false;
  ++m.remaps;
  // First a shift by whole cells that brings C back to the grid's centre: a copy, exact.
  const double fi = std::round(m.wheel_to_grid.tx / g.cell_m), fk = std::round(m.wheel_to_grid.ty / g.cell_m);
  RigidMap shifted = m.wheel_to_grid;
  shifted.tx -= fi * g.cell_m;
  shifted.ty -= fk * g.cell_m;
  if (covered(g, shifted, x_c) && std::abs(fi) < g.nx && std::abs(fk) < g.ny) {
    const int di = int(fi), dk = int(fk);
    for (int i = 0; i < g.nx; ++i)
      for (int k = 0; k < g.ny; ++k) {
        const int oi = i + di, ok = k + dk;
        const bool in = oi >= 0 && oi < g.nx && ok >= 0 && ok < g.ny;
        const std::size_t c = std::size_t(i) * g.ny + k, o = in ? std::size_t(oi) * g.ny + ok : 0;
        m.next_depth[c] = in ? m.depth_m[o] : 0.0;
        m.next_inside[c] = in ? m.inside_m[o] : -band(g);
      }
    m.wheel_to_grid = shifted;
  } else {
    // The wheel has turned too far in the grid: re-map onto its frame now, each new centre taking
    // the old fields where it lies (bilinear: it smears the fields' creases, so only here).
    for (int i = 0; i < g.nx; ++i)
      for (int k = 0; k < g.ny; ++k) {
        const double x = centre_x(g, i), y = centre_y(g, k);
        const double qx = m.wheel_to_grid.x(x, y), qy = m.wheel_to_grid.y(x, y);
        const std::size_t c = std::size_t(i) * g.ny + k;
        m.next_depth[c] =
            profile_depth(g, m.depth_m, grid_u(g, qx), grid_v(g, qy), tread_rise_m(g.radius_m, x),
                          [&](int ii, int kk) { return profile_at(g, m.depth_m, m.wheel_to_grid, ii, kk); });
        m.next_inside[c] = bilinear_at(g, m.inside_m, qx, qy, -band(g));
      }
    m.wheel_to_grid = {};
    ++m.rotations;
    for (const double d : m.next_depth) m.depth_bound_m = std::max(m.depth_bound_m, std::abs(d));
  }
  m.depth_m.swap(m.next_depth);
  m.inside_m.swap(m.next_inside);
  return true;
}

double plastic_bound(const SinkageMemory& m) { return 1.5 * m.depth_bound_m; }

void press(const SinkageMemoryGrid& g, SinkageMemory& m, double s, double s_before, bool crossings_only) {
  ++m.stamp;
  const double x_c = tread_half_length_m(g.radius_m, s);
  const double reach_y = g.tread_half_width_m + band(g);
  double reach_x = std::min(g.radius_m, x_c + band(g));
  if (crossings_only) {
    // A node whose path crossed x = 0 is now at most its displacement over the step from it:
    // |trace(p) − p| ≤ |t| + |R − I|·|p|, |R − I| = 2|sin(α/2)|.
    const RigidMap& b = m.last_trace;
    const double moved = std::hypot(b.tx, b.ty) + std::hypot(1.0 - b.c, b.s) * std::hypot(reach_x, reach_y);
    reach_x = std::min(reach_x, moved + 1e-12);
  }
  // The nodes inside the band's bounding box in the grid's frame.
  double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
  for (const double sx : {-reach_x, reach_x})
    for (const double sy : {-reach_y, reach_y}) {
      const double qx = m.wheel_to_grid.x(sx, sy), qy = m.wheel_to_grid.y(sx, sy);
      lo_x = std::min(lo_x, qx), hi_x = std::max(hi_x, qx), lo_y = std::min(lo_y, qy),
      hi_y = std::max(hi_y, qy);
    }
  const auto index = [&](double q, double half, int n, bool up) {
    const double u = (q + half) / g.cell_m - 0.5;
    return int(std::clamp(up ? std::ceil(u) : std::floor(u), 0.0, double(n - 1)));
  };
  const int i_lo = index(lo_x, g.half_length_m, g.nx, false), i_hi = index(hi_x, g.half_length_m, g.nx, true);
  const int k_lo = index(lo_y, g.half_width_m, g.ny, false), k_hi = index(hi_y, g.half_width_m, g.ny, true);
  // Locals (copies of the grid and the maps, the bound, the fields' pointers): the nodes' stores
  // could alias members, which would be loaded again after every node.
  const SinkageMemoryGrid grid = g;
  const RigidMap w = m.wheel_to_grid, back = m.last_trace;
  double depth_bound = m.depth_bound_m;
  double* const depth = m.depth_m.data();
  double* const inside = m.inside_m.data();
  const double whole = band(grid), deepest = std::max(s, s_before);
  for (int i = i_lo; i <= i_hi; ++i)
    for (int k = k_lo; k <= k_hi; ++k) {
      const std::size_t c = std::size_t(i) * grid.ny + k;
      // press_node()'s own first test of what it cannot change, before the node's place is computed
      if (inside[c] >= whole && depth[c] >= deepest) continue;
      const double qx = centre_x(grid, i), qy = centre_y(grid, k);
      const double px = w.inverse_x(qx, qy), py = w.inverse_y(qx, qy);
      depth_bound = std::max(depth_bound, press_node(grid, s, s_before, x_c, px, py, back.x(px, py),
                                                     crossings_only, depth[c], inside[c]));
    }
  m.depth_bound_m = depth_bound;
}

}  // namespace dutycycle

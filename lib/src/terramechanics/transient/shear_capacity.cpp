#include "dutycycle/terramechanics/transient/shear_capacity.hpp"

#include <algorithm>
#include <cmath>

namespace dutycycle {

ShearLimit shear_limit(const Soil& soil, ContactConventions conventions) {
  ShearLimit l;
  l.friction_coefficient = soil.friction_coefficient;
  l.cohesion_Pa = soil.rigid ? 0.0 : soil.cohesion_Pa;
  l.tan_phi = soil.rigid ? soil.friction_coefficient : std::tan(soil.friction_angle_rad);
  l.friction_cap = conventions == ContactConventions::paper;
  return l;
}

ShearCapacityMap make_shear_capacity_map(const TreadLattice& t, double r, const std::vector<double>& faces,
                                         int shear_rows, double b, const ShearLimit& limit) {
  ShearCapacityMap m;
  m.columns = int(faces.size()) - 1;
  m.shear_rows = shear_rows;
  m.lattice_rows = t.rows;
  m.intervals = t.nodes - 1;
  m.limit = limit;
  const auto theta = [&](double x) { return std::asin(std::clamp(x / r, -1.0, 1.0)); };
  for (int j = 0; j < m.intervals; ++j) {
    m.piece_begin.push_back(int(m.pieces.size()));
    m.column_end.assign(m.columns, 0);
    for (std::size_t p = 0; p < m.pieces.size(); ++p) m.column_end[m.pieces[p].column] = int(p) + 1;
    const double xa = t.x[j], xb = t.x[j + 1];
    for (int i = 0; i < m.columns; ++i) {
      const double lo = std::max(xa, faces[i]), hi = std::min(xb, faces[i + 1]);
      if (!(hi > lo)) continue;
      const double ta = theta(lo), tb = theta(hi);
      m.pieces.push_back({j, i, r * (tb - ta), r * r * (std::cos(ta) - std::cos(tb)), hi - lo});
    }
  }
  m.piece_begin.push_back(int(m.pieces.size()));
  m.column_end.assign(m.columns, 0);
  for (std::size_t p = 0; p < m.pieces.size(); ++p) m.column_end[m.pieces[p].column] = int(p) + 1;
  const double hy = b / shear_rows;
  for (int row = 0; row < t.rows; ++row) {
    m.share_begin.push_back(int(m.shares.size()));
    const double ya = -b / 2.0 + row * t.row_width_m, yb = ya + t.row_width_m;
    for (int k = 0; k < shear_rows; ++k) {
      const double lo = std::max(ya, -b / 2.0 + k * hy), hi = std::min(yb, -b / 2.0 + (k + 1) * hy);
      if (hi > lo) m.shares.push_back({k, hi - lo});
    }
  }
  m.share_begin.push_back(int(m.shares.size()));
  return m;
}

void shear_capacity(const ShearCapacityMap& m, const std::vector<double>& stress, std::vector<double>& T,
                    std::vector<double>& X, std::vector<double>& A, std::vector<double>& scratch) {
  std::fill(T.begin(), T.end(), 0.0);
  std::fill(X.begin(), X.end(), 0.0);
  std::fill(A.begin(), A.end(), 0.0);
  double* rt = scratch.data();
  double* rx = rt + m.columns;
  double* ra = rx + m.columns;
  double* tau = ra + m.columns;
  for (int row = 0; row < m.lattice_rows; ++row) {
    const double* sigma = &stress[std::size_t(row) * m.intervals];
    // Only the row's loaded intervals and the columns they touch: elsewhere τ = 0, and the sums
    // below would add exact zeros.
    int first = 0, last = m.intervals - 1;
    while (first <= last && !(sigma[first] > 0.0)) ++first;
    while (last >= first && !(sigma[last] > 0.0)) --last;
    if (first > last) continue;
    const int begin = m.piece_begin[first], end = m.piece_begin[last + 1];
    if (begin == end) continue;
    std::fill_n(rt, 3 * m.columns, 0.0);
    // τ per interval first (no call, a select: it vectorises), then the pieces.
    const ShearLimit limit = m.limit;
    for (int j = first; j <= last; ++j) tau[j] = limit(sigma[j]);
    // The pieces run along x, so that a column's are consecutive: per column its sums in
    // registers, in the pieces' order. An unloaded interval inside adds τ = 0, an exact zero.
    for (int p = begin; p < end;) {
      const int column = m.pieces[p].column, stop = std::min(end, m.column_end[column]);
      double sum_t = 0.0, sum_x = 0.0, sum_a = 0.0;
      for (; p < stop; ++p) {
        const auto& piece = m.pieces[p];
        const double t = tau[piece.interval];
        sum_t += t * piece.area_m;
        sum_x += t * piece.first_moment_m2;
        sum_a += t * piece.axle_m;
      }
      rt[column] += sum_t;
      rx[column] += sum_x;
      ra[column] += sum_a;
    }
    const int lo = m.pieces[begin].column, hi = m.pieces[end - 1].column;
    for (int s = m.share_begin[row]; s < m.share_begin[row + 1]; ++s) {
      const auto& share = m.shares[s];
      for (int i = lo; i <= hi; ++i) {
        const int c = i * m.shear_rows + share.shear_row;
        T[c] += share.width_m * rt[i];
        X[c] += share.width_m * rx[i];
        A[c] += share.width_m * ra[i];
      }
    }
  }
}

}  // namespace dutycycle

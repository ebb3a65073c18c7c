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
    const double xa = t.x[j], xb = t.x[j + 1];
    for (int i = 0; i < m.columns; ++i) {
      const double lo = std::max(xa, faces[i]), hi = std::min(xb, faces[i + 1]);
      if (!(hi > lo)) continue;
      const double ta = theta(lo), tb = theta(hi);
      m.pieces.push_back({j, i, r * (tb - ta), r * r * (std::cos(ta) - std::cos(tb)), hi - lo});
    }
  }
  m.piece_begin.push_back(int(m.pieces.size()));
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
  for (int row = 0; row < m.lattice_rows; ++row) {
    const double* sigma = &stress[std::size_t(row) * m.intervals];
    // Only the row's loaded intervals and the columns they touch: elsewhere τ = 0, and the sums
    // below would add exact zeros.
    int first = 0, last = m.intervals - 1;
    while (first <= last && !(sigma[first] > 0.0)) ++first;
    while (last >= first && !(sigma[last] > 0.0)) --last;
    if (first > last) continue;
    std::fill_n(rt, 3 * m.columns, 0.0);
    int lo = m.columns, hi = -1;
    for (int p = m.piece_begin[first]; p < m.piece_begin[last + 1]; ++p) {
      const auto& piece = m.pieces[p];
      const double tau = m.limit(sigma[piece.interval]);
      if (tau == 0.0) continue;
      lo = std::min(lo, piece.column);
      hi = std::max(hi, piece.column);
      rt[piece.column] += tau * piece.area_m;
      rx[piece.column] += tau * piece.first_moment_m2;
      ra[piece.column] += tau * piece.axle_m;
    }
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

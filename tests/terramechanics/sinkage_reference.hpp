#pragma once
// A Lagrangian reference of the plastic sinkage field (model.md §14), in long double, that
// shares no code with the library's grid: the soil is a lattice of material points FIXED ON THE
// GROUND, each remembering the deepest the tread has pressed it (its own sinkage history, never
// advected, never re-mapped), and the wheel's pose (C over ground, heading ψ) is given per sample
// in the ground frame. Each sample:
//   * the tread's quadrature points (a lattice fixed to the wheel, finer than the library's) look
//     up z_p in the ground lattice where they now stand (bilinear, clamped at 0: no rim
//     extension, the material lattice is fine enough that a clamped rim costs < 1e-3);
//   * the balance Σσ·ΔA = W is solved by the Illinois method (regula falsi) in a bracket grown
//     from the last sinkage, with each interval of the quadrature integrated piecewise: split
//     where the tread meets the plastic sinkage (loading | unloading) and the loading part in
//     closed form for the depth linear across it, the unloading part by 4-point Gauss–Legendre;
//   * every material point under the tread takes z_p = max(z_p, z_t), and one whose straight
//     path since the last pose crossed under the axle at least the sinkage there.
// Plain structs carry the inputs.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sinkage_ref {

using ld = long double;

struct Case {
  ld r = 0, b = 0;  ///< tread radius, width
  ld k = 0, n = 0;  ///< σ = k z^n on virgin soil
  ld Ke = 0;        ///< elastic unloading modulus
  ld W = 0;         ///< wheel load
  ld zs = 0;        ///< §5's sinkage: the start's pit
};

/// The wheel frame's place on the ground: g = C + R(ψ)·p, R(ψ) = [[cos, −sin], [sin, cos]].
struct Pose {
  ld cx = 0, cy = 0, psi = 0;
};

struct Result {
  ld sinkage = 0;     ///< s
  ld resistance = 0;  ///< the horizontal part of the normal stress along −x̂
};

inline ld rise(ld r, ld x) { return r - std::sqrt(std::max(ld(0), r * r - x * x)); }

class Lagrangian {
 public:
  /// Material points at spacing h over [x0, x1] × [y0, y1] of the ground (the wheel starts at the
  /// origin heading along x); the quadrature: intervals of at most dx along |x| ≤ reach, `rows`
  /// rows across b.
  Lagrangian(const Case& c, ld x0, ld x1, ld y0, ld y1, ld h, ld reach, ld dx, int rows)
      : c_(c), x0_(x0), y0_(y0), h_(h), rows_(rows) {
    nx_ = int(std::ceil((x1 - x0) / h)) + 1;
    ny_ = int(std::ceil((y1 - y0) / h)) + 1;
    zp_.assign(std::size_t(nx_) * ny_, 0);
    const ld xs = std::sqrt(c.zs * (2 * c.r - c.zs));
    for (int i = 0; i < nx_; ++i)
      for (int j = 0; j < ny_; ++j) {
        const ld x = x0 + i * h, y = y0 + j * h;
        if (std::fabs(x) <= xs && std::fabs(y) <= c.b / 2)
          zp_[idx(i, j)] = std::max(ld(0), c.zs - rise(c.r, x));
      }
    const int half = int(std::ceil(reach / dx));
    for (int j = -half; j <= half; ++j) qx_.push_back(reach * j / half);
    for (int k = 0; k < rows; ++k) qy_.push_back(-c.b / 2 + (k + ld(0.5)) * c.b / rows);
    s_ = c.zs;
    node_zp_.assign(qx_.size() * rows, 0);
  }

  Result step(const Pose& pose) {
    const ld cs = std::cos(pose.psi), sn = std::sin(pose.psi);
    const ld last_s = s_;
    press(pose, last_s, true);  // the elements the tread passed over on its way, before the balance
    for (int k = 0; k < rows_; ++k)
      for (std::size_t j = 0; j < qx_.size(); ++j) {
        const ld px = qx_[j], py = qy_[k];
        node_zp_[k * qx_.size() + j] = lookup(pose.cx + cs * px - sn * py, pose.cy + sn * px + cs * py);
      }
    s_ = solve();
    press(pose, last_s, false);
    last_ = pose;
    Result out;
    out.sinkage = s_;
    out.resistance = total(s_, true);
    return out;
  }

 private:
  /// z_p = max(z_p, z_t) for the material points the tread covers at `pose`, and at least the
  /// sinkage at the crossing for one whose straight path since the last pose crossed under the
  /// axle; with crossings_only, the latter alone, at the last sinkage.
  void press(const Pose& pose, ld last_s, bool crossings_only) {
    const ld cs = std::cos(pose.psi), sn = std::sin(pose.psi);
    const ld pcs = std::cos(last_.psi), psn = std::sin(last_.psi);
    const ld s = crossings_only ? last_s : s_;
    const ld reach = std::sqrt(std::max(ld(0), s * (2 * c_.r - s)));
    const ld extent = std::hypot(reach, c_.b / 2) + h_;
    const int i_lo = std::max(0, int(std::floor((pose.cx - extent - x0_) / h_)));
    const int i_hi = std::min(nx_ - 1, int(std::ceil((pose.cx + extent - x0_) / h_)));
    const int j_lo = std::max(0, int(std::floor((pose.cy - extent - y0_) / h_)));
    const int j_hi = std::min(ny_ - 1, int(std::ceil((pose.cy + extent - y0_) / h_)));
    for (int i = i_lo; i <= i_hi; ++i)
      for (int j = j_lo; j <= j_hi; ++j) {
        const ld gx = x0_ + i * h_ - pose.cx, gy = y0_ + j * h_ - pose.cy;
        const ld px = cs * gx + sn * gy, py = -sn * gx + cs * gy;
        if (std::fabs(py) > c_.b / 2 || std::fabs(px) >= reach) continue;
        ld& z = zp_[idx(i, j)];
        if (!crossings_only) z = std::max(z, s - rise(c_.r, px));
        const ld hx = x0_ + i * h_ - last_.cx, hy = y0_ + j * h_ - last_.cy;
        const ld qx = pcs * hx + psn * hy;
        if ((px > 0) != (qx > 0) && px != qx) z = std::max(z, last_s + (s - last_s) * qx / (qx - px));
      }
  }

  std::size_t idx(int i, int j) const { return std::size_t(i) * ny_ + j; }

  ld lookup(ld gx, ld gy) const {
    const ld u = (gx - x0_) / h_, v = (gy - y0_) / h_;
    if (!(u >= 0 && v >= 0 && u <= nx_ - 1 && v <= ny_ - 1)) return 0;
    const int i = std::min(int(u), nx_ - 2), j = std::min(int(v), ny_ - 2);
    const ld a = u - i, b = v - j;
    return (1 - a) * ((1 - b) * zp_[idx(i, j)] + b * zp_[idx(i, j + 1)]) +
           a * ((1 - b) * zp_[idx(i + 1, j)] + b * zp_[idx(i + 1, j + 1)]);
  }

  /// ∫σ dx over one interval with z (tread) and p (plastic) linear from (za, pa) to (zb, pb), of
  /// length len.
  ld interval(ld za, ld zb, ld pa, ld pb, ld len) const {
    if (za <= 0 && zb <= 0 && pa <= 0 && pb <= 0) return 0;
    const ld da = za - pa, db = zb - pb;
    ld t_split = -1;
    if ((da > 0) != (db > 0) && da != db) t_split = da / (da - db);
    ld sum = 0;
    const auto piece = [&](ld t0, ld t1) {
      if (!(t1 > t0)) return;
      const ld tm = (t0 + t1) / 2, zm = za + (zb - za) * tm, pm = pa + (pb - pa) * tm;
      const ld L = (t1 - t0) * len;
      if (zm > pm) {  // loading: k·max(z, 0)^n, z linear: closed form
        const ld z0 = za + (zb - za) * t0, z1 = za + (zb - za) * t1;
        const ld u = std::max(z0, ld(0)), v = std::max(z1, ld(0));
        if (std::fabs(z1 - z0) < 1e-15L)
          sum += L * (zm > 0 ? c_.k * std::pow(zm, c_.n) : 0);
        else
          sum += L * c_.k * (std::pow(u, c_.n + 1) - std::pow(v, c_.n + 1)) / ((c_.n + 1) * (z0 - z1));
      } else {  // unloading: 4-point Gauss–Legendre (k p^n is linear to 1e-8 over an interval)
        static const ld xg[2] = {0.33998104358485626480L, 0.86113631159405257522L};
        static const ld wg[2] = {0.65214515486254614263L, 0.34785484513745385737L};
        ld acc = 0;
        for (int g = 0; g < 2; ++g)
          for (const ld sgn : {ld(-1), ld(1)}) {
            const ld t = tm + sgn * xg[g] * (t1 - t0) / 2;
            const ld z = za + (zb - za) * t, p = pa + (pb - pa) * t;
            if (p > 0) acc += wg[g] * std::max(ld(0), c_.k * std::pow(p, c_.n) - c_.Ke * (p - z));
          }
        sum += acc * L / 2;
      }
    };
    if (t_split > 0 && t_split < 1) {
      piece(0, t_split);
      piece(t_split, 1);
    } else {
      piece(0, 1);
    }
    return sum;
  }

  /// Σσ·ΔA at sinkage s, or (horizontal) the resistance Σ ∫σ·tan θ dx·ΔY.
  ld total(ld s, bool horizontal) const {
    const ld hy = c_.b / rows_;
    ld sum = 0;
    const std::size_t m = qx_.size();
    for (int k = 0; k < rows_; ++k)
      for (std::size_t j = 0; j + 1 < m; ++j) {
        const ld ra = rise(c_.r, qx_[j]), rb = rise(c_.r, qx_[j + 1]), len = qx_[j + 1] - qx_[j];
        const ld f = interval(s - ra, s - rb, node_zp_[k * m + j], node_zp_[k * m + j + 1], len);
        sum += horizontal ? f * (rb - ra) / len : f;
      }
    return sum * hy;
  }

  ld solve() const {
    const ld W = c_.W;
    ld step = 2e-4L;
    ld lo = std::max(ld(0), s_ - step), hi = s_ + step;
    ld flo = total(lo, false) - W, fhi = total(hi, false) - W;
    while (flo > 0) {
      lo = std::max(ld(0), lo - (step *= 2));
      flo = total(lo, false) - W;
      if (lo == 0 && flo > 0) throw std::runtime_error("sinkage_ref: no bracket below");
    }
    while (fhi < 0) {
      hi += (step *= 2);
      if (hi > c_.r) throw std::runtime_error("sinkage_ref: no bracket above");
      fhi = total(hi, false) - W;
    }
    int side = 0;
    for (int it = 0; it < 200 && hi - lo > 1e-15L; ++it) {
      const ld s = (lo * fhi - hi * flo) / (fhi - flo);
      const ld f = total(s, false) - W;
      if (std::fabs(f) < 1e-13L * W) return s;
      if ((f < 0) == (flo < 0)) {
        lo = s, flo = f;
        if (side == -1) fhi /= 2;  // Illinois
        side = -1;
      } else {
        hi = s, fhi = f;
        if (side == 1) flo /= 2;
        side = 1;
      }
    }
    return (lo + hi) / 2;
  }

  Case c_;
  ld x0_, y0_, h_;
  int rows_, nx_ = 0, ny_ = 0;
  std::vector<ld> zp_, qx_, qy_, node_zp_;
  ld s_ = 0;
  Pose last_;
};

}  // namespace sinkage_ref

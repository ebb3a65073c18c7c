#pragma once
// The actuator's end stops (model.md §3, §13): u_min ≤ u ≤ u_max. The through-rod axle's are
// ±stroke/2, the rod centred straight ahead; a trapezoid axle's are the locks, which need not
// be symmetric (a single cylinder on one knuckle).
#include <string>

namespace dutycycle {

class EndStops {
 public:
  /// Symmetric stops ±stroke/2.
  explicit EndStops(double stroke_m) : u_min_m_(-stroke_m / 2.0), u_max_m_(stroke_m / 2.0), rod_(true) {}
  /// The stops at the locks of a trapezoid axle (u is then a cylinder travel).
  EndStops(double u_min_m, double u_max_m) : u_min_m_(u_min_m), u_max_m_(u_max_m), rod_(false) {}
  /// The +u stop (half the stroke when the stops are symmetric).
  double half_stroke_m() const { return u_max_m_; }
  double u_min_m() const { return u_min_m_; }
  double u_max_m() const { return u_max_m_; }

  /// Whether the rod can be at u. A rounding hair past a stop (1e-12 relative, e.g. k/rate at
  /// the last sample of a sweep) is the stop itself; NaN and infinity are not positions.
  bool reach(double u_m) const;
  /// The position the stops allow for a demanded u: beyond a stop the rod rests on it, and
  /// `beyond` tells whether the demand was past the rounding slack (the wheel asks for more).
  double clamp(double u_m, bool& beyond) const;
  /// Throws Error(data) naming u when the rod cannot be there.
  void require(double u_m) const;

 private:
  double u_min_m_, u_max_m_;
  bool rod_;  ///< the through rod's ±stroke/2 (its messages speak of the rod position)
};

}  // namespace dutycycle

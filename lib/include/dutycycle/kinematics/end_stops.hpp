#pragma once
// The rod's end stops (model.md §3): |u| ≤ stroke/2, the rod centred straight ahead.
#include <string>

namespace dutycycle {

class EndStops {
 public:
  explicit EndStops(double stroke_m) : half_stroke_m_(stroke_m / 2.0) {}
  double half_stroke_m() const { return half_stroke_m_; }

  /// Whether the rod can be at u. A rounding hair past a stop (1e-12 relative, e.g. k/rate at
  /// the last sample of a sweep) is the stop itself; NaN and infinity are not positions.
  bool reach(double u_m) const;
  /// The position the stops allow for a demanded u: beyond a stop the rod rests on it, and
  /// `beyond` tells whether the demand was past the rounding slack (the wheel asks for more).
  double clamp(double u_m, bool& beyond) const;
  /// Throws Error(data) naming u when the rod cannot be there.
  void require(double u_m) const;

 private:
  double half_stroke_m_;
};

}  // namespace dutycycle

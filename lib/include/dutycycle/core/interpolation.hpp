#pragma once
// Linear interpolation, the one rule every table in the chain uses (a logged manoeuvre, a duty
// cycle's branch, a valve calibration): the DAQ's Interpolate 1D Array does the same.

namespace dutycycle {

/// y on the segment from (x0, y0) to (x1, y1) at x; x1 != x0.
constexpr double interpolate_linear(double x0, double y0, double x1, double y1, double x) {
  const double w = (x - x0) / (x1 - x0);
  return y0 + w * (y1 - y0);
}

}  // namespace dutycycle

#include "dutycycle/core/monotone_inverse.hpp"

#include <algorithm>

namespace dutycycle {

HermiteTable::HermiteTable(std::vector<double> x, std::vector<double> y, std::vector<double> slope)
    : x_(std::move(x)), y_(std::move(y)), slope_(std::move(slope)) {}

double HermiteTable::operator()(double x) const {
  const std::size_t n = x_.size();
  std::size_t k = static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin());
  k = k == 0 ? 0 : std::min(k - 1, n - 2);
  const double h = x_[k + 1] - x_[k], t = (x - x_[k]) / h, t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y_[k] + (t3 - 2 * t2 + t) * h * slope_[k] + (-2 * t3 + 3 * t2) * y_[k + 1] +
         (t3 - t2) * h * slope_[k + 1];
}

}  // namespace dutycycle

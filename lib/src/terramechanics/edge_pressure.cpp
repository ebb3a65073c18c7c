#include "dutycycle/terramechanics/edge_pressure.hpp"

#include <cmath>

#include "dutycycle/terramechanics/node_math.hpp"

namespace dutycycle {

double edge_gap(double theta_s, double phi) {
  return 2.0 * std::sin(theta_s - phi / 2.0) * std::sin(phi / 2.0);
}

double edge_profile(double theta_s, double phi, double n) {
  return n == 0.0 ? 1.0 : std::pow(edge_gap(theta_s, phi), n);
}

DUTYCYCLE_NODE_LOOPS
void evaluate_edge_nodes(const GaussJacobiRule& rule, double theta_s, double end, EdgeNodes& e) {
  const double n = rule.beta;
  double sh, ch;  // θs/2 ≤ π/4
  node_math::sincos_quarter_pi(0.5 * theta_s, sh, ch);
  const double S = 2.0 * sh * ch, C = (ch - sh) * (ch + sh), inv_S = 1.0 / S;
  e.theta_s = theta_s;
  e.end = end;
  e.n = n;
  e.sin_s = S;
  e.cos_s = C;
  e.scale = end * node_math::pow_normal(end * S, n);  // Φ^(n+1)·(sin θs)^n
  constexpr int N = EdgeNodes::size;
  // Stage by stage over all nodes (each loop vectorises, and its iterations are independent, so
  // the long polynomial chains of neighbouring nodes overlap). One sincos of φ/2 ∈ [0, π/4] per
  // node gives everything by the angle-sum formulas, with no cancellation at the edge:
  // cos θ − cos θs = 2 sin(θs − φ/2) sin(φ/2) (model.md §8).
  double s[N], c[N], log_ratio[N];
  for (int i = 0; i < N; ++i) e.phi[i] = end * rule.x[i];
  for (int i = 0; i < N; ++i) node_math::sincos_quarter_pi(0.5 * e.phi[i], s[i], c[i]);
  for (int i = 0; i < N; ++i) {
    const double sin_mid = S * c[i] - C * s[i], cos_mid = C * c[i] + S * s[i];
    const double two_sc = 2.0 * s[i] * c[i], cos_phi = 1.0 - 2.0 * s[i] * s[i];
    e.sin_mid[i] = sin_mid;
    e.cos_mid[i] = cos_mid;
    e.cos_theta[i] = C * cos_phi + S * two_sc;
    e.sin_theta[i] = S * cos_phi - C * two_sc;
    // The profile's smooth factor stays within [0.45, 1], so its n-th power is accurate to a
    // few ulp; the rest, φ^n (sin θs)^n, is the rule's weight and `scale`.
    e.gap_ratio[i] = 2.0 * sin_mid * s[i] / e.phi[i] * inv_S;
  }
  for (int i = 0; i < N; ++i) log_ratio[i] = node_math::log_normal(e.gap_ratio[i]);
  for (int i = 0; i < N; ++i) e.weight[i] = rule.w[i] * node_math::exp_normal(n * log_ratio[i]);
}

double edge_sum(const EdgeNodes& e, const double (&f)[EdgeNodes::size]) {
  double sum = 0.0;
  for (int i = 0; i < EdgeNodes::size; ++i) sum += e.weight[i] * f[i];
  return e.scale * sum;
}

DUTYCYCLE_NODE_LOOPS
void centre_profile(double h, double n, const double* __restrict half_sin, int count,
                    double* __restrict profile) {
  const double inv_h2 = 1.0 / (h * h);
  for (int j = 0; j < count; ++j)  // the ratio is in [3/4, 1] for |θ| ≤ θs/2
    profile[j] = node_math::log_normal(1.0 - half_sin[j] * half_sin[j] * inv_h2);
  for (int j = 0; j < count; ++j) profile[j] = node_math::exp_normal(n * profile[j]);
}

}  // namespace dutycycle

// The fixed quadrature rules of the contact model (model.md §8): the Gauss–Jacobi rules for the
// pressure's (θs − θ)^n edge, summed from tabulated Chebyshev series in n, against their defining
// property (exact for polynomials of degree 2N − 1 against the weight x^β) and against an
// independent Golub–Welsch eigensolve; the tabulated Gauss–Legendre and Gauss–log rules against
// their moments.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "dutycycle/terramechanics/gauss_jacobi.hpp"
#include "dutycycle/terramechanics/quadrature.hpp"

namespace {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using ld = long double;

/// Σ w_i x_i^k in long double, so that the check sees the rule's error, not the sum's.
template <class Rule>
ld moment(const Rule& rule, int size, int k) {
  ld sum = 0;
  for (int i = 0; i < size; ++i) sum += ld(rule.w[i]) * std::pow(ld(rule.x[i]), k);
  return sum;
}

/// The largest relative error of the moments 0..2N−1 of a Gauss–Jacobi rule.
double worst_moment_error(const dutycycle::GaussJacobiRule& rule) {
  double worst = 0;
  for (int k = 0; k < 2 * dutycycle::gauss_jacobi_nodes; ++k) {
    const ld exact = 1 / (ld(rule.beta) + k + 1);  // ∫₀¹ x^(β+k) dx
    worst = std::max(
        worst, static_cast<double>(std::fabs(moment(rule, dutycycle::gauss_jacobi_nodes, k) / exact - 1)));
  }
  return worst;
}

std::vector<double> betas_to_check() {
  std::vector<double> betas{0.0, 1e-9, 0.11, 0.7, 1.0, 1.01, 1.3, 1.9, 2.0};
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) betas.push_back(2.0 * std::generate_canonical<double, 53>(rng));
  return betas;
}

}  // namespace

TEST_CASE("Gauss-Jacobi rule from the table: exact to degree 2N - 1 for every beta in [0, 2]",
          "[quadrature]") {
  double worst = 0;
  for (const double beta : betas_to_check()) {
    const dutycycle::GaussJacobiRule& rule = dutycycle::gauss_jacobi_rule(beta);
    CAPTURE(beta);
    REQUIRE(rule.beta == beta);
    const double error = worst_moment_error(rule);
    // 2e-15: the Chebyshev series are cut below 1e-19 (quadrature_rules.py), so what remains is
    // the rounding of nodes and weights to double, a few ulp each, which the degree-19 moment
    // amplifies by up to 19 through x^19.
    CHECK(error <= 2e-15);
    worst = std::max(worst, error);
    for (int i = 0; i < dutycycle::gauss_jacobi_nodes; ++i) {
      CHECK(rule.x[i] > (i == 0 ? 0.0 : rule.x[i - 1]));  // ascending, inside (0, 1)
      CHECK(rule.x[i] < 1.0);
      CHECK(rule.w[i] > 0.0);
    }
  }
  INFO("worst moment error " << worst);
  CHECK(worst > 0);  // the check compares computed sums, not copies
}

TEST_CASE("Gauss-Jacobi rule from the table agrees with an independent Golub-Welsch eigensolve",
          "[quadrature]") {
  for (const double beta : betas_to_check()) {
    CAPTURE(beta);
    const dutycycle::GaussJacobiRule table = dutycycle::gauss_jacobi_rule(beta);
    const dutycycle::GaussJacobiRule eigen = dutycycle::gauss_jacobi_rule_by_eigensolve(beta);
    for (int i = 0; i < dutycycle::gauss_jacobi_nodes; ++i) {
      CAPTURE(i);
      // 1e-13: the eigensolve carries ~1e-14 relative on its smallest node and weight (its
      // rounding errors are absolute, of order ε·‖J‖), the table ~1e-16.
      CHECK_THAT(table.x[i], WithinRel(eigen.x[i], 1e-13));
      CHECK_THAT(table.w[i], WithinRel(eigen.w[i], 1e-13));
    }
  }
}

TEST_CASE("Gauss-Jacobi rule outside the table (beta > 2 or < 0): the eigensolve, still exact",
          "[quadrature]") {
  for (const double beta : {-0.5, 2.5, 4.0}) {
    CAPTURE(beta);
    const dutycycle::GaussJacobiRule& rule = dutycycle::gauss_jacobi_rule(beta);
    REQUIRE(rule.beta == beta);
    // 1e-13: Golub–Welsch in double.
    CHECK(worst_moment_error(rule) <= 1e-13);
  }
}

TEST_CASE("Gauss-Jacobi rule cache: the same reference for the same beta", "[quadrature]") {
  const dutycycle::GaussJacobiRule& rule = dutycycle::gauss_jacobi_rule(0.7);
  CHECK(&dutycycle::gauss_jacobi_rule(0.7) == &rule);
  CHECK(dutycycle::gauss_jacobi_rule(1.1).beta == 1.1);  // another β replaces it
}

TEST_CASE("Gauss-Legendre rules: exact to degree 2n - 1 on [0, 1]", "[quadrature]") {
  for (int n = 1; n <= dutycycle::max_gauss_legendre_nodes; ++n) {
    const dutycycle::FixedRule rule = dutycycle::gauss_legendre_rule(n);
    REQUIRE(rule.size == n);
    for (int k = 0; k < 2 * n; ++k) {
      CAPTURE(n, k);
      // 1e-15 (abs on 1/(k+1) ≤ 1): nodes and weights rounded once from 60 digits.
      CHECK_THAT(static_cast<double>(moment(rule, n, k)), WithinAbs(1.0 / (k + 1), 1e-15));
    }
    // One degree more is not integrated exactly (the rule is what it claims, not more).
    if (n <= 8) {
      CAPTURE(n);
      CHECK(std::fabs(moment(rule, n, 2 * n) - 1.0L / (2 * n + 1)) > 1e-12L);
    }
  }
  CHECK_THROWS(dutycycle::gauss_legendre_rule(0));
  CHECK_THROWS(dutycycle::gauss_legendre_rule(dutycycle::max_gauss_legendre_nodes + 1));
}

TEST_CASE("Gauss-log rules: exact for -ln t times a polynomial of degree 2n - 1", "[quadrature]") {
  for (int n = 1; n <= dutycycle::max_gauss_log_nodes; ++n) {
    const dutycycle::FixedRule rule = dutycycle::gauss_log_rule(n);
    REQUIRE(rule.size == n);
    for (int k = 0; k < 2 * n; ++k) {
      CAPTURE(n, k);
      // ∫₀¹ −ln t·t^k dt = 1/(k + 1)². 1e-15 absolute: rounded once from 60 digits.
      CHECK_THAT(static_cast<double>(moment(rule, n, k)), WithinAbs(1.0 / ((k + 1.0) * (k + 1.0)), 1e-15));
    }
  }
  // The rule integrates the x² ln x of the extended levers: ∫₀¹ t² ln t·cos t dt against the
  // series Σ (−1)^m/(2m)!·(−1/(2m + 3)²). 1e-15: 12 nodes, an entire integrand.
  ld series = 0, term = 1;
  for (int m = 0; m < 20; ++m) {
    series -= term / ((2 * m + 3.0L) * (2 * m + 3.0L));
    term *= -1.0L / ((2 * m + 1.0L) * (2 * m + 2.0L));
  }
  const dutycycle::FixedRule rule = dutycycle::gauss_log_rule(12);
  ld sum = 0;
  for (int i = 0; i < rule.size; ++i) sum -= ld(rule.w[i]) * rule.x[i] * rule.x[i] * std::cos(ld(rule.x[i]));
  CHECK_THAT(static_cast<double>(sum), WithinAbs(static_cast<double>(series), 1e-15));
}

TEST_CASE("small-angle coefficient K(n) series against the Gamma functions", "[quadrature]") {
  for (double n = 0.0; n <= 2.0; n += 0.0625) {
    CAPTURE(n);
    const double K =
        std::sqrt(std::numbers::pi) * std::tgamma(n + 1.0) / (2.0 * std::tgamma(n + 1.5)) * std::exp2(-n);
    const double series = dutycycle::chebyshev_sum(dutycycle::quadrature_tables::small_angle_log_K,
                                                   dutycycle::quadrature_tables::small_angle_log_K_terms,
                                                   dutycycle::series_argument(n));
    // 1e-9 on ln K: the series is cut at 1e-10 (it only starts Newton's method, model.md §8).
    CHECK_THAT(series, WithinAbs(std::log(K), 1e-9));
  }
}

#pragma once
// Elementary functions for the quadrature node loops (model.md §8). Branch-free and free of
// library calls, so that the compiler vectorises a loop over the nodes on any x86-64 (SSE2) and
// wider where the CPU has it; each keeps the error of the C library's own (fdlibm's algorithms,
// below 1 ulp), but only on the ranges the contact model needs, which the names say.
#include <bit>
#include <cstdint>

/// On x86-64 Linux with GCC or Clang, a function with node loops is also compiled for AVX2 and
/// the wider version chosen at load time (an ifunc): the default build stays portable, and the
/// per-node arithmetic is the same IEEE operations either way (AVX2 brings no FMA, and the build
/// turns contraction off: -ffp-contract=off in CMakeLists.txt), so the results are the same bits
/// on every machine.
#if defined(__x86_64__) && defined(__linux__) && (defined(__GNUC__) || defined(__clang__))
#define DUTYCYCLE_NODE_LOOPS __attribute__((target_clones("avx2", "default")))
#else
#define DUTYCYCLE_NODE_LOOPS
#endif

namespace dutycycle::node_math {

/// sin x and cos x for |x| ≤ π/4: fdlibm's kernel polynomials (musl __sin, __cos with y = 0).
inline void sincos_quarter_pi(double x, double& sin_x, double& cos_x) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = x * x, w = z * z;
  const double rs = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  sin_x = x + z * x * (S1 + z * rs);
  const double rc = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const double hz = 0.5 * z, one_minus_hz = 1.0 - hz;
  cos_x = one_minus_hz + (((1.0 - one_minus_hz) - hz) + z * rc);
}

/// ln x for a positive normal x (fdlibm's e_log: x = 2^k·m, m ∈ [√2/2, √2), then a polynomial
/// in s = (m − 1)/(m + 1)). The exponent is read from the bits, so no branch and no table.
inline double log_normal(double x) {
  constexpr double ln2_hi = 6.93147180369123816490e-01, ln2_lo = 1.90821492927058770002e-10;
  constexpr double Lg1 = 6.666666666666735130e-01, Lg2 = 3.999999999940941908e-01,
                   Lg3 = 2.857142874366239149e-01, Lg4 = 2.222219843214978396e-01,
                   Lg5 = 1.818357216161805012e-01, Lg6 = 1.531383769920937332e-01,
                   Lg7 = 1.479819860511658591e-01;
  // Shift the exponent's boundary from 1 to √2/2 (0x3fe6a09e is the high word of √2/2).
  std::uint64_t bits = std::bit_cast<std::uint64_t>(x) + (std::uint64_t{0x3ff00000 - 0x3fe6a09e} << 32);
  // k = biased exponent − 1023, converted exactly through the 2^52 shift (no int64 → double
  // conversion, which SSE2 and AVX2 lack).
  const double k = std::bit_cast<double>((bits >> 52) | 0x4330000000000000) - (4503599627370496.0 + 1023.0);
  bits = (bits & 0x000fffffffffffff) + (std::uint64_t{0x3fe6a09e} << 32);
  const double f = std::bit_cast<double>(bits) - 1.0;
  const double hfsq = 0.5 * f * f, s = f / (2.0 + f), z = s * s, w = z * z;
  const double R = z * (Lg1 + w * (Lg3 + w * (Lg5 + w * Lg7))) + w * (Lg2 + w * (Lg4 + w * Lg6));
  return s * (hfsq + R) + k * ln2_lo - hfsq + f + k * ln2_hi;
}

/// e^t for −708 ≤ t ≤ 709 (fdlibm's e_exp: t = k ln 2 + r, |r| ≤ ln 2/2, a rational form for
/// e^r, 2^k put into the exponent bits).
inline double exp_normal(double t) {
  constexpr double inv_ln2 = 1.44269504088896338700e+00, ln2_hi = 6.93147180369123816490e-01,
                   ln2_lo = 1.90821492927058770002e-10;
  constexpr double P1 = 1.66666666666666019037e-01, P2 = -2.77777777770155933842e-03,
                   P3 = 6.61375632143793436117e-05, P4 = -1.65339022054652515390e-06,
                   P5 = 4.13813679705723846039e-08;
  constexpr double shift = 6755399441055744.0;  // 1.5·2^52: adding it rounds to an integer
  const double shifted = t * inv_ln2 + shift;
  const std::uint64_t k_bits = std::bit_cast<std::uint64_t>(shifted);  // k in the low bits
  const double k = shifted - shift;
  const double hi = t - k * ln2_hi, lo = k * ln2_lo, r = hi - lo;
  const double rr = r * r;
  const double c = r - rr * (P1 + rr * (P2 + rr * (P3 + rr * (P4 + rr * P5))));
  const double y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
  return y * std::bit_cast<double>((k_bits + 1023) << 52);
}

/// sinh t and cosh t for 0 ≤ t ≤ 708: (e^t ∓ e^−t)/2, and below t = 0.3, where the difference
/// would cancel, sinh by its series to t¹¹ (the rest below 3e-17 of it).
inline void sinh_cosh(double t, double& sinh_t, double& cosh_t) {
  const double e = exp_normal(t), inv_e = 1.0 / e, t2 = t * t;
  const double series =
      t * (1.0 + t2 / 6.0 * (1.0 + t2 / 20.0 * (1.0 + t2 / 42.0 * (1.0 + t2 / 72.0 * (1.0 + t2 / 110.0)))));
  sinh_t = t < 0.3 ? series : 0.5 * (e - inv_e);
  cosh_t = 0.5 * (e + inv_e);
}

/// x^a = e^(a ln x) for a positive normal x and |a ln x| ≤ 708. Its relative error is
/// about (1 + |a ln x|) ulp: callers keep x near 1 by scaling (model.md §8).
inline double pow_normal(double x, double a) { return exp_normal(a * log_normal(x)); }

}  // namespace dutycycle::node_math

/* The C library's math functions that libdutycycle_rt.so calls, each over 20000 arguments from a
 * fixed generator in the ranges the model uses, printed as hexadecimal floats: the x86_64
 * build's output against the armel build's (under qemu) says which functions round differently
 * on the two (README, "On the controller"). Usage: libm_values > values.txt */
#include <math.h>
#include <stdint.h>
#include <stdio.h>

static uint64_t state = 0x9e3779b97f4a7c15u;
static double uniform(double lo, double hi) { /* xorshift64*: the same sequence everywhere */
  state ^= state >> 12;
  state ^= state << 25;
  state ^= state >> 27;
  return lo + (hi - lo) * (double)((state * 2685821657736338717u) >> 11) * 0x1p-53;
}

int main(void) {
  int i;
  for (i = 0; i < 20000; ++i) {
    const double a = uniform(-3.2, 3.2), b = uniform(1e-6, 50.0), c = uniform(-1.0, 1.0);
    const double d = uniform(-30.0, 30.0), e = uniform(0.0, 2.0), f = uniform(-5.0, 5.0);
    printf("sin %a\ncos %a\ntan %a\natan2 %a\nasin %a\nacos %a\n", sin(a), cos(a), tan(0.49 * a), atan2(a, f),
           asin(c), acos(c));
    printf("exp %a\nexp2 %a\nexpm1 %a\nlog %a\nlog10 %a\nlog1p %a\n", exp(d), exp2(d), expm1(0.1 * d), log(b),
           log10(b), log1p(e));
    printf("pow %a\nhypot %a\nsqrt %a\nsinh %a\ncosh %a\ntanh %a\n", pow(b, e), hypot(a, f), sqrt(b), sinh(f),
           cosh(f), tanh(f));
    printf("asinh %a\nacosh %a\ntgamma %a\n", asinh(d), acosh(1.0 + b), tgamma(e + 0.5));
  }
  return 0;
}

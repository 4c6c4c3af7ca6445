#pragma once
// x^y from additions, multiplications and divisions alone, which IEEE 754
// rounds the same on every processor and in WebAssembly; libm's pow does
// not promise that (glibc's FMA and plain variants give 0.998^3.75 an ulp
// apart), and a chaotic fold turns an ulp into millimetres within a second.
#include <cmath>

namespace clothsim {

// For x in [0, 1] and y >= 0 (a share kept per step, over a fraction of
// steps): within a few ulps of std::pow while y ln x is small (16 ulps for
// x >= 0.5 and y <= 30, tests/xpbd_test.cpp).
inline double portable_pow(double x, double y) {
  if (y == 0.0 || x == 1.0) return 1.0;
  if (!(x > 0.0)) return 0.0;
  constexpr double ln2 = 0.69314718055994530942;
  // ln x = e ln 2 + ln m, with m in [sqrt(1/2), sqrt(2)): ln m = 2 atanh(u),
  // u = (m - 1) / (m + 1) within 0.172, its series to u^25 (0.172^26 / 27 < 1e-21)
  int e = 0;
  double m = std::frexp(x, &e);
  if (m < 0.70710678118654752440) m *= 2.0, --e;
  const double u = (m - 1.0) / (m + 1.0), u2 = u * u;
  double series = 0.0;
  for (int k = 25; k >= 1; k -= 2) series = series * u2 + 1.0 / k;
  const double z = y * (e * ln2 + 2.0 * u * series);
  // e^z = 2^n e^r with |r| <= ln 2 / 2, e^r by its Taylor series to r^20
  const double n = std::floor(z / ln2 + 0.5), r = z - n * ln2;
  double taylor = 1.0;
  for (int k = 20; k >= 1; --k) taylor = 1.0 + taylor * r / k;
  return std::ldexp(taylor, static_cast<int>(n));
}

}  // namespace clothsim

// Elementary functions of small arguments by truncated series, accurate to
// round-off, for the per-particle loops: in quasi-static runs rotations and
// diameter increments are tiny, and the library's general-purpose sincos
// and exp dominate those loops. Outside the small range they call the
// library.
#pragma once

#include <cmath>

namespace swellcheck::dem
{
  /// exp(x); |x| < 1e-3: Horner form of the series to x^5, truncation
  /// x^6/720 < 1.4e-21, below the round-off of 1.
  inline double exp_of_small(const double x)
  {
    if (std::fabs(x) < 1e-3)
      // Reciprocals as constants: multiplications, not divisions (the
      // rounding of 1/3 and 1/5 costs at most an ulp of terms below 1e-6).
      return 1.0 + x * (1.0 + x * 0.5 * (1.0 + x * (1.0 / 3.0) * (1.0 + x * 0.25 * (1.0 + x * 0.2))));
    return std::exp(x);
  }

  /// sin and cos of x; |x| < 1e-2: series to x^9 and x^8, truncation
  /// below 3e-27 (relative to |x| ~ 1e-2: 1e-25), below round-off.
  inline void sincos_of_small(const double x, double &sine, double &cosine)
  {
    if (std::fabs(x) < 1e-2)
      {
        const double x2 = x * x;
        sine   = x * (1.0 - x2 * (1.0 / 6.0) * (1.0 - x2 * (1.0 / 20.0) * (1.0 - x2 * (1.0 / 42.0) * (1.0 - x2 * (1.0 / 72.0)))));
        cosine = 1.0 - x2 * 0.5 * (1.0 - x2 * (1.0 / 12.0) * (1.0 - x2 * (1.0 / 30.0) * (1.0 - x2 * (1.0 / 56.0))));
        return;
      }
    __builtin_sincos(x, &sine, &cosine);
  }
} // namespace swellcheck::dem

// Elementary functions of small arguments by truncated series, accurate to
// round-off, for the per-particle loops: in quasi-static runs rotations and
// diameter increments are tiny, and the library's general-purpose sincos
// and exp dominate those loops. Outside the small range they call the
// library.
//
// A vectorised loop evaluates the series alone (exp_series, sin_series,
// cos_series: no branch, no call) for every item and then redoes, in a
// scalar pass, the rare items outside the range (exp_series_holds,
// sincos_series_holds), which gives the same numbers as exp_of_small and
// sincos_of_small item by item.
#pragma once

#include <cmath>

namespace swellcheck::dem
{
  /// Whether exp_series(x) is exp(x) to round-off: |x| < 1e-3.
  inline bool exp_series_holds(const double x)
  {
    return std::fabs(x) < 1e-3;
  }

  /// exp(x) for |x| < 1e-3: Horner form of the series to x^5, truncation
  /// x^6/720 < 1.4e-21, below the round-off of 1. Reciprocals as constants:
  /// multiplications, not divisions (the rounding of 1/3 and 1/5 costs at
  /// most an ulp of terms below 1e-6).
  inline double exp_series(const double x)
  {
    return 1.0 + x * (1.0 + x * 0.5 * (1.0 + x * (1.0 / 3.0) * (1.0 + x * 0.25 * (1.0 + x * 0.2))));
  }

  /// exp(x); the series where it holds.
  inline double exp_of_small(const double x)
  {
    return exp_series_holds(x) ? exp_series(x) : std::exp(x);
  }

  /// Whether sin_series and cos_series are sin and cos to round-off:
  /// |x| < 1e-2 (series to x^9 and x^8, truncation below 3e-27, relative to
  /// |x| ~ 1e-2: 1e-25).
  inline bool sincos_series_holds(const double x)
  {
    return std::fabs(x) < 1e-2;
  }

  /// For one value (T = double) or lane by lane (T = Double4, simd.h).
  template <typename T>
  inline T sin_series(const T x)
  {
    const T x2 = x * x;
    return x * (1.0 - x2 * (1.0 / 6.0) * (1.0 - x2 * (1.0 / 20.0) * (1.0 - x2 * (1.0 / 42.0) * (1.0 - x2 * (1.0 / 72.0)))));
  }

  template <typename T>
  inline T cos_series(const T x)
  {
    const T x2 = x * x;
    return 1.0 - x2 * 0.5 * (1.0 - x2 * (1.0 / 12.0) * (1.0 - x2 * (1.0 / 30.0) * (1.0 - x2 * (1.0 / 56.0))));
  }

  /// sin and cos of x; the series where they hold.
  inline void sincos_of_small(const double x, double &sine, double &cosine)
  {
    if (sincos_series_holds(x))
      {
        sine   = sin_series(x);
        cosine = cos_series(x);
        return;
      }
    __builtin_sincos(x, &sine, &cosine);
  }
} // namespace swellcheck::dem

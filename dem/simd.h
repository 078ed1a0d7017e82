// Four doubles as one value (GCC's and Clang's vector extension), for the
// bond loop written once for one bond (T = double) and for four at a time
// (T = Double4). The arithmetic operators, comparisons (a mask) and the
// conditional `mask ? a : b` act lane by lane; a scalar operand is
// broadcast. Built for the CPU it runs on (-march=native) a Double4 is one
// 256-bit register and its operations single instructions (FMA contraction
// as for scalars); on plain x86-64 the compiler uses two 128-bit halves, so
// the code stays portable.
#pragma once

#include <cmath>
#include <cstring>

namespace swellcheck::dem
{
  typedef double    Double4 __attribute__((vector_size(4 * sizeof(double))));
  typedef long long Index4 __attribute__((vector_size(4 * sizeof(long long))));

  /// Whether a Double4 is one register here (AVX). Without it (the portable
  /// build) the four-at-a-time loops were slower than one at a time
  /// (DemPaperSample: 7.8 M particle-steps/s, the bond loop and the packing
  /// through memory), so they run one at a time there.
#if defined(__AVX__)
  constexpr bool double4_is_native = true;
#else
  constexpr bool double4_is_native = false;
#endif

  /// v broadcast to every lane of T (T itself for double).
  template <typename T>
  inline T splat(const double v);
  template <>
  inline double splat<double>(const double v)
  {
    return v;
  }
  template <>
  inline Double4 splat<Double4>(const double v)
  {
    return Double4{v, v, v, v};
  }

  template <typename T>
  struct LaneMath; // bond_law.h

  template <>
  struct LaneMath<Double4>
  {
    /// Lane by lane: one vector square root where the CPU has it.
    static Double4 square_root(const Double4 x)
    {
      return Double4{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
    }
  };

  /// Four consecutive doubles (any alignment).
  inline Double4 load4(const double *const p)
  {
    Double4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }

  inline void store4(double *const p, const Double4 v)
  {
    std::memcpy(p, &v, sizeof v);
  }

  /// Lanes of a and b chosen by indices 0-3 (a) and 4-7 (b).
#if defined(__clang__)
#  define SWELLCHECK_SHUFFLE4(a, b, i0, i1, i2, i3) __builtin_shufflevector((a), (b), i0, i1, i2, i3)
#else
#  define SWELLCHECK_SHUFFLE4(a, b, i0, i1, i2, i3) __builtin_shuffle((a), (b), Index4{i0, i1, i2, i3})
#endif

  /// The first half of a 4x4 transpose: t0 = (r0[0], r1[0], r0[2], r1[2]),
  /// t1 = (r0[1], r1[1], r0[3], r1[3]), t2 and t3 the same of r2 and r3.
  inline void interleave_rows(const Double4 r0, const Double4 r1, const Double4 r2, const Double4 r3, Double4 &t0,
                              Double4 &t1, Double4 &t2, Double4 &t3)
  {
    t0 = SWELLCHECK_SHUFFLE4(r0, r1, 0, 4, 2, 6);
    t1 = SWELLCHECK_SHUFFLE4(r0, r1, 1, 5, 3, 7);
    t2 = SWELLCHECK_SHUFFLE4(r2, r3, 0, 4, 2, 6);
    t3 = SWELLCHECK_SHUFFLE4(r2, r3, 1, 5, 3, 7);
  }

  /// Rows r0..r3 of a 4x4 matrix become its columns, in place.
  inline void transpose4(Double4 &r0, Double4 &r1, Double4 &r2, Double4 &r3)
  {
    Double4 t0, t1, t2, t3;
    interleave_rows(r0, r1, r2, r3, t0, t1, t2, t3);
    r0 = SWELLCHECK_SHUFFLE4(t0, t2, 0, 1, 4, 5);
    r1 = SWELLCHECK_SHUFFLE4(t1, t3, 0, 1, 4, 5);
    r2 = SWELLCHECK_SHUFFLE4(t0, t2, 2, 3, 6, 7);
    r3 = SWELLCHECK_SHUFFLE4(t1, t3, 2, 3, 6, 7);
  }

  /// The first two columns of the 4x4 matrix of rows r0..r3 (its last two
  /// columns unused).
  inline void transpose4_first_two(const Double4 r0, const Double4 r1, const Double4 r2, const Double4 r3,
                                   Double4 &c0, Double4 &c1)
  {
    Double4 t0, t1, t2, t3;
    interleave_rows(r0, r1, r2, r3, t0, t1, t2, t3);
    c0 = SWELLCHECK_SHUFFLE4(t0, t2, 0, 1, 4, 5);
    c1 = SWELLCHECK_SHUFFLE4(t1, t3, 0, 1, 4, 5);
  }

  /// The lanes' sum, in a fixed order.
  inline double sum_of_lanes(const Double4 v)
  {
    return (v[0] + v[1]) + (v[2] + v[3]);
  }
} // namespace swellcheck::dem

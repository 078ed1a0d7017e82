// The bond's yield surface (the paper's Eq. 1), written once.
//
// Sign convention: compression positive, f_n > 0 pushes the particles apart.
// The paper prints zeta = f_n/f_n^y + ... and in the same paragraph says that
// compression is positive, that f_n is unbounded in compression and that its
// lower bound is -f_n^y. Taken literally the printed formula would break a
// bond in compression at f_n = +f_n^y; the stated behaviour requires the
// normal term to enter with the tensile force -f_n. So here
//   zeta = -f_n/f_n^y + (f_t/f_t^y)^2 + (M/M^y)^2 - 1,
// pure tension breaks at f_n = -f_n^y, compression raises the shear and
// bending strength and never breaks a bond on its own.
#pragma once

#include <string>

namespace swellcheck::dem
{
  struct YieldStrength
  {
    double normal_force;     ///< f_n^y > 0, tensile strength
    double tangential_force; ///< f_t^y > 0
    double moment;           ///< M^y > 0
  };

  /// Which term of zeta weighs most when a bond breaks.
  enum class YieldTerm
  {
    normal,     ///< tension: -f_n/f_n^y
    tangential, ///< (f_t/f_t^y)^2
    rotational  ///< (M/M^y)^2
  };

  std::string to_string(YieldTerm term);

  /// The three terms of zeta + 1.
  struct YieldTerms
  {
    double normal;     ///< -f_n/f_n^y (positive in tension)
    double tangential; ///< (f_t/f_t^y)^2
    double rotational; ///< (M/M^y)^2
  };

  /// The yield function with its strengths' reciprocals precomputed (the
  /// contact loop evaluates it for every bond in every step).
  class YieldSurface
  {
  public:
    explicit YieldSurface(const YieldStrength &strength)
      : inverse_normal_(1.0 / strength.normal_force)
      , inverse_tangential_(1.0 / strength.tangential_force)
      , inverse_moment_(1.0 / strength.moment)
    {}

    YieldTerms terms(const double f_n, const double f_t, const double moment) const
    {
      const double shear   = f_t * inverse_tangential_;
      const double bending = moment * inverse_moment_;
      return {-f_n * inverse_normal_, shear * shear, bending * bending};
    }

    /// zeta(f_n, f_t, M) with compression positive; a bond breaks when >= 0.
    /// zeta of one bond (T = double) or of four (T = Double4, simd.h): the
    /// same expression as terms() summed.
    template <typename T>
    T zeta(const T f_n, const T f_t, const T moment) const
    {
      const T shear   = f_t * inverse_tangential_;
      const T bending = moment * inverse_moment_;
      return -f_n * inverse_normal_ + shear * shear + bending * bending - 1.0;
    }

    /// The largest of the three terms (ties go to the first).
    YieldTerm dominant(const double f_n, const double f_t, const double moment) const
    {
      const YieldTerms t = terms(f_n, f_t, moment);
      if (t.normal >= t.tangential && t.normal >= t.rotational)
        return YieldTerm::normal;
      return t.tangential >= t.rotational ? YieldTerm::tangential : YieldTerm::rotational;
    }

  private:
    double inverse_normal_, inverse_tangential_, inverse_moment_;
  };

  /// zeta for one set of actions (YieldSurface::zeta).
  inline double yield_function(const double f_n, const double f_t, const double moment,
                               const YieldStrength &strength)
  {
    return YieldSurface(strength).zeta(f_n, f_t, moment);
  }

  /// The dominant term for one set of actions (YieldSurface::dominant).
  inline YieldTerm dominant_yield_term(const double f_n, const double f_t, const double moment,
                                       const YieldStrength &strength)
  {
    return YieldSurface(strength).dominant(f_n, f_t, moment);
  }
} // namespace swellcheck::dem

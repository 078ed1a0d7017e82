#include "dem/yield_surface.h"

#include <stdexcept>

namespace swellcheck::dem
{
  std::string to_string(const YieldTerm term)
  {
    switch (term)
      {
        case YieldTerm::normal:
          return "normal";
        case YieldTerm::tangential:
          return "tangential";
        case YieldTerm::rotational:
          return "rotational";
      }
    throw std::logic_error("unhandled YieldTerm");
  }

  YieldTerm dominant_yield_term(const double f_n, const double f_t, const double moment,
                                const YieldStrength &strength)
  {
    const double normal     = -f_n / strength.normal_force;
    const double tangential = (f_t / strength.tangential_force) * (f_t / strength.tangential_force);
    const double rotational = (moment / strength.moment) * (moment / strength.moment);
    if (normal >= tangential && normal >= rotational)
      return YieldTerm::normal;
    return tangential >= rotational ? YieldTerm::tangential : YieldTerm::rotational;
  }
} // namespace swellcheck::dem

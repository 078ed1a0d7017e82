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

} // namespace swellcheck::dem

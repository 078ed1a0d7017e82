#include "dem/records.h"

#include <stdexcept>

namespace swellcheck::dem
{
  std::string to_string(const StopReason reason)
  {
    switch (reason)
      {
        case StopReason::end_time:
          return "end time";
        case StopReason::first_break:
          return "first break";
        case StopReason::crack_through:
          return "crack through";
        case StopReason::equilibrium_lost:
          return "equilibrium lost";
      }
    throw std::logic_error("unhandled StopReason");
  }
} // namespace swellcheck::dem

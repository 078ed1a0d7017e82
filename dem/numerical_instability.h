// The error a run raises when it goes numerically unstable: an unstable run
// stops with this exception and never returns results.
#pragma once

#include <stdexcept>

namespace swellcheck::dem
{
  class NumericalInstability : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// The quasi-static solver found no equilibrium near the current state
  /// (network_solver.h): the network has lost its stability there.
  class EquilibriumLost : public NumericalInstability
  {
  public:
    using NumericalInstability::NumericalInstability;
  };
} // namespace swellcheck::dem

// The numbers the paper reports of its results (El Youssoufi, Delenne &
// Radjai, Phys. Rev. E 71, 051307, 2005), named once. Its sample parameters
// (1133 disks, D_max/D_min = 1.2, mu = 0.1) are the scene defaults, named
// once in dem/parameters.h.
#pragma once

namespace swellcheck::compare::paper
{
  inline constexpr double strength_ratio = 4.3;  ///< sigma_th^y / sigma^y at crack initiation
  inline constexpr double force_ratio    = 5.0;  ///< strongest / mean tensile force at failure
  inline constexpr double solid_fraction = 0.89; ///< of its sample
  inline constexpr double coordination   = 3.8;  ///< of its sample
} // namespace swellcheck::compare::paper

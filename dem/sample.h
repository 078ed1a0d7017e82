// A bonded sample as the discrete model receives it: particles in their
// reference state (actions zero), the bonds with their reference geometry,
// and the circle the sample was cut to.
#pragma once

#include "dem/bonds.h"
#include "dem/particles.h"

namespace swellcheck::dem
{
  struct Sample
  {
    Particles particles;
    Bonds     bonds;
    double    initial_radius = 0.0; ///< R0
    double    centre_x = 0.0, centre_y = 0.0; ///< the sample centre (swelling gradient, r/R)
  };
} // namespace swellcheck::dem

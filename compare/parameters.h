// Plain parameter struct of the comparison layer. Its defaults are the scene
// defaults (pipeline/scene_schema.cc declares the keys with them).
#pragma once

#include <cstdint>

namespace swellcheck::compare
{
  struct Parameters
  {
    double        annulus_width          = 2.0;  ///< in D_min
    double        inner_radius           = 3.0;  ///< innermost region: a disk of this radius
    unsigned int  fit_times              = 4;    ///< snapshots before failure used by the fits
    double        independent_test_strain = 1e-4; ///< imposed strain of the elastic test
    /// The scene breaks no bond by design: its crack and strength checks are
    /// listed as not applicable instead of failing as not reached.
    bool          elastic_only            = false;
  };
} // namespace swellcheck::compare

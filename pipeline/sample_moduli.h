// The sample's own elastic moduli, from an independent test: an isotropic and
// a pure-shear strain imposed through the sample's boundary (dem/elastic_test.h
// solves the network), the stress measured by compare's coarse graining
// (compare/coarse_grained_stress.h) in a disk inside the free particles, the
// moduli from the two stresses (compare/elastic_moduli.h). It joins dem/ and
// compare/, which know nothing of each other, so it lives here.
#pragma once

#include "rundir/dem_data.h"

#include "dem/parameters.h"
#include "dem/sample.h"

#include <optional>

namespace swellcheck::pipeline
{
  /// Held boundary ring, and the margin between it and the control disk, in
  /// minimum diameters: the control disk sees no held particle.
  inline constexpr double elastic_test_boundary_width_diameters = 2.5;
  inline constexpr double elastic_test_control_margin_diameters = 2.0;

  /// Refuses (rundir::InputError, naming Sample/particles) a sample whose
  /// radius cannot hold the held ring, the margin and a control disk of one
  /// minimum diameter: the condition measure_sample_moduli() meets only after
  /// its solve, checked before anything of the run is written.
  void require_room_for_elastic_test(const dem::Sample &sample);

  /// The sample's 2D moduli under the imposed `strain`. By default the
  /// network's linear solve; with `relaxation_tolerance` a dynamic relaxation
  /// to that unbalanced-force ratio instead (the two agree: tests).
  rundir::ElasticTest measure_sample_moduli(const dem::Sample &sample,
                                            const dem::ContactParameters &contact, double strain,
                                            std::optional<double> relaxation_tolerance = {});
} // namespace swellcheck::pipeline

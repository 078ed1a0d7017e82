#include "pipeline/sample_moduli.h"

#include "rundir/errors.h"

#include "compare/coarse_grained_stress.h"
#include "compare/elastic_moduli.h"
#include "dem/elastic_test.h"

#include <algorithm>
#include <limits>

namespace swellcheck::pipeline
{
  namespace
  {
    double smallest_diameter(const dem::Sample &sample)
    {
      double d_min = std::numeric_limits<double>::infinity();
      for (const double D : sample.particles.diameter)
        d_min = std::min(d_min, D);
      return d_min;
    }

    [[noreturn]] void refuse_too_small(const dem::Sample &sample, const double d_min)
    {
      throw rundir::InputError(
        "the sample (" + std::to_string(sample.particles.size()) + " disks, R0 = " +
        std::to_string(sample.initial_radius) + ") is too small for the elastic test that measures "
        "its moduli: it needs R0 above its boundary layer and margin, about " +
        std::to_string((elastic_test_boundary_width_diameters + elastic_test_control_margin_diameters + 1.0) *
                       d_min) +
        "; raise Sample/particles (a few hundred disks at least)");
    }
  } // namespace

  void require_room_for_elastic_test(const dem::Sample &sample)
  {
    const double d_min = smallest_diameter(sample);
    if (!(sample.initial_radius >
          (elastic_test_boundary_width_diameters + elastic_test_control_margin_diameters + 1.0) * d_min))
      refuse_too_small(sample, d_min);
  }

  rundir::ElasticTest measure_sample_moduli(const dem::Sample &sample,
                                            const dem::ContactParameters &contact,
                                            const double strain,
                                            const std::optional<double> relaxation_tolerance)
  {
    const double        d_min = smallest_diameter(sample);
    rundir::ElasticTest test;
    test.strain         = strain;
    test.boundary_width = elastic_test_boundary_width_diameters * d_min;
    const std::vector<dem::HomogeneousStrain> strains = {{strain, 0.0, strain}, {strain, 0.0, -strain}};
    const auto stress = [&](const dem::ElasticTestOutcome &outcome) {
      std::vector<compare::ContactForce> contacts;
      contacts.reserve(outcome.relaxation.contacts.size());
      for (const auto &record : outcome.relaxation.contacts)
        contacts.push_back(rundir::to_contact_force(record));
      compare::AnnulusGrid grid;
      grid.centre         = {sample.centre_x, sample.centre_y};
      test.control_radius = outcome.interior_radius - elastic_test_control_margin_diameters * d_min;
      if (!(test.control_radius > d_min))
        refuse_too_small(sample, d_min);
      grid.inner_radius   = test.control_radius;
      grid.width          = d_min;
      grid.outer_radius   = sample.initial_radius + d_min;
      return compare::annulus_stress_profile(contacts, grid).front().cartesian;
    };
    // One strain at a time, each outcome's bond records reduced to its
    // stress and freed before the next (both at once held 60 MB more for a
    // 100000-disk lattice); the linear solve assembles nothing to share.
    const auto stress_under = [&](const dem::HomogeneousStrain &imposed) {
      const dem::ElasticTestOutcome outcome =
        relaxation_tolerance
          ? dem::strained_equilibrium(sample, contact, imposed, test.boundary_width, *relaxation_tolerance)
          : dem::linear_strained_equilibrium(sample, contact, imposed, test.boundary_width);
      return stress(outcome);
    };
    const auto first = stress_under(strains[0]);
    test.moduli = compare::moduli_from_strain_tests(first, stress_under(strains[1]), strain);
    return test;
  }
} // namespace swellcheck::pipeline

// Small samples shared by the DEM tests.
#pragma once

#include "dem/bonds.h"
#include "dem/contact_forces.h"
#include "dem/lattice_sample.h"
#include "dem/parameters.h"
#include "dem/sample.h"
#include "dem/system.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace swellcheck::dem::testing
{
  /// Two disks of diameter 1 (density 1) on the x axis, centre distance
  /// `distance`, bonded in that configuration if `bonded`.
  inline Sample two_disks(const double distance = 1.0, const bool bonded = true)
  {
    Sample sample;
    sample.particles.add(0, 0.0, 0.0, 1.0, 1.0);
    sample.particles.add(1, distance, 0.0, 1.0, 1.0);
    if (bonded)
      sample.bonds.add(sample.particles, 0, 1);
    sample.centre_x       = 0.5 * distance;
    sample.initial_radius = 0.5 * distance + 0.5;
    return sample;
  }

  /// A bonded lattice sample of n disks (lattice_sample.h).
  inline Sample lattice(const unsigned n, const double diameter_ratio = 1.0, const std::uint64_t seed = 1)
  {
    SampleParameters p;
    p.particles      = n;
    p.diameter_ratio = diameter_ratio;
    p.seed           = seed;
    return make_bonded_triangular_lattice(p);
  }

  /// A System holding a sample, ready for evaluate_contacts (at rest).
  inline System system_of(const Sample &sample)
  {
    System s;
    s.particles = sample.particles;
    s.bonds     = sample.bonds;
    s.resize_work_arrays();
    return s;
  }

  /// Parameters for short deterministic tests: strong bonds unless a test
  /// lowers them, end condition end time.
  inline Parameters quiet_parameters()
  {
    // The scene defaults (dem/parameters.h), but a tenth of the critical
    // step, which the tolerances of these tests are stated for, and masses
    // that follow the diameters, which several of them check.
    Parameters p;
    p.integration.end_condition          = EndCondition::end_time;
    p.integration.series_interval        = 10;
    p.integration.time_step_fraction     = 0.1;
    p.loading.mass_follows_diameter      = true;
    return p;
  }

  /// Largest |f_n|, |f_t| and |M| of a contact list, as one number each.
  struct ActionExtremes
  {
    double normal = 0.0, tangential = 0.0, moment = 0.0;
    double largest() const { return std::max({normal, tangential, moment}); }
  };

  inline ActionExtremes extremes(const std::vector<ContactRecord> &contacts)
  {
    ActionExtremes e;
    for (const ContactRecord &c : contacts)
      {
        e.normal     = std::max(e.normal, std::fabs(c.normal_force));
        e.tangential = std::max(e.tangential, std::fabs(c.tangential_force));
        e.moment     = std::max(e.moment, std::fabs(c.moment));
      }
    return e;
  }

  /// Contact records of a static evaluation of the system.
  inline std::vector<ContactRecord> contact_records(System &s, const ContactParameters &c)
  {
    std::vector<BreakRecord> breaks;
    std::vector<ContactRecord> records;
    evaluate_contacts(s, make_contact_law(c), 0.0, 0.0, 0, breaks, &records);
    return records;
  }
} // namespace swellcheck::dem::testing

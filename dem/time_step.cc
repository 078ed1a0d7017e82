#include "dem/time_step.h"

#include "dem/system.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace swellcheck::dem
{
  namespace
  {
    // The isolated pair's squared eigenfrequencies of the three springs.
    struct PairFrequencies
    {
      double normal, tangential, twisting;
    };

    PairFrequencies pair_frequencies_squared(const Particles &p, const std::size_t i,
                                             const std::size_t j, const double arm_i,
                                             const double arm_j, const bool bonded,
                                             const ContactParameters &c)
    {
      const double translation = 1.0 / p.mass[i] + 1.0 / p.mass[j];
      return {c.normal_stiffness * translation,
              c.tangential_stiffness *
                (translation + arm_i * arm_i / p.inertia[i] + arm_j * arm_j / p.inertia[j]),
              bonded ? c.rotational_stiffness * (1.0 / p.inertia[i] + 1.0 / p.inertia[j]) : 0.0};
    }

    // One contact's share of the two row sums: sum of w^2, and of the
    // damping rates 2 z w of the damped springs (a bond damps all three; a
    // frictional contact its normal spring only, dem/contact_forces.cc).
    FrequencyBounds contact_share(const PairFrequencies &w2, const bool bonded, const double z)
    {
      const double damped = bonded ? std::sqrt(w2.normal) + std::sqrt(w2.tangential) +
                                       std::sqrt(w2.twisting)
                                   : std::sqrt(w2.normal);
      return {w2.normal + w2.tangential + w2.twisting, 2.0 * z * damped};
    }
  } // namespace

  FrequencyBounds frequency_bounds(const System &s, const ContactParameters &c)
  {
    const Particles &p = s.particles;
    const double     z = c.damping_ratio;
    std::vector<FrequencyBounds> sum(p.size(), FrequencyBounds{0.0, 0.0});
    std::vector<unsigned> count(p.size(), 0);
    const auto add = [&](const std::size_t i, const std::size_t j, const FrequencyBounds &share) {
      for (const std::size_t k : {i, j})
        {
          sum[k].stiffness += share.stiffness;
          sum[k].damping += share.damping;
          ++count[k];
        }
    };
    for (std::size_t k = 0; k < s.bonds.size(); ++k)
      {
        const std::size_t i = s.bonds.i[k], j = s.bonds.j[k];
        const double arm_i = 0.5 * p.diameter[i] * std::hypot(s.bonds.arm_i_x[k], s.bonds.arm_i_y[k]);
        const double arm_j = 0.5 * p.diameter[j] * std::hypot(s.bonds.arm_j_x[k], s.bonds.arm_j_y[k]);
        add(i, j, contact_share(pair_frequencies_squared(p, i, j, arm_i, arm_j, true, c), true, z));
      }
    for (std::size_t k = 0; k < s.contacts.size(); ++k)
      {
        const std::size_t i = s.contacts.i[k], j = s.contacts.j[k];
        add(i, j,
            contact_share(pair_frequencies_squared(p, i, j, 0.5 * p.diameter[i], 0.5 * p.diameter[j],
                                                   false, c),
                          false, z));
      }
    FrequencyBounds highest{0.0, 0.0};
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        if (count[i] == 0)
          sum[i] = contact_share(pair_frequencies_squared(p, i, i, 0.5 * p.diameter[i],
                                                          0.5 * p.diameter[i], true, c),
                                 true, z);
        highest.stiffness = std::max(highest.stiffness, sum[i].stiffness);
        highest.damping   = std::max(highest.damping, sum[i].damping);
      }
    return highest;
  }

  double stable_time_step(const double frequency_squared, const double damping_rate)
  {
    if (!(frequency_squared > 0.0) || !(damping_rate >= 0.0))
      throw std::invalid_argument("stable_time_step: need w^2 > 0 and a damping rate >= 0");
    // The root of (w dt / 2)^2 + gamma dt = 1, written without cancellation.
    return 2.0 / (damping_rate + std::sqrt(damping_rate * damping_rate + frequency_squared));
  }

  double stable_step_frequency_product(const double z)
  {
    if (!(z >= 0.0))
      throw std::invalid_argument("stable_step_frequency_product: the damping ratio must be >= 0");
    return stable_time_step(1.0, 2.0 * z);
  }

  double critical_time_step(const System &s, const ContactParameters &c)
  {
    const FrequencyBounds b = frequency_bounds(s, c);
    return stable_time_step(b.stiffness, b.damping);
  }
} // namespace swellcheck::dem

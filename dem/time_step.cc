#include "dem/time_step.h"

#include "dem/system.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace swellcheck::dem
{
  namespace
  {
    double pair_frequency_squared(const Particles &p, const std::size_t i, const std::size_t j,
                                  const double arm_i, const double arm_j, const bool bonded,
                                  const ContactParameters &c)
    {
      const double translation = 1.0 / p.mass[i] + 1.0 / p.mass[j];
      const double normal      = c.normal_stiffness * translation;
      const double tangential  = c.tangential_stiffness *
                                (translation + arm_i * arm_i / p.inertia[i] + arm_j * arm_j / p.inertia[j]);
      const double twisting =
        bonded ? c.rotational_stiffness * (1.0 / p.inertia[i] + 1.0 / p.inertia[j]) : 0.0;
      return normal + tangential + twisting;
    }
  } // namespace

  double highest_frequency_squared_bound(const System &s, const ContactParameters &c)
  {
    const Particles &p = s.particles;
    std::vector<double> sum(p.size(), 0.0);
    std::vector<unsigned> count(p.size(), 0);
    for (std::size_t k = 0; k < s.bonds.size(); ++k)
      {
        const std::size_t i = s.bonds.i[k], j = s.bonds.j[k];
        const double arm_i = 0.5 * p.diameter[i] * std::hypot(s.bonds.arm_i_x[k], s.bonds.arm_i_y[k]);
        const double arm_j = 0.5 * p.diameter[j] * std::hypot(s.bonds.arm_j_x[k], s.bonds.arm_j_y[k]);
        const double w2 = pair_frequency_squared(p, i, j, arm_i, arm_j, true, c);
        sum[i] += w2;
        sum[j] += w2;
        ++count[i];
        ++count[j];
      }
    for (std::size_t k = 0; k < s.contacts.size(); ++k)
      {
        const std::size_t i = s.contacts.i[k], j = s.contacts.j[k];
        const double w2 = pair_frequency_squared(p, i, j, 0.5 * p.diameter[i], 0.5 * p.diameter[j], false, c);
        sum[i] += w2;
        sum[j] += w2;
        ++count[i];
        ++count[j];
      }
    double highest = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        if (count[i] == 0)
          sum[i] = pair_frequency_squared(p, i, i, 0.5 * p.diameter[i], 0.5 * p.diameter[i], true, c);
        highest = std::max(highest, sum[i]);
      }
    return highest;
  }

  double critical_time_step(const System &s, const ContactParameters &c)
  {
    const double z = c.damping_ratio;
    return 2.0 * (std::sqrt(1.0 + z * z) - z) / std::sqrt(highest_frequency_squared_bound(s, c));
  }
} // namespace swellcheck::dem

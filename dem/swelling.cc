#include "dem/swelling.h"

#include "dem/series_expansions.h"
#include "dem/threads.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swellcheck::dem
{
  std::size_t nearest_particle(const Particles &p, const double x, const double y)
  {
    std::size_t best = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        const double d = (p.x[k] - x) * (p.x[k] - x) + (p.y[k] - y) * (p.y[k] - y);
        if (d < best_distance)
          {
            best_distance = d;
            best = k;
          }
      }
    return best;
  }

  void compute_swelling_rates(const Particles &p, const LoadingParameters &loading,
                              const SwellingFrame &frame, const std::size_t chosen,
                              std::vector<double> &rates)
  {
    rates.resize(p.size());
    const double alpha = loading.swelling_rate;
    switch (loading.field)
      {
        case SwellingField::gradient:
          for_each_index(p.size(), [&](const std::size_t k) {
            const double dx = p.x[k] - frame.centre_x, dy = p.y[k] - frame.centre_y;
            rates[k] = alpha * std::sqrt(dx * dx + dy * dy) / frame.initial_radius;
          });
          break;
        case SwellingField::uniform:
          std::fill(rates.begin(), rates.end(), alpha);
          break;
        case SwellingField::single_particle:
          std::fill(rates.begin(), rates.end(), 0.0);
          rates.at(chosen) = alpha;
          break;
      }
    if (loading.diameter_exponent != 0.0)
      for_each_index(p.size(),
                     [&](const std::size_t k) { rates[k] *= std::pow(p.diameter[k], loading.diameter_exponent); });
  }

  double swell_diameters(Particles &p, const std::vector<double> &rates, const double time_step,
                         const bool mass_follows_diameter)
  {
    return sum_over_blocks(p.size(), [&](const std::size_t begin, const std::size_t end) {
      double added_kinetic = 0.0;
#pragma omp simd reduction(+ : added_kinetic)
      for (std::size_t k = begin; k < end; ++k)
        {
          if (rates[k] == 0.0)
            continue;
          const double factor = exp_of_small(rates[k] * time_step);
          p.diameter[k] *= factor;
          if (mass_follows_diameter)
            {
              const double mass_factor = factor * factor;
              const double added_mass = p.mass[k] * (mass_factor - 1.0);
              const double added_inertia = p.inertia[k] * (mass_factor * mass_factor - 1.0);
              added_kinetic += 0.5 * (added_mass * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]) +
                                      added_inertia * p.omega[k] * p.omega[k]);
              p.mass[k] *= mass_factor;
              p.inertia[k] *= mass_factor * mass_factor;
            }
        }
      return added_kinetic;
    });
  }
} // namespace swellcheck::dem

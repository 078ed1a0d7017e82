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

  namespace
  {
    /// s_i = alpha r_i / R0 over [begin, end) (restrict parameters: it
    /// vectorises).
    void gradient_rates(const std::size_t begin, const std::size_t end, const double alpha,
                        const SwellingFrame frame, const double *__restrict x, const double *__restrict y,
                        double *__restrict rates)
    {
#pragma omp simd
      for (std::size_t k = begin; k < end; ++k)
        {
          const double dx = x[k] - frame.centre_x, dy = y[k] - frame.centre_y;
          rates[k] = alpha * std::sqrt(dx * dx + dy * dy) / frame.initial_radius;
        }
    }
  } // namespace

  void compute_swelling_rates(const Particles &p, const LoadingParameters &loading,
                              const SwellingFrame &frame, const std::size_t chosen,
                              std::vector<double> &rates)
  {
    rates.resize(p.size());
    const double alpha = loading.swelling_rate;
    switch (loading.field)
      {
        case SwellingField::gradient:
          for_each_range(p.size(), [&](const std::size_t begin, const std::size_t end) {
            gradient_rates(begin, end, alpha, frame, p.x.data(), p.y.data(), rates.data());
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

  namespace
  {
    /// One particle's growth by `factor`: D, and m and I if they follow;
    /// returns the kinetic energy of the added mass.
    inline double grow(const double factor, const bool mass_follows_diameter, double &diameter, double &mass,
                       double &inertia, const double vx, const double vy, const double omega)
    {
      diameter *= factor;
      if (!mass_follows_diameter)
        return 0.0;
      const double mass_factor = factor * factor;
      const double added_mass = mass * (mass_factor - 1.0);
      const double added_inertia = inertia * (mass_factor * mass_factor - 1.0);
      mass *= mass_factor;
      inertia *= mass_factor * mass_factor;
      return 0.5 * (added_mass * (vx * vx + vy * vy) + added_inertia * omega * omega);
    }

    /// swell_diameters over [begin, end), vectorised: the series factor for
    /// every particle where it holds (1 where it does not), then exp() for
    /// the rare others, so each particle grows once by exp_of_small's factor.
    double swell_range(const std::size_t begin, const std::size_t end, const double *__restrict rates,
                       const double time_step, const bool mass_follows_diameter, double *__restrict diameter,
                       double *__restrict mass, double *__restrict inertia, const double *__restrict vx,
                       const double *__restrict vy, const double *__restrict omega)
    {
      double      added_kinetic = 0.0;
      std::size_t outside       = 0;
      if (!mass_follows_diameter)
        {
          // The common case, on its own: no kinetic energy to add up (its
          // reduction beside the count kept GCC's accumulators on the stack).
#pragma omp simd reduction(+ : outside)
          for (std::size_t k = begin; k < end; ++k)
            {
              const double x = rates[k] * time_step;
              const bool holds = exp_series_holds(x);
              diameter[k] *= holds ? exp_series(x) : 1.0;
              outside += holds ? 0 : 1;
            }
        }
      else
        {
#pragma omp simd reduction(+ : added_kinetic, outside)
          for (std::size_t k = begin; k < end; ++k)
            {
              const double x = rates[k] * time_step;
              const bool holds = exp_series_holds(x);
              outside += holds ? 0 : 1;
              added_kinetic += grow(holds ? exp_series(x) : 1.0, true, diameter[k], mass[k], inertia[k], vx[k],
                                    vy[k], omega[k]);
            }
        }
      // The rare increments outside the series' range, by the library.
      if (outside > 0)
        for (std::size_t k = begin; k < end; ++k)
          {
            const double x = rates[k] * time_step;
            if (!exp_series_holds(x))
              added_kinetic += grow(exp_of_small(x), mass_follows_diameter, diameter[k], mass[k], inertia[k],
                                    vx[k], vy[k], omega[k]);
          }
      return added_kinetic;
    }
  } // namespace

  double swell_diameters(Particles &p, const std::vector<double> &rates, const double time_step,
                         const bool mass_follows_diameter)
  {
    return sum_over_blocks(p.size(), [&](const std::size_t begin, const std::size_t end) {
      return swell_range(begin, end, rates.data(), time_step, mass_follows_diameter, p.diameter.data(),
                         p.mass.data(), p.inertia.data(), p.vx.data(), p.vy.data(), p.omega.data());
    });
  }
} // namespace swellcheck::dem

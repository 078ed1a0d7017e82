#include "dem/lattice_sample.h"

#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace swellcheck::dem
{
  Sample make_bonded_triangular_lattice(const SampleParameters &parameters)
  {
    if (parameters.particles < 2)
      throw std::invalid_argument("Sample/particles must be at least 2");
    if (!(parameters.minimum_diameter > 0.0) || !(parameters.diameter_ratio >= 1.0))
      throw std::invalid_argument("Sample: need minimum diameter > 0 and diameter ratio >= 1");
    if (!(parameters.density > 0.0))
      throw std::invalid_argument("Sample/density must be > 0");

    const double d_min = parameters.minimum_diameter;
    const double d_max = parameters.diameter_ratio * d_min;
    const double spacing = 0.5 * (d_min + d_max);
    const int extent = int(std::ceil(std::sqrt(double(parameters.particles)))) + 2;

    struct Site
    {
      int a, b;
      double x, y, r, angle;
    };
    std::vector<Site> sites;
    for (int b = -extent; b <= extent; ++b)
      for (int a = -extent; a <= extent; ++a)
        {
          const double x = spacing * (a + 0.5 * b), y = spacing * (std::sqrt(3.0) / 2.0) * b;
          sites.push_back({a, b, x, y, std::hypot(x, y), std::atan2(y, x)});
        }
    // Nearest the centre first; equal distances in order of angle, so the
    // cut is deterministic.
    std::sort(sites.begin(), sites.end(), [](const Site &s, const Site &t) {
      if (std::fabs(s.r - t.r) > 1e-9 * (s.r + t.r))
        return s.r < t.r;
      return s.angle < t.angle;
    });
    sites.resize(parameters.particles);

    std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free);
    gsl_rng_set(rng.get(), static_cast<unsigned long>(parameters.seed));

    Sample sample;
    std::map<std::pair<int, int>, std::uint32_t> index_of;
    sample.particles.reserve(sites.size());
    for (std::size_t k = 0; k < sites.size(); ++k)
      {
        const double diameter =
          d_max > d_min ? d_min + (d_max - d_min) * gsl_rng_uniform(rng.get()) : d_min;
        sample.particles.add(k, sites[k].x, sites[k].y, diameter, parameters.density);
        index_of[{sites[k].a, sites[k].b}] = std::uint32_t(k);
      }
    for (std::size_t k = 0; k < sites.size(); ++k)
      for (const auto &[da, db] : {std::pair{1, 0}, std::pair{0, 1}, std::pair{-1, 1}})
        {
          const auto other = index_of.find({sites[k].a + da, sites[k].b + db});
          if (other != index_of.end())
            sample.bonds.add(sample.particles, std::uint32_t(k), other->second);
        }

    double cx = 0.0, cy = 0.0;
    for (std::size_t k = 0; k < sites.size(); ++k)
      {
        cx += sample.particles.x[k];
        cy += sample.particles.y[k];
      }
    sample.centre_x = cx / double(sites.size());
    sample.centre_y = cy / double(sites.size());
    for (std::size_t k = 0; k < sites.size(); ++k)
      sample.initial_radius =
        std::max(sample.initial_radius,
                 std::hypot(sample.particles.x[k] - sample.centre_x, sample.particles.y[k] - sample.centre_y) +
                   0.5 * sample.particles.diameter[k]);
    return sample;
  }
} // namespace swellcheck::dem

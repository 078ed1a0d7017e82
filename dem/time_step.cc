#include "dem/time_step.h"

#include "dem/system.h"

#include <gsl/gsl_poly.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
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

  namespace
  {
    // Spectral radius of one step on x'' = -x - 2 z x' (w = 1) with step h:
    //   v+ = v + h/2 a, x' = x + h v+, v* = v+ + h/2 a (the predicted
    //   velocity), a' = -x' - 2 z v*, v' = v+ + h/2 a'.
    double amplification_radius(const double h, const double z)
    {
      double m[3][3]; // m[row][column], state (x, v, a)
      for (int column = 0; column < 3; ++column)
        {
          const double x = column == 0, v = column == 1, a = column == 2;
          const double half = v + 0.5 * h * a, x1 = x + h * half;
          const double predicted = half + 0.5 * h * a;
          const double a1 = -x1 - 2.0 * z * predicted;
          m[0][column] = x1;
          m[1][column] = half + 0.5 * h * a1;
          m[2][column] = a1;
        }
      const double trace = m[0][0] + m[1][1] + m[2][2];
      const double minors = m[0][0] * m[1][1] - m[0][1] * m[1][0] + m[0][0] * m[2][2] -
                            m[0][2] * m[2][0] + m[1][1] * m[2][2] - m[1][2] * m[2][1];
      const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      // lambda^3 - trace lambda^2 + minors lambda - det = 0
      const double coefficients[4] = {-det, minors, -trace, 1.0};
      double       roots[6];
      gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(4);
      gsl_poly_complex_solve(coefficients, 4, w, roots);
      gsl_poly_complex_workspace_free(w);
      double radius = 0.0;
      for (int k = 0; k < 3; ++k)
        radius = std::max(radius, std::hypot(roots[2 * k], roots[2 * k + 1]));
      return radius;
    }
  } // namespace

  double stable_step_frequency_product(const double z)
  {
    if (!(z >= 0.0))
      throw std::invalid_argument("stable_step_frequency_product: the damping ratio must be >= 0");
    if (z == 0.0)
      return 2.0; // undamped velocity-Verlet
    // Stable below, unstable above: bisection between 0 (stable) and 2
    // (unstable for any z > 0), to 1e-12.
    double stable = 0.0, unstable = 2.0;
    while (unstable - stable > 1e-12)
      {
        const double h = 0.5 * (stable + unstable);
        (amplification_radius(h, z) <= 1.0 + 1e-12 ? stable : unstable) = h;
      }
    return stable;
  }

  double critical_time_step(const System &s, const ContactParameters &c)
  {
    return stable_step_frequency_product(c.damping_ratio) /
           std::sqrt(highest_frequency_squared_bound(s, c));
  }
} // namespace swellcheck::dem

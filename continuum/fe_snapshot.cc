// Evaluation of FE snapshots (plain C++: readers need no deal.II).
#include "continuum/radial_fe_solver.h"

#include <algorithm>
#include <stdexcept>

namespace swellcheck::continuum
{
  namespace
  {
    /// Lagrange interpolation through the points (x[k], y[k]), k in [first, first + n).
    double lagrange(const std::vector<double> &x, const std::vector<double> &y,
                    const std::size_t first, const std::size_t n, const double at)
    {
      double sum = 0.0;
      for (std::size_t k = first; k < first + n; ++k)
        {
          double basis = 1.0;
          for (std::size_t m = first; m < first + n; ++m)
            if (m != k)
              basis *= (at - x[m]) / (x[k] - x[m]);
          sum += basis * y[k];
        }
      return sum;
    }
  } // namespace

  StressPoint FESnapshot::stress_at_r_over_R(const double r_over_R) const
  {
    const std::size_t n       = points_per_cell;
    const std::size_t n_cells = X.size() / n;
    if (n_cells == 0 || vertex_X.size() != n_cells + 1)
      throw std::logic_error("empty FE snapshot");
    const double target = std::min(std::max(r_over_R, 0.0), 1.0) * R;
    // Cells are numbered from the centre outwards. Find the cell by the
    // current radius at its material ends (interpolated: r(X) has the
    // degree of the element, and n = degree + 1 points reproduce it).
    for (std::size_t c = 0; c < n_cells; ++c)
      {
        const std::size_t first  = c * n;
        const double      X_low  = vertex_X[c];
        const double      X_high = vertex_X[c + 1];
        const double r_high = lagrange(X, r, first, n, X_high);
        if (target > r_high && c + 1 < n_cells)
          continue;
        double low = X_low, high = X_high;
        for (int iteration = 0; iteration < 200 && high - low > 4e-16 * vertex_X.back(); ++iteration)
          {
            const double middle = 0.5 * (low + high);
            (lagrange(X, r, first, n, middle) < target ? low : high) = middle;
          }
        const double X_point = 0.5 * (low + high);
        return {lagrange(X, sigma_rr, first, n, X_point), lagrange(X, sigma_tt, first, n, X_point)};
      }
    throw std::logic_error("FE snapshot: r/R not located");
  }
} // namespace swellcheck::continuum

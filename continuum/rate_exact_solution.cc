#include "continuum/rate_exact_solution.h"

#include "continuum/plane_moduli.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace swellcheck::continuum
{
  // ---------------------------------------------------------------- first order

  StressPoint first_order_stress(const Parameters &parameters, const double t,
                                 const double r_over_R)
  {
    const double amplitude =
      plane_moduli(parameters).modulus * parameters.swelling_rate * t / 3.0;
    return {amplitude * (r_over_R - 1.0), amplitude * (2.0 * r_over_R - 1.0)};
  }

  double first_order_radius(const Parameters &parameters, const double t)
  {
    return parameters.initial_radius * (1.0 + 2.0 * parameters.swelling_rate * t / 3.0);
  }

  double first_order_displacement(const Parameters &parameters, const double t,
                                  const double X)
  {
    const double nu = plane_moduli(parameters).poisson;
    const double R0 = parameters.initial_radius;
    return parameters.swelling_rate * t / (3.0 * R0) * X *
           ((1.0 + nu) * X + (1.0 - nu) * R0);
  }

  // ------------------------------------------------------ Chebyshev machinery

  namespace
  {
    /// Barycentric weights of the Chebyshev-Lobatto nodes (any common factor).
    double chebyshev_weight(const std::size_t j, const std::size_t n_intervals)
    {
      const double sign = (j % 2 == 0) ? 1.0 : -1.0;
      return (j == 0 || j == n_intervals) ? 0.5 * sign : sign;
    }

    double barycentric(const std::vector<double> &nodes,
                       const std::vector<double> &values, const double x)
    {
      const std::size_t n = nodes.size() - 1;
      double numerator = 0.0, denominator = 0.0;
      for (std::size_t j = 0; j <= n; ++j)
        {
          const double difference = x - nodes[j];
          if (difference == 0.0)
            return values[j];
          const double weight = chebyshev_weight(j, n) / difference;
          numerator += weight * values[j];
          denominator += weight;
        }
      return numerator / denominator;
    }

    /// Collocation discretisation of the rate problem in the scaled
    /// variables of rate_exact.md: X, r in units of R0, stresses in units of
    /// the plane stiffness C.
    class ChebyshevRateProblem
    {
    public:
      ChebyshevRateProblem(const unsigned int n_intervals, const double alpha,
                           const double poisson, const double blowup_ratio)
        : n(n_intervals)
        , alpha(alpha)
        , poisson(poisson)
        , blowup_ratio(blowup_ratio)
        , nodes(n + 1)
        , D((n + 1) * (n + 1), 0.0)
        , D2((n + 1) * (n + 1), 0.0)
        , matrix(gsl_matrix_alloc(n + 1, n + 1))
        , rhs(gsl_vector_alloc(n + 1))
        , velocity(gsl_vector_alloc(n + 1))
        , permutation(gsl_permutation_alloc(n + 1))
      {
        const double pi = std::acos(-1.0);
        for (std::size_t j = 0; j <= n; ++j)
          nodes[j] = 0.5 * (1.0 - std::cos(pi * double(j) / double(n)));
        // D_ij = (w_j / w_i) / (x_i - x_j), D_ii = -sum of the row.
        for (std::size_t i = 0; i <= n; ++i)
          {
            double diagonal = 0.0;
            for (std::size_t j = 0; j <= n; ++j)
              if (i != j)
                {
                  const double entry = chebyshev_weight(j, n) / chebyshev_weight(i, n) /
                                       (nodes[i] - nodes[j]);
                  D[i * (n + 1) + j] = entry;
                  diagonal -= entry;
                }
            D[i * (n + 1) + i] = diagonal;
          }
        for (std::size_t i = 0; i <= n; ++i)
          for (std::size_t j = 0; j <= n; ++j)
            {
              double sum = 0.0;
              for (std::size_t k = 0; k <= n; ++k)
                sum += D[i * (n + 1) + k] * D[k * (n + 1) + j];
              D2[i * (n + 1) + j] = sum;
            }
      }

      ~ChebyshevRateProblem()
      {
        gsl_matrix_free(matrix);
        gsl_vector_free(rhs);
        gsl_vector_free(velocity);
        gsl_permutation_free(permutation);
      }

      ChebyshevRateProblem(const ChebyshevRateProblem &) = delete;
      ChebyshevRateProblem &operator=(const ChebyshevRateProblem &) = delete;

      std::size_t size() const { return 3 * (n + 1); }

      /// State y = [sigma_rr(X_j), sigma_tt(X_j), r(X_j)], j = 0..n.
      void initial_state(double *y) const
      {
        for (std::size_t j = 0; j <= n; ++j)
          {
            y[j]             = 0.0;
            y[n + 1 + j]     = 0.0;
            y[2 * (n + 1) + j] = nodes[j];
          }
      }

      /// Solves the rate-equilibrium BVP for v and returns dy/dt.
      int rates(const double t, const double *y, double *dydt)
      {
        ++rhs_evaluations;
        const double *srr = y, *stt = y + n + 1, *r = y + 2 * (n + 1);
        if (r[n] > blowup_ratio)
          return fail(t, "the sample radius exceeds the blow-up guard (R > " +
                           std::to_string(blowup_ratio) + " R0): R(t) blows up at a finite time");
        std::vector<double> r_X(n + 1), r_XX(n + 1), srr_X(n + 1);
        apply(D, r, r_X);
        apply(D2, r, r_XX);
        apply(D, srr, srr_X);
        for (std::size_t i = 0; i <= n; ++i)
          if (!(r_X[i] > 0.0))
            return fail(t, "the material map r(X) folded over (dr/dX <= 0)");

        // Row 0: v(0) = 0 (u(0) = 0). Rows 1..n-1: (r P)_r = Q written as
        //   -(r v_rr + v_r - v/r) + (1+nu) alpha r + s_rr,r v + (s_rr - s_tt) v_r = 0.
        // Row n: P(R) = 0, i.e. -(v_r + nu v/r) + s_rr v/r = -(1+nu) alpha r.
        gsl_matrix_set_zero(matrix);
        gsl_matrix_set(matrix, 0, 0, 1.0);
        gsl_vector_set(rhs, 0, 0.0);
        for (std::size_t i = 1; i <= n; ++i)
          {
            const double inv_rX = 1.0 / r_X[i];
            for (std::size_t j = 0; j <= n; ++j)
              {
                const double d1   = D[i * (n + 1) + j] * inv_rX; // d/dr
                const double d2   = (D2[i * (n + 1) + j] - D[i * (n + 1) + j] * r_XX[i] * inv_rX) *
                                  inv_rX * inv_rX;                // d2/dr2
                const double mass = (i == j) ? 1.0 : 0.0;
                double       entry;
                if (i < n)
                  entry = -(r[i] * d2 + d1 - mass / r[i]) + srr_X[i] * inv_rX * mass +
                          (srr[i] - stt[i]) * d1;
                else
                  entry = -(d1 + poisson * mass / r[i]) + srr[i] * mass / r[i];
                gsl_matrix_set(matrix, i, j, entry);
              }
            gsl_vector_set(rhs, i, -(1.0 + poisson) * alpha * r[i]);
          }
        int sign = 0;
        gsl_linalg_LU_decomp(matrix, permutation, &sign);
        double largest_pivot = 0.0, smallest_pivot = HUGE_VAL;
        for (std::size_t i = 0; i <= n; ++i)
          {
            const double pivot = std::abs(gsl_matrix_get(matrix, i, i));
            largest_pivot      = std::max(largest_pivot, pivot);
            smallest_pivot     = std::min(smallest_pivot, pivot);
          }
        if (!(smallest_pivot > 1e-13 * largest_pivot))
          return fail(t, "the rate-equilibrium operator became singular (loss of "
                         "ellipticity: stresses comparable to the stiffness)");
        gsl_linalg_LU_solve(matrix, permutation, rhs, velocity);
        ++linear_solves;

        std::vector<double> v(n + 1), v_X(n + 1);
        for (std::size_t j = 0; j <= n; ++j)
          v[j] = gsl_vector_get(velocity, j);
        apply(D, v.data(), v_X);
        for (std::size_t j = 0; j <= n; ++j)
          {
            const double v_r        = v_X[j] / r_X[j];
            const double v_over_r   = (j == 0) ? v_r : v[j] / r[j]; // v(0) = 0
            const double metric     = (1.0 + poisson) * alpha * r[j];
            dydt[j]                 = -(v_r + poisson * v_over_r) + metric;
            dydt[n + 1 + j]         = -(v_over_r + poisson * v_r) + metric;
            dydt[2 * (n + 1) + j]   = v[j];
          }
        return GSL_SUCCESS;
      }

      const std::vector<double> &material_nodes() const { return nodes; }

      long        rhs_evaluations = 0;
      long        linear_solves   = 0;
      std::string failure;

    private:
      int fail(const double t, const std::string &why)
      {
        std::ostringstream message;
        message.precision(10);
        message << "rate-exact reference stopped at t = " << t << " (alpha t = " << alpha * t
                << "): " << why;
        failure = message.str();
        return GSL_EBADFUNC;
      }

      void apply(const std::vector<double> &M, const double *x, std::vector<double> &out) const
      {
        for (std::size_t i = 0; i <= n; ++i)
          {
            double sum = 0.0;
            for (std::size_t j = 0; j <= n; ++j)
              sum += M[i * (n + 1) + j] * x[j];
            out[i] = sum;
          }
      }

      const std::size_t   n;
      const double        alpha, poisson, blowup_ratio;
      std::vector<double> nodes, D, D2;
      gsl_matrix         *matrix;
      gsl_vector         *rhs, *velocity;
      gsl_permutation    *permutation;
    };

    int gsl_rates(double t, const double y[], double dydt[], void *problem)
    {
      return static_cast<ChebyshevRateProblem *>(problem)->rates(t, y, dydt);
    }

    /// Restores GSL's error handler on scope exit.
    struct GslErrorHandlerOff
    {
      GslErrorHandlerOff() : previous(gsl_set_error_handler_off()) {}
      ~GslErrorHandlerOff() { gsl_set_error_handler(previous); }
      gsl_error_handler_t *previous;
    };
  } // namespace

  // ------------------------------------------------------------- snapshots

  StressPoint RateExactSnapshot::stress_at_material(const double X_point) const
  {
    return {barycentric(X, sigma_rr, X_point), barycentric(X, sigma_tt, X_point)};
  }

  double RateExactSnapshot::position_at_material(const double X_point) const
  {
    return barycentric(X, r, X_point);
  }

  double RateExactSnapshot::material_at_r_over_R(const double r_over_R) const
  {
    // r(X) is increasing (checked during the integration): bisection to
    // round-off is cheap and cannot fail.
    const double target = r_over_R * R;
    double       low = X.front(), high = X.back();
    if (r_over_R <= 0.0)
      return low;
    if (r_over_R >= 1.0)
      return high;
    for (int iteration = 0; iteration < 200 && high - low > 4e-16 * X.back(); ++iteration)
      {
        const double middle = 0.5 * (low + high);
        (position_at_material(middle) < target ? low : high) = middle;
      }
    return 0.5 * (low + high);
  }

  StressPoint RateExactSnapshot::stress_at_r_over_R(const double r_over_R) const
  {
    return stress_at_material(material_at_r_over_R(r_over_R));
  }

  // ------------------------------------------------------------- integration

  RateExactSolution solve_rate_exact(const Parameters          &parameters,
                                     const std::vector<double> &times,
                                     const double reference_relative_tolerance)
  {
    validate(parameters);
    const auto   start   = std::chrono::steady_clock::now();
    const auto   moduli  = plane_moduli(parameters);
    const double R0      = parameters.initial_radius;
    const double alpha   = parameters.swelling_rate;
    const auto   n       = parameters.collocation_points;
    if (n < 4)
      throw std::invalid_argument("rate-exact: collocation points must be at least 4");
    for (std::size_t k = 0; k < times.size(); ++k)
      if (!(times[k] > (k == 0 ? 0.0 : times[k - 1])))
        throw std::invalid_argument("rate-exact: output times must be positive and increasing");

    ChebyshevRateProblem problem(n, alpha, moduli.poisson, parameters.blowup_radius_ratio);
    std::vector<double>  y(problem.size());
    problem.initial_state(y.data());

    GslErrorHandlerOff handler_off;
    gsl_odeiv2_system  system{gsl_rates, nullptr, problem.size(), &problem};
    // Tolerances on the scaled state: stresses / C are of order
    // |alpha| t_end / 3, positions / R0 of order 1. The absolute tolerance is
    // set against the stress scale, so that both are controlled to
    // reference_relative_tolerance.
    const double t_end        = times.empty() ? 1.0 : times.back();
    const double stress_scale = std::abs(alpha) * t_end / 3.0;
    const double first_step   = 1e-3 * (times.empty() ? 1.0 : times.front());
    gsl_odeiv2_driver *driver = gsl_odeiv2_driver_alloc_y_new(
      &system, gsl_odeiv2_step_rk8pd, first_step,
      reference_relative_tolerance * std::max(stress_scale, 1e-300), reference_relative_tolerance);
    gsl_odeiv2_driver_set_nmax(driver, parameters.max_steps);
    // A step 1e-12 of the time scale 1/|alpha| means the solution is singular.
    gsl_odeiv2_driver_set_hmin(driver, 1e-12 / std::max(std::abs(alpha), 1e-300));

    RateExactSolution solution;
    double            t = 0.0;
    for (const double target : times)
      {
        const int status = gsl_odeiv2_driver_apply(driver, &t, target, y.data());
        if (status != GSL_SUCCESS)
          {
            std::ostringstream message;
            message.precision(10);
            if (!problem.failure.empty())
              message << problem.failure;
            else
              message << "rate-exact reference stopped at t = " << t << " (alpha t = "
                      << alpha * t << ") before reaching t = " << target << ": "
                      << (status == GSL_EMAXITER
                            ? "more than the allowed " + std::to_string(parameters.max_steps) +
                                " steps per output interval (Continuum/max steps)"
                            : std::string("the step size collapsed"))
                      << " (GSL status " << status << ", " << gsl_strerror(status) << ")";
            if (alpha > 0.0)
              message << "; the paper's R(t) blows up at t* = 3/(2 alpha) = "
                      << paper_blowup_time(parameters);
            gsl_odeiv2_driver_free(driver);
            throw std::runtime_error(message.str());
          }
        RateExactSnapshot snapshot;
        snapshot.t = target;
        for (std::size_t j = 0; j <= n; ++j)
          {
            snapshot.X.push_back(R0 * problem.material_nodes()[j]);
            snapshot.sigma_rr.push_back(moduli.stiffness * y[j]);
            snapshot.sigma_tt.push_back(moduli.stiffness * y[n + 1 + j]);
            snapshot.r.push_back(R0 * y[2 * (n + 1) + j]);
          }
        snapshot.R = snapshot.r.back();
        solution.snapshots.push_back(std::move(snapshot));
      }
    solution.statistics.model              = rate_exact_model_name;
    solution.statistics.setting            = "Chebyshev collocation, " + std::to_string(n) +
                                  " intervals, GSL rk8pd";
    solution.statistics.relative_tolerance = reference_relative_tolerance;
    solution.statistics.degree             = n;
    solution.statistics.steps              = static_cast<long>(driver->n);
    solution.statistics.rhs_evaluations    = problem.rhs_evaluations;
    solution.statistics.linear_solves      = problem.linear_solves;
    solution.statistics.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    gsl_odeiv2_driver_free(driver);
    return solution;
  }
} // namespace swellcheck::continuum

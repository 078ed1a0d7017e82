#include "continuum/solve_all.h"

#include "continuum/paper_solution.h"
#include "continuum/plane_moduli.h"
#include "continuum/radial_fe_solver.h"
#include "continuum/rate_exact_solution.h"
#include "continuum/reference_errors.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace swellcheck::continuum
{
  std::vector<double> output_times(const Parameters &parameters)
  {
    std::vector<double> times;
    for (unsigned int k = 1; k <= parameters.output_times; ++k)
      times.push_back(parameters.end_time * double(k) / double(parameters.output_times));
    return times;
  }

  namespace
  {
    std::string format(const double value)
    {
      std::ostringstream stream;
      stream.precision(4);
      stream << value;
      return stream.str();
    }

    /// Zero of sigma_tt(r/R) of the rate-exact solution (one sign change).
    double hoop_zero_crossing(const RateExactSnapshot &snapshot)
    {
      double low = 0.0, high = 1.0;
      const double sign_low = snapshot.stress_at_r_over_R(low).sigma_tt;
      for (int iteration = 0; iteration < 60; ++iteration)
        {
          const double middle = 0.5 * (low + high);
          (snapshot.stress_at_r_over_R(middle).sigma_tt * sign_low > 0.0 ? low : high) = middle;
        }
      return 0.5 * (low + high);
    }

    void add_fe_statistics(Results &results, const FESolution &fe,
                           const RateExactSolution &reference)
    {
      auto       statistics = fe.statistics;
      const auto errors     = compare_to_reference(fe.snapshots.back(), reference.snapshots.back());
      statistics.sigma_rr_relative_error = errors.sigma_rr_max_relative;
      statistics.radius_relative_error   = errors.radius_relative;
      results.statistics.push_back(statistics);
    }
  } // namespace

  Results solve_all(const Parameters &parameters)
  {
    validate(parameters);
    const double alpha = parameters.swelling_rate;
    if (alpha > 0.0 && parameters.end_time >= paper_blowup_time(parameters))
      throw std::runtime_error(
        "continuum: end time " + format(parameters.end_time) +
        " is at or past the finite-time blow-up of the swelling sample, t* = 3/(2 alpha) = " +
        format(paper_blowup_time(parameters)) + " (paper's R(t) = R0/(1 - 2 alpha t/3) is infinite there)");

    const auto times     = output_times(parameters);
    const auto reference = solve_rate_exact(parameters, times);
    const auto fe        = solve_radial_fe(parameters, times);

    Results results;
    // ---- radius and profiles
    for (const auto *model : {&paper_model_name, &rate_exact_model_name, &fe_model_name})
      results.radius.push_back({*model, 0.0, parameters.initial_radius});
    for (std::size_t k = 0; k < times.size(); ++k)
      {
        const double t = times[k];
        results.radius.push_back({paper_model_name, t, paper_radius(parameters, t)});
        results.radius.push_back({rate_exact_model_name, t, reference.snapshots[k].R});
        results.radius.push_back({fe_model_name, t, fe.snapshots[k].R});
        for (unsigned int j = 0; j < parameters.profile_points; ++j)
          {
            const double rho   = double(j) / double(parameters.profile_points - 1);
            const auto   paper = paper_stress(parameters, t, rho);
            const auto   exact = reference.snapshots[k].stress_at_r_over_R(rho);
            const auto   fe_at = fe.snapshots[k].stress_at_r_over_R(rho);
            results.profiles.push_back({paper_model_name, t, rho, paper.sigma_rr, paper.sigma_tt});
            results.profiles.push_back({rate_exact_model_name, t, rho, exact.sigma_rr, exact.sigma_tt});
            results.profiles.push_back({fe_model_name, t, rho, fe_at.sigma_rr, fe_at.sigma_tt});
          }
      }

    // ---- findings: where the paper's Eq. 8 and its own rate equations part
    const bool   strain      = parameters.plane == PlaneModel::plane_strain;
    const double nu          = parameters.poisson_ratio;
    const double first_ratio = strain ? 2.0 * (1.0 - nu * nu) : 2.0;
    results.findings.push_back(
      {"stress amplitude ratio paper / rate-exact, first order", first_ratio,
       std::string("Eq. 8's amplitude E (1 - R0/R) = (2/3) E alpha t is, at first order in alpha t, ") +
         (strain ? "2 (1 - nu^2)" : "2") +
         " times that of the solution of the stated rate equations, (1/3) E' alpha t with E' = " +
         (strain ? "E / (1 - nu^2) (plane strain)" : "E (plane stress)") +
         ": the shapes (r/R - 1) and (2 r/R - 1) agree, the amplitude does not"});
    for (std::size_t k = 0; k < times.size(); ++k)
      {
        const double t        = times[k];
        const auto  &snapshot = reference.snapshots[k];
        const std::string at  = " at alpha t = " + format(alpha * t);
        results.findings.push_back(
          {"stress amplitude ratio paper / rate-exact" + at,
           paper_stress(parameters, t, 0.0).sigma_rr / snapshot.stress_at_r_over_R(0.0).sigma_rr,
           "sigma_rr at the centre, Eq. 8 over the rate-exact solution; tends to the first-order "
           "ratio as alpha t -> 0 and drifts at finite alpha t (convective terms, current r in the "
           "metric change)"});
        results.findings.push_back(
          {"radius relative difference (paper - rate-exact) / rate-exact" + at,
           (paper_radius(parameters, t) - snapshot.R) / snapshot.R,
           "Eq. 8's R(t) is exact at first order in alpha t; the difference is of second order "
           "(elastic area change of the stressed disk, nu-dependent)"});
        results.findings.push_back(
          {"rate-exact centre stress over its first-order closed form" + at,
           snapshot.stress_at_r_over_R(0.0).sigma_rr / first_order_stress(parameters, t, 0.0).sigma_rr,
           "finite-alpha t correction of the solution of the rate equations"});
      }
    const auto &last = reference.snapshots.back();
    results.findings.push_back(
      {"rate-exact hoop stress zero crossing r/R at end time", hoop_zero_crossing(last),
       "sigma_tt changes sign at r/R = 1/2 in Eq. 8 and at first order; at finite alpha t it moves"});
    {
      const auto   centre  = last.stress_at_r_over_R(0.0);
      const auto   edge    = last.stress_at_r_over_R(1.0);
      const double tensile = alpha >= 0.0 ? -centre.sigma_rr : -edge.sigma_tt;
      results.findings.push_back(
        {"largest tensile stress ratio paper (2/3) E |alpha| t / rate-exact at end time",
         paper_max_tensile_stress(parameters, parameters.end_time) / tensile,
         std::string("largest tension at the ") + (alpha >= 0.0 ? "centre (swelling)" : "edge, hoop (shrinkage)")});
    }
    const auto fe_errors = compare_to_reference(fe.snapshots.back(), last);
    results.findings.push_back(
      {"fe sigma_rr max relative error against rate-exact at end time", fe_errors.sigma_rr_max_relative,
       "deal.II radial FE (" + fe.statistics.setting + ") against the Chebyshev reference"});
    results.findings.push_back(
      {"fe radius relative error against rate-exact at end time", fe_errors.radius_relative,
       "the FE confirms the rate-exact solution, not Eq. 8, where they part"});

    // ---- cost of the integrator settings
    results.statistics.push_back(reference.statistics);
    add_fe_statistics(results, fe, reference);
    if (parameters.cost_study)
      for (const auto integrator : {TimeIntegrator::arkode_explicit, TimeIntegrator::arkode_implicit,
                                      TimeIntegrator::ida})
        for (const double tolerance : {1e-4, 1e-6, 1e-8})
          {
            Parameters setting         = parameters;
            setting.integrator         = integrator;
            setting.relative_tolerance = tolerance;
            setting.fixed_step_size    = 0.0;
            setting.integrator_order   = 0;
            add_fe_statistics(results, solve_radial_fe(setting, times), reference);
          }
    return results;
  }
} // namespace swellcheck::continuum

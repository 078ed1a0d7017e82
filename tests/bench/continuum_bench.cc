// Work-precision of the `fe` model (not a test): wall time, RHS evaluations
// and the relative sigma_rr (max over quadrature points) and R errors at the
// end time against the rate-exact reference, for ARKode explicit / implicit
// at several tolerances and meshes. The paper's scale: alpha = 1e-5, end
// time 200 (alpha t = 0.002); and alpha t = 0.5. Target: relative error
// 1e-8 in sigma_rr in under 1 s on one core.
#include "continuum/radial_fe_solver.h"
#include "continuum/rate_exact_solution.h"
#include "continuum/reference_errors.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

namespace
{
  using namespace swellcheck::continuum;

  Parameters at_alpha_t(const double alpha_t)
  {
    Parameters p;
    p.end_time = alpha_t / p.swelling_rate;
    return p;
  }

  const RateExactSnapshot &reference(const double alpha_t)
  {
    static std::map<double, RateExactSnapshot> cache;
    if (cache.count(alpha_t) == 0)
      {
        const Parameters p = at_alpha_t(alpha_t);
        cache[alpha_t]     = solve_rate_exact(p, {p.end_time}).snapshots.back();
      }
    return cache.at(alpha_t);
  }

  // Arguments: integrator (0 ARKode explicit, 1 ARKode implicit, 2 IDA), -log10(rtol), degree,
  // refinements, 1000 alpha t.
  void fe_work_precision(benchmark::State &state)
  {
    const double alpha_t = 1e-3 * double(state.range(4));
    Parameters   p       = at_alpha_t(alpha_t);
    p.integrator = state.range(0) == 0   ? TimeIntegrator::arkode_explicit :
                   state.range(0) == 1   ? TimeIntegrator::arkode_implicit :
                                           TimeIntegrator::ida;
    p.relative_tolerance = std::pow(10.0, -double(state.range(1)));
    p.element_degree     = static_cast<unsigned int>(state.range(2));
    p.refinements        = static_cast<unsigned int>(state.range(3));
    const auto &exact    = reference(alpha_t);
    FESolution  solution;
    for (auto _ : state)
      {
        solution = solve_radial_fe(p, {p.end_time});
        benchmark::DoNotOptimize(solution.snapshots.back().R);
      }
    const auto errors = compare_to_reference(solution.snapshots.back(), exact);
    state.counters["sigma_rr_err"] = errors.sigma_rr_max_relative;
    state.counters["R_err"]        = errors.radius_relative;
    state.counters["steps"]        = double(solution.statistics.steps);
    state.counters["rhs"]          = double(solution.statistics.rhs_evaluations);
    state.counters["solves"]       = double(solution.statistics.linear_solves);
    state.counters["cells"]        = double(solution.statistics.cells);
    state.SetLabel(solution.statistics.setting);
  }

  void work_precision_arguments(benchmark::internal::Benchmark *benchmark)
  {
    for (const int integrator : {0, 1, 2})
      for (const int digits : {6, 8, 10})
        {
          // The paper's scale, alpha t = 0.002 (end time 200).
          for (const int refinements : {2, 3, 4})
            benchmark->Args({integrator, digits, 3, refinements, 2}); // P3 on 4, 8, 16 cells
          benchmark->Args({integrator, digits, 2, 6, 2});               // P2 on 64 cells
        }
    // Large strain, alpha t = 0.5, where the time error matters (read R_err:
    // R is superconvergent in space, ~1e-15 with P3 on 32 cells).
    for (const int integrator : {0, 1, 2})
      for (const int digits : {4, 6, 8, 10})
        benchmark->Args({integrator, digits, 3, 5, 500});
  }
} // namespace

BENCHMARK(fe_work_precision)->Apply(work_precision_arguments)->Unit(benchmark::kMillisecond);

// Entry point of `swellcheck continuum SCENE --out DIR`: the three models
// (paper, rate-exact, fe), the findings where they disagree, and the cost
// of every integrator setting run. No file I/O here: the pipeline
// writes continuum/profiles.csv and continuum/radius.csv from Results.
#pragma once

#include "continuum/parameters.h"
#include "continuum/results.h"

#include <vector>

namespace swellcheck::continuum
{
  /// t_k = k end_time / output_times, k = 1..output_times.
  std::vector<double> output_times(const Parameters &parameters);

  /// Profiles at output_times() and profile_points values of r/R in [0, 1],
  /// radius rows at t = 0 and output_times(), for models paper, rate-exact
  /// and fe; findings; statistics of the rate-exact reference, the fe run
  /// with the given parameters and (cost_study) a sweep of ARKode explicit,
  /// ARKode implicit and IDA at relative tolerances 1e-4, 1e-6, 1e-8.
  /// Throws std::invalid_argument for bad parameters and std::runtime_error
  /// (naming the time and the reason) for swelling past the blow-up of R(t)
  /// or a failed integration.
  Results solve_all(const Parameters &parameters);
} // namespace swellcheck::continuum

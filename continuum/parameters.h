// Plain parameter struct of the continuum model. Its defaults are the scene
// defaults (pipeline/scene_schema.cc declares the keys with them).
#pragma once

#include <string>

namespace swellcheck::continuum
{
  /// Which two-dimensional idealisation of the disk.
  enum class PlaneModel
  {
    plane_stress,
    plane_strain
  };

  /// SUNDIALS time integrator of the finite-element solve.
  enum class TimeIntegrator
  {
    arkode_explicit,
    arkode_implicit,
    ida
  };

  std::string    to_string(PlaneModel model);
  PlaneModel     plane_model_from_string(const std::string &name);
  std::string    to_string(TimeIntegrator integrator);
  TimeIntegrator time_integrator_from_string(const std::string &name);

  struct Parameters
  {
    double         youngs_modulus     = 1.0;  ///< E (effective, 2D)
    double         poisson_ratio      = 0.3;  ///< nu
    double         swelling_rate      = 2e-6; ///< alpha (Loading/swelling rate)
    double         initial_radius     = 19.6; ///< R0
    double         end_time           = 1500.0;
    unsigned int   output_times       = 5;    ///< profile times in (0, end time]
    PlaneModel     plane              = PlaneModel::plane_stress;
    unsigned int   element_degree     = 3;
    unsigned int   refinements        = 3;    ///< global refinements of the radial mesh
    TimeIntegrator integrator         = TimeIntegrator::arkode_implicit;
    double         relative_tolerance = 1e-10;
    double         absolute_tolerance = 1e-14; ///< in units of E (stresses) and R0 (positions)

    // Added for issue 5 (the lead maps these to scene keys).
    unsigned int   integrator_order   = 0;    ///< ARKode table order; 0 = 5 (deal.II's default); not used by IDA
    double         fixed_step_size    = 0.0;  ///< > 0: fixed ARKode steps (no error control); not with IDA
    double         minimum_step_size  = 0.0;  ///< ARKode and IDA refuse steps below this; 0 = none
    unsigned int   max_steps          = 100000; ///< ARKode steps per output interval (IDA: SUNDIALS' 500)
    double         blowup_radius_ratio = 100.0; ///< stop (exception) once R > this * R0
    unsigned int   collocation_points = 20;   ///< Chebyshev intervals of the rate-exact reference
    unsigned int   profile_points     = 21;   ///< r/R samples per profile, 0 and 1 included
    bool           cost_study         = true; ///< solve_all also runs an integrator sweep
  };

  /// Throws std::invalid_argument naming the first field that is out of
  /// range (inadmissible_moduli, R0 > 0, end time > 0, finite alpha, ...).
  void validate(const Parameters &parameters);

  /// Why E and nu are not an admissible elastic material for `plane`, or ""
  /// if they are: E > 0, and -1 < nu < 1 in plane stress (the 2D, areal
  /// moduli of a disk network reach nu near 1 when the tangential springs
  /// are soft), -1 < nu < 1/2 in plane strain.
  std::string inadmissible_moduli(double youngs_modulus, double poisson_ratio, PlaneModel plane);
} // namespace swellcheck::continuum

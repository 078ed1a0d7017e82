#include "continuum/parameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace swellcheck::continuum
{
  std::string to_string(const PlaneModel model)
  {
    switch (model)
      {
        case PlaneModel::plane_stress:
          return "plane stress";
        case PlaneModel::plane_strain:
          return "plane strain";
      }
    throw std::logic_error("unhandled PlaneModel");
  }

  PlaneModel plane_model_from_string(const std::string &name)
  {
    for (const auto model : {PlaneModel::plane_stress, PlaneModel::plane_strain})
      if (to_string(model) == name)
        return model;
    throw std::invalid_argument("unknown plane model '" + name +
                                "': expected plane stress or plane strain");
  }

  std::string to_string(const TimeIntegrator integrator)
  {
    switch (integrator)
      {
        case TimeIntegrator::arkode_explicit:
          return "arkode explicit";
        case TimeIntegrator::arkode_implicit:
          return "arkode implicit";
        case TimeIntegrator::ida:
          return "ida";
      }
    throw std::logic_error("unhandled TimeIntegrator");
  }

  TimeIntegrator time_integrator_from_string(const std::string &name)
  {
    for (const auto integrator : {TimeIntegrator::arkode_explicit,
                                  TimeIntegrator::arkode_implicit,
                                  TimeIntegrator::ida})
      if (to_string(integrator) == name)
        return integrator;
    throw std::invalid_argument("unknown time integrator '" + name +
                                "': expected arkode explicit, arkode implicit or ida");
  }

  std::string inadmissible_moduli(const double E, const double nu, const PlaneModel plane)
  {
    if (!(std::isfinite(E) && E > 0.0))
      return "E must be a positive number (it is " + std::to_string(E) + ")";
    const double upper = plane == PlaneModel::plane_stress ? 1.0 : 0.5;
    if (!(std::isfinite(nu) && nu > -1.0 && nu < upper))
      return "Poisson ratio must lie in (-1, " + std::string(upper == 1.0 ? "1" : "0.5") + ") in " +
             to_string(plane) + " (it is " + std::to_string(nu) + ")";
    return "";
  }

  void validate(const Parameters &p)
  {
    const auto require = [](const bool ok, const std::string &what) {
      if (!ok)
        throw std::invalid_argument("continuum parameters: " + what);
    };
    const std::string moduli = inadmissible_moduli(p.youngs_modulus, p.poisson_ratio, p.plane);
    require(moduli.empty(), moduli);
    require(std::isfinite(p.swelling_rate), "swelling rate alpha must be a finite number");
    require(std::isfinite(p.initial_radius) && p.initial_radius > 0.0,
            "R0 must be a positive number");
    require(std::isfinite(p.end_time) && p.end_time > 0.0, "end time must be positive");
    require(p.output_times >= 1, "output times must be at least 1");
    require(p.element_degree >= 1 && p.element_degree <= 6, "element degree must be in 1..6");
    require(p.refinements <= 14, "refinements must be at most 14");
    require(std::isfinite(p.relative_tolerance) && p.relative_tolerance > 0.0,
            "relative tolerance must be positive");
    require(std::isfinite(p.absolute_tolerance) && p.absolute_tolerance > 0.0,
            "absolute tolerance must be positive");
    require(p.integrator_order <= 8, "integrator order must be in 0..8");
    require(std::isfinite(p.fixed_step_size) && p.fixed_step_size >= 0.0,
            "fixed step size must be >= 0");
    require(std::isfinite(p.minimum_step_size) && p.minimum_step_size >= 0.0,
            "minimum step size must be >= 0");
    require(p.max_steps >= 1, "max steps must be at least 1");
    if (p.fixed_step_size > 0.0)
      {
        // ARKode's step budget holds per output interval.
        const double steps = p.end_time / p.output_times / p.fixed_step_size;
        std::ostringstream why;
        why << "fixed step size " << p.fixed_step_size << " takes " << steps
            << " steps per output interval (end time / output times / fixed step size), more than "
               "max steps = "
            << p.max_steps;
        require(steps <= double(p.max_steps), why.str());
      }
    require(p.blowup_radius_ratio > 1.0, "blow-up radius ratio must exceed 1");
    require(p.collocation_points >= 4 && p.collocation_points <= 40,
            "collocation points must be in 4..40 (the cost grows like their sixth power)");
    require(p.profile_points >= 2, "profile points must be at least 2");
  }
} // namespace swellcheck::continuum

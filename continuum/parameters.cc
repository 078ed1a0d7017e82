#include "continuum/parameters.h"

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
} // namespace swellcheck::continuum

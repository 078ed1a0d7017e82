#include "continuum/parameters.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swellcheck::continuum
{
  TEST(ContinuumParameters, NamesRoundTrip)
  {
    for (const auto model : {PlaneModel::plane_stress, PlaneModel::plane_strain})
      EXPECT_EQ(plane_model_from_string(to_string(model)), model);
    for (const auto integrator : {TimeIntegrator::arkode_explicit,
                                  TimeIntegrator::arkode_implicit,
                                  TimeIntegrator::ida})
      EXPECT_EQ(time_integrator_from_string(to_string(integrator)), integrator);
    EXPECT_THROW(plane_model_from_string("axisymmetric"), std::invalid_argument);
    EXPECT_THROW(time_integrator_from_string("euler"), std::invalid_argument);
  }
} // namespace swellcheck::continuum

#include "continuum/parameters.h"

#include <gtest/gtest.h>

#include <cmath>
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
  TEST(ContinuumParameters, AdmissibleMaterialsDependOnThePlaneIdealisation)
  {
    // The 2D (areal) moduli of a disk network: nu up to 1 in plane stress
    // (a soft tangential spring gives 0.72 on 300 disks); plane strain, a
    // thick body, keeps nu below 1/2.
    EXPECT_EQ(inadmissible_moduli(0.24, 0.72, PlaneModel::plane_stress), "");
    EXPECT_NE(inadmissible_moduli(0.24, 0.72, PlaneModel::plane_strain), "");
    EXPECT_EQ(inadmissible_moduli(0.24, 0.49, PlaneModel::plane_strain), "");
    EXPECT_NE(inadmissible_moduli(0.24, 1.0, PlaneModel::plane_stress), "");
    EXPECT_NE(inadmissible_moduli(0.24, -1.0, PlaneModel::plane_stress), "");
    EXPECT_NE(inadmissible_moduli(0.0, 0.3, PlaneModel::plane_stress).find("E must be"), std::string::npos);
    EXPECT_NE(inadmissible_moduli(NAN, 0.3, PlaneModel::plane_stress), "");
    Parameters p;
    p.poisson_ratio = 0.72;
    EXPECT_NO_THROW(validate(p));
    p.plane = PlaneModel::plane_strain;
    EXPECT_THROW(validate(p), std::invalid_argument);
  }
} // namespace swellcheck::continuum

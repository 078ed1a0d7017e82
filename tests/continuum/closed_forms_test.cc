// Unit tests of the closed forms: the paper's Eq. 8 as published and the
// first-order solution of the rate equations, checked against the general
// thermoelastic-disk integrals evaluated by quadrature (an independent
// route to the same answer).
#include "continuum/paper_solution.h"
#include "continuum/plane_moduli.h"
#include "continuum/rate_exact_solution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swellcheck::continuum
{
  namespace
  {
    Parameters swelling(const double alpha_t)
    {
      Parameters parameters;
      parameters.end_time = alpha_t / parameters.swelling_rate;
      return parameters;
    }

    /// int_0^x f(s) ds by composite Simpson with 2000 panels (exact for the
    /// cubic integrands used here up to round-off).
    template <typename F>
    double simpson(const F &f, const double x)
    {
      const int    n = 2000;
      const double h = x / n;
      double       sum = f(0.0) + f(x);
      for (int i = 1; i < n; ++i)
        sum += (i % 2 ? 4.0 : 2.0) * f(i * h);
      return sum * h / 3.0;
    }
  } // namespace

  TEST(PaperSolution, EquationEightAsPublished)
  {
    const Parameters p = swelling(0.1);
    const double     t = p.end_time;
    const double     R = paper_radius(p, t);
    // R = R0 / (1 - 2 alpha t / 3); 1e-14: one division, round-off only.
    EXPECT_NEAR(R, p.initial_radius / (1.0 - 0.2 / 3.0), 1e-14 * R);
    const double amplitude = p.youngs_modulus * (1.0 - p.initial_radius / R);
    for (const double rho : {0.0, 0.25, 0.5, 0.9, 1.0})
      {
        const auto s = paper_stress(p, t, rho);
        EXPECT_DOUBLE_EQ(s.sigma_rr, amplitude * (rho - 1.0));
        EXPECT_DOUBLE_EQ(s.sigma_tt, amplitude * (2.0 * rho - 1.0));
      }
    // Traction free edge, hoop stress changing sign at r = R/2, and
    // sigma_max = E (1 - R0/R) = (2/3) E alpha t exactly with this R(t).
    EXPECT_EQ(paper_stress(p, t, 1.0).sigma_rr, 0.0);
    EXPECT_EQ(paper_stress(p, t, 0.5).sigma_tt, 0.0);
    EXPECT_NEAR(paper_max_tensile_stress(p, t), amplitude, 1e-14);
    EXPECT_NEAR(-paper_stress(p, t, 0.0).sigma_rr, paper_max_tensile_stress(p, t), 1e-14);
  }

  TEST(PaperSolution, BlowUpTimeAndShrinkage)
  {
    Parameters p;
    EXPECT_DOUBLE_EQ(paper_blowup_time(p), 1.5 / p.swelling_rate);
    EXPECT_THROW(paper_radius(p, paper_blowup_time(p)), std::domain_error);
    EXPECT_THROW(paper_radius(p, 2.0 * paper_blowup_time(p)), std::domain_error);
    p.swelling_rate = -1e-5;
    EXPECT_TRUE(std::isinf(paper_blowup_time(p)));
    EXPECT_LT(paper_radius(p, 1e6), p.initial_radius);
    // Shrinkage: largest tension is the hoop stress at the edge.
    EXPECT_LT(paper_stress(p, 1e4, 1.0).sigma_tt, 0.0);
    EXPECT_NEAR(-paper_stress(p, 1e4, 1.0).sigma_tt, paper_max_tensile_stress(p, 1e4), 1e-14);
  }

  TEST(FirstOrderSolution, MatchesThermoelasticDiskIntegrals)
  {
    // Linear disk of radius b with eigenstrain e(r) = k r (metric change
    // integrated to first order), tension positive (Timoshenko & Goodier):
    //   s_rr = E' (I(b)/b^2 - I(r)/r^2), s_tt = E' (I(b)/b^2 + I(r)/r^2 - e),
    //   u = (1 + nu') I(r)/r + (1 - nu') r I(b)/b^2,  I(r) = int_0^r e s ds.
    for (const auto plane : {PlaneModel::plane_stress, PlaneModel::plane_strain})
      for (const double nu : {0.0, 0.25, 0.45})
        {
          Parameters p = swelling(1e-3);
          p.plane         = plane;
          p.poisson_ratio = nu;
          const double t  = p.end_time;
          const double b  = p.initial_radius;
          const double k  = p.swelling_rate * t / b;
          const auto   moduli = plane_moduli(p);
          const auto   I = [&](const double r) { return simpson([&](double s) { return k * s * s; }, r); };
          for (const double rho : {0.1, 0.3, 0.5, 0.8, 1.0})
            {
              const double r       = rho * b;
              const double tension_rr = moduli.modulus * (I(b) / (b * b) - I(r) / (r * r));
              const double tension_tt = moduli.modulus * (I(b) / (b * b) + I(r) / (r * r) - k * r);
              const double u = (1.0 + moduli.poisson) * I(r) / r + (1.0 - moduli.poisson) * r * I(b) / (b * b);
              const auto   closed = first_order_stress(p, t, rho);
              // 1e-12 relative to the stress scale E' alpha t: Simpson is exact
              // for the quadratic integrand, so only round-off remains.
              const double scale = moduli.modulus * p.swelling_rate * t;
              EXPECT_NEAR(closed.sigma_rr, -tension_rr, 1e-12 * scale);
              EXPECT_NEAR(closed.sigma_tt, -tension_tt, 1e-12 * scale);
              EXPECT_NEAR(first_order_displacement(p, t, r), u, 1e-12 * k * b * b);
            }
          // The edge moves by (2/b) I(b), independent of nu: R = R0 (1 + 2 alpha t / 3).
          EXPECT_NEAR(first_order_radius(p, t), b + 2.0 * I(b) / b, 1e-12 * b);
          EXPECT_NEAR(first_order_radius(p, t), b + first_order_displacement(p, t, b), 1e-12 * b);
        }
  }

  TEST(FirstOrderSolution, HalfThePaperAmplitudeInPlaneStress)
  {
    // At first order E (1 - R0/R) = (2/3) E alpha t + O((alpha t)^2), twice
    // the amplitude (1/3) E alpha t of the solution of the rate equations.
    const Parameters p = swelling(1e-6);
    const double     t = p.end_time;
    for (const double rho : {0.0, 0.2, 0.7})
      // 1e-5 relative: the paper's amplitude is (2/3) alpha t / (1 - 2 alpha t/3),
      // off 2 by a relative 2/3 * 1e-6.
      EXPECT_NEAR(paper_stress(p, t, rho).sigma_rr / first_order_stress(p, t, rho).sigma_rr, 2.0, 1e-5);
  }

  TEST(PlaneModuli, PlaneStrainIsLambdaPlusTwoMu)
  {
    Parameters p;
    p.youngs_modulus = 3.0;
    p.poisson_ratio  = 0.3;
    p.plane          = PlaneModel::plane_strain;
    const auto   moduli = plane_moduli(p);
    const double lambda = 3.0 * 0.3 / (1.3 * 0.4), mu = 3.0 / (2.0 * 1.3);
    EXPECT_NEAR(moduli.stiffness, lambda + 2.0 * mu, 1e-14);
    EXPECT_NEAR(moduli.stiffness * moduli.poisson, lambda, 1e-14);
    p.plane = PlaneModel::plane_stress;
    EXPECT_NEAR(plane_moduli(p).stiffness, 3.0 / (1.0 - 0.09), 1e-14);
  }

  TEST(ContinuumParameters, ValidateNamesTheBadField)
  {
    Parameters p;
    EXPECT_NO_THROW(validate(p));
    p.youngs_modulus = -1.0;
    EXPECT_THROW(validate(p), std::invalid_argument);
    p = Parameters{};
    p.poisson_ratio = 1.0; // plane stress admits nu < 1 (the 2D moduli)
    EXPECT_THROW(validate(p), std::invalid_argument);
    p.poisson_ratio = 0.5;
    p.plane         = PlaneModel::plane_strain;
    EXPECT_THROW(validate(p), std::invalid_argument);
    p = Parameters{};
    p.swelling_rate = std::nan("");
    try
      {
        validate(p);
        FAIL() << "NaN alpha accepted";
      }
    catch (const std::invalid_argument &error)
      {
        EXPECT_NE(std::string(error.what()).find("alpha"), std::string::npos);
      }
  }
} // namespace swellcheck::continuum

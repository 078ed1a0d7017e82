#include "compare/modulus_fit.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_statistics_double.h>

#include <cmath>
#include <stdexcept>

namespace swellcheck::compare
{
  namespace
  {
    struct Slope
    {
      double slope = 0.0, variance = 0.0, sum_squares = 0.0;
    };

    // Least-squares slope through the origin, sigma = E g, with GSL.
    Slope fit_through_origin(const std::vector<double> &model, const std::vector<double> &data)
    {
      Slope result;
      gsl_fit_mul(model.data(), 1, data.data(), 1, model.size(), &result.slope, &result.variance,
                  &result.sum_squares);
      return result;
    }
  } // namespace

  ModulusFit fit_modulus(const std::vector<ProfilePoint> &points, const unsigned int sectors)
  {
    std::vector<std::vector<double>> model(sectors), data(sectors);
    std::vector<double>              all_model, all_data;
    for (const auto &p : points)
      {
        if (p.sector >= sectors)
          throw std::invalid_argument("fit_modulus: a point lies in sector " +
                                      std::to_string(p.sector) + " of " + std::to_string(sectors));
        for (const auto &[g, s] : {std::pair{p.model_rr, p.sigma_rr}, std::pair{p.model_tt, p.sigma_tt}})
          {
            model[p.sector].push_back(g);
            data[p.sector].push_back(s);
            all_model.push_back(g);
            all_data.push_back(s);
          }
      }

    ModulusFit fit;
    fit.points = points.size();
    for (unsigned int k = 0; k < sectors; ++k)
      if (model[k].size() >= 2)
        fit.sector_estimates.push_back(fit_through_origin(model[k], data[k]).slope);
    const std::size_t n = fit.sector_estimates.size();
    if (n < 2)
      throw std::invalid_argument("fit_modulus: fewer than two sectors hold data");

    const double *e = fit.sector_estimates.data();
    fit.E              = gsl_stats_mean(e, 1, n);
    fit.standard_error = gsl_stats_sd_m(e, 1, n, fit.E) / std::sqrt(static_cast<double>(n));
    const double t     = gsl_cdf_tdist_Pinv(0.975, static_cast<double>(n - 1));
    fit.ci95_low       = fit.E - t * fit.standard_error;
    fit.ci95_high      = fit.E + t * fit.standard_error;

    const Slope pooled = fit_through_origin(all_model, all_data);
    fit.pooled_E       = pooled.slope;
    const double t_naive =
      gsl_cdf_tdist_Pinv(0.975, static_cast<double>(std::max<std::size_t>(1, all_model.size() - 1)));
    fit.naive_ci95_low  = pooled.slope - t_naive * std::sqrt(pooled.variance);
    fit.naive_ci95_high = pooled.slope + t_naive * std::sqrt(pooled.variance);
    double signal = 0.0;
    for (const double g : all_model)
      signal += (pooled.slope * g) * (pooled.slope * g);
    fit.relative_rms_residual = signal > 0.0 ? std::sqrt(pooled.sum_squares / signal) : 0.0;
    return fit;
  }
} // namespace swellcheck::compare

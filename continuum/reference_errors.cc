#include "continuum/reference_errors.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swellcheck::continuum
{
  ReferenceErrors compare_to_reference(const FESnapshot &fe, const RateExactSnapshot &reference)
  {
    if (std::abs(fe.t - reference.t) > 1e-12 * std::max(1.0, std::abs(fe.t)))
      throw std::invalid_argument("compare_to_reference: snapshots at different times");
    double max_difference = 0.0, max_value = 0.0;
    double rr_difference = 0.0, rr_norm = 0.0, tt_difference = 0.0, tt_norm = 0.0;
    double u_difference = 0.0, u_norm = 0.0;
    for (std::size_t q = 0; q < fe.X.size(); ++q)
      {
        const auto   exact    = reference.stress_at_material(fe.X[q]);
        const double r_exact  = reference.position_at_material(fe.X[q]);
        const double weight   = fe.weight[q];
        max_difference = std::max(max_difference, std::abs(fe.sigma_rr[q] - exact.sigma_rr));
        max_value      = std::max(max_value, std::abs(exact.sigma_rr));
        rr_difference += std::pow(fe.sigma_rr[q] - exact.sigma_rr, 2) * weight;
        rr_norm += std::pow(exact.sigma_rr, 2) * weight;
        tt_difference += std::pow(fe.sigma_tt[q] - exact.sigma_tt, 2) * weight;
        tt_norm += std::pow(exact.sigma_tt, 2) * weight;
        u_difference += std::pow(fe.r[q] - r_exact, 2) * weight;
        u_norm += std::pow(r_exact - fe.X[q], 2) * weight;
      }
    return {max_difference / max_value, std::sqrt(rr_difference / rr_norm),
            std::sqrt(tt_difference / tt_norm), std::sqrt(u_difference / u_norm),
            std::abs(fe.R - reference.R) / reference.R};
  }
} // namespace swellcheck::continuum

// Plain results of the continuum module, read by the comparison and report
// layers. No deal.II here on purpose: compare/ and the layers above must be able to
// include this header without depending on deal.II (DESIGN.md section 2).
#pragma once

#include <string>
#include <vector>

namespace swellcheck::continuum
{
  /// Model names as they appear in continuum/profiles.csv and radius.csv.
  inline const std::string paper_model_name      = "paper";
  inline const std::string rate_exact_model_name = "rate-exact";
  inline const std::string fe_model_name         = "fe";

  /// One row of continuum/profiles.csv. Compression positive.
  struct ProfileRow
  {
    std::string model;
    double      t;
    double      r_over_R; ///< current radius over current sample radius
    double      sigma_rr;
    double      sigma_tt;
  };

  /// One row of continuum/radius.csv.
  struct RadiusRow
  {
    std::string model;
    double      t;
    double      R;
  };

  /// A quantified statement about the models, e.g. where the paper's Eq. 8
  /// and the solution of its own rate equations disagree.
  struct Finding
  {
    std::string name;
    double      value;
    std::string explanation;
  };

  /// Cost and accuracy of one time-integration setting, so that accuracy
  /// can be charted against cost.
  struct IntegratorStatistics
  {
    std::string  model;       ///< "fe" or "rate-exact"
    std::string  setting;     ///< e.g. "arkode explicit, rtol 1e-08, 16 cells P2"
    double       relative_tolerance = 0.0;
    double       fixed_step_size    = 0.0; ///< 0 when adaptive
    unsigned int cells              = 0;   ///< 0 for the spectral reference
    unsigned int degree             = 0;
    long         steps              = 0; ///< IDA: attempted steps (distinct residual times)
    long         rhs_evaluations    = 0;
    long         linear_solves      = 0; ///< velocity (rate-equilibrium) solves; IDA: Jacobian solves
    long         newton_iterations  = 0; ///< ARKode implicit only (deal.II 9.4 hides IDA's memory)
    long         krylov_iterations  = 0; ///< ARKode implicit only
    double       wall_seconds       = 0.0;
    /// max over quadrature points of |sigma_rr - reference| / max |reference|
    /// at the end time; negative if no reference was available.
    double       sigma_rr_relative_error = -1.0;
    /// |R - R_reference| / R_reference at the end time; negative if none.
    double       radius_relative_error = -1.0;
  };

  /// Everything `swellcheck continuum` writes.
  struct Results
  {
    std::vector<ProfileRow>           profiles;
    std::vector<RadiusRow>            radius;
    std::vector<Finding>              findings;
    std::vector<IntegratorStatistics> statistics;
  };
} // namespace swellcheck::continuum

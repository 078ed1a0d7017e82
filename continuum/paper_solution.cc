#include "continuum/paper_solution.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace swellcheck::continuum
{
  double paper_blowup_time(const Parameters &parameters)
  {
    const double alpha = parameters.swelling_rate;
    if (alpha <= 0.0)
      return std::numeric_limits<double>::infinity();
    return 3.0 / (2.0 * alpha);
  }

  double paper_radius(const Parameters &parameters, const double t)
  {
    const double denominator = 1.0 - 2.0 * parameters.swelling_rate * t / 3.0;
    if (!(denominator > 0.0))
      throw std::domain_error(
        "paper model: R(t) = R0 / (1 - 2 alpha t / 3) is infinite at t* = 3/(2 alpha) = " +
        std::to_string(paper_blowup_time(parameters)) + "; asked for t = " +
        std::to_string(t) + ", past the blow-up of the swelling sample");
    return parameters.initial_radius / denominator;
  }

  StressPoint paper_stress(const Parameters &parameters, const double t,
                           const double r_over_R)
  {
    const double R         = paper_radius(parameters, t);
    const double amplitude = parameters.youngs_modulus * (1.0 - parameters.initial_radius / R);
    return {amplitude * (r_over_R - 1.0), amplitude * (2.0 * r_over_R - 1.0)};
  }

  double paper_max_tensile_stress(const Parameters &parameters, const double t)
  {
    return 2.0 / 3.0 * parameters.youngs_modulus * std::abs(parameters.swelling_rate) * t;
  }
} // namespace swellcheck::continuum

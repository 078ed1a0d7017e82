#include "rundir/version.h"

#include "swellcheck_git_commit.h"

#include <deal.II/base/config.h>

#include <Eigen/Core>
#include <gsl/gsl_version.h>
#include <sundials/sundials_config.h>

#include <sstream>

namespace swellcheck::rundir
{
  std::string version_line()
  {
    return std::string(SWELLCHECK_VERSION) + " (" + SWELLCHECK_GIT_COMMIT + ")";
  }

  std::string version_text()
  {
    std::ostringstream out;
    out << "swellcheck " << version_line() << '\n'
        << "  deal.II   " << DEAL_II_PACKAGE_VERSION << '\n'
        << "  SUNDIALS  " << SUNDIALS_VERSION << '\n'
        << "  GSL       " << GSL_VERSION << " (runtime " << gsl_version << ")\n"
        << "  Eigen     " << EIGEN_WORLD_VERSION << '.' << EIGEN_MAJOR_VERSION << '.'
        << EIGEN_MINOR_VERSION << '\n'
        << "  compiler  " << __VERSION__ << '\n'
        << "  build     " << SWELLCHECK_BUILD_TYPE << '\n';
    return out.str();
  }
} // namespace swellcheck::rundir

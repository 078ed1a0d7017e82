// The separate elastic test of a bonded sample: a small homogeneous strain
// imposed through its boundary particles (held at the affinely displaced
// positions), the interior relaxed to static equilibrium. The coarse-grained
// stress of the interior (compare/) then gives the sample's own 2D moduli,
// independently of any swelling run.
#pragma once

#include "dem/parameters.h"
#include "dem/sample.h"
#include "dem/static_relaxation.h"

#include <vector>

namespace swellcheck::dem
{
  struct HomogeneousStrain
  {
    double xx = 0.0, xy = 0.0, yy = 0.0; ///< symmetric, extension positive
  };

  struct ElasticTestOutcome
  {
    RelaxationOutcome relaxation; ///< contacts at equilibrium
    double            interior_radius = 0.0; ///< free particles have r < this
    std::size_t       held_particles  = 0;
  };

  /// Imposes x -> c + (I + strain)(x - c) on every particle, holds those with
  /// r > R0 - boundary_width, and relaxes the others to equilibrium
  /// (largest unbalanced / mean contact force below `tolerance`). Bonds do
  /// not break in this test: it must stay elastic (std::logic_error if one
  /// reaches its yield surface).
  ElasticTestOutcome strained_equilibrium(const Sample &sample, const ContactParameters &contact,
                                          const HomogeneousStrain &strain, double boundary_width,
                                          double tolerance);

  /// The same test solved as the linear elastic network it is at small
  /// strain: the bond law linearised about the reference state (where every
  /// action is zero, so there is no geometric stiffness), over (u_x, u_y,
  /// theta) of every particle, solved by conjugate gradients (Jacobi
  /// preconditioner, relative residual 1e-12) that apply the stiffness bond
  /// by bond, never assembled (48 bytes a bond), for the free particles,
  /// the held ones displaced affinely; std::runtime_error if the
  /// iteration does not converge (a mechanism). Exact for the linear problem, and thousands of times faster
  /// than relaxing the dynamics when the slowest modes span the sample.
  /// Particles without bonds are held; a degree of freedom without stiffness
  /// (a rotation when E_t = E_gamma = 0: diagonal below 1e-12 of the largest) is held at zero. The contacts come
  /// back in the reference geometry, with the force on j.
  /// relaxation.steps: the iterations.
  class LinearisedNetwork;

  /// The linear elastic test's problem over the unknowns (u, v, theta of
  /// each particle): which are free, and the displacement imposed on the
  /// held ones (the affine strain on the positions, no rotation). Held: the
  /// particles with r > R0 - boundary_width, those without a bond, and any
  /// unknown no bond resists (diagonal below 1e-12 of the largest). One
  /// definition for every solver of the test (the matrix-free one below,
  /// the distributed one of distributed/).
  struct LinearElasticTestProblem
  {
    std::vector<char>   free;
    std::vector<double> imposed;
    double              interior_radius = 0.0;
    std::size_t         held_particles  = 0;
  };
  LinearElasticTestProblem linear_elastic_test_problem(const Sample &sample, const LinearisedNetwork &network,
                                                       const HomogeneousStrain &strain, double boundary_width);

  ElasticTestOutcome linear_strained_equilibrium(const Sample &sample,
                                                 const ContactParameters &contact,
                                                 const HomogeneousStrain &strain,
                                                 double                   boundary_width);
} // namespace swellcheck::dem

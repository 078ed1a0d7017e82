// The linear elastic test of a bonded sample (dem/elastic_test.h: a
// homogeneous strain imposed on the boundary ring, the interior in
// equilibrium) solved on PETSc over MPI ranks: the same linearised network
// (dem/network_stiffness.h) and the same held unknowns
// (linear_elastic_test_problem), assembled into a distributed sparse matrix
// (rows of whole particles, particle k's three rows on rank k * ranks / N),
// each rank adding only its own rows of each bond, so nothing is sent during
// assembly; the held unknowns are eliminated with their values kept
// (MatZeroRowsColumns), and the system is solved by conjugate gradients with
// PETSc's algebraic multigrid (GAMG) as preconditioner. The first step of a
// quasi-static solve too large for one machine: every rank still holds the
// whole sample (positions, bonds), 0.2 KB a disk, but only its share of the
// matrix and of the multigrid hierarchy, which are most of the memory.
#pragma once

#include "dem/elastic_test.h"
#include "dem/parameters.h"
#include "dem/sample.h"

#include <cstddef>
#include <vector>

namespace swellcheck::distributed
{
  /// PETSc (and MPI) for the lifetime of the object; one per process.
  class PetscSession
  {
  public:
    PetscSession(int &argc, char **&argv);
    ~PetscSession();
    PetscSession(const PetscSession &) = delete;
    PetscSession &operator=(const PetscSession &) = delete;
    int rank() const;
    int size() const;
    /// Rank 0's value, on every rank (collective).
    int broadcast_from_root(int value) const;
  };

  struct DistributedElasticSolve
  {
    /// (u, v, theta) of every particle, on rank 0 only (empty elsewhere).
    std::vector<double> displacement;
    int         iterations        = 0;
    double      relative_residual = 0.0; ///< |b - K u| / |b| (PETSc's, preconditioned norm aside)
    double      assembly_s = 0.0, setup_s = 0.0, solve_s = 0.0; ///< the slowest rank's wall times
    std::size_t rows = 0;         ///< this rank's rows
    double      memory_bytes = 0; ///< the largest rank's resident memory after the solve (the whole process)
  };

  /// Solves the sample's linear elastic test (held unknowns as
  /// linear_elastic_test_problem says) to `relative_tolerance` on every
  /// rank of PETSC_COMM_WORLD; collective. std::runtime_error if the
  /// iteration does not converge.
  DistributedElasticSolve solve_elastic_test_on_petsc(const dem::Sample &sample, const dem::ContactParameters &contact,
                                                      const dem::HomogeneousStrain &strain, double boundary_width,
                                                      double relative_tolerance);
} // namespace swellcheck::distributed

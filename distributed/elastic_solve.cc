#include "distributed/elastic_solve.h"

#include "dem/network_stiffness.h"

#include <petscksp.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

namespace swellcheck::distributed
{
  namespace
  {
    void check(const PetscErrorCode code, const char *what)
    {
      if (code != 0)
        throw std::runtime_error(std::string("PETSc: ") + what + " failed (error " + std::to_string(int(code)) + ")");
    }

    double slowest(const double seconds)
    {
      double largest = seconds;
      MPI_Allreduce(&seconds, &largest, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
      return largest;
    }

    /// The first particle of rank r's share (whole particles, in order).
    PetscInt first_particle(const PetscInt particles, const int rank, const int ranks)
    {
      return PetscInt((long long)particles * rank / ranks);
    }

    double seconds_since(const std::chrono::steady_clock::time_point start)
    {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  } // namespace

  PetscSession::PetscSession(int &argc, char **&argv)
  {
    check(PetscInitialize(&argc, &argv, nullptr, nullptr), "PetscInitialize");
  }

  PetscSession::~PetscSession()
  {
    PetscFinalize();
  }

  int PetscSession::rank() const
  {
    int r = 0;
    MPI_Comm_rank(PETSC_COMM_WORLD, &r);
    return r;
  }

  int PetscSession::size() const
  {
    int s = 1;
    MPI_Comm_size(PETSC_COMM_WORLD, &s);
    return s;
  }

  int PetscSession::broadcast_from_root(int value) const
  {
    MPI_Bcast(&value, 1, MPI_INT, 0, PETSC_COMM_WORLD);
    return value;
  }

  DistributedElasticSolve solve_elastic_test_on_petsc(const dem::Sample &sample, const dem::ContactParameters &contact,
                                                      const dem::HomogeneousStrain &strain, const double boundary_width,
                                                      const double relative_tolerance)
  {
    int rank = 0, ranks = 1;
    MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
    MPI_Comm_size(PETSC_COMM_WORLD, &ranks);
    const dem::Particles &p = sample.particles;
    const dem::Bonds     &b = sample.bonds;
    const PetscInt particles = PetscInt(p.size());
    const PetscInt first = first_particle(particles, rank, ranks), last = first_particle(particles, rank + 1, ranks);
    const PetscInt row_begin = 3 * first, row_end = 3 * last, dofs = 3 * particles;
    DistributedElasticSolve out;
    out.rows = std::size_t(row_end - row_begin);

    const auto assembly_start = std::chrono::steady_clock::now();
    const dem::LinearisedNetwork network(p, b, {contact.normal_stiffness, contact.tangential_stiffness,
                                                contact.rotational_stiffness});
    const dem::LinearElasticTestProblem problem =
      dem::linear_elastic_test_problem(sample, network, strain, boundary_width);
    const auto owned = [&](const Eigen::Index dof) { return dof >= row_begin && dof < row_end; };

    // Preallocation: each row's entries, on this rank's columns and off them.
    std::vector<PetscInt> diagonal_nonzeros(std::size_t(row_end - row_begin), 3),
      off_diagonal_nonzeros(std::size_t(row_end - row_begin), 0);
    for (std::size_t k = 0; k < b.size(); ++k)
      for (const auto &[self, other] : {std::pair{b.i[k], b.j[k]}, std::pair{b.j[k], b.i[k]}})
        if (PetscInt(self) >= first && PetscInt(self) < last)
          for (int c = 0; c < 3; ++c)
            {
              auto &count = (PetscInt(other) >= first && PetscInt(other) < last) ? diagonal_nonzeros
                                                                                  : off_diagonal_nonzeros;
              count[std::size_t(3 * (PetscInt(self) - first) + c)] += 3;
            }
    Mat K;
    check(MatCreateAIJ(PETSC_COMM_WORLD, row_end - row_begin, row_end - row_begin, dofs, dofs, 0,
                       diagonal_nonzeros.data(), 0, off_diagonal_nonzeros.data(), &K),
          "MatCreateAIJ");
    check(MatSetBlockSize(K, 3), "MatSetBlockSize"); // (u, v, theta) of a particle
    // Each rank adds its own rows of every bond that touches its particles.
    std::array<Eigen::Index, 6> index;
    std::array<double, 36>      block;
    for (std::size_t k = 0; k < b.size(); ++k)
      {
        const bool mine_i = PetscInt(b.i[k]) >= first && PetscInt(b.i[k]) < last;
        const bool mine_j = PetscInt(b.j[k]) >= first && PetscInt(b.j[k]) < last;
        if (!mine_i && !mine_j)
          continue;
        network.bond_block(k, index, block);
        PetscInt columns[6];
        for (int c = 0; c < 6; ++c)
          columns[c] = PetscInt(index[std::size_t(c)]);
        for (int a = 0; a < 6; ++a)
          if (owned(index[std::size_t(a)]))
            check(MatSetValues(K, 1, &columns[a], 6, columns, &block[std::size_t(6 * a)], ADD_VALUES),
                  "MatSetValues");
      }
    check(MatAssemblyBegin(K, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
    check(MatAssemblyEnd(K, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");

    // The held unknowns keep their imposed values: K u = 0 becomes, on the
    // free rows, K_ff u_f = -K_fh u_h, and u_h = imposed on the held.
    Vec u, rhs;
    check(MatCreateVecs(K, &u, &rhs), "MatCreateVecs");
    std::vector<PetscInt> held;
    for (PetscInt d = row_begin; d < row_end; ++d)
      {
        check(VecSetValue(u, d, problem.imposed[std::size_t(d)], INSERT_VALUES), "VecSetValue");
        if (!problem.free[std::size_t(d)])
          held.push_back(d);
      }
    check(VecAssemblyBegin(u), "VecAssemblyBegin");
    check(VecAssemblyEnd(u), "VecAssemblyEnd");
    check(VecSet(rhs, 0.0), "VecSet");
    check(MatZeroRowsColumns(K, PetscInt(held.size()), held.data(), 1.0, u, rhs), "MatZeroRowsColumns");
    out.assembly_s = slowest(seconds_since(assembly_start));

    // GAMG's near-null space: the three rigid motions of the disks (along
    // x, along y, turning about the centre with every disk), which its
    // coarse spaces must represent to stay an elasticity preconditioner.
    {
      Vec modes[3];
      for (int m = 0; m < 3; ++m)
        check(MatCreateVecs(K, &modes[m], nullptr), "MatCreateVecs");
      for (PetscInt q = first; q < last; ++q)
        {
          const double rx = p.x[std::size_t(q)] - sample.centre_x, ry = p.y[std::size_t(q)] - sample.centre_y;
          const PetscInt d = 3 * q;
          check(VecSetValue(modes[0], d, 1.0, INSERT_VALUES), "VecSetValue");
          check(VecSetValue(modes[1], d + 1, 1.0, INSERT_VALUES), "VecSetValue");
          check(VecSetValue(modes[2], d, -ry, INSERT_VALUES), "VecSetValue");
          check(VecSetValue(modes[2], d + 1, rx, INSERT_VALUES), "VecSetValue");
          check(VecSetValue(modes[2], d + 2, 1.0, INSERT_VALUES), "VecSetValue");
        }
      for (int m = 0; m < 3; ++m)
        {
          check(VecAssemblyBegin(modes[m]), "VecAssemblyBegin");
          check(VecAssemblyEnd(modes[m]), "VecAssemblyEnd");
        }
      // MatNullSpaceCreate asks for orthonormal vectors.
      check(VecNormalize(modes[0], nullptr), "VecNormalize");
      check(VecNormalize(modes[1], nullptr), "VecNormalize");
      PetscScalar projections[2];
      check(VecMDot(modes[2], 2, modes, projections), "VecMDot");
      for (int m = 0; m < 2; ++m)
        check(VecAXPY(modes[2], -projections[m], modes[m]), "VecAXPY");
      check(VecNormalize(modes[2], nullptr), "VecNormalize");
      MatNullSpace near_null;
      check(MatNullSpaceCreate(PETSC_COMM_WORLD, PETSC_FALSE, 3, modes, &near_null), "MatNullSpaceCreate");
      check(MatSetNearNullSpace(K, near_null), "MatSetNearNullSpace");
      MatNullSpaceDestroy(&near_null);
      for (int m = 0; m < 3; ++m)
        VecDestroy(&modes[m]);
    }

    const auto setup_start = std::chrono::steady_clock::now();
    KSP ksp;
    PC  pc;
    check(KSPCreate(PETSC_COMM_WORLD, &ksp), "KSPCreate");
    check(KSPSetOperators(ksp, K, K), "KSPSetOperators");
    check(KSPSetType(ksp, KSPCG), "KSPSetType");
    check(KSPGetPC(ksp, &pc), "KSPGetPC");
    check(PCSetType(pc, PCGAMG), "PCSetType");
    check(KSPSetTolerances(ksp, relative_tolerance, PETSC_DEFAULT, PETSC_DEFAULT, 10000), "KSPSetTolerances");
    check(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
    check(KSPSetInitialGuessNonzero(ksp, PETSC_TRUE), "KSPSetInitialGuessNonzero");
    check(KSPSetFromOptions(ksp), "KSPSetFromOptions"); // -ksp_* and -pc_* from the command line
    check(KSPSetUp(ksp), "KSPSetUp");
    out.setup_s = slowest(seconds_since(setup_start));

    const auto solve_start = std::chrono::steady_clock::now();
    check(KSPSolve(ksp, rhs, u), "KSPSolve");
    out.solve_s = slowest(seconds_since(solve_start));
    KSPConvergedReason reason;
    check(KSPGetConvergedReason(ksp, &reason), "KSPGetConvergedReason");
    PetscInt iterations = 0;
    check(KSPGetIterationNumber(ksp, &iterations), "KSPGetIterationNumber");
    out.iterations = int(iterations);
    PetscReal residual = 0.0, rhs_norm = 0.0;
    check(KSPGetResidualNorm(ksp, &residual), "KSPGetResidualNorm");
    check(VecNorm(rhs, NORM_2, &rhs_norm), "VecNorm");
    out.relative_residual = rhs_norm > 0.0 ? double(residual / rhs_norm) : 0.0;
    PetscLogDouble memory = 0.0;
    PetscMemoryGetCurrentUsage(&memory); // the process's resident set
    out.memory_bytes = memory;
    MPI_Allreduce(MPI_IN_PLACE, &out.memory_bytes, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);

    // Every unknown to rank 0.
    VecScatter to_zero;
    Vec        all;
    check(VecScatterCreateToZero(u, &to_zero, &all), "VecScatterCreateToZero");
    check(VecScatterBegin(to_zero, u, all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
    check(VecScatterEnd(to_zero, u, all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
    if (rank == 0)
      {
        const PetscScalar *values;
        check(VecGetArrayRead(all, &values), "VecGetArrayRead");
        out.displacement.assign(values, values + dofs);
        check(VecRestoreArrayRead(all, &values), "VecRestoreArrayRead");
      }
    VecScatterDestroy(&to_zero);
    VecDestroy(&all);
    KSPDestroy(&ksp);
    VecDestroy(&u);
    VecDestroy(&rhs);
    MatDestroy(&K);
    if (reason < 0)
      throw std::runtime_error("PETSc: conjugate gradients with GAMG did not converge (reason " +
                               std::to_string(int(reason)) + ", " + std::to_string(out.iterations) + " iterations)");
    return out;
  }
} // namespace swellcheck::distributed

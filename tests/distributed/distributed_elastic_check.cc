// Runs under mpirun: the linear elastic test of a bonded lattice of N disks
// (argv[1]) solved on PETSc over the ranks (distributed/elastic_solve.h),
// against the serial matrix-free solve of the same problem
// (dem::linear_strained_equilibrium): every bond's normal, tangential and
// rotational action from the distributed displacements, relative to the
// largest. Prints one line of numbers on rank 0 and exits 0 if they agree to
// 1e-6 (both solves stop at a relative residual of 1e-10 / 1e-12). Extra
// arguments go to PETSc (-ksp_*, -pc_*). Also the strong-scaling benchmark:
// run it with -n 1 and -n 2 on a large N.
#include "distributed/elastic_solve.h"

#include "dem/elastic_test.h"
#include "dem/lattice_sample.h"
#include "dem/network_stiffness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char **argv)
{
  using namespace swellcheck;
  distributed::PetscSession session(argc, argv);
  int status = 0;
  try
    {
      dem::SampleParameters parameters;
      parameters.particles      = argc > 1 ? unsigned(std::atoi(argv[1])) : 2000u;
      parameters.diameter_ratio = 1.2;
      const dem::Sample sample = dem::make_bonded_triangular_lattice(parameters);
      const dem::ContactParameters contact;
      const dem::HomogeneousStrain strain{1e-4, 0.3e-4, -0.5e-4};
      const double boundary_width = 2.0;
      const auto distributed_solve =
        distributed::solve_elastic_test_on_petsc(sample, contact, strain, boundary_width, 1e-10);
      if (session.rank() == 0)
        {
          const auto serial = dem::linear_strained_equilibrium(sample, contact, strain, boundary_width);
          const dem::LinearisedNetwork network(sample.particles, sample.bonds,
                                               {contact.normal_stiffness, contact.tangential_stiffness,
                                                contact.rotational_stiffness});
          const Eigen::Map<const Eigen::VectorXd> u(distributed_solve.displacement.data(),
                                                    Eigen::Index(distributed_solve.displacement.size()));
          double difference = 0.0, largest = 0.0;
          for (std::size_t k = 0; k < sample.bonds.size(); ++k)
            {
              const auto e = network.strain(k, u);
              const auto &c = serial.relaxation.contacts[k];
              const double f[3] = {contact.normal_stiffness * e.d_n, contact.tangential_stiffness * e.d_t,
                                   contact.rotational_stiffness * e.gamma};
              const double g[3] = {c.normal_force, c.tangential_force, c.moment};
              for (int m = 0; m < 3; ++m)
                {
                  difference = std::max(difference, std::abs(f[m] - g[m]));
                  largest    = std::max(largest, std::abs(g[m]));
                }
            }
          const double relative = difference / largest;
          std::printf("ranks %d disks %zu bonds %zu rows %zu: PETSc CG+GAMG %d iterations (relative residual %.3g), "
                      "assembly %.3f s, setup %.3f s, solve %.3f s, resident %.1f MB on the largest rank "
                      "(%.0f B a disk); bond actions against the serial solve: %.3g of the largest\n",
                      session.size(), sample.particles.size(), sample.bonds.size(), distributed_solve.rows,
                      distributed_solve.iterations, distributed_solve.relative_residual, distributed_solve.assembly_s,
                      distributed_solve.setup_s, distributed_solve.solve_s, distributed_solve.memory_bytes / 1e6,
                      distributed_solve.memory_bytes / double(sample.particles.size()), relative);
          status = relative < 1e-6 ? 0 : 1;
        }
    }
  catch (const std::exception &error)
    {
      std::fprintf(stderr, "distributed_elastic_check: %s\n", error.what());
      status = 2;
    }
  return session.broadcast_from_root(status);
}

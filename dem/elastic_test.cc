#include "dem/elastic_test.h"

#include "dem/contact_forces.h"

#include <Eigen/Sparse>
#include <Eigen/IterativeLinearSolvers>

#include <array>
#include <vector>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swellcheck::dem
{
  ElasticTestOutcome strained_equilibrium(const Sample &sample, const ContactParameters &contact,
                                          const HomogeneousStrain &strain,
                                          const double boundary_width, const double tolerance)
  {
    if (!(boundary_width > 0.0) || !(boundary_width < sample.initial_radius))
      throw std::invalid_argument("elastic test: the boundary width must lie in (0, R0)");
    System system;
    system.particles = sample.particles;
    system.bonds     = sample.bonds;
    Particles   &p   = system.particles;
    const double cx = sample.centre_x, cy = sample.centre_y;
    ElasticTestOutcome outcome;
    outcome.interior_radius = sample.initial_radius - boundary_width;
    RelaxationSettings settings;
    settings.tolerance = tolerance;
    double d_min       = p.diameter.empty() ? 1.0 : p.diameter[0];
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        d_min = std::min(d_min, p.diameter[k]);
        const double dx = p.x[k] - cx, dy = p.y[k] - cy;
        if (std::hypot(dx, dy) > outcome.interior_radius)
          settings.held.push_back(std::uint32_t(k));
        p.x[k] = cx + (1.0 + strain.xx) * dx + strain.xy * dy;
        p.y[k] = cy + strain.xy * dx + (1.0 + strain.yy) * dy;
      }
    settings.skin          = 0.2 * d_min;
    settings.drag_rate     = slow_mode_drag_rate(p, contact.normal_stiffness, sample.initial_radius);
    outcome.held_particles = settings.held.size();
    const ContactLaw law   = make_contact_law(contact);
    outcome.relaxation     = relax_to_equilibrium(system, law, contact, settings, "elastic test");
    return outcome;
  }
  namespace
  {
    // Relative residual |K_ff u - f| / |f| the linear elastic test stops at.
    constexpr double linear_solve_tolerance = 1e-12;

    // Per bond: the rows of d_n, d_t and gamma over (u_i, v_i, theta_i,
    // u_j, v_j, theta_j), at the reference state (edge points coincide).
    struct BondRows
    {
      std::array<double, 6> normal, tangential, rotation;
      double nx, ny, tx, ty, contact_x, contact_y;
    };

    // The degrees of freedom (u, v, theta of i, then of j) of bond k.
    std::array<std::size_t, 6> bond_dofs(const Bonds &b, const std::size_t k)
    {
      const std::uint32_t i = b.i[k], j = b.j[k];
      return {3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2};
    }

    // The bonds' actions for the displacements u (every degree of freedom),
    // in the reference geometry, with the force on j.
    ElasticTestOutcome bond_actions(const Sample &sample, const ContactParameters &contact,
                                    const std::vector<BondRows> &rows, const Eigen::VectorXd &u)
    {
      const Particles   &p = sample.particles;
      const Bonds       &b = sample.bonds;
      ElasticTestOutcome outcome;
      auto              &contacts = outcome.relaxation.contacts;
      contacts.reserve(b.size());
      for (std::size_t k = 0; k < b.size(); ++k)
        {
          const BondRows &r = rows[k];
          const std::uint32_t i = b.i[k], j = b.j[k];
          const auto index = bond_dofs(b, k);
          double d_n = 0.0, d_t = 0.0, gamma = 0.0;
          for (int a = 0; a < 6; ++a)
            {
              d_n += r.normal[a] * u[index[a]];
              d_t += r.tangential[a] * u[index[a]];
              gamma += r.rotation[a] * u[index[a]];
            }
          ContactRecord c{};
          c.particle_i       = p.id[i];
          c.particle_j       = p.id[j];
          c.bonded           = true;
          c.normal_force     = contact.normal_stiffness * d_n;
          c.tangential_force = contact.tangential_stiffness * d_t;
          c.moment           = contact.rotational_stiffness * gamma;
          c.zeta             = 0.0;
          c.force_x          = c.normal_force * r.nx + c.tangential_force * r.tx;
          c.force_y          = c.normal_force * r.ny + c.tangential_force * r.ty;
          c.contact_x        = r.contact_x;
          c.contact_y        = r.contact_y;
          c.branch_x         = p.x[j] - p.x[i];
          c.branch_y         = p.y[j] - p.y[i];
          contacts.push_back(c);
        }
      outcome.relaxation.criterion = "linear solve (conjugate gradients, relative residual < " +
                                     std::to_string(linear_solve_tolerance) + ")";
      return outcome;
    }
  } // namespace

  std::vector<ElasticTestOutcome> linear_strained_equilibria(const Sample &sample,
                                                             const ContactParameters &contact,
                                                             const std::vector<HomogeneousStrain> &strains,
                                                             const double boundary_width)
  {
    if (!(boundary_width > 0.0) || !(boundary_width < sample.initial_radius))
      throw std::invalid_argument("elastic test: the boundary width must lie in (0, R0)");
    const Particles &p = sample.particles;
    const Bonds     &b = sample.bonds;
    const std::size_t n = p.size(), dofs = 3 * n;
    const double cx = sample.centre_x, cy = sample.centre_y;

    std::vector<BondRows> rows(b.size());
    std::vector<std::size_t> bonds_of(n, 0);
    // K's diagonal, for the degrees of freedom without stiffness.
    Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(dofs);
    const auto stiffness = [&](const BondRows &r, const int a, const int c) {
      return contact.normal_stiffness * r.normal[a] * r.normal[c] +
             contact.tangential_stiffness * r.tangential[a] * r.tangential[c] +
             contact.rotational_stiffness * r.rotation[a] * r.rotation[c];
    };
    for (std::size_t k = 0; k < b.size(); ++k)
      {
        const std::uint32_t i = b.i[k], j = b.j[k];
        ++bonds_of[i];
        ++bonds_of[j];
        BondRows &r  = rows[k];
        const double lx = p.x[j] - p.x[i], ly = p.y[j] - p.y[i], L = std::hypot(lx, ly);
        r.nx = lx / L, r.ny = ly / L, r.tx = -r.ny, r.ty = r.nx;
        // Edge-point offsets in the lab frame (reference rotation).
        const auto offset = [&](const std::uint32_t q, const double ax, const double ay,
                                double &ox, double &oy) {
          const double c = std::cos(p.rotation[q]), s = std::sin(p.rotation[q]);
          ox = 0.5 * p.diameter[q] * (c * ax - s * ay);
          oy = 0.5 * p.diameter[q] * (s * ax + c * ay);
        };
        double aix, aiy, ajx, ajy;
        offset(i, b.arm_i_x[k], b.arm_i_y[k], aix, aiy);
        offset(j, b.arm_j_x[k], b.arm_j_y[k], ajx, ajy);
        r.contact_x = p.x[i] + aix;
        r.contact_y = p.y[i] + aiy;
        // Delta = (u_j + theta_j z x a_j) - (u_i + theta_i z x a_i);
        // d_n = -Delta.n, d_t = -Delta.t, gamma = theta_j - theta_i.
        const auto row = [&](const double ex, const double ey) {
          return std::array<double, 6>{ex, ey, -aiy * ex + aix * ey,
                                       -ex, -ey, -(-ajy * ex + ajx * ey)};
        };
        r.normal     = row(r.nx, r.ny);
        r.tangential = row(r.tx, r.ty);
        r.rotation   = {0.0, 0.0, -1.0, 0.0, 0.0, 1.0};
        const auto index = bond_dofs(b, k);
        for (int a = 0; a < 6; ++a)
          diagonal[Eigen::Index(index[a])] += stiffness(r, a, a);
      }

    // Held degrees of freedom (the same for every strain).
    const double        interior_radius = sample.initial_radius - boundary_width;
    std::size_t         held_particles  = 0;
    std::vector<char>   held(dofs, 0);
    for (std::size_t q = 0; q < n; ++q)
      if (std::hypot(p.x[q] - cx, p.y[q] - cy) > interior_radius || bonds_of[q] == 0)
        {
          held[3 * q] = held[3 * q + 1] = held[3 * q + 2] = 1;
          ++held_particles;
        }
    // A degree of freedom with no stiffness of its own (to round-off of the
    // largest) would make K_ff singular: it is held (a rotation at zero, a
    // translation at its affine value).
    const double largest_diagonal = dofs ? diagonal.maxCoeff() : 0.0;
    for (std::size_t d = 0; d < dofs; ++d)
      if (diagonal[Eigen::Index(d)] <= 1e-12 * largest_diagonal)
        held[d] = 1;
    std::vector<std::ptrdiff_t> free_index(dofs, -1);
    std::ptrdiff_t              free_count = 0;
    for (std::size_t d = 0; d < dofs; ++d)
      if (!held[d])
        free_index[d] = free_count++;

    // Each strain's held values, the affine displacement.
    std::vector<Eigen::VectorXd> u(strains.size(), Eigen::VectorXd::Zero(dofs));
    for (std::size_t s = 0; s < strains.size(); ++s)
      for (std::size_t q = 0; q < n; ++q)
        {
          const double dx = p.x[q] - cx, dy = p.y[q] - cy;
          const HomogeneousStrain &e = strains[s];
          u[s][3 * q]     = e.xx * dx + e.xy * dy;
          u[s][3 * q + 1] = e.xy * dx + e.yy * dy;
        }

    // K_ff (its lower half) assembled in place, bond by bond, and
    // K_ff u_f = -K_fh u_h for every strain: no triplets and no whole K
    // (at 100000 disks they had been 220 MB of the peak).
    Eigen::VectorXi per_column = Eigen::VectorXi::Zero(free_count);
    for (std::size_t k = 0; k < b.size(); ++k)
      {
        const auto index = bond_dofs(b, k);
        for (int a = 0; a < 6; ++a)
          for (int c = 0; c < 6; ++c)
            {
              const auto r = free_index[index[a]], col = free_index[index[c]];
              if (r >= 0 && col >= 0 && r >= col)
                ++per_column[col];
            }
      }
    Eigen::SparseMatrix<double> K_ff(free_count, free_count);
    K_ff.reserve(per_column);
    std::vector<Eigen::VectorXd> rhs(strains.size(), Eigen::VectorXd::Zero(free_count));
    for (std::size_t k = 0; k < b.size(); ++k)
      {
        const BondRows &bond  = rows[k];
        const auto      index = bond_dofs(b, k);
        for (int a = 0; a < 6; ++a)
          {
            const auto r = free_index[index[a]];
            if (r < 0)
              continue;
            for (int c = 0; c < 6; ++c)
              {
                const double value = stiffness(bond, a, c);
                const auto   col   = free_index[index[c]];
                if (col < 0)
                  for (std::size_t s = 0; s < strains.size(); ++s)
                    rhs[s][r] -= value * u[s][Eigen::Index(index[c])];
                else if (r >= col)
                  K_ff.coeffRef(r, col) += value;
              }
          }
      }
    K_ff.makeCompressed();
    // Conjugate gradients preconditioned by the diagonal: memory of K_ff's
    // order (a sparse LDL^T's factor took 540 MB at 100000 disks, this
    // solve under 100 MB) and 2.7 times faster there (6.7 s against 17.7
    // s; 1100 iterations), the same E and nu to six digits.
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
    solver.setTolerance(linear_solve_tolerance);
    // Its iterations grow as the sample's radius (1100 at 100000 disks, 229
    // at 1133): a budget a hundred times that tells a mechanism in time.
    const auto budget = Eigen::Index(1000 + 100 * std::sqrt(double(free_count)));
    solver.setMaxIterations(budget);
    solver.compute(K_ff);
    std::vector<ElasticTestOutcome> outcomes(strains.size());
    for (std::size_t s = 0; s < strains.size(); ++s)
      {
        const Eigen::VectorXd u_free = solver.solve(rhs[s]);
        if (solver.info() != Eigen::Success)
          throw std::runtime_error(
            "elastic test: conjugate gradients stopped at a relative residual of " +
            std::to_string(solver.error()) + " after " + std::to_string(solver.iterations()) +
            " iterations (needed " + std::to_string(linear_solve_tolerance) +
            "): the free particles' bond network has a mechanism");
        for (std::size_t d = 0; d < dofs; ++d)
          if (free_index[d] >= 0)
            u[s][d] = u_free[free_index[d]];
        outcomes[s]                  = bond_actions(sample, contact, rows, u[s]);
        outcomes[s].relaxation.steps = std::uint64_t(solver.iterations());
        outcomes[s].interior_radius  = interior_radius;
        outcomes[s].held_particles   = held_particles;
      }
    return outcomes;
  }

  ElasticTestOutcome linear_strained_equilibrium(const Sample &sample, const ContactParameters &contact,
                                                 const HomogeneousStrain &strain,
                                                 const double             boundary_width)
  {
    return linear_strained_equilibria(sample, contact, {strain}, boundary_width).front();
  }
} // namespace swellcheck::dem

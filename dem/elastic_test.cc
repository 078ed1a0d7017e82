#include "dem/elastic_test.h"

#include "dem/contact_forces.h"
#include "dem/network_stiffness.h"

#include <Eigen/Core>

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

    // The bonds' actions for the displacements u (every degree of freedom),
    // in the reference geometry, with the force on j.
    ElasticTestOutcome bond_actions(const Sample &sample, const ContactParameters &contact,
                                    const LinearisedNetwork &network, const Eigen::VectorXd &u)
    {
      const Particles   &p = sample.particles;
      const Bonds       &b = sample.bonds;
      ElasticTestOutcome outcome;
      auto              &contacts = outcome.relaxation.contacts;
      contacts.reserve(b.size());
      for (std::size_t k = 0; k < b.size(); ++k)
        {
          const BondRow &r = network.row(k);
          const std::uint32_t i = b.i[k], j = b.j[k];
          const auto [d_n, d_t, gamma] = network.strain(k, u);
          double aix, aiy;
          edge_offset(p, i, b.arm_i_x[k], b.arm_i_y[k], aix, aiy);
          ContactRecord c{};
          c.particle_i       = p.id[i];
          c.particle_j       = p.id[j];
          c.bonded           = true;
          c.normal_force     = contact.normal_stiffness * d_n;
          c.tangential_force = contact.tangential_stiffness * d_t;
          c.moment           = contact.rotational_stiffness * gamma;
          c.zeta             = 0.0;
          c.force_x          = c.normal_force * r.nx - c.tangential_force * r.ny;
          c.force_y          = c.normal_force * r.ny + c.tangential_force * r.nx;
          c.contact_x        = p.x[i] + aix;
          c.contact_y        = p.y[i] + aiy;
          c.branch_x         = p.x[j] - p.x[i];
          c.branch_y         = p.y[j] - p.y[i];
          contacts.push_back(c);
        }
      outcome.relaxation.criterion = "linear solve (conjugate gradients, relative residual < " +
                                     std::to_string(linear_solve_tolerance) + ")";
      return outcome;
    }
  } // namespace

  LinearElasticTestProblem linear_elastic_test_problem(const Sample &sample, const LinearisedNetwork &network,
                                                       const HomogeneousStrain &e, const double boundary_width)
  {
    if (!(boundary_width > 0.0) || !(boundary_width < sample.initial_radius))
      throw std::invalid_argument("elastic test: the boundary width must lie in (0, R0)");
    const Particles &p = sample.particles;
    const Bonds     &b = sample.bonds;
    const std::size_t n = p.size();
    const Eigen::Index dofs = Eigen::Index(3 * n);
    const double cx = sample.centre_x, cy = sample.centre_y;
    std::vector<std::size_t> bonds_of(n, 0);
    for (std::size_t k = 0; k < b.size(); ++k)
      {
        ++bonds_of[b.i[k]];
        ++bonds_of[b.j[k]];
      }
    const Eigen::VectorXd diagonal = network.diagonal();

    // Held: the boundary ring, particles without a bond, and directions no
    // bond resists.
    LinearElasticTestProblem problem;
    problem.interior_radius = sample.initial_radius - boundary_width;
    problem.free.assign(std::size_t(dofs), 1);
    problem.imposed.assign(std::size_t(dofs), 0.0);
    for (std::size_t q = 0; q < n; ++q)
      if (std::hypot(p.x[q] - cx, p.y[q] - cy) > problem.interior_radius || bonds_of[q] == 0)
        {
          for (int c = 0; c < 3; ++c)
            problem.free[3 * q + std::size_t(c)] = 0;
          ++problem.held_particles;
        }
    const double largest_diagonal = dofs ? diagonal.maxCoeff() : 0.0;
    for (Eigen::Index d = 0; d < dofs; ++d)
      if (diagonal[d] <= 1e-12 * largest_diagonal)
        problem.free[std::size_t(d)] = 0;
    // The imposed displacements (the affine strain; no rotation) on the held.
    for (std::size_t k = 0; k < n; ++k)
      {
        const double dx = p.x[k] - cx, dy = p.y[k] - cy;
        if (!problem.free[3 * k])
          problem.imposed[3 * k] = e.xx * dx + e.xy * dy;
        if (!problem.free[3 * k + 1])
          problem.imposed[3 * k + 1] = e.xy * dx + e.yy * dy;
      }
    return problem;
  }

  ElasticTestOutcome linear_strained_equilibrium(const Sample &sample, const ContactParameters &contact,
                                                 const HomogeneousStrain &e, const double boundary_width)
  {
    const Particles &p = sample.particles;
    const Bonds     &b = sample.bonds;
    const std::size_t n = p.size();
    const Eigen::Index dofs = Eigen::Index(3 * n);
    const LinearisedNetwork network(p, b, {contact.normal_stiffness, contact.tangential_stiffness,
                                           contact.rotational_stiffness});
    const LinearElasticTestProblem problem = linear_elastic_test_problem(sample, network, e, boundary_width);
    const double interior_radius = problem.interior_radius;
    const std::size_t held_particles = problem.held_particles;
    const Eigen::VectorXd diagonal = network.diagonal();
    Eigen::VectorXd free(dofs), inverse_diagonal = Eigen::VectorXd::Zero(dofs); // Jacobi, 0 where held
    double free_count = 0.0;
    for (Eigen::Index d = 0; d < dofs; ++d)
      {
        free[d] = problem.free[std::size_t(d)] ? 1.0 : 0.0;
        if (free[d] != 0.0)
          {
            inverse_diagonal[d] = 1.0 / diagonal[d];
            free_count += 1.0;
          }
      }
    const auto budget = Eigen::Index(1000 + 100 * std::sqrt(free_count));

    // The imposed displacements on the held; the free ones are then the
    // unknowns x of K_ff x = -K_fh u_h.
    Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(problem.imposed.data(), dofs), x = Eigen::VectorXd::Zero(dofs), q(dofs);
    network.apply(u, q);
    const Eigen::VectorXd f = -q.cwiseProduct(free);
    // Jacobi-preconditioned conjugate gradients on the free unknowns from x = 0.
    const ConjugateGradientsOutcome solve = conjugate_gradients(
      [&](const Eigen::VectorXd &v, Eigen::VectorXd &y) {
        network.apply(v, y);
        y = y.cwiseProduct(free);
      },
      [&](const Eigen::VectorXd &r, Eigen::VectorXd &z) { z = inverse_diagonal.cwiseProduct(r); }, f, x,
      linear_solve_tolerance, unsigned(budget));
    const double error = solve.relative_residual;
    const unsigned iterations = solve.iterations;
    if (!(error <= linear_solve_tolerance))
      throw std::runtime_error("elastic test: conjugate gradients stopped at a relative residual of " +
                               std::to_string(error) + " after " + std::to_string(iterations) +
                               " iterations (needed " + std::to_string(linear_solve_tolerance) +
                               "): the free particles' bond network has a mechanism");
    u += x;
    ElasticTestOutcome outcome = bond_actions(sample, contact, network, u);
    outcome.relaxation.steps   = std::uint64_t(iterations);
    outcome.interior_radius    = interior_radius;
    outcome.held_particles     = held_particles;
    return outcome;
  }
} // namespace swellcheck::dem

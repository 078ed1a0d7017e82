#include "dem/elastic_test.h"

#include "dem/contact_forces.h"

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

    /// A bond's linearised kinematics, compactly: with (u_i, v_i, w_i, u_j,
    /// v_j, w_j) its particles' displacements and rotations, the normal
    /// relative displacement is d_n = n.(u_i - u_j) + m_i^n w_i - m_j^n w_j,
    /// the tangential one the same with t = (-n_y, n_x) and the m^t, and
    /// gamma = w_j - w_i, at the reference state (edge points coincide).
    /// 48 bytes a bond: the stiffness matrix is never assembled, conjugate
    /// gradients apply it bond by bond (an assembled K_ff and full rows took
    /// 180 MB for a 100000-disk lattice).
    struct BondRow
    {
      double nx, ny, normal_i, normal_j, tangential_i, tangential_j;
    };

    // The degrees of freedom (u, v, theta of i, then of j) of bond k.
    std::array<Eigen::Index, 6> bond_dofs(const Bonds &b, const std::size_t k)
    {
      const Eigen::Index i = b.i[k], j = b.j[k];
      return {3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2};
    }

    /// The lab-frame offset of particle q's edge point of a bond from its centre.
    void edge_offset(const Particles &p, const std::uint32_t q, const double ax, const double ay, double &ox,
                     double &oy)
    {
      const double c = std::cos(p.rotation[q]), s = std::sin(p.rotation[q]);
      ox = 0.5 * p.diameter[q] * (c * ax - s * ay);
      oy = 0.5 * p.diameter[q] * (s * ax + c * ay);
    }

    BondRow bond_row(const Particles &p, const Bonds &b, const std::size_t k)
    {
      const std::uint32_t i = b.i[k], j = b.j[k];
      const double lx = p.x[j] - p.x[i], ly = p.y[j] - p.y[i], L = std::hypot(lx, ly);
      BondRow r;
      r.nx = lx / L;
      r.ny = ly / L;
      double aix, aiy, ajx, ajy;
      edge_offset(p, i, b.arm_i_x[k], b.arm_i_y[k], aix, aiy);
      edge_offset(p, j, b.arm_j_x[k], b.arm_j_y[k], ajx, ajy);
      const double tx = -r.ny, ty = r.nx;
      r.normal_i     = -aiy * r.nx + aix * r.ny;
      r.normal_j     = -ajy * r.nx + ajx * r.ny;
      r.tangential_i = -aiy * tx + aix * ty;
      r.tangential_j = -ajy * tx + ajx * ty;
      return r;
    }

    /// d_n, d_t and gamma of a bond under the displacements u.
    void bond_strains(const BondRow &r, const std::array<Eigen::Index, 6> &index, const Eigen::VectorXd &u,
                      double &d_n, double &d_t, double &gamma)
    {
      const double du = u[index[0]] - u[index[3]], dv = u[index[1]] - u[index[4]];
      const double wi = u[index[2]], wj = u[index[5]];
      d_n   = r.nx * du + r.ny * dv + r.normal_i * wi - r.normal_j * wj;
      d_t   = -r.ny * du + r.nx * dv + r.tangential_i * wi - r.tangential_j * wj;
      gamma = wj - wi;
    }

    /// y = K u, bond by bond: each adds B^T diag(E_n, E_t, E_gamma) B u.
    void apply_stiffness(const Bonds &b, const std::vector<BondRow> &rows, const ContactParameters &contact,
                         const Eigen::VectorXd &u, Eigen::VectorXd &y)
    {
      y.setZero();
      for (std::size_t k = 0; k < b.size(); ++k)
        {
          const BondRow &r = rows[k];
          const auto index = bond_dofs(b, k);
          double d_n, d_t, gamma;
          bond_strains(r, index, u, d_n, d_t, gamma);
          const double f_n = contact.normal_stiffness * d_n, f_t = contact.tangential_stiffness * d_t;
          const double moment = contact.rotational_stiffness * gamma;
          const double fx = f_n * r.nx - f_t * r.ny, fy = f_n * r.ny + f_t * r.nx;
          y[index[0]] += fx;
          y[index[1]] += fy;
          y[index[2]] += f_n * r.normal_i + f_t * r.tangential_i - moment;
          y[index[3]] -= fx;
          y[index[4]] -= fy;
          y[index[5]] += moment - f_n * r.normal_j - f_t * r.tangential_j;
        }
    }

    // The bonds' actions for the displacements u (every degree of freedom),
    // in the reference geometry, with the force on j.
    ElasticTestOutcome bond_actions(const Sample &sample, const ContactParameters &contact,
                                    const std::vector<BondRow> &rows, const Eigen::VectorXd &u)
    {
      const Particles   &p = sample.particles;
      const Bonds       &b = sample.bonds;
      ElasticTestOutcome outcome;
      auto              &contacts = outcome.relaxation.contacts;
      contacts.reserve(b.size());
      for (std::size_t k = 0; k < b.size(); ++k)
        {
          const BondRow &r = rows[k];
          const std::uint32_t i = b.i[k], j = b.j[k];
          double d_n, d_t, gamma;
          bond_strains(r, bond_dofs(b, k), u, d_n, d_t, gamma);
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

  ElasticTestOutcome linear_strained_equilibrium(const Sample &sample, const ContactParameters &contact,
                                                 const HomogeneousStrain &e, const double boundary_width)
  {
    if (!(boundary_width > 0.0) || !(boundary_width < sample.initial_radius))
      throw std::invalid_argument("elastic test: the boundary width must lie in (0, R0)");
    const Particles &p = sample.particles;
    const Bonds     &b = sample.bonds;
    const std::size_t n = p.size();
    const Eigen::Index dofs = Eigen::Index(3 * n);
    const double cx = sample.centre_x, cy = sample.centre_y;

    // The rows and the stiffness's diagonal (the preconditioner).
    std::vector<BondRow> rows(b.size());
    std::vector<std::size_t> bonds_of(n, 0);
    Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(dofs);
    const double kn = contact.normal_stiffness, kt = contact.tangential_stiffness;
    const double kr = contact.rotational_stiffness;
    for (std::size_t k = 0; k < b.size(); ++k)
      {
        ++bonds_of[b.i[k]];
        ++bonds_of[b.j[k]];
        const BondRow &r = rows[k] = bond_row(p, b, k);
        const auto index = bond_dofs(b, k);
        const double xx = kn * r.nx * r.nx + kt * r.ny * r.ny, yy = kn * r.ny * r.ny + kt * r.nx * r.nx;
        diagonal[index[0]] += xx;
        diagonal[index[3]] += xx;
        diagonal[index[1]] += yy;
        diagonal[index[4]] += yy;
        diagonal[index[2]] += kn * r.normal_i * r.normal_i + kt * r.tangential_i * r.tangential_i + kr;
        diagonal[index[5]] += kn * r.normal_j * r.normal_j + kt * r.tangential_j * r.tangential_j + kr;
      }

    // Held: the boundary ring, particles without a bond, and directions no
    // bond resists. free is 1 on the unknowns, 0 on the held.
    const double    interior_radius = sample.initial_radius - boundary_width;
    std::size_t     held_particles  = 0;
    Eigen::VectorXd free = Eigen::VectorXd::Ones(dofs);
    for (std::size_t q = 0; q < n; ++q)
      if (std::hypot(p.x[q] - cx, p.y[q] - cy) > interior_radius || bonds_of[q] == 0)
        {
          free.segment(Eigen::Index(3 * q), 3).setZero();
          ++held_particles;
        }
    const double largest_diagonal = dofs ? diagonal.maxCoeff() : 0.0;
    double       free_count       = 0.0;
    Eigen::VectorXd inverse_diagonal = Eigen::VectorXd::Zero(dofs); // Jacobi preconditioner, 0 where held
    for (Eigen::Index d = 0; d < dofs; ++d)
      {
        if (diagonal[d] <= 1e-12 * largest_diagonal)
          free[d] = 0.0;
        if (free[d] != 0.0)
          {
            inverse_diagonal[d] = 1.0 / diagonal[d];
            free_count += 1.0;
          }
      }
    const Eigen::VectorXd held = Eigen::VectorXd::Ones(dofs) - free;
    const auto budget = Eigen::Index(1000 + 100 * std::sqrt(free_count));

    // The imposed displacements on every particle; the free ones are then
    // the unknowns x of K_ff x = -K_fh u_h.
    Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs), x(dofs), r(dofs), z(dofs), d(dofs), q(dofs);
    for (std::size_t k = 0; k < n; ++k)
      {
        const double dx = p.x[k] - cx, dy = p.y[k] - cy;
        u[Eigen::Index(3 * k)]     = e.xx * dx + e.xy * dy;
        u[Eigen::Index(3 * k + 1)] = e.xy * dx + e.yy * dy;
      }
    u = u.cwiseProduct(held);
    apply_stiffness(b, rows, contact, u, q);
    r = -q.cwiseProduct(free);
    // Jacobi-preconditioned conjugate gradients from x = 0, stopped at
    // |r| < tolerance |f| (Eigen's criterion).
    x.setZero();
    const double rhs_norm2 = r.squaredNorm(), threshold = linear_solve_tolerance * linear_solve_tolerance * rhs_norm2;
    double       residual_norm2 = rhs_norm2;
    Eigen::Index iterations     = 0;
    if (rhs_norm2 > 0.0)
      {
        z = inverse_diagonal.cwiseProduct(r);
        d = z;
        double rz = r.dot(z);
        while (residual_norm2 >= threshold && iterations < budget)
          {
            apply_stiffness(b, rows, contact, d, q);
            q = q.cwiseProduct(free);
            const double alpha = rz / d.dot(q);
            x += alpha * d;
            r -= alpha * q;
            residual_norm2 = r.squaredNorm();
            ++iterations;
            z = inverse_diagonal.cwiseProduct(r);
            const double rz_next = r.dot(z);
            d = z + (rz_next / rz) * d;
            rz = rz_next;
          }
      }
    const double error = rhs_norm2 > 0.0 ? std::sqrt(residual_norm2 / rhs_norm2) : 0.0;
    if (!(error <= linear_solve_tolerance))
      throw std::runtime_error("elastic test: conjugate gradients stopped at a relative residual of " +
                               std::to_string(error) + " after " + std::to_string(iterations) +
                               " iterations (needed " + std::to_string(linear_solve_tolerance) +
                               "): the free particles' bond network has a mechanism");
    u += x;
    ElasticTestOutcome outcome = bond_actions(sample, contact, rows, u);
    outcome.relaxation.steps   = std::uint64_t(iterations);
    outcome.interior_radius    = interior_radius;
    outcome.held_particles     = held_particles;
    return outcome;
  }
} // namespace swellcheck::dem

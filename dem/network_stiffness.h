// The bonded network's stiffness linearised about its current state, over
// the unknowns (u_x, u_y, theta) of every particle (3 k, 3 k + 1, 3 k + 2):
//   K = sum over bonds of B^T diag(E_n, E_t, E_gamma) B
//     + sum over touching contacts of E_n b b^T,
// where B maps the six unknowns of a bond's two disks onto the increments of
// its d_n, d_t and gamma (bond_law.h) at the current geometry, and b those of
// a frictionless contact onto its overlap. The geometric stiffness of the
// actions already carried (f_n / L and the like, relative to E of the order
// of the strain, 1e-3 here) is left out: the elastic test linearises about
// the reference state, where every action is zero and K is exact, and the
// quasi-static solver (network_solver.h) iterates on the exact forces, K
// only choosing its steps. Used matrix-free (apply, 56 bytes a bond) and
// assembled for a sparse factorisation (add_to).
#pragma once

#include "dem/bond_law.h"
#include "dem/bonds.h"
#include "dem/frictional_contacts.h"
#include "dem/particles.h"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <array>
#include <cstdint>
#include <vector>

namespace swellcheck::dem
{
  /// A bond's linearised kinematics: with (u_i, v_i, w_i, u_j, v_j, w_j) its
  /// particles' displacements and rotations,
  ///   d_n = n.(u_i - u_j) + m_i^n w_i - m_j^n w_j,
  ///   d_t = t.(u_i - u_j) + m_i^t w_i - m_j^t w_j,  t = (-n_y, n_x),
  ///   gamma = w_j - w_i,
  /// with m^n = (z x e).n and m^t = (z x e).t of the lab-frame edge offsets e.
  struct BondRow
  {
    double nx, ny, normal_i, normal_j, tangential_i, tangential_j;
  };

  /// The lab-frame offset (ox, oy) from particle q's centre of a bond's edge
  /// point, whose body-frame arm per radius is (ax, ay).
  void edge_offset(const Particles &particles, std::uint32_t q, double ax, double ay, double &ox, double &oy);

  /// Bond k's row in the particles' current configuration.
  BondRow bond_row(const Particles &particles, const Bonds &bonds, std::size_t k);

  struct LinearisedStrain
  {
    double d_n, d_t, gamma;
  };

  class LinearisedNetwork
  {
  public:
    /// Every intact bond, in the particles' current configuration.
    LinearisedNetwork(const Particles &particles, const Bonds &bonds, const BondStiffness &stiffness);

    /// A frictionless contact between i and j (unit normal n from i to j),
    /// stiffness E_n on its overlap.
    void add_contact(std::uint32_t i, std::uint32_t j, double nx, double ny);
    /// A pair in the assembled matrix's pattern without stiffness (a broken
    /// bond's contact that does not act): its 6 x 6 block is stored as
    /// zeros, so that a break leaves the pattern as it was and a
    /// factorisation's analysis can be kept.
    void add_pattern_pair(std::uint32_t i, std::uint32_t j);

    /// The sorted pair keys (frictional_contacts.h's pair_key) of the bonds,
    /// contacts and pattern pairs: what the assembled matrix's pattern is
    /// made of.
    std::vector<std::uint64_t> pattern_keys() const;

    /// Removes every contact and pattern pair (the bonds stay).
    void clear_contacts();

    std::size_t particles() const { return particles_; }
    std::size_t bonds() const { return rows_.size(); }
    std::size_t contacts() const { return contact_i_.size(); }
    const BondRow &row(std::size_t k) const { return rows_[k]; }

    /// d_n, d_t and gamma of bond k under the unknowns u.
    LinearisedStrain strain(std::size_t k, const Eigen::VectorXd &u) const;

    /// y = K u.
    void apply(const Eigen::VectorXd &u, Eigen::VectorXd &y) const;

    /// The diagonal of K.
    Eigen::VectorXd diagonal() const;

    /// Bond k's unknowns (u, v, theta of i, then of j) and its three scaled
    /// rows: sqrt(E_m) times B's row m (normal, tangential, rotational), so
    /// that its block of K is the sum over m of row_m row_m^T.
    void bond_scaled_rows(std::size_t k, std::array<Eigen::Index, 6> &dofs,
                          std::array<std::array<double, 6>, 3> &rows) const;

    /// Bond k's unknowns (u, v, theta of i, then of j) and its 6 x 6 block
    /// of K, row-major.
    void bond_block(std::size_t k, std::array<Eigen::Index, 6> &dofs, std::array<double, 36> &block) const;

    /// K + shift I, assembled (lower and upper triangles), every pair's whole
    /// 6 x 6 block stored (zeros included): the pattern depends on the pairs
    /// only, never on the values.
    Eigen::SparseMatrix<double> assemble(double shift) const;

  private:
    std::size_t particles_;
    BondStiffness stiffness_;
    std::vector<std::uint32_t> i_, j_;
    std::vector<BondRow> rows_;
    std::vector<std::uint32_t> contact_i_, contact_j_;
    std::vector<double> contact_nx_, contact_ny_;
    std::vector<std::uint32_t> pattern_i_, pattern_j_;
  };

  struct ConjugateGradientsOutcome
  {
    unsigned iterations = 0;
    double   relative_residual = 0.0; ///< |r| / |b|
  };

  /// Preconditioned conjugate gradients for A x = b from the given x:
  /// apply(v, y) sets y = A v, precondition(r, z) sets z = M^-1 r; stops when
  /// |r| < tolerance |b| or after `budget` iterations (the outcome says
  /// which). A and M symmetric positive (semi-)definite.
  template <typename Apply, typename Precondition>
  ConjugateGradientsOutcome conjugate_gradients(const Apply &apply, const Precondition &precondition,
                                                const Eigen::VectorXd &b, Eigen::VectorXd &x,
                                                const double tolerance, const unsigned budget)
  {
    ConjugateGradientsOutcome outcome;
    const double b_norm2 = b.squaredNorm();
    if (b_norm2 == 0.0)
      {
        x.setZero();
        return outcome;
      }
    Eigen::VectorXd r(b.size()), z(b.size()), d(b.size()), q(b.size());
    apply(x, q);
    r = b - q;
    const double threshold = tolerance * tolerance * b_norm2;
    double residual_norm2 = r.squaredNorm();
    if (residual_norm2 >= threshold)
      {
        precondition(r, z);
        d = z;
        double rz = r.dot(z);
        while (residual_norm2 >= threshold && outcome.iterations < budget)
          {
            apply(d, q);
            const double curvature = d.dot(q);
            if (!(curvature > 0.0))
              break; // no descent left (a mechanism, or round-off at the solution)
            const double alpha = rz / curvature;
            x += alpha * d;
            r -= alpha * q;
            residual_norm2 = r.squaredNorm();
            ++outcome.iterations;
            if (residual_norm2 < threshold)
              break; // converged: no preconditioning of the last residual (a solve saved)
            precondition(r, z);
            const double rz_next = r.dot(z);
            d = z + (rz_next / rz) * d;
            rz = rz_next;
          }
      }
    outcome.relative_residual = std::sqrt(residual_norm2 / b_norm2);
    return outcome;
  }
} // namespace swellcheck::dem

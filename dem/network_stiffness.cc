#include "dem/network_stiffness.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace swellcheck::dem
{
  void edge_offset(const Particles &p, const std::uint32_t q, const double ax, const double ay, double &ox,
                   double &oy)
  {
    const double c = std::cos(p.rotation[q]), s = std::sin(p.rotation[q]);
    ox = 0.5 * p.diameter[q] * (c * ax - s * ay);
    oy = 0.5 * p.diameter[q] * (s * ax + c * ay);
  }

  namespace
  {

    // The unknowns (u, v, theta of i, then of j) of a pair.
    std::array<Eigen::Index, 6> pair_dofs(const std::uint32_t i, const std::uint32_t j)
    {
      const Eigen::Index a = i, b = j;
      return {3 * a, 3 * a + 1, 3 * a + 2, 3 * b, 3 * b + 1, 3 * b + 2};
    }

    /// The three rows of B of a bond over its six unknowns.
    std::array<std::array<double, 6>, 3> bond_matrix(const BondRow &r)
    {
      return {{{r.nx, r.ny, r.normal_i, -r.nx, -r.ny, -r.normal_j},
               {-r.ny, r.nx, r.tangential_i, r.ny, -r.nx, -r.tangential_j},
               {0.0, 0.0, -1.0, 0.0, 0.0, 1.0}}};
    }
  } // namespace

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

  LinearisedNetwork::LinearisedNetwork(const Particles &particles, const Bonds &bonds,
                                       const BondStiffness &stiffness)
    : particles_(particles.size())
    , stiffness_(stiffness)
    , i_(bonds.i)
    , j_(bonds.j)
    , rows_(bonds.size())
  {
    for (std::size_t k = 0; k < bonds.size(); ++k)
      rows_[k] = bond_row(particles, bonds, k);
  }

  void LinearisedNetwork::add_contact(const std::uint32_t i, const std::uint32_t j, const double nx,
                                      const double ny)
  {
    contact_i_.push_back(i);
    contact_j_.push_back(j);
    contact_nx_.push_back(nx);
    contact_ny_.push_back(ny);
  }

  void LinearisedNetwork::add_pattern_pair(const std::uint32_t i, const std::uint32_t j)
  {
    pattern_i_.push_back(i);
    pattern_j_.push_back(j);
  }

  std::vector<std::uint64_t> LinearisedNetwork::pattern_keys() const
  {
    std::vector<std::uint64_t> keys;
    keys.reserve(i_.size() + contact_i_.size() + pattern_i_.size());
    for (std::size_t k = 0; k < i_.size(); ++k)
      keys.push_back(pair_key(i_[k], j_[k]));
    for (std::size_t k = 0; k < contact_i_.size(); ++k)
      keys.push_back(pair_key(contact_i_[k], contact_j_[k]));
    for (std::size_t k = 0; k < pattern_i_.size(); ++k)
      keys.push_back(pair_key(pattern_i_[k], pattern_j_[k]));
    std::sort(keys.begin(), keys.end());
    return keys;
  }

  void LinearisedNetwork::clear_contacts()
  {
    pattern_i_.clear();
    pattern_j_.clear();
    contact_i_.clear();
    contact_j_.clear();
    contact_nx_.clear();
    contact_ny_.clear();
  }

  LinearisedStrain LinearisedNetwork::strain(const std::size_t k, const Eigen::VectorXd &u) const
  {
    const BondRow &r = rows_[k];
    const auto index = pair_dofs(i_[k], j_[k]);
    const double du = u[index[0]] - u[index[3]], dv = u[index[1]] - u[index[4]];
    const double wi = u[index[2]], wj = u[index[5]];
    return {r.nx * du + r.ny * dv + r.normal_i * wi - r.normal_j * wj,
            -r.ny * du + r.nx * dv + r.tangential_i * wi - r.tangential_j * wj, wj - wi};
  }

  void LinearisedNetwork::apply(const Eigen::VectorXd &u, Eigen::VectorXd &y) const
  {
    y.setZero(u.size());
    for (std::size_t k = 0; k < rows_.size(); ++k)
      {
        const BondRow &r = rows_[k];
        const auto index = pair_dofs(i_[k], j_[k]);
        const LinearisedStrain e = strain(k, u);
        const double f_n = stiffness_.normal * e.d_n, f_t = stiffness_.tangential * e.d_t;
        const double moment = stiffness_.rotational * e.gamma;
        const double fx = f_n * r.nx - f_t * r.ny, fy = f_n * r.ny + f_t * r.nx;
        y[index[0]] += fx;
        y[index[1]] += fy;
        y[index[2]] += f_n * r.normal_i + f_t * r.tangential_i - moment;
        y[index[3]] -= fx;
        y[index[4]] -= fy;
        y[index[5]] += moment - f_n * r.normal_j - f_t * r.tangential_j;
      }
    for (std::size_t c = 0; c < contact_i_.size(); ++c)
      {
        const Eigen::Index i = 3 * Eigen::Index(contact_i_[c]), j = 3 * Eigen::Index(contact_j_[c]);
        const double nx = contact_nx_[c], ny = contact_ny_[c];
        const double f = stiffness_.normal * (nx * (u[i] - u[j]) + ny * (u[i + 1] - u[j + 1]));
        y[i] += f * nx;
        y[i + 1] += f * ny;
        y[j] -= f * nx;
        y[j + 1] -= f * ny;
      }
  }

  Eigen::VectorXd LinearisedNetwork::diagonal() const
  {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(Eigen::Index(3 * particles_));
    const std::array<double, 3> k = {stiffness_.normal, stiffness_.tangential, stiffness_.rotational};
    for (std::size_t b = 0; b < rows_.size(); ++b)
      {
        const auto rows = bond_matrix(rows_[b]);
        const auto index = pair_dofs(i_[b], j_[b]);
        for (int a = 0; a < 6; ++a)
          for (int m = 0; m < 3; ++m)
            d[index[a]] += k[m] * rows[m][a] * rows[m][a];
      }
    for (std::size_t c = 0; c < contact_i_.size(); ++c)
      {
        const Eigen::Index i = 3 * Eigen::Index(contact_i_[c]), j = 3 * Eigen::Index(contact_j_[c]);
        const double xx = stiffness_.normal * contact_nx_[c] * contact_nx_[c];
        const double yy = stiffness_.normal * contact_ny_[c] * contact_ny_[c];
        d[i] += xx;
        d[j] += xx;
        d[i + 1] += yy;
        d[j + 1] += yy;
      }
    return d;
  }

  void LinearisedNetwork::bond_scaled_rows(const std::size_t b, std::array<Eigen::Index, 6> &dofs,
                                           std::array<std::array<double, 6>, 3> &rows) const
  {
    const std::array<double, 3> k = {stiffness_.normal, stiffness_.tangential, stiffness_.rotational};
    const auto plain = bond_matrix(rows_[b]);
    dofs = pair_dofs(i_[b], j_[b]);
    for (int m = 0; m < 3; ++m)
      for (int a = 0; a < 6; ++a)
        rows[std::size_t(m)][std::size_t(a)] = std::sqrt(k[std::size_t(m)]) * plain[std::size_t(m)][std::size_t(a)];
  }

  void LinearisedNetwork::bond_block(const std::size_t b, std::array<Eigen::Index, 6> &dofs,
                                     std::array<double, 36> &block) const
  {
    const std::array<double, 3> k = {stiffness_.normal, stiffness_.tangential, stiffness_.rotational};
    const auto rows = bond_matrix(rows_[b]);
    dofs = pair_dofs(i_[b], j_[b]);
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 6; ++c)
        block[std::size_t(6 * a + c)] =
          k[0] * rows[0][a] * rows[0][c] + k[1] * rows[1][a] * rows[1][c] + k[2] * rows[2][a] * rows[2][c];
  }

  Eigen::SparseMatrix<double> LinearisedNetwork::assemble(const double shift) const
  {
    const Eigen::Index dofs = Eigen::Index(3 * particles_);
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(36 * (rows_.size() + contact_i_.size() + pattern_i_.size()) + std::size_t(dofs));
    std::array<Eigen::Index, 6> index;
    std::array<double, 36>      block;
    const auto add_block = [&]() {
      for (int a = 0; a < 6; ++a)
        for (int c = 0; c < 6; ++c)
          entries.emplace_back(index[std::size_t(a)], index[std::size_t(c)], block[std::size_t(6 * a + c)]);
    };
    for (std::size_t b = 0; b < rows_.size(); ++b)
      {
        bond_block(b, index, block);
        add_block();
      }
    // A contact's normal spring on the translations (positions 0, 1 of i and
    // 3, 4 of j in the pair's block); zeros elsewhere in the block.
    for (std::size_t c = 0; c < contact_i_.size(); ++c)
      {
        index = pair_dofs(contact_i_[c], contact_j_[c]);
        block.fill(0.0);
        const std::array<int, 4> at = {0, 1, 3, 4};
        const std::array<double, 4> row = {contact_nx_[c], contact_ny_[c], -contact_nx_[c], -contact_ny_[c]};
        for (int a = 0; a < 4; ++a)
          for (int m = 0; m < 4; ++m)
            block[std::size_t(6 * at[std::size_t(a)] + at[std::size_t(m)])] =
              stiffness_.normal * row[std::size_t(a)] * row[std::size_t(m)];
        add_block();
      }
    for (std::size_t c = 0; c < pattern_i_.size(); ++c)
      {
        index = pair_dofs(pattern_i_[c], pattern_j_[c]);
        block.fill(0.0);
        add_block();
      }
    for (Eigen::Index d = 0; d < dofs; ++d)
      entries.emplace_back(d, d, shift);
    Eigen::SparseMatrix<double> matrix(dofs, dofs);
    matrix.setFromTriplets(entries.begin(), entries.end());
    return matrix;
  }
} // namespace swellcheck::dem

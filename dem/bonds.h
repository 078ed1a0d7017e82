// Cohesive bonds, structure of arrays. Each bond stores, for both of its
// particles, the body-fixed edge point that coincided with the contact point
// when the bond formed (paper Fig. 1b), in the particle's own frame and in
// units of the particle's CURRENT radius: the edge point of particle i is
//   p_i = x_i + (D_i / 2) R(theta_i) (arm_x_i, arm_y_i).
// Scaling every position and diameter by one factor therefore maps both edge
// points of every bond onto each other exactly (a homothety acts on no bond).
#pragma once

#include "dem/incidence.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swellcheck::dem
{
  struct Particles;

  struct Bonds
  {
    std::vector<std::uint32_t> i, j;     ///< local particle indices
    std::vector<double> arm_i_x, arm_i_y; ///< edge point of i, body frame, / radius
    std::vector<double> arm_j_x, arm_j_y; ///< edge point of j, body frame, / radius
    std::vector<double> rotation_reference; ///< theta_j - theta_i at bonding
    /// Viscous coefficients (contact_damping.h), a cache of a function of
    /// the masses: refresh_bond_damping() fills it, and must be called again
    /// when the masses have changed (the Simulation does so at every series
    /// row and neighbour-list build).
    std::vector<double> damping_normal, damping_tangential, damping_rotational;
    bool damping_current = false;
    /// Each particle's bonds (incidence.h), a cache of i and j that add()
    /// and remove() mark stale.
    Incidence incidence;

    std::size_t size() const { return i.size(); }

    /// Bonds particles a and b in their current configuration: the contact
    /// point is on the line of centres in the middle of the overlap (or gap),
    /// so both edge points start on it and every action starts at zero
    /// (to round-off), whatever the overlap.
    void add(const Particles &particles, std::uint32_t a, std::uint32_t b);

    /// Bonds a and b with a given reference state: body-frame edge points
    /// per radius and theta_b - theta_a at bonding (a sample read back from
    /// file, or a bond whose reference is the touching state).
    void add(std::uint32_t a, std::uint32_t b, double arm_a_x, double arm_a_y, double arm_b_x,
             double arm_b_y, double rotation_reference_ab);

    /// Room for `bonds` bonds in every per-bond array filled by add().
    void reserve(std::size_t bonds);

    /// Removes bond k by moving the last bond into its place.
    void remove(std::size_t k);
  };
} // namespace swellcheck::dem

// Frictional contacts, structure of arrays: the candidate pairs within the
// neighbour skin that are not bonded, and every broken bond, with their
// tangential history.
//
// A broken bond keeps its bond's normal reference: the overlap (or gap) of
// the centres at which its normal spring was unloaded when it broke, as a
// fraction of r_i + r_j so that it follows the diameters (contact_forces.cc).
// Repulsion acts on the overlap beyond it, so the normal force does not jump
// at the rupture. Without this, a bond formed with an overlap (a
// polydisperse lattice, a compacted sample), or whose disks had rolled,
// would on breaking release a repulsion that it never stored: energy from
// nothing. For pairs that were never bonded it is zero. Broken
// bonds stay in the list for good (they are few); candidates come and go
// with the neighbour list.
#pragma once

#include "dem/incidence.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swellcheck::dem
{
  /// i < j packed into one sortable key.
  inline std::uint64_t pair_key(const std::uint32_t a, const std::uint32_t b)
  {
    return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
  }

  /// A touching contact's loads on its particles (evaluate_contacts' work).
  struct FrictionalLoad
  {
    double fx, fy;              ///< on j (on i the opposite)
    double torque_i, torque_j;  ///< subtracted from each particle's torque
    double energy_per_diameter; ///< added to both particles'
  };

  /// One particle's share of a contact's loads, in its incidence slot.
  struct EntryLoad
  {
    double fx, fy, torque, energy_per_diameter; ///< added to the particle's
  };

  struct FrictionalContacts
  {
    std::vector<std::uint32_t> i, j;             ///< local indices, i < j
    std::vector<double> tangential_displacement; ///< xi
    std::vector<double> reference_overlap;       ///< per (r_i + r_j); 0 unless a broken bond
    std::vector<std::uint8_t> broken_bond;       ///< 1: kept for good

    /// evaluate_contacts' work arrays, rebuilt when the pairs change: the
    /// particles' incidence, each contact's two slots in it (slot[2 k + side],
    /// side 0 for i), the loads in those slots (zero for a contact that does
    /// not act), and which contacts acted at the last evaluation.
    Incidence                  incidence;
    std::vector<std::uint32_t> slot;
    std::vector<EntryLoad>     entry_load;
    std::vector<unsigned char> acting;

    std::size_t size() const { return i.size(); }

    void add(std::uint32_t a, std::uint32_t b, double displacement = 0.0,
             double overlap_fraction = 0.0, bool from_broken_bond = false);

    /// Replaces the candidates by the given sorted, unique pair keys, keeping
    /// the history of pairs already present and every broken bond.
    void replace(const std::vector<std::uint64_t> &sorted_keys);
  };
} // namespace swellcheck::dem

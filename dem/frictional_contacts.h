// Candidate frictional contacts (pairs within the neighbour skin that are not
// bonded), with their tangential history, structure of arrays.
#pragma once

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

  struct FrictionalContacts
  {
    std::vector<std::uint32_t> i, j;             ///< local indices, i < j
    std::vector<double> tangential_displacement; ///< xi

    std::size_t size() const { return i.size(); }

    void add(std::uint32_t a, std::uint32_t b, double displacement = 0.0);

    /// Replaces the list by the given sorted, unique pair keys, keeping the
    /// history of pairs already present.
    void replace(const std::vector<std::uint64_t> &sorted_keys);
  };
} // namespace swellcheck::dem

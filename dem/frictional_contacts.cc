#include "dem/frictional_contacts.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace swellcheck::dem
{
  void FrictionalContacts::add(const std::uint32_t a, const std::uint32_t b, const double displacement,
                               const double overlap_fraction, const bool from_broken_bond)
  {
    i.push_back(std::min(a, b));
    j.push_back(std::max(a, b));
    tangential_displacement.push_back(displacement);
    reference_overlap.push_back(overlap_fraction);
    broken_bond.push_back(from_broken_bond ? 1 : 0);
    incidence.current = false;
  }

  void FrictionalContacts::replace(const std::vector<std::uint64_t> &sorted_keys)
  {
    std::vector<std::size_t> order(size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return pair_key(i[a], j[a]) < pair_key(i[b], j[b]);
    });
    FrictionalContacts merged;
    merged.i.reserve(sorted_keys.size());
    merged.j.reserve(sorted_keys.size());
    merged.tangential_displacement.reserve(sorted_keys.size());
    merged.reference_overlap.reserve(sorted_keys.size());
    merged.broken_bond.reserve(sorted_keys.size());
    // Union of the candidates and the old broken bonds, both in key order.
    std::size_t old = 0, candidate = 0;
    while (candidate < sorted_keys.size() || old < order.size())
      {
        const std::uint64_t old_key =
          old < order.size() ? pair_key(i[order[old]], j[order[old]]) : ~std::uint64_t(0);
        const std::uint64_t new_key = candidate < sorted_keys.size() ? sorted_keys[candidate] : ~std::uint64_t(0);
        if (old < order.size() && old_key < new_key)
          {
            const std::size_t k = order[old++];
            if (broken_bond[k])
              merged.add(i[k], j[k], tangential_displacement[k], reference_overlap[k], true);
            continue;
          }
        if (old < order.size() && old_key == new_key)
          {
            const std::size_t k = order[old++];
            merged.add(i[k], j[k], tangential_displacement[k], reference_overlap[k], broken_bond[k] != 0);
          }
        else
          merged.add(std::uint32_t(new_key >> 32), std::uint32_t(new_key & 0xffffffffu));
        ++candidate;
      }
    *this = std::move(merged);
  }
} // namespace swellcheck::dem

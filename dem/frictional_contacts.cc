#include "dem/frictional_contacts.h"

#include <algorithm>
#include <numeric>

namespace swellcheck::dem
{
  void FrictionalContacts::add(const std::uint32_t a, const std::uint32_t b, const double displacement)
  {
    i.push_back(std::min(a, b));
    j.push_back(std::max(a, b));
    tangential_displacement.push_back(displacement);
  }

  void FrictionalContacts::replace(const std::vector<std::uint64_t> &sorted_keys)
  {
    std::vector<std::size_t> order(size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return pair_key(i[a], j[a]) < pair_key(i[b], j[b]);
    });
    std::vector<std::uint32_t> new_i, new_j;
    std::vector<double> new_history;
    new_i.reserve(sorted_keys.size());
    new_j.reserve(sorted_keys.size());
    new_history.reserve(sorted_keys.size());
    std::size_t old = 0;
    for (const std::uint64_t key : sorted_keys)
      {
        while (old < order.size() && pair_key(i[order[old]], j[order[old]]) < key)
          ++old;
        const bool known = old < order.size() && pair_key(i[order[old]], j[order[old]]) == key;
        new_i.push_back(std::uint32_t(key >> 32));
        new_j.push_back(std::uint32_t(key & 0xffffffffu));
        new_history.push_back(known ? tangential_displacement[order[old]] : 0.0);
      }
    i.swap(new_i);
    j.swap(new_j);
    tangential_displacement.swap(new_history);
  }
} // namespace swellcheck::dem

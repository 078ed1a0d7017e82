// The incidence of a list of pairs (bonds, frictional contacts): for each
// particle, its pairs in ascending pair order, each entry 2 k + side (0: the
// particle is pair k's i, 1: its j). evaluate_contacts() gathers the pairs'
// loads through it, one particle at a time: the same sums in the same order
// as a serial loop over the pairs, whatever the thread count.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace swellcheck::dem
{
  struct Incidence
  {
    std::vector<std::uint32_t> offsets; ///< particle p's entries: entries[offsets[p] .. offsets[p + 1])
    std::vector<std::uint32_t> entries;
    bool current = false;               ///< false once the pairs change

    /// Whether it describes `particles` particles and is current.
    bool valid_for(const std::size_t particles) const { return current && offsets.size() == particles + 1; }

    /// Builds it from the pairs (i[k], j[k]), every index < particles.
    void build(const std::vector<std::uint32_t> &i, const std::vector<std::uint32_t> &j, const std::size_t particles)
    {
      offsets.assign(particles + 1, 0);
      for (std::size_t k = 0; k < i.size(); ++k)
        {
          assert(i[k] < particles && j[k] < particles);
          ++offsets[i[k] + 1];
          ++offsets[j[k] + 1];
        }
      for (std::size_t p = 0; p < particles; ++p)
        offsets[p + 1] += offsets[p];
      entries.resize(2 * i.size());
      std::vector<std::uint32_t> next(offsets.begin(), offsets.end() - 1);
      for (std::size_t k = 0; k < i.size(); ++k)
        {
          entries[next[i[k]]++] = std::uint32_t(2 * k);
          entries[next[j[k]]++] = std::uint32_t(2 * k + 1);
        }
      current = true;
    }

    std::size_t memory_bytes() const
    {
      return (offsets.capacity() + entries.capacity()) * sizeof(std::uint32_t);
    }
  };
} // namespace swellcheck::dem

// An order of particles along a space-filling curve (Morton's Z-order on a
// 2^16 x 2^16 grid over their bounding box): particles near each other in
// the plane are then mostly near each other in memory, so a contact loop
// over a sample whose order is random (the preparation places the disks
// largest first, anywhere) reads its particles from cache instead of memory.
#pragma once

#include "dem/particles.h"

#include <cstddef>
#include <vector>

namespace swellcheck::dem
{
  /// The indices of `particles` in Z-order of their centres (ties by index):
  /// a permutation; deterministic.
  std::vector<std::size_t> z_order(const Particles &particles);

  /// The particles taken in `order` (a permutation of their indices), every
  /// field moved with them; ids kept.
  Particles reordered(const Particles &particles, const std::vector<std::size_t> &order);
} // namespace swellcheck::dem

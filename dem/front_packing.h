// A dense geometric packing of disks about the origin, grown by an
// advancing front (Feng, Han and Owen, Int. J. Numer. Meth. Engng 56, 2003):
// the front is the closed chain of outermost disks; each new disk is put
// tangent to the front disk nearest the origin and its successor along the
// front, on the outside; where it would overlap a front disk, the front
// disks between are dropped from the front and the pair is tried again.
// Every disk but the first three touches exactly two disks placed before it,
// and none overlaps another (to round-off): no forces, no dynamics, and a
// cost of O(N log N) (the nearest front disk comes from a heap).
#pragma once

#include <vector>

namespace swellcheck::dem
{
  struct FrontPacking
  {
    std::vector<double> x, y; ///< centres, in the order of the diameters given
  };

  /// Packs disks of these diameters (at least 3, all > 0), in the given
  /// order, about the origin (the first three touch each other, centroid at
  /// the origin). Deterministic: the same diameters give the same centres.
  FrontPacking advancing_front_packing(const std::vector<double> &diameters);
} // namespace swellcheck::dem

// The radius of a disk sample from the second moment of area of its disks.
//
// Definition: with A = sum of the disks' areas and J = sum over disks of
// their polar second moment about the centre (A_i |x_i - c|^2 + A_i D_i^2/8),
// R = sqrt(2 J / A), the radius of the uniform disk with the same A and J.
// Why: it uses every particle, not the few on the edge, so its noise is small
// and it does not depend on which particles one calls the boundary; it moves
// exactly with a homothety; its offset from the outer envelope (a fraction of
// a diameter, from the looser packing at the edge) is constant in time, so
// R(t)/R(0) compares with the continuum's R(t)/R0.
#pragma once

#include "compare/contact_network.h"

#include <vector>

namespace swellcheck::compare
{
  /// The area-weighted centroid of the disks.
  Point area_centroid(const std::vector<Disk> &disks);

  /// R = sqrt(2 J / A) about `centre` (see above).
  double second_moment_radius(const std::vector<Disk> &disks, const Point &centre);
} // namespace swellcheck::compare

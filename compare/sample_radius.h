// The radius of a disk sample from the second moment of area of its disks.
//
// Two definitions:
// - the edge ring (what the checks use), measured by the DEM itself
//   (dem/simulation.cc, its one producer; compare reads it as
//   DemSnapshot::radius): the disks whose edge lies within D_max of R0 at
//   t = 0, and R(t)/R(0) the ratio of the mean distance of their edges
//   r_i + D_i/2 to the sample centre. Why: the continuum's R is the position
//   of the boundary, and this is the boundary, averaged over some hundred
//   disks so that its noise is small; it moves exactly with a homothety.
// - the second moment (here): with A = sum of the disks' areas and J = sum of
//   their polar second moments about the centre (A_i |x_i - c|^2 + A_i
//   D_i^2/8), R = sqrt(2 J / A), the uniform disk with the same A and J. It
//   uses every disk, but a swelling gradient changes the disks' areas, its
//   weights, unevenly: on the paper's gradient it runs ahead of the boundary
//   by some 7% of the radial strain, so it is reported, not checked.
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

// Pictures of the packing (the paper's Figs. 1a, 3 and 4), drawn by cairo
// on an SVG surface into memory: disks to scale, contacts as segments
// between the centres, in a frame with axes in units of D_min; the disks
// and contacts of a large sample as one embedded image (see
// vector_picture_element_limit).
#pragma once

#include "reports/report_inputs.h"

#include <cstddef>
#include <string>
#include <vector>

namespace swellcheck::reports
{
  /// The sample: disks to scale and the bonded contacts as lines (Fig. 1a).
  std::string sample_picture_svg(const SnapshotPicture &snapshot);

  /// Normal forces: tensile and compressive contacts in two colours, the
  /// line width proportional to |f_n| (Fig. 3).
  std::string normal_force_picture_svg(const SnapshotPicture &snapshot);

  /// Broken bonds at their positions, coloured by the time they broke, over
  /// the disks of `snapshot` (the final state), with a colour bar (Fig. 4).
  std::string crack_picture_svg(const SnapshotPicture &snapshot, const std::vector<BrokenBond> &breaks);

  /// The largest |f_n| of the snapshot's contacts (0 if none).
  double largest_normal_force(const SnapshotPicture &snapshot);

  /// The line width, in pixels, of the strongest contact in the force picture.
  constexpr double largest_force_line_width = 4.0;

  /// A snapshot of more disks and contacts than this is drawn as an image
  /// (PNG, `raster_pixels_per_point` pixels a point) inside the SVG's
  /// vector frame, axes and legend; fewer, as vector paths. Every picture
  /// stays an SVG document either way.
  constexpr std::size_t vector_picture_element_limit = 40000;
  constexpr double      raster_pixels_per_point      = 2.0;
} // namespace swellcheck::reports

#include "compare/sample_radius.h"

#include <cmath>
#include <stdexcept>

namespace swellcheck::compare
{
  Point area_centroid(const std::vector<Disk> &disks)
  {
    double area = 0.0, ax = 0.0, ay = 0.0;
    for (const auto &disk : disks)
      {
        const double a = disk.diameter * disk.diameter; // pi/4 cancels
        area += a;
        ax += a * disk.x;
        ay += a * disk.y;
      }
    if (!(area > 0.0))
      throw std::invalid_argument("area_centroid: no disk with a positive diameter");
    return {ax / area, ay / area};
  }

  double second_moment_radius(const std::vector<Disk> &disks, const Point &centre)
  {
    double area = 0.0, moment = 0.0;
    for (const auto &disk : disks)
      {
        const double a  = disk.diameter * disk.diameter; // pi/4 cancels in J/A
        const double dx = disk.x - centre.x, dy = disk.y - centre.y;
        area += a;
        moment += a * (dx * dx + dy * dy + disk.diameter * disk.diameter / 8.0);
      }
    if (!(area > 0.0))
      throw std::invalid_argument("second_moment_radius: no disk with a positive diameter");
    return std::sqrt(2.0 * moment / area);
  }
} // namespace swellcheck::compare

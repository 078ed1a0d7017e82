// The plain data the comparison layer reads from a DEM snapshot: disks and
// contact forces with their branch vectors. Filled by rundir/ (dem_data.h)
// from dem/ snapshots; nothing here runs a simulation.
#pragma once

#include <cstdint>
#include <vector>

namespace swellcheck::compare
{
  struct Point
  {
    double x = 0.0;
    double y = 0.0;
  };

  struct Disk
  {
    double x        = 0.0;
    double y        = 0.0;
    double diameter = 0.0;
  };

  /// One contact. The branch vector l is the vector from the centre of the
  /// first particle to the centre of the second; f is the force the first
  /// particle exerts on the second. With this pairing f . l > 0 for a
  /// compressive contact, so the stress sum_c f_i l_j / V is compression
  /// positive, as everywhere in swellcheck. The segment [start, start + l]
  /// along which the contribution is shared between annuli is l centred on
  /// the contact point (start = position - l/2): it runs between the two
  /// centres only when the contact point is their midpoint (equal disks).
  struct ContactForce
  {
    Point  position;   ///< the contact point: where the contribution is rotated to polar axes
    Point  start;      ///< position - l/2: start of the segment l centred on the contact point
    double lx = 0.0;   ///< branch vector, first centre -> second centre
    double ly = 0.0;
    double fx = 0.0;   ///< force on the second particle from the first
    double fy = 0.0;
    double normal_force = 0.0; ///< f_n, compression positive
    bool   bonded       = false;
    std::uint64_t first = 0, second = 0; ///< the particles' global ids
  };

  /// A broken bond (from dem/breaks.csv).
  struct BreakEvent
  {
    double time     = 0.0;
    Point  position;        ///< where the bond was
    double r_over_R = 0.0;  ///< its distance to the centre over the sample radius
    std::uint64_t first = 0, second = 0; ///< the bond's particles (global ids)
  };

  /// A 2x2 tensor, row-major: (xx, xy; yx, yy). Coarse-grained stresses of
  /// discrete systems need not be symmetric, so all four components are kept.
  struct Tensor2
  {
    double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;

    Tensor2 &operator+=(const Tensor2 &o)
    {
      xx += o.xx, xy += o.xy, yx += o.yx, yy += o.yy;
      return *this;
    }
    Tensor2 operator*(const double s) const { return {xx * s, xy * s, yx * s, yy * s}; }
  };
} // namespace swellcheck::compare

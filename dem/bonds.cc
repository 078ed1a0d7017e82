#include "dem/bonds.h"

#include "dem/particles.h"

#include <cassert>
#include <cmath>

namespace swellcheck::dem
{
  void Bonds::add(const Particles &particles, const std::uint32_t a, const std::uint32_t b)
  {
    assert(a != b && a < particles.size() && b < particles.size());
    const double lx = particles.x[b] - particles.x[a];
    const double ly = particles.y[b] - particles.y[a];
    const double length = std::hypot(lx, ly);
    const double nx = lx / length, ny = ly / length;
    const double radius_a = 0.5 * particles.diameter[a];
    const double radius_b = 0.5 * particles.diameter[b];
    const double overlap = radius_a + radius_b - length;
    const double distance_from_a = radius_a - 0.5 * overlap;
    const double cx = particles.x[a] + distance_from_a * nx;
    const double cy = particles.y[a] + distance_from_a * ny;

    // Edge point of a particle, rotated back into its body frame, per radius.
    const auto body_arm = [&](const std::uint32_t p, double &arm_x, double &arm_y) {
      const double rx = (cx - particles.x[p]) / (0.5 * particles.diameter[p]);
      const double ry = (cy - particles.y[p]) / (0.5 * particles.diameter[p]);
      const double c = std::cos(particles.rotation[p]), s = std::sin(particles.rotation[p]);
      arm_x = c * rx + s * ry;
      arm_y = -s * rx + c * ry;
    };
    double aix, aiy, ajx, ajy;
    body_arm(a, aix, aiy);
    body_arm(b, ajx, ajy);
    add(a, b, aix, aiy, ajx, ajy, particles.rotation[b] - particles.rotation[a]);
  }

  void Bonds::add(const std::uint32_t a, const std::uint32_t b, const double arm_a_x,
                  const double arm_a_y, const double arm_b_x, const double arm_b_y,
                  const double rotation_reference_ab)
  {
    i.push_back(a);
    j.push_back(b);
    arm_i_x.push_back(arm_a_x);
    arm_i_y.push_back(arm_a_y);
    arm_j_x.push_back(arm_b_x);
    arm_j_y.push_back(arm_b_y);
    rotation_reference.push_back(rotation_reference_ab);
    damping_normal.push_back(0.0);
    damping_tangential.push_back(0.0);
    damping_rotational.push_back(0.0);
    damping_current = false;
    incidence.current = false;
  }

  void Bonds::reserve(const std::size_t bonds)
  {
    for (auto *ends : {&i, &j})
      ends->reserve(bonds);
    for (auto *field : {&arm_i_x, &arm_i_y, &arm_j_x, &arm_j_y, &rotation_reference, &damping_normal,
                        &damping_tangential, &damping_rotational})
      field->reserve(bonds);
  }

  void Bonds::remove(const std::size_t k)
  {
    assert(k < size());
    const std::size_t last = size() - 1;
    i[k] = i[last];
    j[k] = j[last];
    arm_i_x[k] = arm_i_x[last];
    arm_i_y[k] = arm_i_y[last];
    arm_j_x[k] = arm_j_x[last];
    arm_j_y[k] = arm_j_y[last];
    rotation_reference[k] = rotation_reference[last];
    damping_normal[k] = damping_normal[last];
    damping_tangential[k] = damping_tangential[last];
    damping_rotational[k] = damping_rotational[last];
    i.pop_back();
    j.pop_back();
    arm_i_x.pop_back();
    arm_i_y.pop_back();
    arm_j_x.pop_back();
    arm_j_y.pop_back();
    rotation_reference.pop_back();
    damping_normal.pop_back();
    damping_tangential.pop_back();
    damping_rotational.pop_back();
    incidence.current = false;
  }

} // namespace swellcheck::dem

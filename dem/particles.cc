#include "dem/particles.h"

#include <algorithm>
#include <cmath>

namespace swellcheck::dem
{
  double disk_mass(const double diameter, const double density)
  {
    return density * M_PI * diameter * diameter / 4.0;
  }

  double disk_moment_of_inertia(const double mass, const double diameter)
  {
    return mass * diameter * diameter / 8.0;
  }

  std::size_t Particles::add(const std::uint64_t global_id,
                             const double x_centre,
                             const double y_centre,
                             const double disk_diameter,
                             const double density)
  {
    id.push_back(global_id);
    x.push_back(x_centre);
    y.push_back(y_centre);
    rotation.push_back(0.0);
    vx.push_back(0.0);
    vy.push_back(0.0);
    omega.push_back(0.0);
    diameter.push_back(disk_diameter);
    const double m = disk_mass(disk_diameter, density);
    mass.push_back(m);
    inertia.push_back(disk_moment_of_inertia(m, disk_diameter));
    return x.size() - 1;
  }

  void Particles::reserve(const std::size_t n)
  {
    for (auto *field : {&x, &y, &rotation, &vx, &vy, &omega, &diameter, &mass, &inertia})
      field->reserve(n);
    id.reserve(n);
  }

  void ParticleLoads::resize(const std::size_t n)
  {
    for (auto *field : {&fx, &fy, &torque, &energy_per_diameter})
      field->assign(n, 0.0);
  }

  void ParticleLoads::set_zero()
  {
    for (auto *field : {&fx, &fy, &torque, &energy_per_diameter})
      std::fill(field->begin(), field->end(), 0.0);
  }
} // namespace swellcheck::dem

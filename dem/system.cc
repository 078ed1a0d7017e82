#include "dem/system.h"

namespace swellcheck::dem
{
  void System::resize_work_arrays()
  {
    const std::size_t n = particles.size();
    loads.resize(n);
    swelling_rate.assign(n, 0.0);
    cos_rotation.assign(n, 1.0);
    sin_rotation.assign(n, 0.0);
    set_predicted_velocities_to_current();
  }

  void System::set_predicted_velocities_to_current()
  {
    vx_predicted    = particles.vx;
    vy_predicted    = particles.vy;
    omega_predicted = particles.omega;
  }
} // namespace swellcheck::dem

#include "dem/system.h"

namespace swellcheck::dem
{
  void System::resize_work_arrays()
  {
    const std::size_t n = particles.size();
    loads.resize(n);
    swelling_rate.assign(n, 0.0);
    packed.resize(n);
    set_predicted_velocities_to_current();
  }

  std::size_t System::memory_bytes() const
  {
    const Particles &p = particles;
    std::size_t bytes = vector_bytes(p.id);
    for (const auto *field : {&p.x, &p.y, &p.rotation, &p.vx, &p.vy, &p.omega, &p.diameter, &p.mass, &p.inertia,
                              &loads.fx, &loads.fy, &loads.torque, &loads.energy_per_diameter, &swelling_rate,
                              &vx_predicted, &vy_predicted, &omega_predicted,
                              &bonds.arm_i_x, &bonds.arm_i_y, &bonds.arm_j_x, &bonds.arm_j_y,
                              &bonds.rotation_reference, &contacts.tangential_displacement,
                              &contacts.reference_overlap})
      bytes += vector_bytes(*field);
    bytes += vector_bytes(packed) + bond_loads.memory_bytes() + vector_bytes(bonds.damping_normal) +
             vector_bytes(bonds.damping_tangential) + vector_bytes(bonds.damping_rotational) +
             bonds.incidence.memory_bytes();
    bytes += vector_bytes(bonds.i) + vector_bytes(bonds.j) + vector_bytes(contacts.i) + vector_bytes(contacts.j) +
             vector_bytes(contacts.broken_bond);
    return bytes;
  }

  void BondLoads::resize(const std::size_t bonds)
  {
    end.resize(2 * bonds);
    zeta.resize(bonds);
    tension.resize(bonds);
  }

  std::size_t BondLoads::memory_bytes() const
  {
    return vector_bytes(end) + vector_bytes(zeta) + vector_bytes(tension);
  }

  void System::set_predicted_velocities_to_current()
  {
    vx_predicted    = particles.vx;
    vy_predicted    = particles.vy;
    omega_predicted = particles.omega;
  }
} // namespace swellcheck::dem

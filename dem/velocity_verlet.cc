#include "dem/velocity_verlet.h"

#include <algorithm>
#include <cmath>

namespace swellcheck::dem
{
  void kick_and_drift(System &s, const double dt)
  {
    Particles &p = s.particles;
    const ParticleLoads &l = s.loads;
    const double half = 0.5 * dt;
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        const double inverse_mass = 1.0 / p.mass[k];
        const double ax = l.fx[k] * inverse_mass, ay = l.fy[k] * inverse_mass;
        const double alpha = l.torque[k] / p.inertia[k];
        p.vx[k] += half * ax;
        p.vy[k] += half * ay;
        p.omega[k] += half * alpha;
        s.vx_predicted[k] = p.vx[k] + half * ax;
        s.vy_predicted[k] = p.vy[k] + half * ay;
        s.omega_predicted[k] = p.omega[k] + half * alpha;
        p.x[k] += dt * p.vx[k];
        p.y[k] += dt * p.vy[k];
        p.rotation[k] += dt * p.omega[k];
      }
  }

  double finish_kick(System &s, const double dt)
  {
    Particles &p = s.particles;
    const ParticleLoads &l = s.loads;
    const double half = 0.5 * dt;
    double twice_kinetic = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        const double step_per_mass = half / p.mass[k];
        p.vx[k] += step_per_mass * l.fx[k];
        p.vy[k] += step_per_mass * l.fy[k];
        p.omega[k] += half * l.torque[k] / p.inertia[k];
        twice_kinetic += p.mass[k] * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]) +
                         p.inertia[k] * p.omega[k] * p.omega[k];
      }
    return 0.5 * twice_kinetic;
  }

  double kinetic_energy(const Particles &p)
  {
    double twice_kinetic = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k)
      twice_kinetic += p.mass[k] * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]) +
                       p.inertia[k] * p.omega[k] * p.omega[k];
    return 0.5 * twice_kinetic;
  }
} // namespace swellcheck::dem

#include "dem/velocity_verlet.h"

#include "dem/threads.h"

#include <algorithm>
#include <cmath>

namespace swellcheck::dem
{
  // The loops below are functions of their own whose arrays come as
  // restrict parameters: through the vectors, or through a lambda's
  // captures, the compiler reloads their data pointers at every item (a
  // store could alias them) and stores by scatter, or does not vectorise.

  namespace
  {
    void kick_and_drift_range(const std::size_t begin, const std::size_t end, const double dt,
                              const double *__restrict mass, const double *__restrict inertia,
                              const double *__restrict fx, const double *__restrict fy,
                              const double *__restrict torque, double *__restrict vx, double *__restrict vy,
                              double *__restrict omega, double *__restrict vx_predicted,
                              double *__restrict vy_predicted, double *__restrict omega_predicted,
                              double *__restrict x, double *__restrict y, double *__restrict rotation)
    {
      const double half = 0.5 * dt;
#pragma omp simd
      for (std::size_t k = begin; k < end; ++k)
        {
          const double inverse_mass = 1.0 / mass[k];
          const double ax = fx[k] * inverse_mass, ay = fy[k] * inverse_mass;
          const double alpha = torque[k] / inertia[k];
          vx[k] += half * ax;
          vy[k] += half * ay;
          omega[k] += half * alpha;
          vx_predicted[k] = vx[k] + half * ax;
          vy_predicted[k] = vy[k] + half * ay;
          omega_predicted[k] = omega[k] + half * alpha;
          x[k] += dt * vx[k];
          y[k] += dt * vy[k];
          rotation[k] += dt * omega[k];
        }
    }
  } // namespace

  void kick_and_drift(System &s, const double dt)
  {
    Particles &p = s.particles;
    const ParticleLoads &l = s.loads;
    for_each_range(p.size(), [&](const std::size_t begin, const std::size_t end) {
      kick_and_drift_range(begin, end, dt, p.mass.data(), p.inertia.data(), l.fx.data(), l.fy.data(),
                           l.torque.data(), p.vx.data(), p.vy.data(), p.omega.data(), s.vx_predicted.data(),
                           s.vy_predicted.data(), s.omega_predicted.data(), p.x.data(), p.y.data(),
                           p.rotation.data());
    });
  }

  namespace
  {
    /// finish_kick over items [begin, end): its own function so that the
    /// restrict qualifiers hold in the loop (through a lambda's captures GCC
    /// lost them and stored the velocities by scatter instructions).
    double finish_kick_block(const std::size_t begin, const std::size_t end, const double half,
                             const double *__restrict mass, const double *__restrict inertia,
                             const double *__restrict fx, const double *__restrict fy,
                             const double *__restrict torque, double *__restrict vx, double *__restrict vy,
                             double *__restrict omega)
    {
      double sum = 0.0;
#pragma omp simd reduction(+ : sum)
      for (std::size_t k = begin; k < end; ++k)
        {
          const double step_per_mass = half / mass[k];
          vx[k] += step_per_mass * fx[k];
          vy[k] += step_per_mass * fy[k];
          omega[k] += half * torque[k] / inertia[k];
          sum += mass[k] * (vx[k] * vx[k] + vy[k] * vy[k]) + inertia[k] * omega[k] * omega[k];
        }
      return sum;
    }
  } // namespace

  double finish_kick(System &s, const double dt)
  {
    Particles &p = s.particles;
    const ParticleLoads &l = s.loads;
    const double half = 0.5 * dt;
    const double twice_kinetic = sum_over_blocks(p.size(), [&](const std::size_t begin, const std::size_t end) {
      return finish_kick_block(begin, end, half, p.mass.data(), p.inertia.data(), l.fx.data(), l.fy.data(),
                               l.torque.data(), p.vx.data(), p.vy.data(), p.omega.data());
    });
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

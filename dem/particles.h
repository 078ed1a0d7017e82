// Particle state of 2D disks, structure of arrays: one flat vector per field,
// indexed by a local index; `id` carries the global id (DESIGN.md section 2:
// nothing assumes one process owns every particle).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace swellcheck::dem
{
  /// Mass of a disk of diameter D and areal density rho (2D: m = rho pi D^2/4).
  double disk_mass(double diameter, double density);

  /// Moment of inertia of a uniform disk about its centre: m D^2 / 8.
  double disk_moment_of_inertia(double mass, double diameter);

  struct Particles
  {
    std::vector<std::uint64_t> id;
    std::vector<double> x, y;          ///< centre position
    std::vector<double> rotation;      ///< theta, counter-clockwise, unwrapped
    std::vector<double> vx, vy;        ///< translational velocity
    std::vector<double> omega;         ///< angular velocity
    std::vector<double> diameter;
    std::vector<double> mass;
    std::vector<double> inertia;       ///< moment of inertia about the centre

    std::size_t size() const { return x.size(); }

    /// Appends a disk at rest with mass and inertia from its diameter.
    /// Returns its local index.
    std::size_t add(std::uint64_t global_id, double x, double y,
                    double diameter, double density);

    void reserve(std::size_t n);
  };

  /// Generalised forces on the particles, filled by the contact evaluation.
  struct ParticleLoads
  {
    std::vector<double> fx, fy, torque;
    /// dU/dD_i: derivative of the stored elastic energy with respect to the
    /// particle's diameter at fixed positions (the force conjugate to
    /// swelling; used for the work of swelling).
    std::vector<double> energy_per_diameter;

    void resize(std::size_t n);
    void set_zero();
  };
} // namespace swellcheck::dem

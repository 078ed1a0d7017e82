// Plain records a DEM run hands to the layers above (rundir/, compare/). Nothing
// here writes files: rundir/ writes dem/series.csv, dem/breaks.csv and the
// snapshots from these.
#pragma once

#include "dem/yield_surface.h"

#include <cstdint>
#include <string>
#include <vector>

namespace swellcheck::dem
{
  /// One row of dem/series.csv. Energies are cumulative from t = 0.
  struct SeriesRow
  {
    double        time;
    std::uint64_t step;
    double        radius;            ///< R: mean edge distance of the outer ring, scaled to R0 at t = 0
    double        radius_max;        ///< max over particles of r_i + D_i/2
    double        kinetic_energy;    ///< translational + rotational
    double        elastic_bond_energy;
    double        elastic_frictional_energy; ///< overlap and tangential springs of frictional contacts
    double        dissipated_by_damping;
    double        dissipated_by_friction;
    double        released_by_breaking;      ///< bond energy lost when bonds break
    double        work_of_swelling;          ///< elastic work of the diameter change
    double        kinetic_energy_of_mass_change; ///< only when mass follows the diameter
    double        balance_residual;  ///< E_kin + E_el + dissipated - work - E(0)
    std::uint64_t intact_bonds;
    std::uint64_t broken_bonds;
    std::uint64_t frictional_contacts; ///< touching, non-bonded
    double        max_zeta;          ///< over intact bonds
    double        max_tensile_force; ///< max of -f_n over intact bonds (0 if none tensile)
    double        mean_tensile_force; ///< mean of -f_n over tensile intact bonds
    double        net_force_x, net_force_y, net_torque; ///< sums over particles (free sample: 0)
    double        sum_force_magnitude; ///< sum over particles of |force|, scale for the net force
  };

  /// One row of dem/breaks.csv.
  struct BreakRecord
  {
    double        time;
    std::uint64_t step;
    std::uint64_t particle_i, particle_j; ///< global ids
    double        x, y;                   ///< contact point
    double        r_over_R;               ///< contact point's distance to the centre / current R
    double        normal_force, tangential_force, moment; ///< actions at breaking
    double        zeta;
    YieldTerm     dominant;
  };

  /// One contact of a snapshot. Forces are those exerted BY i ON j; the
  /// branch vector l = x_j - x_i, so sum over contacts of force (x) branch / V
  /// is the Love-Weber stress with compression positive.
  struct ContactRecord
  {
    std::uint64_t particle_i, particle_j; ///< global ids
    bool          bonded;
    double        normal_force;      ///< f_n (bond: E_n d_n; frictional: E_n overlap), compression > 0
    double        tangential_force;  ///< f_t along t = z x n (bond: E_t d_t)
    double        moment;            ///< bond: E_gamma gamma (0 for frictional)
    double        zeta;              ///< bond: yield function; frictional: NaN
    double        force_x, force_y;  ///< total force on j (springs, geometric term, damping)
    double        contact_x, contact_y;
    double        branch_x, branch_y;
  };

  struct ParticleSnapshot
  {
    std::vector<std::uint64_t> id;
    std::vector<double> x, y, diameter, vx, vy, omega, rotation;
  };

  struct Snapshot
  {
    double        time;
    std::uint64_t step;
    double        radius; ///< R as in SeriesRow
    ParticleSnapshot particles;
    std::vector<ContactRecord> contacts; ///< intact bonds, then touching frictional contacts
  };

  enum class StopReason
  {
    end_time,
    first_break,
    crack_through,
    /// Quasi-static only: no equilibrium could be found after a break (the
    /// network lost its stability); the run ends at the last equilibrium.
    equilibrium_lost
  };

  std::string to_string(StopReason reason);

  /// What the quasi-static solver did (network_solver.h); zeros for a
  /// dynamic run.
  struct EquilibriumStatistics
  {
    std::uint64_t solves            = 0; ///< equilibrate() calls
    std::uint64_t newton_iterations = 0;
    std::uint64_t linear_iterations = 0; ///< conjugate-gradient iterations, all solves
    std::uint64_t factorisations    = 0;
    std::uint64_t analyses          = 0; ///< of the pattern (ordering): when the pairs changed
    std::uint64_t bonds_taken_out   = 0; ///< broken bonds removed from a factorisation (Woodbury)
    std::uint64_t halvings          = 0; ///< steps halved by the line search
    std::uint64_t relaxations       = 0; ///< damped relaxations of a stalled iteration
    double        factorisation_s   = 0.0; ///< wall time spent factorising
    std::size_t   factor_nonzeros   = 0;   ///< of the last factorisation's L
  };

  struct RunResult
  {
    std::vector<SeriesRow>   series;
    std::vector<BreakRecord> breaks;
    std::vector<Snapshot>    snapshots;      ///< at the requested times
    Snapshot                 final_state;    ///< at the stop
    StopReason               stop_reason;
    double                   time_step;
    double                   critical_time_step;
    std::uint64_t            steps;
    std::uint64_t            neighbour_list_builds;
    /// The single-particle field's swelling particle (its id); -1 for the
    /// other fields. The one place that choice is made is the DEM's.
    std::int64_t             swelling_particle = -1;
    EquilibriumStatistics    equilibrium; ///< quasi-static runs
    std::string              stop_detail; ///< why an equilibrium_lost run stopped
  };
} // namespace swellcheck::dem

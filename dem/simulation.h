// The DEM run: a Sample and Parameters in, series rows, breaks and snapshots
// out (plain records, no files). Read run() first: it is the algorithm.
//
//   Simulation simulation(make_bonded_triangular_lattice(p.sample), p);
//   simulation.set_observer({...});          // optional streaming
//   const RunResult result = simulation.run();
//
// The time step is IntegrationParameters::time_step_fraction of
// critical_time_step() (time_step.h); a fraction above 1 is refused unless
// allow_unstable_time_step, and an instability (non-finite state, or
// mechanical energy beyond ten times all the energy ever put in) stops the
// run with NumericalInstability: an unstable run never returns results.
#pragma once

#include "dem/contact_forces.h"
#include "dem/crack_tracker.h"
#include "dem/energy.h"
#include "dem/neighbour_grid.h"
#include "dem/network_solver.h"
#include "dem/numerical_instability.h"
#include "dem/parameters.h"
#include "dem/records.h"
#include "dem/sample.h"
#include "dem/swelling.h"
#include "dem/system.h"

#include <functional>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace swellcheck::dem
{
  /// Optional callbacks, called as records are made (they are also returned).
  struct RunObserver
  {
    std::function<void(const SeriesRow &)>   on_series;
    std::function<void(const BreakRecord &)> on_break;
    std::function<void(const Snapshot &)>    on_snapshot;
    /// false: RunResult::snapshots keeps each requested snapshot's time,
    /// step and radius only, its particles and contacts handed to
    /// on_snapshot and dropped (a large run's snapshots need not all sit in
    /// memory). The final state is kept whole either way.
    bool keep_snapshots = true;
  };

  class Simulation
  {
  public:
    Simulation(Sample sample, Parameters parameters);

    void set_observer(RunObserver observer);

    /// Runs to the end condition and returns everything recorded. Once.
    RunResult run();

    double time_step() const { return time_step_; }
    double critical_time_step() const { return critical_time_step_; }
    double time() const { return time_; }
    const System &system() const { return system_; }
    const EnergyLedger &energy() const { return ledger_; }
    const SwellingFrame &frame() const { return frame_; }

    /// Heap bytes of the run's state: particles, bonds, contacts, neighbour
    /// grid and work arrays (not the recorded series and snapshots).
    std::size_t memory_bytes() const;

  private:
    /// The quasi-static method's state at one load: what a trial load
    /// starts from and what a rejected trial goes back to.
    struct LoadState
    {
      double time;
      std::vector<double> x, y, rotation, diameter, swelling_rate, energy_per_diameter;
      ContactEvaluation evaluation;
    };

    void run_dynamic();
    void run_quasi_static();
    LoadState save_load_state() const;
    void restore_load_state(const LoadState &state);
    /// Equilibrium at `time`, the diameters swollen from `start` by the
    /// trapezoidal rule on the rates; returns the evaluation at rest.
    ContactEvaluation equilibrium_at(double time, const LoadState &start, NetworkSolver &solver);
    /// From the state at time_ to the load `target` or to the first load
    /// at which a bond reaches its yield surface, whichever comes first; true
    /// if a bond did (the state is then there, the bond not yet broken).
    bool advance_load(double target, NetworkSolver &solver);
    /// Breaks, one at a time and re-solving at the same load, every bond at
    /// or beyond its yield surface (an avalanche); a run that ends at its
    /// first break breaks only the bonds at their surface now, unsolved.
    void break_yielding_bonds(NetworkSolver &solver);
    /// Books the increment from `from` to the current equilibrium: the
    /// swelling's work (trapezoidal rule on dU/dD, as the dynamic run) and
    /// the elastic energies.
    void book_load_state(const ContactEvaluation &at_rest, const LoadState &from);
    /// evaluation_ of the current state by the run's law (records and
    /// series); breaks nothing (every bond is inside its surface here).
    void refresh_evaluation();
    std::vector<double> load_targets() const;

    void index_particles();
    void choose_swelling_particle();
    void mark_outer_ring();
    void setup_contacts();
    void choose_time_step();
    void advance_one_step();
    void swell_particles();
    void update_neighbour_list();
    void book_breaks_from(std::size_t first);
    void check_stability() const;
    void record_series();
    void record_due_snapshots();
    Snapshot make_snapshot();
    bool end_condition_reached() const;
    double current_radius() const;
    double current_radius_max() const;

    Parameters    parameters_;
    ContactLaw    law_;
    System        system_;
    SwellingFrame frame_;
    NeighbourGrid grid_;
    std::vector<std::uint32_t> outer_ring_;
    double        outer_ring_initial_sum_ = 0.0;
    CrackTracker  cracks_;
    EnergyLedger  ledger_;
    ContactEvaluation evaluation_;

    std::unordered_map<std::uint64_t, std::uint32_t> local_index_;
    std::size_t   swelling_particle_ = 0;
    std::vector<double> previous_diameter_, previous_energy_per_diameter_;
    double        added_kinetic_step_ = 0.0;

    double        critical_time_step_ = 0.0;
    double        time_step_ = 0.0;
    double        time_ = 0.0;
    std::uint64_t step_ = 0;
    std::size_t   next_snapshot_ = 0;
    std::vector<double> snapshot_times_;
    std::vector<double> quasi_static_rates_; ///< s_i at the current load (quasi-static)
    /// Quasi-static: the positions at the start of the last increment, from
    /// which the next one's are extrapolated (its Newton iteration's start).
    std::vector<double> previous_x_, previous_y_, previous_rotation_;
    double previous_time_ = -1.0; ///< < 0: none yet

    bool        has_run_ = false;
    RunObserver observer_;
    RunResult   result_;
  };
} // namespace swellcheck::dem

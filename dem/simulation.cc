#include "dem/simulation.h"

#include "dem/threads.h"
#include "dem/time_step.h"
#include "dem/velocity_verlet.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <utility>

namespace swellcheck::dem
{
  namespace
  {
    /// The work of the swelling over [begin, end) in a step, by the
    /// trapezoidal rule on dU/dD (a function of its own, so that its
    /// restrict pointers let it vectorise).
    double swelling_work(const std::size_t begin, const std::size_t end,
                         const double *__restrict previous_energy_per_diameter,
                         const double *__restrict energy_per_diameter, const double *__restrict previous_diameter,
                         const double *__restrict diameter)
    {
      double work = 0.0;
#pragma omp simd reduction(+ : work)
      for (std::size_t k = begin; k < end; ++k)
        work += 0.5 * (previous_energy_per_diameter[k] + energy_per_diameter[k]) * (diameter[k] - previous_diameter[k]);
      return work;
    }
  } // namespace

  Simulation::Simulation(Sample sample, Parameters parameters)
    : parameters_(std::move(parameters))
    , law_(make_contact_law(parameters_.contact))
    , frame_{sample.centre_x, sample.centre_y, sample.initial_radius}
    , grid_(parameters_.integration.neighbour_skin *
            (sample.particles.size() ?
               *std::min_element(sample.particles.diameter.begin(), sample.particles.diameter.end()) :
               1.0))
    , cracks_(std::vector<bool>(sample.particles.size(), false), 0.0)
  {
    validate(parameters_);
    if (sample.particles.size() == 0)
      throw std::invalid_argument("DEM sample has no particles");
    if (!(sample.initial_radius > 0.0))
      throw std::invalid_argument("DEM sample: R0 must be > 0");
    system_.particles = std::move(sample.particles);
    system_.bonds     = std::move(sample.bonds);
    system_.resize_work_arrays();
    index_particles();
    choose_swelling_particle();
    mark_outer_ring();
    snapshot_times_ = parameters_.integration.snapshot_times;
    std::sort(snapshot_times_.begin(), snapshot_times_.end());
    setup_contacts();
    choose_time_step();
  }

  void Simulation::index_particles()
  {
    const Particles &p = system_.particles;
    for (std::size_t k = 0; k < p.size(); ++k)
      if (!local_index_.emplace(p.id[k], std::uint32_t(k)).second)
        throw std::invalid_argument("DEM sample: particle id " + std::to_string(p.id[k]) + " appears twice");
  }

  void Simulation::choose_swelling_particle()
  {
    const LoadingParameters &loading = parameters_.loading;
    if (loading.field != SwellingField::single_particle)
      return;
    if (loading.particle < 0)
      {
        swelling_particle_ = nearest_particle(system_.particles, frame_.centre_x, frame_.centre_y);
        return;
      }
    const auto found = local_index_.find(std::uint64_t(loading.particle));
    if (found == local_index_.end())
      throw std::invalid_argument("LoadingParameters::particle: no particle with id " +
                                  std::to_string(loading.particle));
    swelling_particle_ = found->second;
  }

  void Simulation::mark_outer_ring()
  {
    // The outer ring measures R and marks the edge for cracks: disks whose
    // edge is within D_max of R0.
    const Particles &p = system_.particles;
    const double d_max = *std::max_element(p.diameter.begin(), p.diameter.end());
    std::vector<bool> on_edge(p.size(), false);
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        const double edge = std::hypot(p.x[k] - frame_.centre_x, p.y[k] - frame_.centre_y) + 0.5 * p.diameter[k];
        if (edge >= frame_.initial_radius - d_max)
          {
            outer_ring_.push_back(std::uint32_t(k));
            outer_ring_initial_sum_ += edge;
            on_edge[k] = true;
          }
      }
    // The central region is at least one D_max in radius (small samples).
    cracks_ = CrackTracker(std::move(on_edge), std::max(parameters_.integration.crack_through_centre_radius,
                                                        d_max / frame_.initial_radius));
  }

  void Simulation::set_observer(RunObserver observer)
  {
    observer_ = std::move(observer);
  }

  RunResult Simulation::run()
  {
    if (has_run_)
      throw std::logic_error("Simulation::run() called twice: make a new Simulation");
    has_run_ = true;
    record_series();
    record_due_snapshots();
    if (parameters_.integration.method == IntegrationMethod::quasi_static)
      run_quasi_static();
    else
      run_dynamic();
    if (result_.series.empty() || result_.series.back().step != step_)
      record_series();
    result_.final_state        = make_snapshot();
    result_.time_step          = time_step_;
    result_.critical_time_step = critical_time_step_;
    result_.steps              = step_;
    result_.neighbour_list_builds = grid_.builds();
    result_.swelling_particle =
      parameters_.loading.field == SwellingField::single_particle
        ? std::int64_t(system_.particles.id[swelling_particle_])
        : -1;
    const EndCondition end     = parameters_.integration.end_condition;
    if (!result_.stop_detail.empty())
      result_.stop_reason = StopReason::equilibrium_lost;
    else if (end == EndCondition::first_break && !result_.breaks.empty())
      result_.stop_reason = StopReason::first_break;
    else if (end == EndCondition::crack_through && cracks_.through())
      result_.stop_reason = StopReason::crack_through;
    else
      result_.stop_reason = StopReason::end_time;
    return std::move(result_);
  }

  void Simulation::run_dynamic()
  {
    while (!end_condition_reached())
      {
        advance_one_step();
        if (step_ % std::max(1u, parameters_.integration.series_interval) == 0)
          record_series();
        record_due_snapshots();
      }
  }

  void Simulation::setup_contacts()
  {
    update_neighbour_list();
    evaluation_ = evaluate_contacts(system_, law_, 0.0, 0.0, 0, result_.breaks);
    book_breaks_from(0);
    ledger_.start(kinetic_energy(system_.particles), evaluation_);
  }

  void Simulation::choose_time_step()
  {
    const double fraction = parameters_.integration.time_step_fraction;
    if (!(fraction > 0.0) || !std::isfinite(fraction))
      throw std::invalid_argument("Integration/time step fraction must be a finite number > 0, not " +
                                  std::to_string(fraction));
    critical_time_step_ = dem::critical_time_step(system_, parameters_.contact);
    if (fraction > 1.0 && !parameters_.integration.allow_unstable_time_step)
      {
        std::ostringstream message;
        message << "Integration/time step fraction = " << fraction
                << " exceeds 1: the time step would be above the critical time step "
                << critical_time_step_
                << " of velocity-Verlet for this contact network (dem/time_step.h). "
                   "Use a fraction <= 1, or set allow unstable time step to force it.";
        throw std::invalid_argument(message.str());
      }
    time_step_ = fraction * critical_time_step_;
    // Quasi-static: no time step; the load step stands in for it.
    if (parameters_.integration.method == IntegrationMethod::quasi_static)
      time_step_ = parameters_.integration.load_step;
  }

  void Simulation::advance_one_step()
  {
    const double dt = time_step_;
    kick_and_drift(system_, dt);
    swell_particles();
    update_neighbour_list();
    const ContactEvaluation previous = evaluation_;
    const std::size_t breaks_before   = result_.breaks.size();
    // Masses that follow the diameters change the bonds' damping
    // coefficients: refreshed at every series interval (relative mass change
    // in between: 2 |s| dt x interval, ~1e-4 at the paper's rates).
    if (parameters_.loading.mass_follows_diameter && parameters_.loading.swelling_rate != 0.0 &&
        (step_ + 1) % std::max(1u, parameters_.integration.series_interval) == 0)
      system_.bonds.damping_current = false;
    evaluation_ = evaluate_contacts(system_, law_, dt, time_ + dt, step_ + 1, result_.breaks);

    double work_of_swelling = 0.0;
    if (parameters_.loading.swelling_rate != 0.0)
      {
        const Particles &p = system_.particles;
        work_of_swelling = sum_over_blocks(p.size(), [&](const std::size_t begin, const std::size_t end) {
          return swelling_work(begin, end, previous_energy_per_diameter_.data(),
                               system_.loads.energy_per_diameter.data(), previous_diameter_.data(),
                               p.diameter.data());
        });
      }
    const double kinetic = finish_kick(system_, dt);
    ledger_.book_step(kinetic, previous, evaluation_, dt, work_of_swelling, added_kinetic_step_);
    time_ += dt;
    ++step_;
    book_breaks_from(breaks_before);
    check_stability();
  }

  void Simulation::book_breaks_from(const std::size_t first)
  {
    if (first == result_.breaks.size())
      return;
    const double radius = current_radius();
    for (std::size_t b = first; b < result_.breaks.size(); ++b)
      {
        BreakRecord &record = result_.breaks[b];
        record.r_over_R = std::hypot(record.x - frame_.centre_x, record.y - frame_.centre_y) / radius;
        cracks_.add_break(local_index_.at(record.particle_i), local_index_.at(record.particle_j), record.r_over_R);
        if (observer_.on_break)
          observer_.on_break(record);
      }
  }

  void Simulation::swell_particles()
  {
    added_kinetic_step_ = 0.0;
    if (parameters_.loading.swelling_rate == 0.0)
      return;
    previous_diameter_           = system_.particles.diameter;
    previous_energy_per_diameter_ = system_.loads.energy_per_diameter;
    compute_swelling_rates(system_.particles, parameters_.loading, frame_, swelling_particle_,
                           system_.swelling_rate);
    added_kinetic_step_ = swell_diameters(system_.particles, system_.swelling_rate, time_step_,
                                          parameters_.loading.mass_follows_diameter);
  }

  void Simulation::update_neighbour_list()
  {
    update_frictional_contacts(system_, grid_);
  }

  std::size_t Simulation::memory_bytes() const
  {
    // unordered_map: a node (key, value, next pointer, cached hash) and a
    // bucket pointer per entry.
    const std::size_t index_bytes =
      local_index_.size() * (sizeof(std::uint64_t) + sizeof(std::uint32_t) + 2 * sizeof(void *)) +
      local_index_.bucket_count() * sizeof(void *);
    return system_.memory_bytes() + grid_.memory_bytes() + index_bytes + vector_bytes(outer_ring_) +
           vector_bytes(previous_diameter_) + vector_bytes(previous_energy_per_diameter_);
  }

  void Simulation::check_stability() const
  {
    const double mechanical = ledger_.mechanical();
    const double supplied = ledger_.initial_total + std::max(0.0, ledger_.work_of_swelling) +
                            ledger_.kinetic_of_mass_change;
    // Floor: 1e-12 of the energy of every particle's bonds at yield, so that
    // round-off in a state at rest is not taken for growth.
    const ContactParameters &c = parameters_.contact;
    const double floor = 1e-12 * double(system_.particles.size()) * c.normal_yield_force *
                         c.normal_yield_force / c.normal_stiffness;
    const double residual = ledger_.residual();
    const bool   finite   = std::isfinite(mechanical) && std::isfinite(residual);
    // Two signs of divergence: the energy grows past what was supplied, or
    // the balance (which a stable run closes to O(dt^2) plus a little per
    // rupture: ~1% of the supplied energy in the paper scenes) is off by half
    // of it, which catches a diverging run within a few steps, before it can
    // end on a break it caused.
    const bool grown    = mechanical > 10.0 * supplied + floor;
    const bool off      = std::abs(residual) > 0.5 * supplied + floor;
    if (finite && !grown && !off)
      return;
    std::ostringstream message;
    message << "numerical instability at t = " << time_ << " (step " << step_ << "): ";
    if (!finite)
      message << "the state is no longer finite";
    else if (grown)
      message << "mechanical energy " << mechanical << " exceeds ten times the energy supplied ("
              << supplied << ")";
    else
      message << "the energy balance is off by " << residual << ", over half the energy supplied ("
              << supplied << ")";
    message << "; time step " << time_step_ << " = " << parameters_.integration.time_step_fraction
            << " x critical " << critical_time_step_
            << ". Reduce Integration/time step fraction (<= 1 is stable).";
    throw NumericalInstability(message.str());
  }

  double Simulation::current_radius() const
  {
    const Particles &p = system_.particles;
    double sum = 0.0;
    for (const std::uint32_t k : outer_ring_)
      sum += std::hypot(p.x[k] - frame_.centre_x, p.y[k] - frame_.centre_y) + 0.5 * p.diameter[k];
    return frame_.initial_radius * sum / outer_ring_initial_sum_;
  }

  double Simulation::current_radius_max() const
  {
    const Particles &p = system_.particles;
    double largest = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k)
      largest = std::max(largest, std::hypot(p.x[k] - frame_.centre_x, p.y[k] - frame_.centre_y) + 0.5 * p.diameter[k]);
    return largest;
  }

  void Simulation::record_series()
  {
    SeriesRow row{};
    row.time                          = time_;
    row.step                          = step_;
    row.radius                        = current_radius();
    row.radius_max                    = current_radius_max();
    row.kinetic_energy                = ledger_.kinetic;
    row.elastic_bond_energy           = ledger_.elastic_bonds;
    row.elastic_frictional_energy     = ledger_.elastic_frictional;
    row.dissipated_by_damping         = ledger_.dissipated_by_damping;
    row.dissipated_by_friction        = ledger_.dissipated_by_friction;
    row.released_by_breaking          = ledger_.released_by_breaking;
    row.work_of_swelling              = ledger_.work_of_swelling;
    row.kinetic_energy_of_mass_change = ledger_.kinetic_of_mass_change;
    row.balance_residual              = ledger_.residual();
    row.intact_bonds                  = system_.bonds.size();
    row.broken_bonds                  = result_.breaks.size();
    row.frictional_contacts           = evaluation_.touching_contacts;
    row.max_zeta                      = evaluation_.max_zeta;
    row.max_tensile_force             = evaluation_.max_tensile_force;
    row.mean_tensile_force            = evaluation_.tensile_bonds ?
                                          evaluation_.sum_tensile_force / double(evaluation_.tensile_bonds) :
                                          0.0;
    const Particles &p = system_.particles;
    const ParticleLoads &l = system_.loads;
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        row.net_force_x += l.fx[k];
        row.net_force_y += l.fy[k];
        // Torque about the sample centre: spins plus moments of the forces.
        row.net_torque += l.torque[k] + (p.x[k] - frame_.centre_x) * l.fy[k] - (p.y[k] - frame_.centre_y) * l.fx[k];
        row.sum_force_magnitude += std::hypot(l.fx[k], l.fy[k]);
      }
    result_.series.push_back(row);
    if (observer_.on_series)
      observer_.on_series(row);
  }

  void Simulation::record_due_snapshots()
  {
    // A snapshot is taken at the end of the first step reaching its time.
    while (next_snapshot_ < snapshot_times_.size() && snapshot_times_[next_snapshot_] <= time_)
      {
        Snapshot snapshot = make_snapshot();
        if (observer_.on_snapshot)
          observer_.on_snapshot(snapshot);
        if (!observer_.keep_snapshots)
          {
            // Moved-from temporaries: `= {}` would keep the vectors' capacity.
            snapshot.particles = ParticleSnapshot();
            snapshot.contacts  = std::vector<ContactRecord>();
          }
        result_.snapshots.push_back(std::move(snapshot));
        ++next_snapshot_;
      }
  }

  Snapshot Simulation::make_snapshot()
  {
    Snapshot snapshot;
    snapshot.time   = time_;
    snapshot.step   = step_;
    snapshot.radius = current_radius();
    const Particles &p = system_.particles;
    snapshot.particles = {p.id, p.x, p.y, p.diameter, p.vx, p.vy, p.omega, p.rotation};
    // Re-evaluating the same state with a zero step reproduces this step's
    // actions exactly (histories and loads unchanged, no new rupture).
    std::vector<BreakRecord> breaks;
    // At most every bond and every frictional pair: one allocation, not a
    // doubling vector's 1.5 to 2 times (a third of a 100000-disk run's peak).
    snapshot.contacts.reserve(system_.bonds.size() + system_.contacts.size());
    evaluate_contacts(system_, law_, 0.0, time_, step_, breaks, &snapshot.contacts);
    if (!breaks.empty())
      throw std::logic_error("snapshot re-evaluation broke a bond");
    return snapshot;
  }

  bool Simulation::end_condition_reached() const
  {
    const IntegrationParameters &integration = parameters_.integration;
    if (time_ >= integration.end_time - 1e-9 * time_step_)
      return true;
    switch (integration.end_condition)
      {
        case EndCondition::end_time:
          return false;
        case EndCondition::first_break:
          return !result_.breaks.empty();
        case EndCondition::crack_through:
          return cracks_.through();
      }
    return false;
  }
} // namespace swellcheck::dem

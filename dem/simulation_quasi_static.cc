// The Simulation's quasi-static method (Integration/method = quasi-static):
// the load (the time of the swelling law) advances by increments, and at each
// load the disks are in static equilibrium (network_solver.h) instead of
// moving under damped dynamics. Breaks are events:
//  - zeta of every intact bond is a convex function of the load along a
//    linear load path (f_n linear, the squared terms convex), so a bond that
//    yields inside an increment does so at its end; the load at which the
//    first bond reaches zeta = 0 is then located inside the increment
//    (Illinois regula falsi, each trial an equilibrium), to 1e-10 in zeta or
//    1e-12 of the load;
//  - that bond breaks (it becomes a frictionless unilateral contact,
//    convert_broken_bond), the network is solved again at the same load, and
//    every bond then at or beyond its yield surface breaks in turn, the most
//    loaded first, each followed by a new equilibrium (an avalanche), before
//    the load grows again.
// The diameters follow the swelling law along the path: over an increment,
// D = D_start exp((s_start + s_end) dt / 2) with the rates s at the
// increment's ends (the trapezoidal rule; s depends on the positions, so
// the end's rates and its equilibrium are iterated to agreement). During an
// avalanche the load, and so the diameters, stay.
//
// Energy: the swelling's work is booked as in the dynamic run; a break
// releases its bond's energy (less what the new contact keeps), and the
// energy the network loses in re-equilibrating at fixed load, which the
// dynamics would dissipate by damping, is booked as dissipated by damping.
#include "dem/simulation.h"

#include "dem/numerical_instability.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace swellcheck::dem
{
  namespace
  {
    // A bond breaks at zeta >= -zeta_margin: the solver's zeta (library sine
    // and cosine) and the DEM loop's (series) differ by round-off, and a bond
    // that the loop's evaluation would break must not survive an avalanche.
    constexpr double zeta_margin = 1e-12;
    // A break's load is located until the bond is within this of its yield
    // surface (beyond it), or its bracket within load_resolution of the load.
    constexpr double zeta_resolution = 1e-10;
    constexpr double load_resolution = 1e-12;
    constexpr unsigned most_bracket_steps = 200;
    // Passes of the end rates' agreement with the end positions (two or
    // three: the rates move with the strain, 1e-3 of themselves).
    constexpr unsigned most_swelling_passes = 20;
    constexpr double   swelling_agreement = 1e-15; ///< on (s_end change) dt / 2
  } // namespace

  std::vector<double> Simulation::load_targets() const
  {
    const double end = parameters_.integration.end_time, step = parameters_.integration.load_step;
    std::vector<double> targets;
    for (double k = 1.0; k * step < end * (1.0 - 1e-12); k += 1.0)
      targets.push_back(k * step);
    for (const double t : snapshot_times_)
      if (t > 0.0 && t < end)
        targets.push_back(t);
    if (end > 0.0)
      targets.push_back(end);
    std::sort(targets.begin(), targets.end());
    std::vector<double> unique;
    for (const double t : targets)
      if (unique.empty() || t > unique.back() + 1e-12 * end)
        unique.push_back(t);
    return unique;
  }

  Simulation::LoadState Simulation::save_load_state() const
  {
    const Particles &p = system_.particles;
    return {time_, p.x, p.y, p.rotation, p.diameter, quasi_static_rates_, system_.loads.energy_per_diameter,
            evaluation_};
  }

  void Simulation::restore_load_state(const LoadState &state)
  {
    Particles &p = system_.particles;
    p.x                 = state.x;
    p.y                 = state.y;
    p.rotation          = state.rotation;
    p.diameter          = state.diameter;
    quasi_static_rates_ = state.swelling_rate;
  }

  ContactEvaluation Simulation::equilibrium_at(const double time, const LoadState &start, NetworkSolver &solver)
  {
    Particles &p = system_.particles;
    const double dt = time - start.time;
    // The end rates the diameters are swollen with: first those of the
    // positions the iteration starts from.
    std::vector<double> used;
    compute_swelling_rates(p, parameters_.loading, frame_, swelling_particle_, used);
    for (unsigned pass = 0;; ++pass)
      {
        for (std::size_t k = 0; k < p.size(); ++k)
          p.diameter[k] = start.diameter[k] * std::exp(0.5 * (start.swelling_rate[k] + used[k]) * dt);
        const ContactEvaluation at_rest = solver.equilibrate(system_, grid_);
        compute_swelling_rates(p, parameters_.loading, frame_, swelling_particle_, quasi_static_rates_);
        double change = 0.0;
        for (std::size_t k = 0; k < p.size(); ++k)
          change = std::max(change, std::abs(0.5 * (quasi_static_rates_[k] - used[k]) * dt));
        if (change <= swelling_agreement)
          return at_rest;
        if (pass + 1 == most_swelling_passes)
          {
            std::ostringstream message;
            message << "quasi-static run: at t = " << time << " the swelling rates and the equilibrium did not "
                    << "agree after " << most_swelling_passes << " passes (last change " << change
                    << " in log D): lower Integration/load step";
            throw NumericalInstability(message.str());
          }
        used = quasi_static_rates_;
      }
  }

  void Simulation::book_load_state(const ContactEvaluation &at_rest, const LoadState &from)
  {
    const Particles &p = system_.particles;
    const std::vector<double> &now = system_.loads.energy_per_diameter;
    double work = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k)
      work += 0.5 * (from.energy_per_diameter[k] + now[k]) * (p.diameter[k] - from.diameter[k]);
    ledger_.work_of_swelling += work;
    ledger_.kinetic            = 0.0;
    ledger_.elastic_bonds      = at_rest.elastic_bond_energy;
    ledger_.elastic_frictional = at_rest.elastic_frictional_energy;
  }

  bool Simulation::advance_load(const double target, NetworkSolver &solver)
  {
    const LoadState start = save_load_state();
    const MostLoadedBond at_start = most_loaded_bond(system_, law_);
    // The equilibrium path is nearly linear in the load: Newton starts from
    // the positions extrapolated along the last increment (it then needs
    // about half the iterations; the equilibrium is the residual's alone).
    Particles &p = system_.particles;
    if (previous_time_ >= 0.0 && time_ > previous_time_)
      {
        const double factor = (target - time_) / (time_ - previous_time_);
        for (std::size_t k = 0; k < p.size(); ++k)
          {
            p.x[k] += factor * (p.x[k] - previous_x_[k]);
            p.y[k] += factor * (p.y[k] - previous_y_[k]);
            p.rotation[k] += factor * (p.rotation[k] - previous_rotation_[k]);
          }
      }
    previous_x_        = start.x;
    previous_y_        = start.y;
    previous_rotation_ = start.rotation;
    previous_time_     = start.time;
    ContactEvaluation at_rest = equilibrium_at(target, start, solver);
    MostLoadedBond most = most_loaded_bond(system_, law_);
    if (!most.found || most.zeta < -zeta_margin)
      {
        book_load_state(at_rest, start);
        time_ = target;
        ++step_;
        return false;
      }
    // Bracket [lo, hi] of the first yield: g = zeta of the most loaded
    // bond, < 0 at the start (every bond held there), >= 0 at hi (or within
    // the margin below 0: then the break is at the target).
    double lo = start.time, g_lo = at_start.found ? at_start.zeta : -1.0;
    double hi = target, g_hi = most.zeta, last = target;
    int side = 0;
    for (unsigned trial = 0; trial < most_bracket_steps; ++trial)
      {
        if (g_hi <= zeta_resolution || hi - lo <= load_resolution * std::max(std::abs(hi), time_step_))
          break;
        double t = hi - g_hi * (hi - lo) / (g_hi - g_lo);
        if (!(t > lo && t < hi))
          t = 0.5 * (lo + hi);
        // From the latest trial's positions (the diameters from the start).
        at_rest = equilibrium_at(t, start, solver);
        last = t;
        const double g = most_loaded_bond(system_, law_).zeta;
        if (g >= 0.0)
          {
            hi = t;
            g_hi = g;
            if (side == 1)
              g_lo *= 0.5; // Illinois: the stale end's weight halves
            side = 1;
          }
        else
          {
            lo = t;
            g_lo = g;
            if (side == -1)
              g_hi *= 0.5;
            side = -1;
          }
      }
    if (last != hi)
      at_rest = equilibrium_at(hi, start, solver);
    book_load_state(at_rest, start);
    time_ = hi;
    ++step_;
    return true;
  }

  void Simulation::break_yielding_bonds(NetworkSolver &solver)
  {
    const YieldSurface surface(law_.strength);
    const Particles &p = system_.particles;
    // A run that ends at its first break ends there, as the dynamic run
    // ends in the step of its first break: the bonds at or beyond their
    // surface at the located load (one, or those that reach it together,
    // as a symmetric lattice's do; the most loaded first) break, and the
    // network is not solved again. Otherwise the whole avalanche, so that
    // the run ends in an equilibrium with every intact bond inside its
    // surface. (Stopped after the first break's re-solve, a run left bonds
    // beyond their surface, which the state's evaluation then broke: a
    // 100000-disk sample's run threw on it; that sample's whole avalanche
    // at its first load ran for more than ten minutes.)
    struct Yielded
    {
      std::size_t bond;
      BondAction  action;
      double      zeta;
    };
    // Breaks `yielded` (recorded in its order, converted from the highest
    // index down so that a removal moves no bond still to be converted),
    // lets `settle` give the state's evaluation after it, and books the
    // energy: released by the breaks (a new contact keeps its bond's
    // compression, if any: its overlap beyond its reference is d_n), the
    // rest of the change dissipated.
    const auto break_bonds = [&](std::vector<Yielded> yielded, const auto &settle) {
      const Bonds &b = system_.bonds;
      const double before   = ledger_.elastic_bonds + ledger_.elastic_frictional;
      double       released = 0.0;
      const std::size_t first = result_.breaks.size();
      for (const Yielded &y : yielded)
        {
          const BondAction &a = y.action;
          result_.breaks.push_back({time_, step_, p.id[b.i[y.bond]], p.id[b.j[y.bond]], a.contact_x, a.contact_y,
                                    0.0, a.f_n, a.f_t, a.moment, y.zeta, surface.dominant(a.f_n, a.f_t, a.moment)});
          const double kept = a.d_n > 0.0 ? 0.5 * law_.stiffness.normal * a.d_n * a.d_n : 0.0;
          released += a.energy - kept;
        }
      std::sort(yielded.begin(), yielded.end(), [](const Yielded &x, const Yielded &y) { return x.bond > y.bond; });
      for (const Yielded &y : yielded)
        convert_broken_bond(system_, y.bond, y.action.d_n);
      ledger_.released_by_breaking += released;
      book_breaks_from(first);
      const ContactEvaluation at_rest = settle();
      const double after = at_rest.elastic_bond_energy + at_rest.elastic_frictional_energy;
      ledger_.dissipated_by_damping += before - released - after;
      ledger_.elastic_bonds      = at_rest.elastic_bond_energy;
      ledger_.elastic_frictional = at_rest.elastic_frictional_energy;
      ++step_;
    };
    if (parameters_.integration.end_condition == EndCondition::first_break)
      {
        std::vector<Yielded> at_surface;
        for (std::size_t k = 0; k < system_.bonds.size(); ++k)
          {
            const BondAction a = bond_action_of(system_, k, law_.stiffness);
            const double zeta  = bond_yield_function(a, surface);
            if (zeta >= -zeta_margin)
              at_surface.push_back({k, a, zeta});
          }
        std::stable_sort(at_surface.begin(), at_surface.end(),
                         [](const Yielded &x, const Yielded &y) { return x.zeta > y.zeta; });
        break_bonds(std::move(at_surface), [&] {
          refresh_evaluation();
          return evaluation_;
        });
        return;
      }
    for (;;)
      {
        const MostLoadedBond most = most_loaded_bond(system_, law_);
        if (!most.found || most.zeta < -zeta_margin)
          return;
        break_bonds({{most.bond, bond_action_of(system_, most.bond, law_.stiffness), most.zeta}},
                    [&] { return solver.equilibrate(system_, grid_); });
      }
  }

  void Simulation::refresh_evaluation()
  {
    std::vector<BreakRecord> none;
    evaluation_ = evaluate_contacts(system_, law_, 0.0, time_, step_, none);
    if (!none.empty())
      throw std::logic_error("quasi-static run: a bond left inside its yield surface broke on re-evaluation");
  }

  void Simulation::run_quasi_static()
  {
    NetworkSolver solver(parameters_.contact, parameters_.integration.equilibrium_tolerance * parameters_.contact.normal_yield_force);
    Particles &p = system_.particles;
    // At rest: no velocity and, for the contact laws' damping, no rate in
    // the System (the swelling's rates drive the diameters only).
    std::fill(p.vx.begin(), p.vx.end(), 0.0);
    std::fill(p.vy.begin(), p.vy.end(), 0.0);
    std::fill(p.omega.begin(), p.omega.end(), 0.0);
    system_.set_predicted_velocities_to_current();
    system_.swelling_rate.assign(p.size(), 0.0);
    compute_swelling_rates(p, parameters_.loading, frame_, swelling_particle_, quasi_static_rates_);
    // The last equilibrium recorded, to end at if a later one is not found.
    struct Checkpoint
    {
      System            system;
      EnergyLedger      ledger;
      ContactEvaluation evaluation;
      CrackTracker      cracks;
      std::vector<double> rates;
      double            time;
      std::uint64_t     step;
      std::size_t       breaks;
    };
    const auto checkpoint = [&] {
      return Checkpoint{system_, ledger_, evaluation_, cracks_, quasi_static_rates_, time_, step_,
                        result_.breaks.size()};
    };
    Checkpoint last = checkpoint();
    try
      {
        for (const double target : load_targets())
          {
            while (time_ < target && !end_condition_reached())
              {
                if (advance_load(target, solver))
                  {
                    break_yielding_bonds(solver);
                    // The avalanche's jump is not the path's slope.
                    previous_time_ = -1.0;
                    compute_swelling_rates(p, parameters_.loading, frame_, swelling_particle_,
                                           quasi_static_rates_);
                  }
                refresh_evaluation();
                record_series();
                last = checkpoint();
              }
            record_due_snapshots();
            if (end_condition_reached())
              break;
          }
      }
    catch (const EquilibriumLost &lost)
      {
        // The run ends at its last equilibrium; the breaks of the load or
        // avalanche it could not follow are dropped with it.
        std::ostringstream detail;
        detail << "no equilibrium after t = " << last.time << " (" << result_.breaks.size() - last.breaks
               << " breaks into the next load or avalanche): " << lost.what();
        result_.stop_detail = detail.str();
        system_     = std::move(last.system);
        ledger_     = last.ledger;
        evaluation_ = last.evaluation;
        cracks_     = std::move(last.cracks);
        quasi_static_rates_ = std::move(last.rates);
        time_ = last.time;
        step_ = last.step;
        result_.breaks.resize(last.breaks);
        if (result_.series.empty() || result_.series.back().time != time_)
          record_series();
      }
    result_.equilibrium = solver.statistics();
  }
} // namespace swellcheck::dem

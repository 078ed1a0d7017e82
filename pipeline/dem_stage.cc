// The DEM stage: the scene's discrete simulation on its sample, written to
// DIR/SCENE/dem/.
#include "rundir/dem_contract.h"
#include "rundir/dem_data.h"
#include "rundir/dem_files.h"
#include "rundir/errors.h"
#include "rundir/version.h"
#include "pipeline/pipeline.h"
#include "pipeline/sample_moduli.h"

#include "dem/simulation.h"
#include "dem/threads.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <memory>
#include <optional>
#include <sstream>
#include <ostream>

namespace swellcheck::pipeline
{
  namespace
  {
    constexpr double largest_dem_steps = 1e7;
  } // namespace

  std::unique_ptr<dem::Simulation> admissible_simulation(const SceneRun &run, const dem::Sample &sample,
                                                         const dem::Parameters &parameters)
  {
    const Scene &scene = run.scene;
    if (parameters.loading.field == dem::SwellingField::single_particle && parameters.loading.particle >= 0 &&
        std::find(sample.particles.id.begin(), sample.particles.id.end(),
                  std::uint64_t(parameters.loading.particle)) == sample.particles.id.end())
      throw rundir::InputError(scene.source() + ": Loading/particle = " + scene.get("Loading", "particle") +
                               ": the sample has no disk with this id (" +
                               std::to_string(sample.particles.size()) + " disks; -1 chooses the one "
                               "nearest the centre)");
    std::unique_ptr<dem::Simulation> simulation;
    try
      {
        require_room_for_elastic_test(sample);
        simulation = std::make_unique<dem::Simulation>(sample, parameters);
      }
    catch (const std::invalid_argument &error) // e.g. Loading/particle not in the sample
      {
        throw rundir::InputError(scene.source() + ": " + error.what());
      }
    catch (const rundir::InputError &error)
      {
        throw rundir::InputError(scene.source() + ": " + error.what());
      }
    const bool dynamic = parameters.integration.method == dem::IntegrationMethod::dynamic;
    // A run of more steps than a machine gets through in an hour or so is
    // refused with the keys that set it.
    const double steps = parameters.integration.end_time / simulation->time_step();
    if (!dynamic && steps > largest_dem_steps)
      throw rundir::InputError(scene.source() + ": Integration/end time = " + scene.get("Integration", "end time") +
                               " takes " + std::to_string(static_cast<long long>(std::min(steps, 1e18))) +
                               " load steps of Integration/load step = " + scene.get("Integration", "load step") +
                               "; at most " + std::to_string(static_cast<long long>(largest_dem_steps)) +
                               ": raise the load step");
    if (dynamic && steps > largest_dem_steps)
      {
        std::ostringstream step;
        step << simulation->time_step();
        throw rundir::InputError(
          scene.source() + ": Integration/end time = " + scene.get("Integration", "end time") +
          " takes " + std::to_string(static_cast<long long>(std::min(steps, 1e18))) + " DEM steps of " +
          step.str() + " (Integration/time step fraction = " +
          scene.get("Integration", "time step fraction") + " of the critical step, which " +
          "Sample/density, minimum diameter and Contact/normal stiffness set); at most " +
          std::to_string(static_cast<long long>(largest_dem_steps)) +
          ": lower the end time or raise the time step fraction");
      }
    // The swelling of one step must stay well inside a bond's elastic range:
    // a pair's overlap changes by |alpha| D dt per step at most (the rate
    // field's largest value; alpha D^exponent with a size exponent), and a
    // bond yields at f_n^y / E_n. A larger step breaks bonds by the step,
    // not by the load (the paper's rate moves about 2e-4 of the range per step).
    // The quasi-static method locates each break inside its increment.
    if (dynamic)
    {
      const dem::Particles &p = sample.particles;
      double                largest_rate = 0.0;
      for (std::size_t k = 0; k < p.size(); ++k)
        largest_rate = std::max(largest_rate, std::abs(parameters.loading.swelling_rate) * p.diameter[k] *
                                                std::pow(p.diameter[k], parameters.loading.diameter_exponent));
      const double per_step      = largest_rate * simulation->time_step();
      const double elastic_range = parameters.contact.normal_yield_force / parameters.contact.normal_stiffness;
      if (!(per_step < elastic_range))
        {
          std::ostringstream message;
          message << scene.source() << ": Loading/swelling rate = " << scene.get("Loading", "swelling rate")
                  << " changes a bonded pair's overlap by up to " << per_step << " per DEM step of "
                  << simulation->time_step() << ", more than a bond's elastic range f_n^y / E_n = "
                  << elastic_range << " (Contact/normal yield force / normal stiffness): bonds would "
                     "break by the step, not by the load; lower the swelling rate (the paper's 2e-6 "
                     "moves about 2e-4 of the range per step)";
          throw rundir::InputError(message.str());
        }
    }
    // Compare's coarse graining: a central disk of Compare/inner radius, then
    // annuli of Compare/annulus width (both in D_min) out to the sample's
    // radius; the profiles need two annuli at least.
    const compare::Parameters compare = scene.compare_parameters();
    const double              d_min   = parameters.sample.minimum_diameter;
    if (!(d_min * (compare.inner_radius + 2.0 * compare.annulus_width) < sample.initial_radius))
      {
        std::ostringstream message;
        message << scene.source() << ": Compare/inner radius = " << scene.get("Compare", "inner radius")
                << " and Compare/annulus width = " << scene.get("Compare", "annulus width")
                << " (in D_min = " << d_min << ") leave fewer than two annuli inside the sample's radius R0 = "
                << sample.initial_radius << " (" << sample.initial_radius / d_min
                << " D_min): the inner radius plus two annulus widths must stay below it";
        throw rundir::InputError(message.str());
      }
    return simulation;
  }

  void run_dem_stage(const SceneRun &run)
  {
    dem::Sample           sample = read_run_sample(run); // read and checked once
    const dem::Parameters scene_parameters = run.scene.dem_parameters();
    dem::Parameters       parameters       = scene_parameters;
    // A mutant's DEM law is the simulation's only: the elastic test keeps
    // the scene's, as the continuum does.
    if (run.mutation && run.mutation->dem)
      run.mutation->dem(parameters);
    if (run.mutation && run.mutation->sample)
      run.mutation->sample(sample);
    const std::size_t     particles  = sample.particles.size();
    // Built to refuse a scene the sample cannot run, then freed: the
    // elastic test does not need its state, which had doubled the peak
    // memory of a large run; it is built again after the test.
    std::unique_ptr<dem::Simulation> simulation = admissible_simulation(run, sample, parameters);
    simulation.reset();
    // The separate elastic test of the same sample (compare's E_independent),
    // first: a sample too small for it is refused before the run writes
    // anything. Written after the run, with its results.
    const auto elastic_start = std::chrono::steady_clock::now();
    const rundir::ElasticTest elastic = [&] {
      try
        {
          return measure_sample_moduli(sample, scene_parameters.contact,
                                       run.scene.compare_parameters().independent_test_strain);
        }
      catch (const rundir::InputError &error)
        {
          throw rundir::InputError(run.scene.source() + ": " + error.what());
        }
    }();
    const std::chrono::duration<double> elastic_wall = std::chrono::steady_clock::now() - elastic_start;
    simulation = std::make_unique<dem::Simulation>(std::move(sample), parameters); // admitted above
    const auto start = std::chrono::steady_clock::now();
    // The snapshots go to their files as they come, staged until the run
    // has ended well (a run that throws leaves none of them).
    rundir::SnapshotFiles snapshot_files(run.directory, run.scene.output_parameters().write_vtu);
    dem::RunObserver      observer;
    observer.on_snapshot    = [&snapshot_files](const dem::Snapshot &s) { snapshot_files.add(s); };
    observer.keep_snapshots = false;
    if (run.progress_bar)
      {
        // Fraction of the end time simulated, and the time left at the rate so far.
        const double end_time = parameters.integration.end_time;
        observer.on_series = [&run, start, end_time](const dem::SeriesRow &row) {
          const double fraction = std::min(1.0, row.time / end_time);
          const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
          const int filled = int(30 * fraction);
          *run.log << "\r  dem [" << std::string(filled, '#') << std::string(30 - filled, '.') << "] "
                   << int(100 * fraction) << "%, t = " << int(row.time) << ", about "
                   << (fraction > 0 ? int(wall.count() * (1 - fraction) / fraction) : 0) << " s left   "
                   << std::flush;
        };
      }
    simulation->set_observer(observer);
    const dem::RunResult result = simulation->run(); // NumericalInstability: nothing is written
    if (run.progress_bar)
      *run.log << '\r' << std::string(72, ' ') << '\r';
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;

    rundir::write_dem_results(run.directory, result, snapshot_files);

    rundir::write_elastic_test(run.directory, elastic);
    *run.log << "  elastic test: E = " << elastic.moduli.youngs << ", nu = " << elastic.moduli.poisson
             << " (" << elastic_wall.count() << " s)\n";
    const double particle_steps = double(result.steps) * double(particles);
    // The loop's own time: the requested snapshots were written during it.
    const double stepping_s = wall.count() - snapshot_files.seconds_writing();
    nlohmann::json info = {
      // The DEM contract's keys (docs/dem-contract.md): who wrote these files.
      {"engine", "swellcheck"},
      {"engine_version", rundir::version_line()},
      {"dem_contract", rundir::dem_contract_version},
      {"stop_reason", dem::to_string(result.stop_reason)},
      {"end_time", result.final_state.time},
      {"time_step", result.time_step},
      {"critical_time_step", result.critical_time_step},
      {"steps", result.steps},
      {"breaks", result.breaks.size()},
      {"snapshots", result.snapshots.size() + 1},
      {"wall_s", wall.count()},
      {"snapshot_files_s", snapshot_files.seconds_writing()},
      // The threads the loops ran on: one below dem::parallel_threshold.
      {"threads", dem::run_in_parallel(particles) ? dem::thread_count() : 1u},
      {"particle_steps_per_second", stepping_s > 0.0 ? particle_steps / stepping_s : 0.0},
      {"method", dem::to_string(parameters.integration.method)}};
    if (parameters.integration.method == dem::IntegrationMethod::quasi_static)
      info["quasi_static"] = {{"load_step", parameters.integration.load_step},
                              {"equilibrium_tolerance", parameters.integration.equilibrium_tolerance},
                              {"equilibria", result.equilibrium.solves},
                              {"newton_iterations", result.equilibrium.newton_iterations},
                              {"conjugate_gradient_iterations", result.equilibrium.linear_iterations},
                              {"factorisations", result.equilibrium.factorisations},
                              {"pattern_analyses", result.equilibrium.analyses},
                              {"bonds_taken_out_of_factorisations", result.equilibrium.bonds_taken_out},
                              {"factorisation_s", result.equilibrium.factorisation_s},
                              {"factor_nonzeros", result.equilibrium.factor_nonzeros},
                              {"line_search_halvings", result.equilibrium.halvings},
                              {"relaxations", result.equilibrium.relaxations}};
    if (!result.stop_detail.empty())
      info["stop_detail"] = result.stop_detail;
    if (result.swelling_particle >= 0)
      info["swelling_particle"] = result.swelling_particle;
    run.directory.write_text("dem/run.json", info.dump(2) + "\n");
    if (parameters.integration.method == dem::IntegrationMethod::quasi_static)
      *run.log << "  dem (quasi-static): " << result.steps << " loads (load step " << result.time_step << "), "
               << result.equilibrium.solves << " equilibria, " << result.equilibrium.newton_iterations << " Newton and "
               << result.equilibrium.linear_iterations << " conjugate-gradient iterations, " << result.equilibrium.factorisations
               << " factorisations";
    else
      *run.log << "  dem: " << result.steps << " steps of " << result.time_step << " ("
               << result.time_step / result.critical_time_step << " of critical)";
    *run.log << ", stopped at t = " << result.final_state.time << " (" << dem::to_string(result.stop_reason)
             << "), " << result.breaks.size() << " broken bonds, " << wall.count() << " s ("
             << snapshot_files.seconds_writing() << " s of it writing snapshots)\n";
    if (!result.stop_detail.empty())
      *run.log << "  dem: " << result.stop_detail << "\n";
  }
  void use_threads(const unsigned threads)
  {
    dem::set_thread_count(threads);
  }

  unsigned available_cores()
  {
    return dem::available_cores();
  }
} // namespace swellcheck::pipeline

// DEM inner-loop benchmarks (not tests), before any rupture:
//   DemGradientSwelling: a bonded 1133-disk lattice (R0 ~ 18 mean
//     diameters) under gradient swelling, one thread;
//   DemPaperSample/STEPS: the embedded paper sample (1133 disks, 2116 bonds)
//     with the paper-swelling scene's laws and time step, one thread: the
//     figure tests/bench/lammps/ sets against LAMMPS;
//   DemThreadScaling/N/THREADS: lattices of N disks on 1 and 2 threads.
//   cmake --build build -j1 --target swellcheck-bench
//   ./build/tests/bench/swellcheck-bench --benchmark_filter=Dem
// Counters: particle_steps_per_second, bond_evaluations_per_second,
// bytes_per_particle (all run state, contacts included; target < 1 KB).
#include "dem/lattice_sample.h"
#include "dem/simulation.h"
#include "dem/threads.h"
#include "pipeline/embedded_data.h"
#include "pipeline/scene.h"
#include "rundir/sample_files.h"

#include <benchmark/benchmark.h>

namespace
{
  using namespace swellcheck::dem;

  /// Runs `steps` steps of `sample` under `parameters` per iteration.
  void run_steps(benchmark::State &state, const Sample &sample, Parameters parameters, const std::uint64_t steps)
  {

    double particle_steps = 0.0, bond_evaluations = 0.0, bytes_per_particle = 0.0;
    for (auto _ : state)
      {
        state.PauseTiming();
        {
          // Its time step only: gone before the measured run is built.
          const Simulation probe(sample, parameters);
          parameters.integration.end_time = double(steps) * probe.time_step();
        }
        Simulation simulation(sample, parameters);
        state.ResumeTiming();
        const RunResult result = simulation.run();
        state.PauseTiming();
        if (!result.breaks.empty())
          state.SkipWithError("a bond broke: the benchmark is meant to run before failure");
        particle_steps += double(sample.particles.size()) * double(result.steps);
        bond_evaluations += double(simulation.system().bonds.size()) * double(result.steps);
        bytes_per_particle = double(simulation.memory_bytes()) / double(sample.particles.size());
        state.ResumeTiming();
      }
    state.counters["particle_steps_per_second"] = benchmark::Counter(particle_steps, benchmark::Counter::kIsRate);
    state.counters["bond_evaluations_per_second"] = benchmark::Counter(bond_evaluations, benchmark::Counter::kIsRate);
    state.counters["bytes_per_particle"] = bytes_per_particle;
    state.counters["particles"] = double(sample.particles.size());
    state.counters["bonds"] = double(sample.bonds.size());
    state.counters["threads"] = double(thread_count());
  }

  Sample swelling_lattice(const unsigned particles)
  {
    SampleParameters sample_parameters;
    sample_parameters.particles = particles;
    sample_parameters.diameter_ratio = 1.2;
    return make_bonded_triangular_lattice(sample_parameters);
  }

  Parameters gradient_swelling()
  {
    Parameters parameters;
    parameters.loading.swelling_rate = 1e-5;
    parameters.integration.end_condition = EndCondition::end_time;
    parameters.integration.series_interval = 100;
    return parameters;
  }

  void DemGradientSwelling(benchmark::State &state)
  {
    set_thread_count(1);
    run_steps(state, swelling_lattice(1133), gradient_swelling(), std::uint64_t(state.range(0)));
  }

  void DemPaperSample(benchmark::State &state)
  {
    namespace pipeline = swellcheck::pipeline;
    set_thread_count(1);
    const auto scene = pipeline::Scene::load("paper-swelling");
    Parameters parameters = scene.dem_parameters();
    parameters.integration.end_condition = EndCondition::end_time;
    parameters.integration.snapshot_times.clear();
    const auto text = [](const char *name) { return std::string(*pipeline::embedded_file(name)); };
    const Sample sample = swellcheck::rundir::read_sample(
      {text("paper-sample/particles.csv"), text("paper-sample/bonds.csv"), text("paper-sample/sample.json")},
      "embedded sample", parameters.sample);
    run_steps(state, sample, parameters, std::uint64_t(state.range(0)));
  }

  void DemThreadScaling(benchmark::State &state)
  {
    set_thread_count(unsigned(state.range(1)));
    const Sample sample = swelling_lattice(unsigned(state.range(0)));
    // About the same work per size: 2e6 particle-steps.
    run_steps(state, sample, gradient_swelling(), std::max<std::uint64_t>(20, 2000000 / sample.particles.size()));
    set_thread_count(0);
  }
} // namespace

BENCHMARK(DemGradientSwelling)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(DemPaperSample)->Arg(2000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(DemThreadScaling)
  ->ArgsProduct({{1133, 4000, 20000, 100000}, {1, 2}})
  ->Unit(benchmark::kMillisecond)
  ->Iterations(3);

// DEM inner-loop benchmark (not a test): a bonded ~1100-disk lattice
// (R0 ~ 18 mean diameters) under gradient swelling, before any rupture.
//   cmake --build build -j1 --target swellcheck-bench
//   ./build/tests/bench/swellcheck-bench --benchmark_filter=Dem
// Counters: particle_steps_per_second (target >= 1e7 on one core,
// Release), bond_evaluations_per_second, bytes_per_particle (all run state,
// contacts included; target < 1 KB).
#include "dem/lattice_sample.h"
#include "dem/simulation.h"

#include <benchmark/benchmark.h>

namespace
{
  using namespace swellcheck::dem;

  void DemGradientSwelling(benchmark::State &state)
  {
    SampleParameters sample_parameters;
    sample_parameters.particles = 1133;
    sample_parameters.diameter_ratio = 1.2;
    const Sample sample = make_bonded_triangular_lattice(sample_parameters);
    Parameters parameters;
    parameters.loading.swelling_rate = 1e-5;
    parameters.integration.end_condition = EndCondition::end_time;
    parameters.integration.series_interval = 100;
    const std::uint64_t steps = std::uint64_t(state.range(0));

    double particle_steps = 0.0, bond_evaluations = 0.0, bytes_per_particle = 0.0;
    for (auto _ : state)
      {
        state.PauseTiming();
        Simulation probe(sample, parameters);
        parameters.integration.end_time = double(steps) * probe.time_step();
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
  }
} // namespace

BENCHMARK(DemGradientSwelling)->Arg(2000)->Unit(benchmark::kMillisecond);

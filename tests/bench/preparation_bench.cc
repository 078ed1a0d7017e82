// Sample preparation benchmark (not a test): the paper's preparation
// (placement, compaction, bonding, relaxation) of N disks.
//   ./build/tests/bench/swellcheck-bench --benchmark_filter=SamplePreparation
// Counters: the steps of each stage, and particle_steps_per_second over
// both (the wall time includes the placement and the bonding, a small
// part). The relaxation's steps should grow about as R0 ~ sqrt(N) (its
// background drag, dem/static_relaxation.h), the compaction's faster.
#include "dem/sample_preparation.h"

#include <benchmark/benchmark.h>

namespace
{
  using namespace swellcheck::dem;

  void SamplePreparationOfNDisks(benchmark::State &state)
  {
    SampleParameters sample;
    sample.particles = unsigned(state.range(0));
    sample.placement = state.range(1) ? Placement::front : Placement::random;
    double compaction = 0.0, relaxation = 0.0, solid_fraction = 0.0, coordination = 0.0;
    for (auto _ : state)
      {
        const PreparedSample prepared = SamplePreparation(sample, ContactParameters{}).run();
        compaction = 0.0;
        for (std::size_t k = 0; k + 1 < prepared.stages.size(); ++k)
          compaction += double(prepared.stages[k].steps);
        relaxation = double(prepared.stages.back().steps);
        solid_fraction = prepared.statistics.solid_fraction;
        coordination = prepared.statistics.coordination_without_rattlers;
        benchmark::DoNotOptimize(prepared.sample.particles.x.data());
      }
    state.counters["compaction_steps"]  = compaction;
    state.counters["relaxation_steps"]  = relaxation;
    state.counters["solid_fraction"]    = solid_fraction;
    state.counters["coordination"]      = coordination;
    state.counters["particle_steps_per_second"] = benchmark::Counter(
      double(state.iterations()) * double(sample.particles) * (compaction + relaxation),
      benchmark::Counter::kIsRate);
  }
} // namespace

// Second argument: the placement, 0 random (the paper's), 1 front.
BENCHMARK(SamplePreparationOfNDisks)
  ->ArgsProduct({{300, 1133, 4000}, {0, 1}})
  ->Args({20000, 0})
  ->Args({20000, 1})
  ->Unit(benchmark::kSecond)
  ->Iterations(1);

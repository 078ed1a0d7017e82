// Cost of reading a scene: declaring every parameter and parsing a file.
// Paid once per stage; here to keep start-up cheap as parameters grow.
#include "pipeline/scene.h"

#include <benchmark/benchmark.h>

namespace
{
  void scene_load_builtin(benchmark::State &state)
  {
    for (auto _ : state)
      {
        auto scene = swellcheck::pipeline::Scene::load("paper-shrinkage");
        benchmark::DoNotOptimize(scene.dem_parameters());
      }
  }
  BENCHMARK(scene_load_builtin);
} // namespace

// `swellcheck verify` with its scenes side by side: each scene runs in a
// child swellcheck process (`verify SCENE --part I/N`), as many at once as
// asked; their progress is relayed scene by scene, in order, when each ends,
// and the run index is written once all have. Processes, not threads: the
// stages share no state then (deal.II, SUNDIALS, GSL, cairo and gnuplot run
// as they do alone), and a scene that crashes takes only itself down.
#pragma once

#include "pipeline/pipeline.h"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace swellcheck::app
{
  /// Runs the scenes, `jobs` at a time (1: one after another in this process,
  /// pipeline::run_verify), each child with `threads` DEM threads (0: the
  /// cores shared out between the jobs). Returns the exit status: 2 if a
  /// scene's input was bad, else 3 if a stage is not built, else 1 if a
  /// check or a run failed, else 0.
  int run_verify_side_by_side(const std::vector<std::string> &scenes,
                              const std::filesystem::path    &out,
                              std::ostream                   &log,
                              const pipeline::VerifyOptions  &options,
                              unsigned                        jobs,
                              unsigned                        threads);
} // namespace swellcheck::app

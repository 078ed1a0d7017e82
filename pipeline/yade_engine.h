// The engine adapter for YADE (Debian package `yade`): the scene exported as
// a self-contained YADE script that writes the DEM contract's files
// (docs/dem-contract.md), and the DEM stage run by YADE through it. The
// script's own header says where YADE's model differs from swellcheck's.
#pragma once

#include "pipeline/pipeline.h"

#include <filesystem>
#include <string>

namespace swellcheck::pipeline
{
  /// The script (pipeline/yade/run_scene.py with the scene and its sample in
  /// it) for `run` on `sample`. Throws rundir::InputError when the scene
  /// cannot run on the sample (admissible_simulation).
  std::string yade_script(const SceneRun &run, const dem::Sample &sample);

  /// `swellcheck export yade SCENE --out DIR` (run: DIR/SCENE-yade, beside
  /// swellcheck's own DIR/SCENE): the run's sample (the sample stage, if it
  /// has none) and DIR/SCENE-yade/yade/run_scene.py, which writes
  /// DIR/SCENE-yade/dem/. Returns the script's path.
  std::filesystem::path run_export_yade_stage(const SceneRun &run);

  /// The yade command: $SWELLCHECK_YADE if set, else `yade` on the PATH;
  /// empty if neither is there.
  std::string yade_command();

  /// The DEM stage run by YADE: exports the script, runs it in batch mode
  /// (`yade -n -x -j1`, its output in DIR/SCENE/yade/yade.log) and checks
  /// the DEM contract of what it wrote into DIR/SCENE/dem/. Throws
  /// rundir::NotBuiltYet when yade is not installed, std::runtime_error
  /// when its run fails (with the log's tail).
  void run_yade_dem_stage(const SceneRun &run);
} // namespace swellcheck::pipeline

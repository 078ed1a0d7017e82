// Two engines' runs of one scene on one sample, side by side: the numbers of
// each (compare::EngineRunNumbers) read from their compared run directories,
// the agreement checks (compare/engine_agreement.h), written to the other
// engine's OTHER/engines.json, which its report shows.
#pragma once

#include "compare/engine_agreement.h"

#include <filesystem>
#include <iosfwd>

namespace swellcheck::pipeline
{
  /// The side-by-side numbers of a compared run directory DIR/SCENE.
  compare::EngineRunNumbers read_engine_run(const std::filesystem::path &scene_directory);

  /// The bonds' normal forces of both runs at one snapshot time: the last
  /// of the reference's before the first break of either (of a run without
  /// a break, its last) that the other has too; none if there is no such time.
  void read_bond_forces(const std::filesystem::path &reference, const std::filesystem::path &other,
                        compare::EngineRunNumbers &reference_numbers, compare::EngineRunNumbers &other_numbers);

  /// Compares `other` (e.g. DIR/SCENE-yade) with `reference` (swellcheck's
  /// DIR/SCENE of the same scene): refuses (rundir::InputError) runs of two
  /// samples, writes OTHER/engines.json and logs the checks. Returns true if
  /// every check that counts passed.
  bool run_side_by_side_stage(const std::filesystem::path &reference, const std::filesystem::path &other,
                              std::ostream &log);
} // namespace swellcheck::pipeline

// A deliberately wrong model: a change to the DEM's parameters, to its
// sample, or to what compare is given, that no scene key can make. Only
// `swellcheck study mutants` and its tests set one (SceneRun::mutation), and
// the same pipeline and verdict then judge the run: a verdict that passes a
// mutant has a check missing.
#pragma once

#include "compare/scene_analysis.h"
#include "continuum/parameters.h"
#include "dem/parameters.h"
#include "dem/sample.h"

#include <functional>
#include <string>

namespace swellcheck::pipeline
{
  struct Mutation
  {
    std::string name;        ///< e.g. "swelling-uniform"
    std::string description; ///< what is wrong, in a line
    /// Not wrong for what the verdict checks, with the argument why: a
    /// mutant no check can kill, reported apart from the score.
    std::string equivalent_because;
    /// Applied to the DEM's parameters (the simulation only: compare and the
    /// continuum still read the scene's).
    std::function<void(dem::Parameters &)> dem;
    /// Applied to the DEM's sample before the run and the elastic test.
    std::function<void(dem::Sample &)> sample;
    /// Applied to the continuum parameters compare computes its models with.
    std::function<void(continuum::Parameters &)> continuum;
    /// Applied to what compare is given, after it is read.
    std::function<void(compare::SceneInput &)> compare;
  };
} // namespace swellcheck::pipeline

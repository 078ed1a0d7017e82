// The built-in scenes: each a name, what it shows, and the PRM text it
// applies over the defaults (DESIGN.md section 3).
#include "pipeline/scene.h"
#include "pipeline/scene_schema.h"

namespace swellcheck::pipeline
{
  namespace
  {
    const std::vector<BuiltinScene> builtin_list = {
      {"paper-swelling",
       "the paper's swelling test: 1133 disks, radial swelling gradient, cracks from the centre",
       ""},
      {"paper-shrinkage",
       "the paper's shrinkage test: the same sample shrinking, cracks from the edge",
       "subsection Loading\n  set swelling rate = -2e-6\nend\n"},
      {"single-particle",
       "one particle swells (the paper's Fig. 2): compressive radial, tensile ring forces",
       "subsection Loading\n  set swelling field = single-particle\n"
       "  set swelling rate = 1e-4\nend\n"
       "subsection Integration\n  set end condition = end time\n  set end time = 20\nend\n"
       "subsection Continuum\n  set end time = 20\nend\n"},
      {"uniform",
       "every particle swells at one rate (a homothety): forces stay at the dynamic lag",
       "subsection Loading\n  set swelling field = uniform\nend\n"
       "subsection Integration\n  set end condition = end time\n  set end time = 1000\nend\n"},
      {"small-swelling",
       "a few hundred disks swelling with a radial gradient: seconds, for tests",
       "subsection Sample\n  set particles = 300\nend\n"
       "subsection Loading\n  set swelling rate = 1e-5\nend\n"
       "subsection Integration\n  set end time = 600\nend\n"
       "subsection Continuum\n  set R0 = 10.1\n  set end time = 300\nend\n"
       "subsection Output\n  set snapshot interval = 20\nend\n"},
    };
  } // namespace

  const std::vector<BuiltinScene> &Scene::builtin_scenes()
  {
    return builtin_list;
  }

  std::string builtin_scene_names()
  {
    std::string names;
    for (const auto &scene : builtin_list)
      names += (names.empty() ? "" : ", ") + scene.name;
    return names;
  }
} // namespace swellcheck::pipeline

// The studies of `swellcheck study NAME --out DIR` (DESIGN.md section 3).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace swellcheck::studies
{
  /// work-precision (studies/study_work_precision.cc, its DEM part in
  /// study_work_precision_dem.cc): the continuum integrators and meshes, and
  /// the DEM time step, swelling rate and sample `sizes`; writes
  /// DIR/study/work-precision/. With the default sizes it runs in about 7
  /// minutes, 5 of them for the 20000-disk sample (its preparation 4.5).
  int run_work_precision_study(const std::filesystem::path &out, std::ostream &log,
                               const std::vector<unsigned> &sizes = {300, 1133, 4000, 20000});

  /// stability (studies/study_stability.cc): the DEM time-step/damping map,
  /// the swelling rate against the wave transit time, and the continuum
  /// integrators towards the blow-up of R(t); writes DIR/study/stability/.
  int run_stability_study(const std::filesystem::path &out, std::ostream &log);

  /// ensemble (studies/study_ensemble.cc): seeds and sizes of the paper's
  /// swelling scene; writes DIR/study/ensemble/. The default sizes (4 seeds
  /// of 300, 1133 and 4000 disks) run in about 3 minutes.
  /// With `resume`, a member that finished earlier for the same parameters
  /// (finished_study_member) is read back instead of run again.
  inline const std::vector<unsigned> default_ensemble_sizes = {300, 1133, 4000};
  inline const std::vector<unsigned> default_ensemble_seeds = {1, 2, 3, 4};
  int run_ensemble_study(const std::filesystem::path &out, std::ostream &log,
                         const std::vector<unsigned> &sizes = default_ensemble_sizes,
                         const std::vector<unsigned> &seeds = default_ensemble_seeds, bool resume = false);

  /// adequacy (studies/study_adequacy.cc): each scene with each part of the
  /// model the paper calls irrelevant switched off or varied; writes
  /// DIR/study/adequacy/. About a minute per paper scene.
  int run_adequacy_study(const std::filesystem::path &out, std::ostream &log,
                         const std::vector<std::string> &scenes = {"paper-swelling",
                                                                   "paper-shrinkage"});

  /// mutants (studies/study_mutants.cc): deliberately wrong models (the DEM's
  /// swelling field, its time step, rate, sign, bond strength, masses,
  /// sample; compare's continuum model and Poisson law), each run through the
  /// same pipeline and verdict on `scene`; writes DIR/study/mutants/ (the
  /// mutation matrix as CSV and a page) and returns 0 only if the baseline
  /// passes and every mutant is rejected by a named verification check.
  int run_mutants_study(const std::filesystem::path &out, std::ostream &log,
                        const std::string &scene = "paper-swelling");
} // namespace swellcheck::studies

// The engine adapter for LAMMPS: a run's dump files read into the DEM
// contract (docs/dem-contract.md), so that compare and report judge it.
// Debian's LAMMPS (29 Sep 2021) predates the bonded-particle package and
// cannot run the swelling scene; what it can run (a bonded network under a
// prescribed deformation, tests/data/lammps/in.stretched_network) tests the
// import, and docs/lammps/in.bpm_swelling is a deck for versions with
// bond_style bpm/rotational, untested here.
//
// The dumps: `dump custom` of the particles (columns id, x, y and diameter
// or radius; one frame per snapshot) and `dump local` of the bonds at the
// same timesteps (by default the columns batom1, batom2, dist, force, fx,
// fy of compute property/local and compute bond/local: force > 0 repulsive,
// (fx, fy) the force on batom1). The first frame is the reference state:
// it becomes the sample; a bond missing from a frame broke there.
#pragma once

#include "pipeline/pipeline.h"

#include <filesystem>
#include <string>
#include <vector>

namespace swellcheck::pipeline
{
  struct LammpsImport
  {
    std::filesystem::path atoms; ///< the dump custom file
    std::filesystem::path bonds; ///< the dump local file
    std::filesystem::path log;   ///< log.lammps (its first line names the version); optional
    double                time_step = 0.0; ///< the deck's timestep: t = timestep number x this
    /// What each column of the bond entries holds, in order: i, j, dist,
    /// force, fx, fy, or skip.
    std::vector<std::string> bond_columns = {"i", "j", "dist", "force", "fx", "fy"};
  };

  /// `swellcheck import lammps SCENE --atoms F --bonds F --time-step DT
  /// --out DIR`: DIR/SCENE-lammps/ with used.prm, sample/ (the first frame)
  /// and dem/ in the contract's format. rundir::InputError naming the file,
  /// the line and what was expected for a dump that cannot be read or does
  /// not fit the scene.
  void run_lammps_import(const SceneRun &run, const LammpsImport &import);
} // namespace swellcheck::pipeline

// DEM results as the comparison layer reads them: snapshots, breaks and
// series rows read back from DIR/SCENE/dem/ into compare's plain types, and
// the record of the sample's independent elastic test.
#pragma once

#include "rundir/run_directory.h"

#include "compare/contact_network.h"
#include "compare/elastic_moduli.h"
#include "compare/scene_analysis.h"
#include "dem/parameters.h"
#include "dem/records.h"
#include "dem/sample.h"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace swellcheck::rundir
{
  /// One contact of a DEM record, as compare reads it.
  compare::ContactForce to_contact_force(const dem::ContactRecord &record);

  /// The snapshots of dem/snapshots/ (CSV), in time order.
  std::vector<compare::DemSnapshot> read_dem_snapshots(const std::filesystem::path &dem_directory);

  /// dem/breaks.csv.
  std::vector<compare::BreakEvent> read_dem_breaks(const std::filesystem::path &dem_directory);

  /// (t, strongest and mean tensile force of the intact bonds) of every row
  /// of dem/series.csv; InputError naming the file if it has none.
  std::vector<std::pair<double, compare::TensileForces>>
  tensile_force_series(const std::filesystem::path &dem_directory);

  /// The forces of the last row of `series` before `time` (NaN if none).
  compare::TensileForces tensile_forces_before(
    const std::vector<std::pair<double, compare::TensileForces>> &series, double time);

  /// The sample's independent elastic test (pipeline/sample_moduli.h), as
  /// dem/elastic_test.json holds it.
  struct ElasticTest
  {
    compare::ElasticModuli moduli;
    double                 strain = 0.0, boundary_width = 0.0, control_radius = 0.0;
  };

  /// dem/elastic_test.json; `written_by` names the stage that computed it
  /// ("dem", or "compare" for a run whose engine wrote none).
  void         write_elastic_test(const RunDirectory &directory, const ElasticTest &test,
                                  const std::string &written_by = "dem");
  ElasticTest  read_elastic_test(const std::filesystem::path &dem_directory);

  /// The id of the particle a single-particle run swelled, as the DEM chose
  /// it (dem/run.json "swelling_particle"); InputError naming the file and
  /// the key if it is not there.
  std::uint64_t read_swelling_particle(const std::filesystem::path &dem_directory);
} // namespace swellcheck::rundir

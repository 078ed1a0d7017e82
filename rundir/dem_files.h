// A DEM run's records written into DIR/SCENE/dem/: series.csv, breaks.csv,
// snapshots as CSV at full precision (the machine-readable truth) and the
// same snapshots as VTU + PVD for ParaView, and run.json.
#pragma once

#include "rundir/run_directory.h"

#include "dem/records.h"

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace swellcheck::rundir
{
  void write_series(std::ostream &out, const std::vector<dem::SeriesRow> &series);
  void write_breaks(std::ostream &out, const std::vector<dem::BreakRecord> &breaks);
  void write_snapshot_particles(std::ostream &out, const dem::Snapshot &snapshot);
  void write_snapshot_contacts(std::ostream &out, const dem::Snapshot &snapshot);

  /// VTU of the disks (points with radius, velocity, ...) and of the
  /// contacts (segments between the centres with forces), by DataOutBase.
  void write_particles_vtu(std::ostream &out, const dem::Snapshot &snapshot, unsigned cycle);
  void write_contacts_vtu(std::ostream &out, const dem::Snapshot &snapshot, unsigned cycle);
  void write_pvd(std::ostream &out, const std::vector<std::pair<double, std::string>> &records);

  /// A run's snapshot files written as the snapshots come (their memory
  /// freed as the run goes on), each staged under its temporary name:
  /// commit() renames them all into place and writes dem/snapshots.csv and
  /// the PVD files, so a run that fails leaves none of them (the destructor
  /// removes what was staged). Snapshot k gets index k, in order of add().
  class SnapshotFiles
  {
  public:
    SnapshotFiles(const RunDirectory &directory, bool vtu);
    ~SnapshotFiles();
    SnapshotFiles(const SnapshotFiles &)            = delete;
    SnapshotFiles &operator=(const SnapshotFiles &) = delete;

    void add(const dem::Snapshot &snapshot);
    void commit();
    /// Wall time spent in add() so far, in seconds.
    double seconds_writing() const { return seconds_writing_; }

  private:
    struct Row
    {
      double        time;
      std::uint64_t step;
      double        radius;
    };
    const RunDirectory &directory_;
    bool                vtu_;
    double              seconds_writing_ = 0.0;
    std::vector<Row>    rows_;
    std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_; ///< temporary, final
  };

  /// Everything above for one run whose requested snapshots went to
  /// `streamed` as they came: dem/series.csv, dem/breaks.csv, the final
  /// state as the last snapshot, then the commit (dem/snapshots/snapshot-
  /// NNNN-{particles,contacts}.csv listed with their times in
  /// dem/snapshots.csv, and with VTU the .vtu files and dem/particles.pvd,
  /// dem/contacts.pvd).
  void write_dem_results(const RunDirectory &directory, const dem::RunResult &result,
                         SnapshotFiles &streamed);

  /// The snapshot file names, shared by the writer and the readers.
  std::string snapshot_file(std::size_t index, const std::string &what, const std::string &extension);
} // namespace swellcheck::rundir

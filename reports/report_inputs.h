// What the report reads from a finished run directory DIR/SCENE/ besides
// summary.json: snapshots of the disks and their contacts, and the broken
// bonds, as plain structs for the pictures.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace swellcheck::reports
{
  struct Disk
  {
    double        x = 0.0, y = 0.0, diameter = 0.0;
    std::uint64_t id = 0;
  };

  /// A contact as a segment between the two centres.
  struct ContactSegment
  {
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
    double normal_force = 0.0; ///< compression positive
    bool   bonded       = false;
  };

  struct SnapshotPicture
  {
    double                      time = 0.0;
    std::vector<Disk>           disks;
    std::vector<ContactSegment> contacts;
  };

  /// One row of dem/snapshots.csv.
  struct SnapshotEntry
  {
    double                time = 0.0;
    std::filesystem::path particles, contacts; ///< absolute paths
  };

  struct BrokenBond
  {
    double time = 0.0, x = 0.0, y = 0.0, r_over_R = 0.0;
  };

  /// dem/snapshots.csv of a run, in file order (the last row is the final state).
  std::vector<SnapshotEntry> read_snapshot_index(const std::filesystem::path &scene_directory);

  /// A snapshot's disks and contacts. Throws InputError naming the file if a
  /// contact refers to a particle the snapshot does not hold.
  SnapshotPicture read_snapshot_picture(const SnapshotEntry &entry);

  /// dem/breaks.csv (an absent file means no break was recorded).
  std::vector<BrokenBond> read_broken_bonds(const std::filesystem::path &scene_directory);

  /// The last snapshot strictly before `time` (the first one if none is).
  const SnapshotEntry &last_snapshot_before(const std::vector<SnapshotEntry> &index, double time);
} // namespace swellcheck::reports

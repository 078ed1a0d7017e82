#include "reports/report_inputs.h"

#include "rundir/csv_reader.h"
#include "rundir/dem_contract.h"
#include "rundir/errors.h"

#include <unordered_map>

namespace swellcheck::reports
{
  std::vector<SnapshotEntry> read_snapshot_index(const std::filesystem::path &scene_directory)
  {
    const auto     dem_directory = scene_directory / "dem";
    const rundir::CsvTable table         = rundir::CsvTable::read(dem_directory / "snapshots.csv");
    table.require_columns(rundir::contract_columns("snapshots.csv"));
    std::vector<SnapshotEntry> entries;
    for (std::size_t row = 0; row < table.rows(); ++row)
      entries.push_back({table.number(row, "t"), dem_directory / table.text(row, "particles"),
                         dem_directory / table.text(row, "contacts")});
    if (entries.empty())
      throw rundir::InputError(table.file() + ": lists no snapshot (the report draws the first and the last)");
    return entries;
  }

  SnapshotPicture read_snapshot_picture(const SnapshotEntry &entry)
  {
    SnapshotPicture picture;
    picture.time = entry.time;
    const rundir::CsvTable particles = rundir::CsvTable::read(entry.particles);
    particles.require_columns(rundir::contract_columns("snapshot particles"));
    std::unordered_map<std::uint64_t, std::size_t> index_of;
    for (std::size_t row = 0; row < particles.rows(); ++row)
      {
        index_of[particles.unsigned_integer(row, "id")] = picture.disks.size();
        picture.disks.push_back(
          {particles.number(row, "x"), particles.number(row, "y"), particles.number(row, "D"),
           particles.unsigned_integer(row, "id")});
      }
    const rundir::CsvTable contacts = rundir::CsvTable::read(entry.contacts);
    contacts.require_columns(rundir::contract_columns("snapshot contacts"));
    for (std::size_t row = 0; row < contacts.rows(); ++row)
      {
        const auto i = index_of.find(contacts.unsigned_integer(row, "i"));
        const auto j = index_of.find(contacts.unsigned_integer(row, "j"));
        if (i == index_of.end() || j == index_of.end())
          throw rundir::InputError(contacts.file() + ":" + std::to_string(contacts.line(row)) +
                           ": a contact with a particle that " + entry.particles.string() +
                           " does not hold");
        const Disk &a = picture.disks[i->second], &b = picture.disks[j->second];
        picture.contacts.push_back({a.x, a.y, b.x, b.y, contacts.number(row, "normal_force"),
                                    contacts.unsigned_integer(row, "bonded") != 0});
      }
    return picture;
  }

  std::vector<BrokenBond> read_broken_bonds(const std::filesystem::path &scene_directory)
  {
    const auto path = scene_directory / "dem" / "breaks.csv";
    if (!std::filesystem::exists(path))
      return {};
    const rundir::CsvTable table = rundir::CsvTable::read(path);
    table.require_columns(rundir::contract_columns("breaks.csv"));
    std::vector<BrokenBond> bonds;
    for (std::size_t row = 0; row < table.rows(); ++row)
      bonds.push_back({table.number(row, "t"), table.number(row, "x"), table.number(row, "y"),
                       table.number(row, "r_over_R")});
    return bonds;
  }

  const SnapshotEntry &last_snapshot_before(const std::vector<SnapshotEntry> &index, const double time)
  {
    const SnapshotEntry *found = &index.front();
    for (const auto &entry : index)
      if (entry.time < time)
        found = &entry;
    return *found;
  }
} // namespace swellcheck::reports

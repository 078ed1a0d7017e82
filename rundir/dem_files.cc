// Writing a DEM run's records into DIR/SCENE/dem/: series.csv, breaks.csv,
// snapshots as CSV (the truth, %.17g) and as VTU + PVD for ParaView.
#include "rundir/dem_files.h"

#include "rundir/csv_writer.h"

#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace swellcheck::rundir
{
  std::string snapshot_file(const std::size_t index, const std::string &what,
                            const std::string &extension)
  {
    std::ostringstream name;
    name << "snapshot-" << std::setw(4) << std::setfill('0') << index << '-' << what << '.'
         << extension;
    return name.str();
  }

  void write_series(std::ostream &out, const std::vector<dem::SeriesRow> &series)
  {
    CsvWriter csv(out, {"t", "step", "R", "R_max", "kinetic_energy", "elastic_bond_energy",
                        "elastic_frictional_energy", "dissipated_by_damping",
                        "dissipated_by_friction", "released_by_breaking", "work_of_swelling",
                        "kinetic_energy_of_mass_change", "balance_residual", "intact_bonds",
                        "broken_bonds", "frictional_contacts", "max_zeta", "max_tensile_force",
                        "mean_tensile_force", "net_force_x", "net_force_y", "net_torque",
                        "sum_force_magnitude"});
    for (const auto &r : series)
      csv.row({r.time, r.step, r.radius, r.radius_max, r.kinetic_energy, r.elastic_bond_energy,
               r.elastic_frictional_energy, r.dissipated_by_damping, r.dissipated_by_friction,
               r.released_by_breaking, r.work_of_swelling, r.kinetic_energy_of_mass_change,
               r.balance_residual, r.intact_bonds, r.broken_bonds, r.frictional_contacts,
               r.max_zeta, r.max_tensile_force, r.mean_tensile_force, r.net_force_x,
               r.net_force_y, r.net_torque, r.sum_force_magnitude});
  }

  void write_breaks(std::ostream &out, const std::vector<dem::BreakRecord> &breaks)
  {
    CsvWriter csv(out, {"t", "step", "i", "j", "x", "y", "r_over_R", "normal_force",
                        "tangential_force", "moment", "zeta", "dominant"});
    for (const auto &b : breaks)
      csv.row({b.time, b.step, b.particle_i, b.particle_j, b.x, b.y, b.r_over_R, b.normal_force,
               b.tangential_force, b.moment, b.zeta, dem::to_string(b.dominant)});
  }

  void write_snapshot_particles(std::ostream &out, const dem::Snapshot &snapshot)
  {
    const auto &p = snapshot.particles;
    CsvWriter   csv(out, {"id", "x", "y", "D", "vx", "vy", "omega", "rotation"});
    for (std::size_t k = 0; k < p.x.size(); ++k)
      csv.row({p.id[k], p.x[k], p.y[k], p.diameter[k], p.vx[k], p.vy[k], p.omega[k], p.rotation[k]});
  }

  void write_snapshot_contacts(std::ostream &out, const dem::Snapshot &snapshot)
  {
    CsvWriter csv(out, {"i", "j", "bonded", "normal_force", "tangential_force", "moment", "zeta",
                        "force_x", "force_y", "contact_x", "contact_y", "branch_x", "branch_y"});
    for (const auto &c : snapshot.contacts)
      csv.row({c.particle_i, c.particle_j, c.bonded, c.normal_force, c.tangential_force, c.moment,
               c.zeta, c.force_x, c.force_y, c.contact_x, c.contact_y, c.branch_x, c.branch_y});
  }
  SnapshotFiles::SnapshotFiles(const RunDirectory &directory, const bool vtu)
    : directory_(directory)
    , vtu_(vtu)
  {}

  SnapshotFiles::~SnapshotFiles()
  {
    std::error_code ignored;
    for (const auto &[temporary, final] : staged_)
      std::filesystem::remove(temporary, ignored);
  }

  void SnapshotFiles::add(const dem::Snapshot &snapshot)
  {
    const auto        start = std::chrono::steady_clock::now();
    const std::size_t k     = rows_.size();
    const auto        stage = [&](const std::string &what, const std::string &extension,
                           const std::function<void(std::ostream &)> &write) {
      const auto final = directory_.path("dem/snapshots/" + snapshot_file(k, what, extension));
      staged_.emplace_back(write_staged_file(final, write), final);
    };
    stage("particles", "csv", [&](std::ostream &out) { write_snapshot_particles(out, snapshot); });
    stage("contacts", "csv", [&](std::ostream &out) { write_snapshot_contacts(out, snapshot); });
    if (vtu_)
      {
        const auto cycle = static_cast<unsigned>(k);
        stage("particles", "vtu", [&](std::ostream &out) { write_particles_vtu(out, snapshot, cycle); });
        stage("contacts", "vtu", [&](std::ostream &out) { write_contacts_vtu(out, snapshot, cycle); });
      }
    rows_.push_back({snapshot.time, snapshot.step, snapshot.radius});
    seconds_writing_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  void SnapshotFiles::commit()
  {
    for (const auto &[temporary, final] : staged_)
      std::filesystem::rename(temporary, final);
    staged_.clear();
    directory_.write("dem/snapshots.csv", [&](std::ostream &out) {
      CsvWriter csv(out, {"index", "t", "step", "R", "particles", "contacts"});
      for (std::size_t k = 0; k < rows_.size(); ++k)
        csv.row({k, rows_[k].time, rows_[k].step, rows_[k].radius,
                 "snapshots/" + snapshot_file(k, "particles", "csv"),
                 "snapshots/" + snapshot_file(k, "contacts", "csv")});
    });
    if (!vtu_)
      return;
    std::vector<std::pair<double, std::string>> particle_records, contact_records;
    for (std::size_t k = 0; k < rows_.size(); ++k)
      {
        particle_records.emplace_back(rows_[k].time, "snapshots/" + snapshot_file(k, "particles", "vtu"));
        contact_records.emplace_back(rows_[k].time, "snapshots/" + snapshot_file(k, "contacts", "vtu"));
      }
    directory_.write("dem/particles.pvd", [&](std::ostream &out) { write_pvd(out, particle_records); });
    directory_.write("dem/contacts.pvd", [&](std::ostream &out) { write_pvd(out, contact_records); });
  }

  void write_dem_results(const RunDirectory &directory, const dem::RunResult &result,
                         SnapshotFiles &streamed)
  {
    directory.write("dem/series.csv", [&](std::ostream &out) { write_series(out, result.series); });
    directory.write("dem/breaks.csv", [&](std::ostream &out) { write_breaks(out, result.breaks); });
    streamed.add(result.final_state);
    streamed.commit();
  }
} // namespace swellcheck::rundir

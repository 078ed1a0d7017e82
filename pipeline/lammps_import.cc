#include "pipeline/lammps_import.h"

#include "rundir/dem_contract.h"
#include "rundir/dem_files.h"
#include "rundir/errors.h"
#include "rundir/sample_files.h"
#include "rundir/version.h"

#include "dem/records.h"
#include "dem/sample.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

namespace swellcheck::pipeline
{
  namespace
  {
    /// One frame of a LAMMPS dump: its timestep, the names of its columns
    /// and its rows (numbers), with the file line of each row.
    struct DumpFrame
    {
      std::uint64_t                    timestep = 0;
      std::vector<std::string>         columns;
      std::vector<std::vector<double>> rows;
      std::vector<std::size_t>         lines;
    };

    [[noreturn]] void refuse(const std::filesystem::path &file, const std::size_t line, const std::string &what)
    {
      throw rundir::InputError(file.string() + ":" + std::to_string(line) + ": " + what);
    }

    /// Every frame of a dump file; `items` is "ATOMS" (dump custom) or
    /// "ENTRIES" (dump local).
    std::vector<DumpFrame> read_dump(const std::filesystem::path &file, const std::string &items)
    {
      std::ifstream in(file);
      if (!in)
        throw rundir::InputError(file.string() + ": cannot be read (expected a LAMMPS dump file)");
      std::vector<DumpFrame> frames;
      std::string            line;
      std::size_t            number = 0;
      const auto next = [&](const std::string &expected) -> std::string & {
        if (!std::getline(in, line))
          refuse(file, number + 1, "the file ends where " + expected + " was expected");
        ++number;
        return line;
      };
      const auto count_of = [&](const std::string &text, const std::string &what) {
        std::istringstream  parse(text);
        unsigned long long  value = 0;
        std::string         rest;
        if (!(parse >> value) || (parse >> rest))
          refuse(file, number, "expected " + what + " (a non-negative integer), not '" + rundir::printable(text) + "'");
        return value;
      };
      while (std::getline(in, line))
        {
          ++number;
          if (line.find_first_not_of(" \t\r") == std::string::npos)
            continue;
          if (line.rfind("ITEM: TIMESTEP", 0) != 0)
            refuse(file, number, "expected 'ITEM: TIMESTEP' (a LAMMPS dump frame), not '" + rundir::printable(line) + "'");
          DumpFrame frame;
          frame.timestep = count_of(next("the timestep"), "the timestep");
          if (!frames.empty() && frame.timestep <= frames.back().timestep)
            refuse(file, number, "timestep " + std::to_string(frame.timestep) + " does not follow " +
                                   std::to_string(frames.back().timestep) + " (frames in order of time)");
          const std::string count_item = "ITEM: NUMBER OF " + items;
          if (next(count_item).rfind(count_item, 0) != 0)
            refuse(file, number, "expected '" + count_item + "', not '" + rundir::printable(line) + "'");
          const auto rows = count_of(next("the number of " + items), "the number of " + items);
          if (next("ITEM: BOX BOUNDS").rfind("ITEM: BOX BOUNDS", 0) != 0)
            refuse(file, number, "expected 'ITEM: BOX BOUNDS', not '" + rundir::printable(line) + "'");
          for (int k = 0; k < 3; ++k)
            next("a box bound");
          const std::string header = "ITEM: " + items;
          if (next(header).rfind(header, 0) != 0)
            refuse(file, number, "expected '" + header + " ...' (the column names), not '" + rundir::printable(line) + "'");
          std::istringstream names(line.substr(header.size()));
          for (std::string name; names >> name;)
            frame.columns.push_back(name);
          for (unsigned long long r = 0; r < rows; ++r)
            {
              std::istringstream  fields(next("a row of " + std::to_string(rows) + " " + items));
              std::vector<double> row;
              for (std::string field; fields >> field;)
                {
                  char       *end   = nullptr;
                  const double value = std::strtod(field.c_str(), &end);
                  if (end == field.c_str() || *end != '\0')
                    refuse(file, number, "'" + rundir::printable(field) + "' is not a number");
                  row.push_back(value);
                }
              if (row.size() != frame.columns.size())
                refuse(file, number, std::to_string(row.size()) + " fields, expected " +
                                       std::to_string(frame.columns.size()) + " (the ITEM: " + items + " line's)");
              frame.rows.push_back(std::move(row));
              frame.lines.push_back(number);
            }
          frames.push_back(std::move(frame));
        }
      if (frames.empty())
        throw rundir::InputError(file.string() + ": no frame (expected LAMMPS dump frames, 'ITEM: TIMESTEP' ...)");
      return frames;
    }

    std::size_t column_of(const DumpFrame &frame, const std::filesystem::path &file, const std::string &name)
    {
      const auto found = std::find(frame.columns.begin(), frame.columns.end(), name);
      if (found == frame.columns.end())
        throw rundir::InputError(file.string() + ": timestep " + std::to_string(frame.timestep) +
                                 ": no column '" + name + "' in ITEM: ATOMS (dump custom ... id x y diameter, "
                                 "or radius)");
      return std::size_t(found - frame.columns.begin());
    }

    /// A frame's particles, by id: x, y, D.
    struct FrameParticles
    {
      std::map<std::uint64_t, std::array<double, 3>> by_id;
    };

    FrameParticles particles_of(const DumpFrame &frame, const std::filesystem::path &file)
    {
      const std::size_t id = column_of(frame, file, "id"), x = column_of(frame, file, "x"),
                        y = column_of(frame, file, "y");
      const bool        has_diameter = std::count(frame.columns.begin(), frame.columns.end(), "diameter") > 0;
      const std::size_t size = column_of(frame, file, has_diameter ? "diameter" : "radius");
      FrameParticles    out;
      for (std::size_t r = 0; r < frame.rows.size(); ++r)
        {
          const auto  &row = frame.rows[r];
          const double D   = has_diameter ? row[size] : 2.0 * row[size];
          if (!(row[id] >= 0) || row[id] != std::floor(row[id]))
            refuse(file, frame.lines[r], "id " + rundir::printable(std::to_string(row[id])) + ": expected an integer >= 0");
          if (!std::isfinite(row[x]) || !std::isfinite(row[y]))
            refuse(file, frame.lines[r], "x and y: expected finite numbers");
          if (!(D > 0) || !std::isfinite(D))
            refuse(file, frame.lines[r], std::string(has_diameter ? "diameter" : "radius") + ": expected a number > 0");
          if (!out.by_id.emplace(std::uint64_t(row[id]), std::array<double, 3>{{row[x], row[y], D}}).second)
            refuse(file, frame.lines[r], "atom " + std::to_string(std::uint64_t(row[id])) + " appears twice");
        }
      return out;
    }

    struct BondAction
    {
      double force, fx, fy; ///< f_n (repulsive > 0), force on i
    };

    /// A frame's bonds, by (smaller id, larger id).
    std::map<std::pair<std::uint64_t, std::uint64_t>, BondAction>
    bonds_of(const DumpFrame &frame, const std::filesystem::path &file, const std::vector<std::string> &meaning,
             const FrameParticles &particles)
    {
      if (frame.columns.size() != meaning.size())
        throw rundir::InputError(file.string() + ": timestep " + std::to_string(frame.timestep) + ": " +
                                 std::to_string(frame.columns.size()) + " columns, but --bond-columns names " +
                                 std::to_string(meaning.size()));
      const auto at = [&](const std::string &name) {
        return std::size_t(std::find(meaning.begin(), meaning.end(), name) - meaning.begin());
      };
      const std::size_t i = at("i"), j = at("j"), force = at("force"), fx = at("fx"), fy = at("fy");
      std::map<std::pair<std::uint64_t, std::uint64_t>, BondAction> out;
      for (std::size_t r = 0; r < frame.rows.size(); ++r)
        {
          const auto &row = frame.rows[r];
          const auto  a = std::uint64_t(row[i]), b = std::uint64_t(row[j]);
          if (!particles.by_id.count(a) || !particles.by_id.count(b) || a == b)
            refuse(file, frame.lines[r], "bond " + std::to_string(a) + "-" + std::to_string(b) +
                                           ": expected two different atoms of the atoms dump's frame");
          // (fx, fy) is the force on the first atom; stored as the force on the smaller id.
          const double sign = a < b ? 1.0 : -1.0;
          if (!out.emplace(std::pair{std::min(a, b), std::max(a, b)}, BondAction{row[force], sign * row[fx], sign * row[fy]})
                 .second)
            refuse(file, frame.lines[r], "bond " + std::to_string(a) + "-" + std::to_string(b) +
                                           " appears twice in this frame");
        }
      return out;
    }

    dem::ContactRecord contact_record(const std::uint64_t a, const std::uint64_t b, const BondAction &action,
                                      const FrameParticles &p)
    {
      const auto &[xa, ya, Da] = p.by_id.at(a);
      const auto &[xb, yb, Db] = p.by_id.at(b);
      const double lx = xb - xa, ly = yb - ya, length = std::hypot(lx, ly);
      const double nx = lx / length, ny = ly / length;
      // The contact point in the middle of the gap (or overlap) on the line of centres.
      const double to_contact = 0.5 * Da + 0.5 * (length - 0.5 * Da - 0.5 * Db);
      dem::ContactRecord c{};
      c.particle_i       = a;
      c.particle_j       = b;
      c.bonded           = true;
      c.normal_force     = action.force;
      c.tangential_force = 0.0;
      c.moment           = 0.0;
      c.zeta             = std::numeric_limits<double>::quiet_NaN();
      c.force_x          = -action.fx; // by i on j: minus the force on i
      c.force_y          = -action.fy;
      c.contact_x        = xa + to_contact * nx;
      c.contact_y        = ya + to_contact * ny;
      c.branch_x         = lx;
      c.branch_y         = ly;
      return c;
    }

    std::string lammps_version(const std::filesystem::path &log)
    {
      if (log.empty())
        return "LAMMPS (version not given: --log log.lammps)";
      std::ifstream in(log);
      if (!in)
        throw rundir::InputError(log.string() + ": cannot be read (expected the run's log.lammps)");
      for (std::string line; std::getline(in, line);)
        if (line.rfind("LAMMPS (", 0) == 0)
          return line;
      throw rundir::InputError(log.string() + ": no 'LAMMPS (version)' line (expected the run's log.lammps)");
    }
  } // namespace

  void run_lammps_import(const SceneRun &run, const LammpsImport &import)
  {
    if (!(import.time_step > 0.0) || !std::isfinite(import.time_step))
      throw rundir::InputError("--time-step: expected the deck's timestep (> 0)");
    for (const char *needed : {"i", "j", "force", "fx", "fy"})
      if (std::count(import.bond_columns.begin(), import.bond_columns.end(), needed) != 1)
        throw rundir::InputError(std::string("--bond-columns: expected '") + needed +
                                 "' once among i, j, dist, force, fx, fy, skip");
    for (const auto &name : import.bond_columns)
      if (name != "i" && name != "j" && name != "dist" && name != "force" && name != "fx" && name != "fy" &&
          name != "skip")
        throw rundir::InputError("--bond-columns: '" + rundir::printable(name) +
                                 "' is none of i, j, dist, force, fx, fy, skip (given: " +
                                 rundir::printable([&] {
                                   std::string all;
                                   for (const auto &n : import.bond_columns)
                                     all += (all.empty() ? "" : ",") + n;
                                   return all;
                                 }()) +
                                 ")");
    const std::string version = lammps_version(import.log);
    const auto atom_frames = read_dump(import.atoms, "ATOMS");
    const auto bond_frames = read_dump(import.bonds, "ENTRIES");
    if (atom_frames.size() != bond_frames.size())
      throw rundir::InputError(import.bonds.string() + ": " + std::to_string(bond_frames.size()) + " frames, but " +
                               import.atoms.string() + " has " + std::to_string(atom_frames.size()) +
                               " (both dumps at the same timesteps)");
    for (std::size_t k = 0; k < atom_frames.size(); ++k)
      if (atom_frames[k].timestep != bond_frames[k].timestep)
        throw rundir::InputError(import.bonds.string() + ": frame " + std::to_string(k + 1) + " at timestep " +
                                 std::to_string(bond_frames[k].timestep) + ", the atoms dump's at " +
                                 std::to_string(atom_frames[k].timestep) + " (both dumps at the same timesteps)");

    // The sample: the first frame, its bonds in their reference state.
    const FrameParticles first = particles_of(atom_frames.front(), import.atoms);
    const dem::SampleParameters parameters = run.scene.dem_parameters().sample;
    if (first.by_id.size() != parameters.particles)
      throw rundir::InputError(import.atoms.string() + ": " + std::to_string(first.by_id.size()) +
                               " atoms, but the scene's Sample/particles is " + std::to_string(parameters.particles) +
                               " (" + run.scene.source() + ")");
    dem::Sample sample;
    std::map<std::uint64_t, std::uint32_t> local;
    {
      std::uint32_t k = 0;
      double        cx = 0.0, cy = 0.0;
      for (const auto &[id, xyD] : first.by_id)
        {
          sample.particles.add(id, xyD[0], xyD[1], xyD[2], parameters.density);
          cx += xyD[0];
          cy += xyD[1];
          local[id] = k++;
        }
      sample.centre_x = cx / double(k);
      sample.centre_y = cy / double(k);
      for (std::uint32_t q = 0; q < k; ++q)
        sample.initial_radius =
          std::max(sample.initial_radius, std::hypot(sample.particles.x[q] - sample.centre_x,
                                                     sample.particles.y[q] - sample.centre_y) +
                                            0.5 * sample.particles.diameter[q]);
    }
    const auto first_bonds = bonds_of(bond_frames.front(), import.bonds, import.bond_columns, first);
    for (const auto &[pair, action] : first_bonds)
      sample.bonds.add(sample.particles, local.at(pair.first), local.at(pair.second));
    // The first frame is t = 0, whatever its timestep.
    const std::uint64_t origin = atom_frames.front().timestep;

    // The outer ring (R), as swellcheck's DEM marks it: disks whose edge is
    // within D_max of R0 in the reference state.
    const double d_max = *std::max_element(sample.particles.diameter.begin(), sample.particles.diameter.end());
    std::vector<std::uint64_t> ring;
    double                     ring_sum = 0.0;
    for (const auto &[id, xyD] : first.by_id)
      {
        const double edge = std::hypot(xyD[0] - sample.centre_x, xyD[1] - sample.centre_y) + 0.5 * xyD[2];
        if (edge >= sample.initial_radius - d_max)
          {
            ring.push_back(id);
            ring_sum += edge;
          }
      }

    // An earlier import's files go first: a refused frame leaves none.
    std::filesystem::remove_all(run.directory.path("dem"));
    rundir::SnapshotFiles            snapshots(run.directory, false);
    // The frames as a DEM run's records: the last frame is the final state.
    dem::RunResult                   result;
    std::vector<dem::SeriesRow>     &series = result.series;
    std::vector<dem::BreakRecord>   &breaks = result.breaks;
    std::map<std::pair<std::uint64_t, std::uint64_t>, BondAction> previous;
    for (std::size_t k = 0; k < atom_frames.size(); ++k)
      {
        const FrameParticles particles = particles_of(atom_frames[k], import.atoms);
        if (particles.by_id.size() != first.by_id.size())
          throw rundir::InputError(import.atoms.string() + ": timestep " + std::to_string(atom_frames[k].timestep) +
                                   ": " + std::to_string(particles.by_id.size()) + " atoms, the first frame " +
                                   std::to_string(first.by_id.size()) + " (particles are neither added nor removed)");
        for (const auto &[id, xyD] : particles.by_id)
          if (!first.by_id.count(id))
            throw rundir::InputError(import.atoms.string() + ": timestep " +
                                     std::to_string(atom_frames[k].timestep) + ": atom " + std::to_string(id) +
                                     " is not in the first frame");
        const auto   bonds = bonds_of(bond_frames[k], import.bonds, import.bond_columns, particles);
        const double t     = double(atom_frames[k].timestep - origin) * import.time_step;
        double       sum = 0.0;
        for (const std::uint64_t id : ring)
          {
            const auto &p = particles.by_id.at(id);
            sum += std::hypot(p[0] - sample.centre_x, p[1] - sample.centre_y) + 0.5 * p[2];
          }
        const double R = sample.initial_radius * sum / ring_sum;
        for (const auto &[pair, action] : bonds)
          if (k > 0 && !previous.count(pair))
            throw rundir::InputError(import.bonds.string() + ": timestep " + std::to_string(atom_frames[k].timestep) +
                                     ": bond " + std::to_string(pair.first) + "-" + std::to_string(pair.second) +
                                     " was not in the frame before (bonds only break)");
        // Bonds of the frame before that this one lacks broke in between.
        for (const auto &[pair, action] : previous)
          if (!bonds.count(pair))
            {
              const dem::ContactRecord c = contact_record(pair.first, pair.second, action, particles);
              dem::BreakRecord b{};
              b.time = t;
              b.step = atom_frames[k].timestep - origin;
              b.particle_i = pair.first;
              b.particle_j = pair.second;
              b.x = c.contact_x;
              b.y = c.contact_y;
              b.r_over_R = std::hypot(c.contact_x - sample.centre_x, c.contact_y - sample.centre_y) / R;
              b.normal_force = action.force;
              b.zeta = std::numeric_limits<double>::quiet_NaN();
              b.dominant = dem::YieldTerm::normal;
              breaks.push_back(b);
            }
        dem::Snapshot snapshot;
        snapshot.time   = t;
        snapshot.step   = atom_frames[k].timestep - origin;
        snapshot.radius = R;
        for (const auto &[id, xyD] : particles.by_id)
          {
            snapshot.particles.id.push_back(id);
            snapshot.particles.x.push_back(xyD[0]);
            snapshot.particles.y.push_back(xyD[1]);
            snapshot.particles.diameter.push_back(xyD[2]);
            for (auto *column : {&snapshot.particles.vx, &snapshot.particles.vy, &snapshot.particles.omega,
                                 &snapshot.particles.rotation})
              column->push_back(std::numeric_limits<double>::quiet_NaN());
          }
        dem::SeriesRow row{};
        const double   nan = std::numeric_limits<double>::quiet_NaN();
        row.time = t;
        row.step = atom_frames[k].timestep - origin;
        row.radius = R;
        row.radius_max = 0.0;
        for (const auto &[id, xyD] : particles.by_id)
          row.radius_max = std::max(row.radius_max, std::hypot(xyD[0] - sample.centre_x, xyD[1] - sample.centre_y) +
                                                        0.5 * xyD[2]);
        for (double *unknown : {&row.kinetic_energy, &row.elastic_bond_energy, &row.elastic_frictional_energy,
                                &row.dissipated_by_damping, &row.dissipated_by_friction, &row.released_by_breaking,
                                &row.work_of_swelling, &row.kinetic_energy_of_mass_change, &row.balance_residual,
                                &row.max_zeta, &row.net_force_x, &row.net_force_y, &row.net_torque,
                                &row.sum_force_magnitude})
          *unknown = nan;
        row.intact_bonds = bonds.size();
        row.broken_bonds = first_bonds.size() - bonds.size();
        std::size_t tensile = 0;
        double      tension = 0.0;
        for (const auto &[pair, action] : bonds)
          {
            snapshot.contacts.push_back(contact_record(pair.first, pair.second, action, particles));
            if (action.force < 0.0)
              {
                ++tensile;
                tension -= action.force;
                row.max_tensile_force = std::max(row.max_tensile_force, -action.force);
              }
          }
        row.mean_tensile_force = tensile ? tension / double(tensile) : 0.0;
        series.push_back(row);
        if (k + 1 < atom_frames.size())
          snapshots.add(snapshot);
        else
          result.final_state = std::move(snapshot);
        previous = bonds;
      }
    // Every frame read and checked: the sample of these dumps.
    rundir::write_sample_directory(run.directory, sample, parameters,
                                   {{"imported_from", import.atoms.string()}, {"engine", "lammps"}});
    rundir::write_dem_results(run.directory, result, snapshots);
    const nlohmann::json info = {
      {"engine", "lammps"},
      {"engine_version", version},
      {"dem_contract", rundir::dem_contract_version},
      {"imported_by", rundir::version_line()},
      {"atoms_dump", import.atoms.string()},
      {"bonds_dump", import.bonds.string()},
      {"stop_reason", "end time"},
      {"end_time", series.back().time},
      {"time_step", import.time_step},
      {"steps", atom_frames.back().timestep - origin},
      {"breaks", breaks.size()},
      {"snapshots", atom_frames.size()},
    };
    run.directory.write_text("dem/run.json", info.dump(2) + "\n");
    rundir::check_dem_directory(run.directory.path("dem"));
    *run.log << "  imported " << version << ": " << atom_frames.size() << " frames, " << sample.particles.size()
             << " atoms, " << first_bonds.size() << " bonds, " << breaks.size() << " broke, into "
             << run.directory.path("dem").string() << '\n';
  }
} // namespace swellcheck::pipeline

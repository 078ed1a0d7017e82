#include "rundir/dem_data.h"

#include "rundir/csv_reader.h"
#include "rundir/dem_contract.h"
#include "rundir/dem_files.h"
#include "rundir/errors.h"


#include <nlohmann/json.hpp>

#include <algorithm>
#include <limits>

namespace swellcheck::rundir
{
  compare::ContactForce to_contact_force(const dem::ContactRecord &c)
  {
    compare::ContactForce f;
    f.position     = {c.contact_x, c.contact_y};
    f.start        = {c.contact_x - 0.5 * c.branch_x, c.contact_y - 0.5 * c.branch_y};
    f.lx           = c.branch_x;
    f.ly           = c.branch_y;
    f.fx           = c.force_x;
    f.fy           = c.force_y;
    f.normal_force = c.normal_force;
    f.bonded       = c.bonded;
    f.first        = c.particle_i;
    f.second       = c.particle_j;
    return f;
  }

  std::vector<compare::DemSnapshot> read_dem_snapshots(const std::filesystem::path &dem_directory)
  {
    std::vector<compare::DemSnapshot> snapshots;
    const CsvTable index = CsvTable::read(dem_directory / "snapshots.csv");
    index.require_columns(contract_columns("snapshots.csv"));
    for (std::size_t k = 0; k < index.rows(); ++k)
      {
        const CsvTable p = CsvTable::read(dem_directory / index.text(k, "particles"));
        p.require_columns(contract_columns("snapshot particles"));
        const CsvTable c = CsvTable::read(dem_directory / index.text(k, "contacts"));
        c.require_columns(contract_columns("snapshot contacts"));
        compare::DemSnapshot snapshot;
        snapshot.time   = index.number(k, "t");
        snapshot.radius = index.number(k, "R");
        for (std::size_t r = 0; r < p.rows(); ++r)
          {
            snapshot.disks.push_back({p.number(r, "x"), p.number(r, "y"), p.number(r, "D")});
            snapshot.ids.push_back(p.unsigned_integer(r, "id"));
          }
        for (std::size_t r = 0; r < c.rows(); ++r)
          {
            dem::ContactRecord record{};
            record.particle_i   = c.unsigned_integer(r, "i");
            record.particle_j   = c.unsigned_integer(r, "j");
            record.bonded       = c.number(r, "bonded") != 0.0;
            record.normal_force = c.number(r, "normal_force");
            record.force_x      = c.number(r, "force_x");
            record.force_y      = c.number(r, "force_y");
            record.contact_x    = c.number(r, "contact_x");
            record.contact_y    = c.number(r, "contact_y");
            record.branch_x     = c.number(r, "branch_x");
            record.branch_y     = c.number(r, "branch_y");
            snapshot.contacts.push_back(to_contact_force(record));
          }
        snapshots.push_back(std::move(snapshot));
      }
    if (snapshots.empty())
      throw InputError((dem_directory / "snapshots.csv").string() +
                       ": lists no DEM snapshot (run `swellcheck dem SCENE --out DIR` first)");
    std::stable_sort(snapshots.begin(), snapshots.end(),
                     [](const auto &a, const auto &b) { return a.time < b.time; });
    return snapshots;
  }

  std::vector<compare::BreakEvent> read_dem_breaks(const std::filesystem::path &dem_directory)
  {
    const CsvTable table = CsvTable::read(dem_directory / "breaks.csv");
    table.require_columns(contract_columns("breaks.csv"));
    std::vector<compare::BreakEvent> breaks;
    for (std::size_t r = 0; r < table.rows(); ++r)
      {
        compare::BreakEvent b;
        b.time     = table.number(r, "t");
        b.position = {table.number(r, "x"), table.number(r, "y")};
        b.r_over_R = table.number(r, "r_over_R");
        b.first    = table.unsigned_integer(r, "i");
        b.second   = table.unsigned_integer(r, "j");
        breaks.push_back(b);
      }
    return breaks;
  }

  std::vector<std::pair<double, compare::TensileForces>>
  tensile_force_series(const std::filesystem::path &dem_directory)
  {
    const CsvTable table = CsvTable::read(dem_directory / "series.csv");
    table.require_columns(contract_columns("series.csv"));
    std::vector<std::pair<double, compare::TensileForces>> series;
    for (std::size_t r = 0; r < table.rows(); ++r)
      series.push_back({table.number(r, "t"),
                        {table.number(r, "max_tensile_force"), table.number(r, "mean_tensile_force")}});
    if (series.empty())
      throw InputError(table.file() + ": no rows (expected the DEM's series)");
    return series;
  }

  compare::TensileForces tensile_forces_before(
    const std::vector<std::pair<double, compare::TensileForces>> &series, const double time)
  {
    compare::TensileForces forces{std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::quiet_NaN()};
    for (const auto &[t, row] : series)
      if (t < time)
        forces = row;
    return forces;
  }

  void write_elastic_test(const RunDirectory &directory, const ElasticTest &test, const std::string &written_by)
  {
    const nlohmann::json json = {{"method", "linear network solve, boundary held (dem/elastic_test.h)"},
                                 {"written_by", written_by},
                                 {"strain", test.strain},
                                 {"boundary_width", test.boundary_width},
                                 {"control_radius", test.control_radius},
                                 {"bulk", test.moduli.bulk},
                                 {"shear", test.moduli.shear},
                                 {"youngs", test.moduli.youngs},
                                 {"poisson", test.moduli.poisson}};
    directory.write_text("dem/elastic_test.json", json.dump(2) + "\n");
  }

  ElasticTest read_elastic_test(const std::filesystem::path &dem_directory)
  {
    const auto path = dem_directory / "elastic_test.json";
    nlohmann::json json;
    try
      {
        json = nlohmann::json::parse(read_text_file(path));
        ElasticTest test;
        test.strain          = json.at("strain").get<double>();
        test.boundary_width  = json.at("boundary_width").get<double>();
        test.control_radius  = json.at("control_radius").get<double>();
        test.moduli.bulk     = json.at("bulk").get<double>();
        test.moduli.shear    = json.at("shear").get<double>();
        test.moduli.youngs   = json.at("youngs").get<double>();
        test.moduli.poisson  = json.at("poisson").get<double>();
        return test;
      }
    catch (const nlohmann::json::exception &error)
      {
        throw InputError(path.string() + ": " + error.what());
      }
  }

  std::uint64_t read_swelling_particle(const std::filesystem::path &dem_directory)
  {
    const auto     path = dem_directory / "run.json";
    nlohmann::json json;
    try
      {
        json = nlohmann::json::parse(read_text_file(path));
      }
    catch (const nlohmann::json::exception &error)
      {
        throw InputError(path.string() + ": " + error.what());
      }
    if (!json.contains("swelling_particle") || !json["swelling_particle"].is_number_unsigned())
      throw InputError(path.string() +
                       ": key 'swelling_particle' missing or not a particle id (an integer >= 0); "
                       "expected the particle the single-particle run swelled (written by "
                       "`swellcheck dem`: run it again)");
    return json["swelling_particle"].get<std::uint64_t>();
  }
} // namespace swellcheck::rundir

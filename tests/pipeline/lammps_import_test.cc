// `swellcheck import lammps` (pipeline/lammps_import.h) on the dumps Debian's
// LAMMPS wrote for a bonded network stretched along x
// (tests/data/lammps/in.stretched_network: harmonic bonds, E = K (r - r0)^2
// with K = 1/2 and r0 = 1, so f_n = -(L - 1); fix bond/break at L > 1.02,
// at most one bond per atom and step): the contract's files come out with
// LAMMPS's forces in swellcheck's sign conventions, the breaks where and
// when the stretch reaches 2%, and compare judges the run by its scene.
#include "rundir/csv_reader.h"
#include "rundir/errors.h"
#include "rundir/json_file.h"

#include "tests/test_support.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace swellcheck::pipeline
{
  using testing::read_file;
  using testing::run_swellcheck;
  using testing::ScratchDirectory;

  namespace
  {
    const std::filesystem::path data = std::filesystem::path(SWELLCHECK_SOURCE_DIR) / "tests/data/lammps";

    std::vector<std::string> import_arguments(const ScratchDirectory &dir)
    {
      return {"import",      "lammps", (data / "stretched-network.prm").string(),
              "--atoms",     (data / "atoms.dump").string(),
              "--bonds",     (data / "bonds.dump").string(),
              "--time-step", "1",
              "--log",       (data / "log.lammps").string(),
              "--out",       dir.path().string()};
    }
  } // namespace

  TEST(LammpsImport, TheStretchedNetworkArrivesInTheContractWithLammpssForcesAndBreaks)
  {
    const ScratchDirectory dir;
    const auto result = run_swellcheck(import_arguments(dir));
    ASSERT_EQ(result.status, rundir::exit_status::success) << result.err;
    const auto run = dir / "stretched-network-lammps";
    const nlohmann::json info = rundir::read_json_file(run / "dem/run.json");
    EXPECT_EQ(info.at("engine"), "lammps");
    EXPECT_EQ(info.at("engine_version"), "LAMMPS (29 Sep 2021 - Update 2)");
    EXPECT_EQ(info.at("dem_contract"), 1);

    // Every frame's bonds: f_n = E_n (1 - L) from the imported branch
    // vector, and the force on j along the line of centres, f_n n.
    const rundir::CsvTable snapshots = rundir::CsvTable::read(run / "dem/snapshots.csv");
    ASSERT_EQ(snapshots.rows(), 5u);
    std::size_t checked = 0;
    for (std::size_t s = 0; s < snapshots.rows(); ++s)
      {
        EXPECT_EQ(snapshots.number(s, "t"), double(s));
        const rundir::CsvTable contacts = rundir::CsvTable::read(run / "dem" / snapshots.text(s, "contacts"));
        for (std::size_t c = 0; c < contacts.rows(); ++c)
          {
            const double bx = contacts.number(c, "branch_x"), by = contacts.number(c, "branch_y");
            const double L  = std::hypot(bx, by);
            const double fn = contacts.number(c, "normal_force");
            ASSERT_NEAR(fn, 1.0 - L, 1e-12) << "snapshot " << s << ", contact " << c;
            ASSERT_NEAR(contacts.number(c, "force_x"), fn * bx / L, 1e-12);
            ASSERT_NEAR(contacts.number(c, "force_y"), fn * by / L, 1e-12);
            ++checked;
          }
      }
    EXPECT_EQ(checked, 659u * 3 + 563 + 475); // the bond counts LAMMPS's dumps hold

    // The breaks: x-aligned bonds only (the others stretch by 1.0076 at
    // most), none before the third frame (1.007^2 < 1.02), each with the
    // force of the frame before (the x bonds' -(1.007^2 - 1)).
    const rundir::CsvTable breaks = rundir::CsvTable::read(run / "dem/breaks.csv");
    EXPECT_EQ(breaks.rows(), 96u + 88u);
    const rundir::CsvTable particles = rundir::CsvTable::read(run / "sample/particles.csv");
    std::map<std::uint64_t, double> y_of;
    for (std::size_t p = 0; p < particles.rows(); ++p)
      y_of[particles.unsigned_integer(p, "id")] = particles.number(p, "y");
    for (std::size_t b = 0; b < breaks.rows(); ++b)
      {
        EXPECT_GE(breaks.number(b, "t"), 3.0);
        EXPECT_NEAR(y_of.at(breaks.unsigned_integer(b, "i")), y_of.at(breaks.unsigned_integer(b, "j")), 1e-12);
        if (breaks.number(b, "t") == 3.0)
          {
            EXPECT_NEAR(breaks.number(b, "normal_force"), -(1.007 * 1.007 - 1.0), 1e-12);
          }
      }
    // The series: the largest tension of an x bond at each frame.
    const rundir::CsvTable series = rundir::CsvTable::read(run / "dem/series.csv");
    ASSERT_EQ(series.rows(), 5u);
    for (std::size_t r = 0; r < series.rows(); ++r)
      EXPECT_NEAR(series.number(r, "max_tensile_force"), std::pow(1.007, double(r)) - 1.0, 1e-12) << r;

    // compare reads it as any run: the scene (unloaded) says no bond may
    // break and the radius may not change, and the verdict says it failed.
    const auto continuum = run_swellcheck({"continuum", (data / "stretched-network.prm").string(), "--out",
                                           dir.path().string()});
    ASSERT_EQ(continuum.status, rundir::exit_status::success) << continuum.err;
    std::filesystem::copy(dir / "stretched-network/continuum", run / "continuum",
                          std::filesystem::copy_options::recursive);
    const auto compare = run_swellcheck({"compare", run.string()});
    EXPECT_EQ(compare.status, rundir::exit_status::failure) << compare.err;
    const nlohmann::json summary = rundir::read_json_file(run / "summary.json");
    EXPECT_EQ(summary.at("dem_engine").at("name"), "lammps");
    EXPECT_EQ(summary.at("verdict"), "fail");
    EXPECT_NE(compare.err.find("FAIL  unloaded.broken_bonds = 184"), std::string::npos) << compare.err;
  }

  TEST(LammpsImport, ABondListedTheOtherWayRoundGivesTheSameContacts)
  {
    // LAMMPS may list a bond as (j, i), its (fx, fy) then the force on j:
    // every row of the dump turned round (ids swapped, fx and fy negated)
    // must import to the same contact files.
    const ScratchDirectory dir;
    std::istringstream     in(read_file(data / "bonds.dump"));
    std::string            turned, line;
    bool                   entries = false;
    while (std::getline(in, line))
      {
        if (line.rfind("ITEM:", 0) == 0)
          entries = line.rfind("ITEM: ENTRIES", 0) == 0;
        else if (entries)
          {
            std::istringstream fields(line);
            std::string        i, j, dist, force, fx, fy;
            fields >> i >> j >> dist >> force >> fx >> fy;
            const auto negated = [](const std::string &v) { return v[0] == '-' ? v.substr(1) : "-" + v; };
            line = j + " " + i + " " + dist + " " + force + " " + negated(fx) + " " + negated(fy);
          }
        turned += line + "\n";
      }
    const auto turned_dump = dir.write("turned.dump", turned);
    auto       arguments   = import_arguments(dir);
    const auto straight    = run_swellcheck(arguments);
    ASSERT_EQ(straight.status, rundir::exit_status::success) << straight.err;
    std::filesystem::rename(dir / "stretched-network-lammps", dir / "straight");
    arguments[6] = turned_dump.string();
    const auto other_way = run_swellcheck(arguments);
    ASSERT_EQ(other_way.status, rundir::exit_status::success) << other_way.err;
    for (int k = 0; k < 5; ++k)
      {
        const std::string file = "dem/snapshots/snapshot-000" + std::to_string(k) + "-contacts.csv";
        EXPECT_EQ(read_file(dir / "straight" / file), read_file(dir / "stretched-network-lammps" / file)) << file;
      }
    EXPECT_EQ(read_file(dir / "straight/dem/breaks.csv"), read_file(dir / "stretched-network-lammps/dem/breaks.csv"));
  }

  TEST(LammpsImport, BadDumpsAndArgumentsAreRefusedByFileLineAndWhatWasExpected)
  {
    const ScratchDirectory dir;
    {
      auto arguments = import_arguments(dir);
      arguments[arguments.size() - 5] = "0"; // --time-step 0
      const auto result = run_swellcheck(arguments);
      EXPECT_EQ(result.status, rundir::exit_status::bad_input);
      EXPECT_NE(result.err.find("--time-step"), std::string::npos) << result.err;
    }
    {
      // A frame whose row lacks a field.
      std::string atoms = read_file(data / "atoms.dump");
      const auto  row   = atoms.find("\n1 ");
      atoms.replace(row, atoms.find('\n', row + 1) - row, "\n1 0.5 0.5");
      const auto bad = dir.write("atoms.dump", atoms);
      auto arguments = import_arguments(dir);
      arguments[4] = bad.string();
      const auto result = run_swellcheck(arguments);
      EXPECT_EQ(result.status, rundir::exit_status::bad_input);
      EXPECT_NE(result.err.find("atoms.dump:10: 3 fields, expected 4"), std::string::npos) << result.err;
    }
    {
      auto arguments = import_arguments(dir);
      arguments.insert(arguments.end(), {"--bond-columns", "i,j,dist,force,fx"});
      const auto result = run_swellcheck(arguments);
      EXPECT_EQ(result.status, rundir::exit_status::bad_input);
      EXPECT_NE(result.err.find("--bond-columns: expected 'fy'"), std::string::npos) << result.err;
    }
    {
      // The dumps of another number of disks than the scene's.
      const auto scene = dir.write("other.prm", "subsection Sample\n  set particles = 300\nend\n");
      auto arguments = import_arguments(dir);
      arguments[2] = scene.string();
      const auto result = run_swellcheck(arguments);
      EXPECT_EQ(result.status, rundir::exit_status::bad_input);
      EXPECT_NE(result.err.find("240 atoms, but the scene's Sample/particles is 300"), std::string::npos) << result.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "stretched-network-lammps/dem"));
  }
} // namespace swellcheck::pipeline

// Regression test: a small fixed sample run to its first break, compared
// with stored numbers, each with its own tolerance justified beside it in
// tests/data/dem/gradient_first_break.txt.
#include "dem/simulation.h"
#include "test_samples.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace swellcheck::dem
{
  namespace
  {
    struct Reference
    {
      double value, relative_tolerance;
    };

    std::map<std::string, Reference> read_reference(const std::string &path)
    {
      std::ifstream in(path);
      if (!in)
        throw std::runtime_error("cannot read " + path);
      std::map<std::string, Reference> reference;
      std::string line;
      while (std::getline(in, line))
        {
          if (line.empty() || line[0] == '#')
            continue;
          std::istringstream fields(line);
          std::string name;
          Reference r{};
          if (!(fields >> name >> r.value >> r.relative_tolerance))
            throw std::runtime_error(path + ": malformed line '" + line + "'");
          reference[name] = r;
        }
      return reference;
    }
  } // namespace

  TEST(Regression, GradientSwellingToTheFirstBreak)
  {
    const auto reference =
      read_reference(std::string(SWELLCHECK_SOURCE_DIR) + "/tests/data/dem/gradient_first_break.txt");
    Parameters p = testing::quiet_parameters();
    p.loading.swelling_rate = 1e-5;
    p.integration.end_time = 5000.0;
    p.integration.end_condition = EndCondition::first_break;
    p.integration.snapshot_times = {200.0};
    Simulation simulation(testing::lattice(127, 1.2, 1), p);
    const RunResult result = simulation.run();
    ASSERT_FALSE(result.breaks.empty());
    ASSERT_EQ(result.snapshots.size(), 1u);
    const BreakRecord &b = result.breaks.front();
    const Snapshot &snapshot = result.snapshots.front();
    double max_tensile = 0.0, sum_normal = 0.0;
    for (const ContactRecord &c : snapshot.contacts)
      {
        max_tensile = std::max(max_tensile, -c.normal_force);
        sum_normal += c.normal_force;
      }
    const SeriesRow *row = nullptr;
    for (const SeriesRow &r : result.series)
      if (r.time >= 200.0)
        {
          row = &r;
          break;
        }
    ASSERT_NE(row, nullptr);
    const std::map<std::string, double> computed{
      {"first_break_step", double(b.step)},
      {"first_break_time", b.time},
      {"first_break_r_over_R", b.r_over_R},
      {"first_break_i", double(b.particle_i)},
      {"first_break_j", double(b.particle_j)},
      {"first_break_normal_force", b.normal_force},
      {"radius_at_break", result.final_state.radius},
      {"snapshot_time", snapshot.time},
      {"snapshot_radius", snapshot.radius},
      {"snapshot_max_tensile_force", max_tensile},
      {"snapshot_sum_normal_force", sum_normal},
      {"series_elastic_bond_energy", row->elastic_bond_energy},
      {"series_work_of_swelling", row->work_of_swelling}};
    ASSERT_EQ(reference.size(), computed.size());
    for (const auto &[name, value] : computed)
      {
        const Reference &r = reference.at(name);
        EXPECT_NEAR(value, r.value, r.relative_tolerance * std::fabs(r.value)) << name;
      }
  }
} // namespace swellcheck::dem

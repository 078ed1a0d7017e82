#include "pipeline/engine_side_by_side.h"

#include "pipeline/pipeline.h"
#include "pipeline/scene.h"
#include "rundir/check_json.h"
#include "rundir/csv_reader.h"
#include "rundir/errors.h"
#include "rundir/json_file.h"
#include "rundir/run_directory.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

namespace swellcheck::pipeline
{
  namespace
  {
    using json = nlohmann::json;
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();

    /// object[section][key] (object[key] for an empty section), NaN if absent.
    double number_in(const json &object, const std::string &section, const std::string &key)
    {
      if (section.empty())
        {
          const auto found = object.find(key);
          return found != object.end() && found->is_number() ? found->get<double>() : nan;
        }
      const auto outer = object.find(section);
      if (outer == object.end() || !outer->is_object())
        return nan;
      const auto found = outer->find(key);
      return found != outer->end() && found->is_number() ? found->get<double>() : nan;
    }

    void read_columns(const std::filesystem::path &file, const std::string &t_column, const std::string &column,
                      std::vector<double> &t, std::vector<double> &values)
    {
      const rundir::CsvTable table = rundir::CsvTable::read(file);
      table.require_columns({t_column, column});
      for (std::size_t row = 0; row < table.rows(); ++row)
        {
          t.push_back(table.number(row, t_column));
          values.push_back(table.number(row, column));
        }
    }

    json numbers_json(const compare::EngineRunNumbers &n)
    {
      return {{"engine", n.engine},
              {"verdict", n.verdict},
              {"yield_rule", n.yield_rule},
              {"E", n.E},
              {"E_independent", n.E_independent},
              {"strength_ratio", n.strength_ratio},
              {"force_ratio", n.force_ratio},
              {"first_break", n.broke ? json{{"t", n.first_break_time},
                                             {"i", n.first_break_i},
                                             {"j", n.first_break_j},
                                             {"x", n.first_break_x},
                                             {"y", n.first_break_y},
                                             {"r_over_R", n.first_break_r_over_R}}
                                      : json(nullptr)},
              {"crack_initiation", n.crack_initiation},
              {"crack_advance", n.crack_advance},
              {"breaks", n.breaks},
              {"dem_wall_s", n.wall_s},
              {"steps", n.steps},
              {"particle_steps_per_second", n.wall_s > 0 ? n.steps * n.particles / n.wall_s : nan}};
    }
  } // namespace

  void read_bond_forces(const std::filesystem::path &reference, const std::filesystem::path &other,
                        compare::EngineRunNumbers &s, compare::EngineRunNumbers &o)
  {
    const rundir::CsvTable a = rundir::CsvTable::read(reference / "dem/snapshots.csv");
    const rundir::CsvTable b = rundir::CsvTable::read(other / "dem/snapshots.csv");
    a.require_columns({"t", "contacts"});
    b.require_columns({"t", "contacts"});
    const double until = std::min(s.broke ? s.first_break_time : std::numeric_limits<double>::infinity(),
                                  o.broke ? o.first_break_time : std::numeric_limits<double>::infinity());
    // The last of the reference's snapshots before `until` (a run without
    // a break: its last) that the other run has at the same time.
    for (std::size_t r = a.rows(); r-- > 0;)
      {
        const double t = a.number(r, "t");
        if (!(t < until) && std::isfinite(until))
          continue;
        for (std::size_t q = 0; q < b.rows(); ++q)
          if (std::abs(b.number(q, "t") - t) <= 1e-9 * std::max(1.0, std::abs(t)))
            {
              const auto forces = [](const std::filesystem::path &file) {
                const rundir::CsvTable c = rundir::CsvTable::read(file);
                c.require_columns({"i", "j", "bonded", "normal_force"});
                std::map<std::pair<std::uint64_t, std::uint64_t>, double> by_bond;
                for (std::size_t row = 0; row < c.rows(); ++row)
                  if (c.number(row, "bonded") == 1.0)
                    {
                      const std::uint64_t i = c.unsigned_integer(row, "i"), j = c.unsigned_integer(row, "j");
                      by_bond[{std::min(i, j), std::max(i, j)}] = c.number(row, "normal_force");
                    }
                return by_bond;
              };
              s.bond_forces      = forces(reference / "dem" / a.text(r, "contacts"));
              o.bond_forces      = forces(other / "dem" / b.text(q, "contacts"));
              s.bond_forces_time = o.bond_forces_time = t;
              return;
            }
      }
  }

  compare::EngineRunNumbers read_engine_run(const std::filesystem::path &dir)
  {
    compare::EngineRunNumbers n;
    const json summary = rundir::read_json_file(dir / "summary.json");
    const json run     = rundir::read_json_file(dir / "dem/run.json");
    const auto engine  = summary.find("dem_engine");
    n.engine  = engine != summary.end() && engine->is_object()
                  ? engine->value("name", "swellcheck") + " " + engine->value("version", "")
                  : "swellcheck";
    // The method, when it is not the dynamic default (two methods of one engine).
    if (engine != summary.end() && engine->is_object() && engine->value("method", "dynamic") != "dynamic")
      n.engine += " (" + engine->value("method", "") + ")";
    n.verdict    = summary.value("verdict", "unknown");
    n.yield_rule = run.value("yield_rule", "zeta");
    n.E              = number_in(summary, "fit", "E");
    n.E_independent  = number_in(summary, "fit", "E_independent");
    n.strength_ratio = number_in(summary, "strength", "ratio");
    n.force_ratio    = number_in(summary, "strength", "force_ratio");
    n.particles      = number_in(summary, "sample", "n_particles");
    if (const auto crack = summary.find("crack"); crack != summary.end() && crack->is_object())
      {
        n.crack_initiation = crack->value("initiation", "");
        n.breaks           = crack->value("breaks", std::size_t(0));
        n.crack_advance    = number_in(*crack, "main_crack", "advance");
      }
    else
      n.crack_advance = nan;
    const rundir::CsvTable breaks = rundir::CsvTable::read(dir / "dem/breaks.csv");
    breaks.require_columns({"t", "i", "j", "x", "y", "r_over_R"});
    n.broke = breaks.rows() > 0;
    for (std::size_t row = 0; row < breaks.rows(); ++row)
      {
        const std::uint64_t i = breaks.unsigned_integer(row, "i"), j = breaks.unsigned_integer(row, "j");
        n.broken_bonds.emplace_back(std::min(i, j), std::max(i, j));
      }
    if (n.broke)
      {
        n.first_break_time     = breaks.number(0, "t");
        n.first_break_i        = breaks.unsigned_integer(0, "i");
        n.first_break_j        = breaks.unsigned_integer(0, "j");
        n.first_break_x        = breaks.number(0, "x");
        n.first_break_y        = breaks.number(0, "y");
        n.first_break_r_over_R = breaks.number(0, "r_over_R");
      }
    // R(t) from the snapshots, which every run has (R0 from the sample);
    // sigma_max(t) where compare made it (the gradient scenes).
    {
      const double R0 = number_in(rundir::read_json_file(dir / "sample/sample.json"), "", "R0");
      read_columns(dir / "dem/snapshots.csv", "t", "R", n.radius_t, n.radius);
      for (double &R : n.radius)
        R /= R0;
    }
    if (std::filesystem::is_regular_file(dir / "compare/stress_growth.csv"))
      read_columns(dir / "compare/stress_growth.csv", "t", "sigma_max_dem", n.sigma_t, n.sigma_max);
    n.wall_s = run.value("wall_s", nan);
    n.steps  = run.value("steps", nan);
    return n;
  }

  bool run_side_by_side_stage(const std::filesystem::path &reference, const std::filesystem::path &other,
                              std::ostream &log)
  {
    const auto hash_of = [](const std::filesystem::path &dir) {
      const std::string hash = rundir::read_json_file(dir / "sample/sample.json").value("hash", "");
      if (hash.empty())
        throw rundir::InputError((dir / "sample/sample.json").string() +
                                 ": no 'hash' (expected the sample's content hash, as swellcheck writes it)");
      return hash;
    };
    if (hash_of(reference) != hash_of(other))
      throw rundir::InputError((other / "sample/sample.json").string() + ": another sample (hash " + hash_of(other) +
                               ") than " + (reference / "sample/sample.json").string() + " (hash " +
                               hash_of(reference) + "): the engines are compared on the same sample only");
    // The same scene (paper-swelling and paper-shrinkage share a sample,
    // not a scene), run by either method: every value of the two used.prm
    // agrees but the method's own (dynamic against quasi-static is the
    // comparison of the two discrete methods).
    const Scene scene = Scene::load((reference / "used.prm").string());
    {
      const Scene other_scene = Scene::load((other / "used.prm").string());
      for (const ParameterEntry &entry : Scene::declared_entries())
        {
          if (entry.section == "Integration" &&
              (entry.name == "method" || entry.name == "load step" || entry.name == "equilibrium tolerance"))
            continue;
          if (scene.get(entry.section, entry.name) != other_scene.get(entry.section, entry.name))
            throw rundir::InputError((other / "used.prm").string() + ": another scene than " +
                                     (reference / "used.prm").string() + " (" + entry.section + "/" + entry.name +
                                     " = " + rundir::printable(other_scene.get(entry.section, entry.name)) +
                                     " against " + rundir::printable(scene.get(entry.section, entry.name)) +
                                     "): the runs are compared on the same scene only (the integration method "
                                     "may differ)");
        }
    }
    const dem::ContactParameters law  = scene.dem_parameters().contact;
    compare::EngineRunNumbers s = read_engine_run(reference);
    compare::EngineRunNumbers o = read_engine_run(other);
    read_bond_forces(reference, other, s, o);
    const double d_min = [&] {
      const rundir::CsvTable particles = rundir::CsvTable::read(reference / "sample/particles.csv");
      particles.require_columns({"D"});
      double smallest = std::numeric_limits<double>::infinity();
      for (std::size_t row = 0; row < particles.rows(); ++row)
        smallest = std::min(smallest, particles.number(row, "D"));
      return smallest;
    }();
    const std::vector<compare::Check> checks =
      compare::engine_agreement(s, o, d_min, law.normal_yield_force / (law.normal_stiffness * d_min),
                                law.normal_yield_force);
    const bool pass = compare::all_pass(checks);
    json checks_json = json::array();
    for (const auto &check : checks)
      checks_json.push_back(rundir::check_to_json(check));
    const json document = {
      {"reference_run", std::filesystem::relative(reference, other).generic_string()},
      {"engines", {numbers_json(s), numbers_json(o)}},
      {"checks", checks_json},
      {"agreement", pass ? "pass" : "fail"},
    };
    rundir::write_file_atomically(other / "engines.json",
                                  [&](std::ostream &out) { out << document.dump(2) << '\n'; });
    log << "  side by side: " << o.engine << " against " << s.engine << " on the same sample ("
        << (pass ? "agree" : "DISAGREE") << ")\n";
    log_checks(log, checks);
    return pass;
  }
} // namespace swellcheck::pipeline

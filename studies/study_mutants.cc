// `swellcheck study mutants`: wrong models the verdict must reject. Each
// mutant is one deliberate error, made by scene parameters (a rate far from
// quasi-static) or by a pipeline::Mutation that only this study can set
// (the DEM's field, sign, strengths, masses or sample; compare's continuum
// model or Poisson law), run through the same stages and checks as any
// scene. The mutation matrix says which named checks failed for each; the
// score is killed / total. A mutant that no check kills is reported as a
// survivor: a check to add, or an argument that the model is right.
#include "studies/studies.h"
#include "studies/study_runs.h"

#include "compare/check.h"
#include "reports/html_page.h"
#include "rundir/check_json.h"
#include "rundir/csv_writer.h"
#include "rundir/errors.h"
#include "rundir/run_directory.h"

#include <cmath>
#include <map>
#include <ostream>
#include <random>
#include <set>

namespace swellcheck::studies
{
  namespace
  {
    struct Mutant
    {
      pipeline::Mutation mutation;
      std::string        overrides; ///< PRM text over the base scene
    };

    std::vector<Mutant> mutants()
    {
      std::vector<Mutant> list;
      const auto add = [&](const std::string &name, const std::string &description,
                           pipeline::Mutation m, const std::string &overrides = "") {
        m.name        = name;
        m.description = description;
        list.push_back({std::move(m), overrides});
      };
      pipeline::Mutation m;
      m     = {};
      m.dem = [](dem::Parameters &p) { p.loading.field = dem::SwellingField::uniform; };
      add("swelling-not-proportional-to-r",
          "the DEM swells every disk at alpha (uniform field), the comparison expects alpha r / R0", m);
      m     = {};
      m.dem = [](dem::Parameters &p) { p.loading.diameter_exponent = 12.0; };
      add("swelling-depends-on-diameter",
          "the DEM's rate is multiplied by D^12 (x1 to x9 over [1, 1.2]): homothety broken", m);
      m         = {};
      m.compare = [](compare::SceneInput &in) { in.rate_exact = in.paper; };
      add("eq8-taken-as-the-solution",
          "compare fits and checks against the paper's Eq. 8 as if it solved the rate equations", m);
      m     = {};
      m.dem = [](dem::Parameters &p) { p.contact.rotational_stiffness = 0.0; };
      add("rotations-free-on-shrinkage",
          "E_gamma = 0 in the DEM on shrinkage, which `study adequacy` finds needs it", m,
          "subsection Loading\n  set swelling rate = -2e-6\nend\n");
      m     = {};
      m.dem = [](dem::Parameters &p) {
        p.integration.time_step_fraction       = 3.0;
        p.integration.allow_unstable_time_step = true;
      };
      add("time-step-above-critical", "3 times the critical time step, the guard switched off", m);
      add("rate-far-above-quasi-static",
          "alpha = 1e-3: alpha R0/c far past the quasi-static limit (about 1e-4, `study stability`)", {},
          "subsection Loading\n  set swelling rate = 1e-3\nend\n"
          "subsection Integration\n  set end time = 60\nend\n"
          "subsection Output\n  set snapshot interval = 2\nend\n");
      m     = {};
      m.dem = [](dem::Parameters &p) { p.loading.swelling_rate = -p.loading.swelling_rate; };
      add("alpha-of-the-wrong-sign", "the DEM shrinks where the scene (and compare) swell", m);
      m     = {};
      m.dem = [](dem::Parameters &p) {
        p.contact.normal_yield_force     = 1e12;
        p.contact.tangential_yield_force = 1e12;
        p.contact.yield_moment           = 1e12;
      };
      add("bonds-never-break", "the DEM's yield forces and moment 1e12: no bond can break", m);
      m     = {};
      m.dem = [](dem::Parameters &p) { p.contact.normal_yield_force *= 1e-3; };
      add("normal-yield-force-far-too-low", "the DEM's f_n^y a thousandth of the scene's", m);
      m           = {};
      m.continuum = [](continuum::Parameters &p) {
        p.plane         = continuum::PlaneModel::plane_strain;
        p.poisson_ratio = 0.45;
      };
      add("wrong-poisson-law",
          "compare's continuum a thick, nearly incompressible body (plane strain, nu = 0.45) "
          "instead of the network's 2D law (plane stress, the sample's nu)", m);
      m           = {};
      m.continuum = [](continuum::Parameters &p) { p.poisson_ratio = -0.9; };
      m.equivalent_because =
        "in plane stress the stress of a disk under an isotropic metric change s(r) does not "
        "depend on nu to first order in alpha t (as the thermal stress of a thin disk: "
        "sigma_rr = E (1/R^2 int_0^R s r dr - 1/r^2 int_0^r s r dr)); nu enters at O((alpha t)^2), "
        "1e-6 here, so this model is right for what the checks measure (measured: E moves by 1e-4)";
      add("poisson-ratio-in-plane-stress",
          "compare's continuum with nu = -0.9 instead of the sample's, still in plane stress", m);
      m        = {};
      m.sample = [](dem::Sample &s) {
        // Every bond with its midpoint in a 90 degree sector removed.
        for (std::size_t k = s.bonds.size(); k-- > 0;)
          {
            const auto   a = s.bonds.i[k], b = s.bonds.j[k];
            const double x = 0.5 * (s.particles.x[a] + s.particles.x[b]) - s.centre_x;
            const double y = 0.5 * (s.particles.y[a] + s.particles.y[b]) - s.centre_y;
            if (x > 0.0 && y > 0.0)
              s.bonds.remove(k);
          }
      };
      add("bonds-missing-from-a-sector", "no bond in one quarter of the sample (anisotropy)", m);
      m        = {};
      m.sample = [](dem::Sample &s) {
        for (std::size_t k = 0; k < s.particles.size(); ++k)
          {
            s.particles.mass[k] *= 1e4;
            s.particles.inertia[k] *= 1e4;
          }
      };
      add("masses-wrong-by-a-factor", "every mass and inertia 1e4 times the density's", m);
      m        = {};
      m.sample = [](dem::Sample &s) {
        // The bonds keep their reference geometry, the disks move by up to
        // 5e-4 D: the reference state carries forces of the order of f_n^y.
        std::mt19937_64                        random(11);
        std::uniform_real_distribution<double> shift(-5e-4, 5e-4);
        for (std::size_t k = 0; k < s.particles.size(); ++k)
          {
            s.particles.x[k] += shift(random);
            s.particles.y[k] += shift(random);
          }
      };
      add("reference-state-not-force-free", "disks moved by up to 5e-4 D after bonding", m);
      return list;
    }

    struct Row
    {
      std::string                                   name, description, failure;
      bool                                          pass = false;
      std::map<std::string, const compare::Check *> by_name;
      std::vector<compare::Check>                   checks;
      std::vector<std::string>                      killed_by;
      std::string                                   equivalent_because;
    };
  } // namespace

  int run_mutants_study(const std::filesystem::path &out, std::ostream &log, const std::string &scene)
  {
    const rundir::RunDirectory study(out, "study/mutants");
    const auto                 runs = study.root() / "runs";
    const auto                 base = study.root() / "base.prm";
    write_study_base(base, scene);
    log << "study mutants: wrong models the verdict must reject, on " << scene << '\n';

    std::vector<Row> rows;
    const auto record = [&](const std::string &name, const std::string &description,
                            const StudyMember &member, const std::string &equivalent_because = "") {
      Row row;
      row.name               = name;
      row.description        = description;
      row.equivalent_because = equivalent_because;
      row.failure     = member.instability ? member.failure : "";
      row.pass        = member.failure.empty() && member.pass;
      if (member.summary.contains("checks"))
        row.checks = rundir::checks_from_json(member.summary.at("checks"), name);
      for (const auto &c : row.checks)
        if (c.applicable && !c.advisory && !c.pass)
          row.killed_by.push_back(c.name);
      // A run stopped by the DEM's own instability detection is rejected
      // by it (dem.instability). A comparison that could not be completed
      // is rejected by its failed compare.analysis (in the summary's
      // checks); any other stop rejects nothing.
      if (member.instability)
        row.killed_by.push_back("dem.instability");
      rows.push_back(std::move(row));
      for (auto &c : rows.back().checks)
        rows.back().by_name[c.name] = &c;
      const Row &r = rows.back();
      log << "  " << name << ": "
          << (r.pass ? "PASSES every check"
                     : !r.failure.empty() ? "stopped (" + r.failure.substr(0, 120) + ")"
                                          : "rejected by " + std::to_string(r.killed_by.size()) + " checks")
          << '\n';
    };
    record("baseline", "the scene as it is: must pass",
           run_study_member(base, "", runs, "baseline"));
    const auto list = mutants();
    for (const auto &m : list)
      record(m.mutation.name, m.mutation.description,
             run_study_member(base, m.overrides, runs, m.mutation.name, &m.mutation),
             m.mutation.equivalent_because);

    // The matrix: every check any row has, applicable somewhere.
    std::vector<std::string> check_names;
    std::set<std::string>    seen;
    for (const auto &r : rows)
      for (const auto &c : r.checks)
        if (c.applicable && seen.insert(c.name).second)
          check_names.push_back(c.name);
    check_names.push_back("dem.instability");

    std::size_t killed = 0, total = 0;
    for (std::size_t k = 1; k < rows.size(); ++k)
      if (rows[k].equivalent_because.empty())
        {
          ++total;
          killed += !rows[k].killed_by.empty();
        }
    const bool        baseline_passes = rows.front().pass;

    study.write("mutants.csv", [&](std::ostream &o) {
      rundir::CsvWriter csv(o, {"mutant", "rejected", "rejected_by", "equivalent", "stopped"});
      for (const auto &r : rows)
        {
          std::string by;
          for (const auto &n : r.killed_by)
            by += (by.empty() ? "" : " ") + n;
          csv.row({r.name, !r.killed_by.empty(), by, !r.equivalent_because.empty(),
                   r.failure.empty() ? "" : "yes"});
        }
    });
    study.write("matrix.csv", [&](std::ostream &o) {
      rundir::CsvWriter csv(o, {"mutant", "check", "status", "tolerance_used"});
      for (const auto &r : rows)
        for (const auto &name : check_names)
          {
            if (name == "dem.instability")
              {
                csv.row({r.name, name, r.failure.empty() ? "passed" : "failed", ""});
                continue;
              }
            const auto found = r.by_name.find(name);
            if (found == r.by_name.end())
              {
                csv.row({r.name, name, r.failure.empty() ? "absent" : "not run", ""});
                continue;
              }
            const compare::Check &c = *found->second;
            csv.row({r.name, name, !c.applicable ? "n/a" : c.pass ? "passed" : "failed",
                     compare::tolerance_used(c)});
          }
    });

    // The page: the matrix as a coloured table (each cell the share of its
    // tolerance the check used), the score, the survivors.
    std::vector<std::vector<std::string>> table;
    for (const auto &r : rows)
      {
        std::vector<std::string> cells = {"<strong>" + reports::html_escape(r.name) + "</strong><br><small>" +
                                          reports::html_escape(r.description) + "</small>"};
        for (const auto &name : check_names)
          {
            std::string text = "", colour = "#eeeeee";
            if (name == "dem.instability")
              {
                text   = r.failure.empty() ? "ok" : "stopped";
                colour = r.failure.empty() ? "#d8f0d8" : "#f4b6b6";
              }
            else if (const auto found = r.by_name.find(name); found != r.by_name.end())
              {
                const compare::Check &c = *found->second;
                if (!c.applicable)
                  text = "n/a";
                else
                  {
                    const double used = compare::tolerance_used(c);
                    text   = std::isfinite(used) ? study_number(used) : (c.pass ? "pass" : "FAIL");
                    colour = c.pass ? "#d8f0d8" : "#f4b6b6";
                  }
              }
            cells.push_back("<td style=\"background:" + colour + "\">" + text + "</td>");
          }
        table.push_back(cells);
      }
    std::vector<std::string> header = {"model"};
    for (const auto &n : check_names)
      header.push_back("<code>" + reports::html_escape(n) + "</code>");
    std::string survivors, equivalents;
    for (std::size_t k = 1; k < rows.size(); ++k)
      if (!rows[k].equivalent_because.empty())
        equivalents += "<li><strong>" + reports::html_escape(rows[k].name) + "</strong> (" +
                       (rows[k].killed_by.empty() ? "survives" : "rejected") +
                       "): " + reports::html_escape(rows[k].equivalent_because) + "</li>";
      else if (rows[k].killed_by.empty())
        survivors += "<li>" + reports::html_escape(rows[k].name + ": " + rows[k].description) + "</li>";
    const std::string score = std::to_string(killed) + " / " + std::to_string(total);
    const std::string body =
      "<h1>swellcheck study: mutants</h1>\n<p>Deliberately wrong models, each run through the same "
      "pipeline and verdict as " + reports::html_escape(scene) + ". <strong>Mutation score: " + score +
      "</strong> rejected by at least one named verification check; the baseline " +
      (baseline_passes ? "passes" : "FAILS") + ".</p>\n<figure>" +
      reports::html_table(header, table) +
      "<figcaption>The mutation matrix: a row per model, a column per verification check; each "
      "cell the share of its tolerance the check used (above 1, or FAIL, in red: the check "
      "rejects the model; n/a: not a check of this field; dem.instability: the DEM stopped the "
      "run). Data: mutants.csv, matrix.csv.</figcaption></figure>\n" +
      (survivors.empty() ? "<p>No mutant survived.</p>\n"
                         : "<p>Survivors (no check rejects them):</p><ul>" + survivors + "</ul>\n") +
      (equivalents.empty() ? ""
                           : "<p>Equivalent mutants, outside the score (not wrong for what the "
                             "verdict checks):</p><ul>" + equivalents + "</ul>\n");
    study.write_text("index.html", reports::html_page("swellcheck study: mutants", body));
    log << "study mutants: score " << score << ", baseline " << (baseline_passes ? "passes" : "FAILS")
        << "; " << study.root().string() << "/index.html\n";
    return baseline_passes && killed == total ? rundir::exit_status::success : rundir::exit_status::failure;
  }
} // namespace swellcheck::studies

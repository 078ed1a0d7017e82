#include "reports/scene.h"

#include "reports/errors.h"

#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

namespace swellcheck::reports
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    constexpr int int_max = std::numeric_limits<int>::max();

    using DeclareEntry = std::function<void(const std::string &section,
                                            const std::string &name,
                                            const std::string &default_value,
                                            const Patterns::PatternBase &pattern,
                                            const std::string &documentation)>;

    // The one place where the parameters of a scene are declared. The
    // defaults are the paper's swelling scene (paper-swelling).
    void declare_all(const DeclareEntry &entry)
    {
      // --- Sample: the bonded polydisperse disk sample (paper: 1133 disks,
      // D uniform in [D_min, 1.2 D_min], mu = 0.1).
      entry("Sample", "particles", "1133", Patterns::Integer(2, 10000000),
            "Number of disks in the circular sample.");
      entry("Sample", "minimum diameter", "1", Patterns::Double(1e-6, 1e6),
            "Smallest disk diameter D_min (the length unit).");
      entry("Sample", "diameter ratio", "1.2", Patterns::Double(1.0, 10.0),
            "D_max / D_min; diameters are uniform in [D_min, D_max].");
      entry("Sample", "compaction friction", "0.1", Patterns::Double(0.0, 10.0),
            "Friction coefficient while the non-cohesive assembly is compacted.");
      entry("Sample", "density", "1", Patterns::Double(1e-12, 1e12),
            "Mass per unit area of the disks.");
      entry("Sample", "seed", "1", Patterns::Integer(0, int_max),
            "Seed of the random numbers that place the disks.");
      entry("Sample", "equilibrium tolerance", "1e-4", Patterns::Double(1e-14, 1.0),
            "Static equilibrium: largest unbalanced force over mean contact force below this.");
      entry("Sample", "directory", "", Patterns::Anything(),
            "A prepared sample directory; empty: the embedded default sample if it "
            "matches the Sample section, else one prepared on the fly.");

      // --- Contact: the bond law, its yield surface and the frictional law.
      entry("Contact", "normal stiffness", "1", Patterns::Double(1e-12, 1e12),
            "E_n: bond normal stiffness, f_n = E_n d_n (force per length).");
      entry("Contact", "tangential stiffness", "0.5", Patterns::Double(0.0, 1e12),
            "E_t: bond and friction tangential stiffness, f_t = E_t d_t.");
      entry("Contact", "rotational stiffness", "0.1", Patterns::Double(0.0, 1e12),
            "E_gamma: bond rotational stiffness, M = E_gamma gamma.");
      entry("Contact", "normal yield force", "1e-3", Patterns::Double(1e-300, 1e12),
            "f_n^y: a bond holds tensile normal forces down to -f_n^y.");
      entry("Contact", "tangential yield force", "1e-3", Patterns::Double(1e-300, 1e12),
            "f_t^y: tangential yield force in zeta = f_n/f_n^y + (f_t/f_t^y)^2 + (M/M^y)^2 - 1.");
      entry("Contact", "yield moment", "1e-3", Patterns::Double(1e-300, 1e12),
            "M^y: yield moment in the yield function zeta.");
      entry("Contact", "damping ratio", "0.1", Patterns::Double(0.0, 10.0),
            "Viscous contact damping as a fraction of the critical damping.");
      entry("Contact", "friction", "0.1", Patterns::Double(0.0, 10.0),
            "mu: Coulomb friction of broken bonds and unbonded contacts.");

      // --- Loading: the swelling kinetics.
      entry("Loading", "swelling rate", "2e-6", Patterns::Double(-1.0, 1.0),
            "alpha: > 0 swelling, < 0 shrinkage; s_i = dD_i/dt / D_i = alpha r_i / R0.");
      entry("Loading", "swelling field", "gradient",
            Patterns::Selection("gradient|uniform|single-particle"),
            "gradient: s_i = alpha r_i/R0; uniform: s_i = alpha (a homothety); "
            "single-particle: one particle swells at alpha.");
      entry("Loading", "particle", "-1", Patterns::Integer(-1, int_max),
            "single-particle field: the particle id; -1 the particle nearest the centre.");
      entry("Loading", "mass follows diameter", "false", Patterns::Bool(),
            "Whether a disk's mass and inertia follow its diameter as it swells. Off by default: "
            "no scene needs it, no check of the paper scenes moves by 0.005 of its tolerance "
            "(`swellcheck study adequacy`).");

      // --- Integration: the DEM time stepping.
      entry("Integration", "time step fraction", "0.5", Patterns::Double(1e-9, 100.0),
            "Time step as a fraction of the critical one (above 1 is refused unless allowed). "
            "0.5: its error on E and R(t) is below 1e-4, `swellcheck study work-precision`.");
      entry("Integration", "allow unstable time step", "false", Patterns::Bool(),
            "Run a step above the stability limit anyway (for stability studies).");
      entry("Integration", "end time", "2000", Patterns::Double(0.0, 1e12),
            "Latest time of the DEM run.");
      entry("Integration", "end condition", "crack through",
            Patterns::Selection("end time|first break|crack through"),
            "Stop at the end time, at the first broken bond, or once a crack runs through.");
      entry("Integration", "crack through centre radius", "0.1", Patterns::Double(0.0, 1.0),
            "A crack runs through once it joins a break within this r/R of the centre to the "
            "outer ring of disks.");
      entry("Integration", "neighbour skin", "0.1", Patterns::Double(0.0, 100.0),
            "Verlet skin of the neighbour search, in D_min.");
      entry("Integration", "series interval", "100", Patterns::Integer(1, int_max),
            "Time steps between two rows of dem/series.csv.");

      // --- Continuum: the elastic disk with metric change.
      entry("Continuum", "E", "1", Patterns::Double(1e-300, 1e300),
            "Effective 2D Young's modulus (1 unless given or fitted).");
      entry("Continuum", "Poisson ratio", "0.3", Patterns::Double(-0.999, 0.499),
            "Effective Poisson ratio nu.");
      entry("Continuum", "use sample moduli", "true", Patterns::Bool(),
            "With a DEM run in the directory: E, nu and R0 of the sample (its elastic test) "
            "replace Continuum/E, Poisson ratio and R0.");
      entry("Continuum", "R0", "19.6", Patterns::Double(1e-12, 1e12),
            "Initial radius of the disk, used when no sample gives one.");
      entry("Continuum", "end time", "1500", Patterns::Double(1e-300, 1e12),
            "Latest time of the continuum solution.");
      entry("Continuum", "output times", "5", Patterns::Integer(1, 10000),
            "Number of evenly spaced times in (0, end time] at which profiles are written.");
      entry("Continuum", "plane", "plane stress",
            Patterns::Selection("plane stress|plane strain"),
            "Two-dimensional idealisation of the disk.");
      entry("Continuum", "element degree", "3", Patterns::Integer(1, 6),
            "Polynomial degree of the radial finite elements.");
      entry("Continuum", "refinements", "3", Patterns::Integer(0, 20),
            "Global refinements of the radial mesh.");
      entry("Continuum", "time integrator", "arkode implicit",
            Patterns::Selection("arkode explicit|arkode implicit|ida"),
            "SUNDIALS integrator of the finite-element solve.");
      entry("Continuum", "relative tolerance", "1e-10", Patterns::Double(1e-15, 1.0),
            "Relative tolerance of the time integration.");
      entry("Continuum", "absolute tolerance", "1e-14", Patterns::Double(0.0, 1.0),
            "Absolute tolerance of the time integration (in units of E and R0).");
      entry("Continuum", "integrator order", "0", Patterns::Integer(0, 8),
            "Order of the ARKode Butcher table; 0: deal.II's default (5). Not used by IDA.");
      entry("Continuum", "fixed step size", "0", Patterns::Double(0.0, 1e12),
            "Above 0: fixed ARKode steps of this size, without error control.");
      entry("Continuum", "minimum step size", "0", Patterns::Double(0.0, 1e12),
            "ARKode and IDA refuse steps below this (0: no limit): a collapsing step stops the run.");
      entry("Continuum", "max steps", "100000", Patterns::Integer(1, int_max),
            "ARKode steps allowed per output interval.");
      entry("Continuum", "blowup radius ratio", "100", Patterns::Double(1.0, 1e12),
            "Swelling: the integration stops with an error once R exceeds this times R0.");
      entry("Continuum", "collocation points", "20", Patterns::Integer(4, 1000),
            "Chebyshev intervals of the rate-exact reference solution.");
      entry("Continuum", "profile points", "21", Patterns::Integer(2, 10000),
            "Samples of r/R in [0, 1] per profile in continuum/profiles.csv.");
      entry("Continuum", "cost study", "true", Patterns::Bool(),
            "Also run the sweep of integrator settings whose cost and error are recorded.");

      // --- Compare: coarse graining, fits and checks.
      entry("Compare", "annulus width", "2", Patterns::Double(1e-3, 1e6),
            "Width of the concentric annuli of the coarse-grained stress, in D_min.");
      entry("Compare", "inner radius", "3", Patterns::Double(0.0, 1e6),
            "The innermost region is a disk of this radius, in D_min.");
      entry("Compare", "fit times", "4", Patterns::Integer(1, 1000),
            "Number of snapshots before failure used by the fits of E.");
      entry("Compare", "bootstrap samples", "1000", Patterns::Integer(10, 10000000),
            "Resamples of the block bootstrap behind the interval of E.");
      entry("Compare", "bootstrap seed", "7", Patterns::Integer(0, int_max),
            "Seed of the bootstrap resampling.");
      entry("Compare", "independent test strain", "1e-4", Patterns::Double(1e-12, 1e-1),
            "Strain imposed by the separate elastic test that measures E and nu.");

      // --- Output.
      entry("Output", "snapshot times", "",
            Patterns::List(Patterns::Double(0.0), 0, 100000, ","),
            "DEM snapshot times (comma separated), in addition to the snapshot interval.");
      entry("Output", "snapshot interval", "100", Patterns::Double(0.0, 1e12),
            "A DEM snapshot every this much time from t = 0 up to the end time; 0: none.");
      entry("Output", "write vtu", "true", Patterns::Bool(),
            "Write VTU + PVD snapshots for ParaView beside the CSV ones.");
    }

    const std::vector<BuiltinScene> builtin_list = {
      {"paper-swelling",
       "the paper's swelling test: 1133 disks, radial swelling gradient, cracks from the centre",
       ""},
      {"paper-shrinkage",
       "the paper's shrinkage test: the same sample shrinking, cracks from the edge",
       "subsection Loading\n  set swelling rate = -2e-6\nend\n"},
      {"single-particle",
       "one particle swells (the paper's Fig. 2): compressive radial, tensile ring forces",
       "subsection Loading\n  set swelling field = single-particle\n"
       "  set swelling rate = 1e-4\nend\n"
       "subsection Integration\n  set end condition = end time\n  set end time = 20\nend\n"
       "subsection Continuum\n  set end time = 20\nend\n"},
      {"uniform",
       "every particle swells at one rate (a homothety): forces stay at the dynamic lag",
       "subsection Loading\n  set swelling field = uniform\nend\n"
       "subsection Integration\n  set end condition = end time\n  set end time = 1000\nend\n"},
      {"small-swelling",
       "a few hundred disks swelling with a radial gradient: seconds, for tests",
       "subsection Sample\n  set particles = 300\nend\n"
       "subsection Loading\n  set swelling rate = 1e-5\nend\n"
       "subsection Integration\n  set end time = 600\nend\n"
       "subsection Continuum\n  set R0 = 10.1\n  set end time = 300\nend\n"
       "subsection Output\n  set snapshot interval = 20\nend\n"},
    };

    void declare_parameters(ParameterHandler &prm)
    {
      declare_all([&prm](const std::string &section, const std::string &name,
                         const std::string &default_value,
                         const Patterns::PatternBase &pattern,
                         const std::string &documentation) {
        prm.enter_subsection(section);
        prm.declare_entry(name, default_value, pattern, documentation);
        prm.leave_subsection();
      });
    }

    // deal.II's messages span several indented lines; a user gets one.
    std::string one_line(const std::string &text)
    {
      std::string out;
      bool        space = false;
      for (const char c : text)
        {
          if (std::isspace(static_cast<unsigned char>(c)))
            space = !out.empty();
          else
            {
              if (space)
                out += ' ';
              out += c;
              space = false;
            }
        }
      return out;
    }

    std::string deal_ii_message(const dealii::ExceptionBase &error)
    {
      std::ostringstream info;
      error.print_info(info);
      return one_line(info.str());
    }

    std::string builtin_names_text()
    {
      std::string names;
      for (const auto &scene : builtin_list)
        names += (names.empty() ? "" : ", ") + scene.name;
      return names;
    }

    // Reads a JSON scene: {"Section": {"key": value}}, where a value is a
    // string, number or bool, or {"value": ...} as `params --format json`
    // writes it. Every key is checked against the declaration, so a message
    // can name the key and what it expects.
    void parse_json_scene(ParameterHandler &prm, const std::string &file)
    {
      std::ifstream in(file);
      if (!in)
        throw InputError(file + ": cannot be opened for reading");
      nlohmann::json document;
      try
        {
          document = nlohmann::json::parse(in);
        }
      catch (const nlohmann::json::parse_error &error)
        {
          throw InputError(file + ": not valid JSON (" + one_line(error.what()) + ")");
        }
      if (!document.is_object())
        throw InputError(file + ": expected a JSON object of subsections (Sample, Contact, ...)");

      const auto entries = Scene::declared_entries();
      for (const auto &[section, keys] : document.items())
        {
          const bool known_section =
            std::any_of(entries.begin(), entries.end(),
                        [&](const ParameterEntry &e) { return e.section == section; });
          if (!known_section || !keys.is_object())
            throw InputError(file + ": '" + section +
                             "' is not a subsection of a scene (expected an object named "
                             "Sample, Contact, Loading, Integration, Continuum, Compare or Output)");
          for (const auto &[name, raw] : keys.items())
            {
              const auto entry =
                std::find_if(entries.begin(), entries.end(), [&](const ParameterEntry &e) {
                  return e.section == section && e.name == name;
                });
              if (entry == entries.end())
                throw InputError(file + ": " + section + "/" + name +
                                 " is not a declared parameter (see `swellcheck params "
                                 "paper-swelling` for every key)");
              const nlohmann::json &value =
                raw.is_object() && raw.contains("value") ? raw.at("value") : raw;
              std::string text;
              if (value.is_string())
                text = value.get<std::string>();
              else if (value.is_boolean())
                text = value.get<bool>() ? "true" : "false";
              else if (value.is_number())
                text = value.dump();
              else
                throw InputError(file + ": " + section + "/" + name +
                                 ": expected a string, number or bool matching " + entry->pattern);
              try
                {
                  prm.enter_subsection(section);
                  prm.set(name, text);
                  prm.leave_subsection();
                }
              catch (const dealii::ExceptionBase &)
                {
                  throw InputError(file + ": " + section + "/" + name + " = '" + text +
                                   "': expected " + entry->pattern);
                }
            }
        }
    }
  } // namespace

  Scene::Scene(std::string name, std::string source)
    : name_(std::move(name))
    , source_(std::move(source))
    , prm_(std::make_unique<ParameterHandler>())
  {
    declare_parameters(*prm_);
  }

  Scene::Scene(Scene &&) noexcept = default;
  Scene &Scene::operator=(Scene &&) noexcept = default;
  Scene::~Scene()                            = default;

  const std::vector<BuiltinScene> &Scene::builtin_scenes()
  {
    return builtin_list;
  }

  std::vector<ParameterEntry> Scene::declared_entries()
  {
    std::vector<ParameterEntry> entries;
    declare_all([&entries](const std::string &section, const std::string &name,
                           const std::string &default_value,
                           const Patterns::PatternBase &pattern,
                           const std::string &documentation) {
      entries.push_back({section, name, default_value, pattern.description(), documentation});
    });
    return entries;
  }

  Scene Scene::load(const std::string &name_or_path)
  {
    namespace fs = std::filesystem;
    const auto builtin = std::find_if(builtin_list.begin(), builtin_list.end(),
                                      [&](const BuiltinScene &s) { return s.name == name_or_path; });
    const fs::path path(name_or_path);
    const std::string extension = path.extension().string();

    std::string file;
    Scene       scene = [&]() {
      if (builtin != builtin_list.end())
        {
          file = "built-in scene " + builtin->name;
          return Scene(builtin->name, "built-in");
        }
      file = name_or_path;
      if (extension != ".prm" && extension != ".json")
        {
          if (fs::exists(path))
            throw InputError(file + ": expected a scene file ending in .prm or .json");
          throw InputError("unknown scene '" + name_or_path + "': expected a built-in scene (" +
                           builtin_names_text() + ") or a path to a .prm or .json file");
        }
      if (!fs::is_regular_file(path))
        throw InputError(file + ": no such scene file (expected a readable .prm or .json file)");
      return Scene(path.stem().string(), name_or_path);
    }();

    try
      {
        if (builtin != builtin_list.end())
          scene.prm_->parse_input_from_string(builtin->overrides, file);
        else if (extension == ".prm")
          scene.prm_->parse_input(name_or_path);
        else
          parse_json_scene(*scene.prm_, name_or_path);
      }
    catch (const InputError &)
      {
        throw;
      }
    catch (const dealii::ExceptionBase &error)
      {
        std::string message = deal_ii_message(error);
        if (message.find(file) == std::string::npos)
          message = file + ": " + message;
        throw InputError(message);
      }
    catch (const std::exception &error)
      {
        throw InputError(file + ": " + one_line(error.what()));
      }
    return scene;
  }

  std::string Scene::get(const std::string &section, const std::string &name) const
  {
    return prm_->get({section}, name);
  }

  dem::Parameters Scene::dem_parameters() const
  {
    const auto &p = *prm_;
    dem::Parameters out;
    out.sample.particles             = p.get_integer({"Sample"}, "particles");
    out.sample.minimum_diameter      = p.get_double({"Sample"}, "minimum diameter");
    out.sample.diameter_ratio        = p.get_double({"Sample"}, "diameter ratio");
    out.sample.compaction_friction   = p.get_double({"Sample"}, "compaction friction");
    out.sample.density               = p.get_double({"Sample"}, "density");
    out.sample.seed                  = p.get_integer({"Sample"}, "seed");
    out.sample.equilibrium_tolerance = p.get_double({"Sample"}, "equilibrium tolerance");

    out.contact.normal_stiffness       = p.get_double({"Contact"}, "normal stiffness");
    out.contact.tangential_stiffness   = p.get_double({"Contact"}, "tangential stiffness");
    out.contact.rotational_stiffness   = p.get_double({"Contact"}, "rotational stiffness");
    out.contact.normal_yield_force     = p.get_double({"Contact"}, "normal yield force");
    out.contact.tangential_yield_force = p.get_double({"Contact"}, "tangential yield force");
    out.contact.yield_moment           = p.get_double({"Contact"}, "yield moment");
    out.contact.damping_ratio          = p.get_double({"Contact"}, "damping ratio");
    out.contact.friction               = p.get_double({"Contact"}, "friction");

    out.loading.swelling_rate = p.get_double({"Loading"}, "swelling rate");
    out.loading.field = dem::swelling_field_from_string(p.get({"Loading"}, "swelling field"));
    out.loading.particle              = p.get_integer({"Loading"}, "particle");
    out.loading.mass_follows_diameter = p.get_bool({"Loading"}, "mass follows diameter");

    out.integration.time_step_fraction = p.get_double({"Integration"}, "time step fraction");
    out.integration.allow_unstable_time_step =
      p.get_bool({"Integration"}, "allow unstable time step");
    out.integration.end_time = p.get_double({"Integration"}, "end time");
    out.integration.end_condition =
      dem::end_condition_from_string(p.get({"Integration"}, "end condition"));
    out.integration.neighbour_skin  = p.get_double({"Integration"}, "neighbour skin");
    out.integration.crack_through_centre_radius =
      p.get_double({"Integration"}, "crack through centre radius");
    out.integration.series_interval = p.get_integer({"Integration"}, "series interval");

    const auto times = dealii::Patterns::Tools::Convert<std::vector<double>>::to_value(
      p.get({"Output"}, "snapshot times"), Patterns::List(Patterns::Double(0.0), 0, 100000, ","));
    out.integration.snapshot_times = times;
    const double interval = p.get_double({"Output"}, "snapshot interval");
    if (interval > 0.0)
      for (double t = 0.0; t <= out.integration.end_time * (1.0 + 1e-12); t += interval)
        out.integration.snapshot_times.push_back(t);
    std::sort(out.integration.snapshot_times.begin(), out.integration.snapshot_times.end());
    out.integration.snapshot_times.erase(
      std::unique(out.integration.snapshot_times.begin(), out.integration.snapshot_times.end()),
      out.integration.snapshot_times.end());
    return out;
  }

  continuum::Parameters Scene::continuum_parameters() const
  {
    const auto &p = *prm_;
    continuum::Parameters out;
    out.youngs_modulus     = p.get_double({"Continuum"}, "E");
    out.poisson_ratio      = p.get_double({"Continuum"}, "Poisson ratio");
    out.swelling_rate      = p.get_double({"Loading"}, "swelling rate");
    out.initial_radius     = p.get_double({"Continuum"}, "R0");
    out.end_time           = p.get_double({"Continuum"}, "end time");
    out.output_times       = p.get_integer({"Continuum"}, "output times");
    out.plane              = continuum::plane_model_from_string(p.get({"Continuum"}, "plane"));
    out.element_degree     = p.get_integer({"Continuum"}, "element degree");
    out.refinements        = p.get_integer({"Continuum"}, "refinements");
    out.integrator         = continuum::time_integrator_from_string(
      p.get({"Continuum"}, "time integrator"));
    out.relative_tolerance = p.get_double({"Continuum"}, "relative tolerance");
    out.absolute_tolerance = p.get_double({"Continuum"}, "absolute tolerance");
    out.integrator_order    = p.get_integer({"Continuum"}, "integrator order");
    out.fixed_step_size     = p.get_double({"Continuum"}, "fixed step size");
    out.minimum_step_size   = p.get_double({"Continuum"}, "minimum step size");
    out.max_steps           = p.get_integer({"Continuum"}, "max steps");
    out.blowup_radius_ratio = p.get_double({"Continuum"}, "blowup radius ratio");
    out.collocation_points  = p.get_integer({"Continuum"}, "collocation points");
    out.profile_points      = p.get_integer({"Continuum"}, "profile points");
    out.cost_study          = p.get_bool({"Continuum"}, "cost study");
    return out;
  }

  compare::Parameters Scene::compare_parameters() const
  {
    const auto &p = *prm_;
    compare::Parameters out;
    out.annulus_width           = p.get_double({"Compare"}, "annulus width");
    out.inner_radius            = p.get_double({"Compare"}, "inner radius");
    out.fit_times               = p.get_integer({"Compare"}, "fit times");
    out.bootstrap_samples       = p.get_integer({"Compare"}, "bootstrap samples");
    out.bootstrap_seed          = p.get_integer({"Compare"}, "bootstrap seed");
    out.independent_test_strain = p.get_double({"Compare"}, "independent test strain");
    return out;
  }

  OutputParameters Scene::output_parameters() const
  {
    OutputParameters out;
    out.write_vtu = prm_->get_bool({"Output"}, "write vtu");
    return out;
  }

  void Scene::print(std::ostream &out, const ParameterFormat format) const
  {
    if (format == ParameterFormat::json)
      {
        prm_->print_parameters(out, ParameterHandler::JSON);
        return;
      }
    // PRM written here rather than by deal.II, whose PRM style leaves out
    // the ranges: each entry with its documentation, range and default.
    std::string section;
    for (const auto &entry : declared_entries())
      {
        if (entry.section != section)
          {
            if (!section.empty())
              out << "end\n\n";
            section = entry.section;
            out << "subsection " << section << '\n';
          }
        out << "  # " << entry.documentation << '\n'
            << "  # range: " << entry.pattern << "; default: "
            << (entry.default_value.empty() ? "(empty)" : entry.default_value) << '\n'
            << "  set " << entry.name << " = " << prm_->get({section}, entry.name) << "\n\n";
      }
    if (!section.empty())
      out << "end\n";
  }

  std::string Scene::used_prm() const
  {
    std::ostringstream out;
    out << "# swellcheck scene '" << name_ << "' (" << source_ << ")\n"
        << "# Every parameter of the run; this file is itself a scene:\n"
        << "#   swellcheck dem used.prm --out DIR\n";
    print(out, ParameterFormat::prm);
    return out.str();
  }
} // namespace swellcheck::reports

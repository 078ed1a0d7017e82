// The scene schema: every key of a scene, declared once, with its default
// (the modules' parameter structs), range and one line of documentation.
#include "pipeline/scene_schema.h"

#include "pipeline/scene.h"

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <charconv>
#include <limits>

namespace swellcheck::pipeline
{
  namespace
  {
    namespace Patterns = dealii::Patterns;

    constexpr int int_max = std::numeric_limits<int>::max();

    // The shortest text that reads back as the same double, exponent
    // without leading zeros: 2e-6, 19.6, 1e12.
    std::string text(const double value)
    {
      char       buffer[64];
      const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
      std::string out(buffer, end);
      const auto  e = out.find('e');
      if (e != std::string::npos)
        {
          std::size_t digits = e + 1;
          if (out[digits] == '+')
            out.erase(digits, 1);
          else if (out[digits] == '-')
            ++digits;
          while (digits + 1 < out.size() && out[digits] == '0')
            out.erase(digits, 1);
        }
      return out;
    }
    std::string text(const bool value) { return value ? "true" : "false"; }
    std::string text(const int value) { return std::to_string(value); }
    std::string text(const unsigned int value) { return std::to_string(value); }
    std::string text(const std::uint64_t value) { return std::to_string(value); }
  } // namespace

  void declare_scene_schema(const DeclareEntry &entry)
  {
    // The defaults are those of the modules' parameter structs: one table.
    const dem::Parameters       dem;
    const continuum::Parameters continuum;
    const compare::Parameters   compare;
    const OutputParameters      output;
    // --- Sample: the bonded polydisperse disk sample (paper: 1133 disks,
    // D uniform in [D_min, 1.2 D_min], mu = 0.1).
    entry("Sample", "particles", text(dem.sample.particles), Patterns::Integer(smallest_sample, largest_sample),
          "Number of disks in the circular sample; at least 200: a smaller one leaves no room for "
          "Compare's annuli and the elastic test (radius about 7 D_min), and its compaction may not "
          "settle (100 disks do not).");
    entry("Sample", "minimum diameter", text(dem.sample.minimum_diameter), Patterns::Double(1e-6, 1e6),
          "Smallest disk diameter D_min (the length unit).");
    entry("Sample", "diameter ratio", text(dem.sample.diameter_ratio), Patterns::Double(1.0, 10.0),
          "D_max / D_min; diameters are uniform in [D_min, D_max].");
    entry("Sample", "compaction friction", text(dem.sample.compaction_friction), Patterns::Double(0.0, 10.0),
          "Friction coefficient while the non-cohesive assembly is compacted.");
    entry("Sample", "density", text(dem.sample.density), Patterns::Double(1e-12, 1e12),
          "Mass per unit area of the disks.");
    entry("Sample", "seed", text(dem.sample.seed), Patterns::Integer(0, int_max),
          "Seed of the random numbers that place the disks.");
    entry("Sample", "equilibrium tolerance", text(dem.sample.equilibrium_tolerance), Patterns::Double(1e-8, 1.0),
          "Static equilibrium: largest unbalanced force over mean contact force below this; at least "
          "1e-8 (a verify at 1e-8 took 8 s here; 1e-14 is below round-off, which the "
          "relaxation met at 1.9e-11 after 400000 steps).");
    entry("Sample", "placement", dem::to_string(dem.sample.placement), Patterns::Selection("random|front"),
          "How the disks are placed before the compaction: random, at random without overlap in a "
          "loose disk that then falls together (the paper's procedure); front, a dense touching "
          "packing grown by an advancing front, from which the same compaction reaches the same "
          "statistics, not faster (README, \"Speed\").");
    entry("Sample", "directory", "", Patterns::Anything(),
          "A prepared sample directory; empty: the embedded default sample if it "
          "matches the Sample section, else one prepared on the fly.");

    // --- Contact: the bond law, its yield surface and the frictional law.
    entry("Contact", "normal stiffness", text(dem.contact.normal_stiffness), Patterns::Double(1e-12, 1e12),
          "E_n: bond normal stiffness, f_n = E_n d_n (force per length).");
    entry("Contact", "tangential stiffness", text(dem.contact.tangential_stiffness), Patterns::Double(0.0, 1e12),
          "E_t: bond and friction tangential stiffness, f_t = E_t d_t.");
    entry("Contact", "rotational stiffness", text(dem.contact.rotational_stiffness), Patterns::Double(0.0, 1e12),
          "E_gamma: bond rotational stiffness, M = E_gamma gamma.");
    entry("Contact", "normal yield force", text(dem.contact.normal_yield_force), Patterns::Double(1e-300, 1e12),
          "f_n^y: a bond holds tensile normal forces down to -f_n^y.");
    entry("Contact", "tangential yield force", text(dem.contact.tangential_yield_force), Patterns::Double(1e-300, 1e12),
          "f_t^y: tangential yield force in zeta = -f_n/f_n^y + (f_t/f_t^y)^2 + (M/M^y)^2 - 1 "
          "(compression positive; dem/yield_surface.h).");
    entry("Contact", "yield moment", text(dem.contact.yield_moment), Patterns::Double(1e-300, 1e12),
          "M^y: yield moment in the yield function zeta.");
    entry("Contact", "damping ratio", text(dem.contact.damping_ratio), Patterns::Double(0.0, 0.99),
          "Viscous contact damping as a fraction of the critical damping.");
    entry("Contact", "friction", text(dem.contact.friction), Patterns::Double(0.0, 10.0),
          "mu: Coulomb friction of broken bonds and unbonded contacts.");

    // --- Loading: the swelling kinetics.
    entry("Loading", "swelling rate", text(dem.loading.swelling_rate), Patterns::Double(-1.0, 1.0),
          "alpha: > 0 swelling, < 0 shrinkage; s_i = dD_i/dt / D_i = alpha r_i / R0.");
    entry("Loading", "swelling field", dem::to_string(dem.loading.field),
          Patterns::Selection("gradient|uniform|single-particle"),
          "gradient: s_i = alpha r_i/R0; uniform: s_i = alpha (a homothety); "
          "single-particle: one particle swells at alpha.");
    entry("Loading", "particle", text(dem.loading.particle), Patterns::Integer(-1, int_max),
          "single-particle field: the particle id; -1 the particle nearest the centre.");
    entry("Loading", "mass follows diameter", text(dem.loading.mass_follows_diameter), Patterns::Bool(),
          "Whether a disk's mass and inertia follow its diameter as it swells. Off by default: "
          "no scene needs it, no check of the paper scenes moves by 0.005 of its tolerance "
          "(`swellcheck study adequacy`).");

    // --- Integration: the DEM time stepping.
    entry("Integration", "method", dem::to_string(dem.integration.method), Patterns::Selection("dynamic|quasi-static"),
          "dynamic: explicit DEM (velocity-Verlet, damping); quasi-static: the bonded network's static "
          "equilibrium solved directly at each load, bonds broken one event at a time (no inertia, "
          "no damping; broken bonds and new contacts repel without friction).");
    entry("Integration", "load step", text(dem.integration.load_step), Patterns::Double(1e-12, 1e12),
          "Quasi-static: largest time (load) increment between two equilibria; a break is located "
          "exactly inside it, so it sets the series' resolution, not the breaks'.");
    entry("Integration", "equilibrium tolerance", text(dem.integration.equilibrium_tolerance),
          Patterns::Double(1e-15, 0.1),
          "Quasi-static: largest unbalanced force (and torque / radius) on a disk at equilibrium, as a "
          "fraction of Contact/normal yield force.");
    entry("Integration", "time step fraction", text(dem.integration.time_step_fraction), Patterns::Double(1e-9, 100.0),
          "Time step as a fraction of the critical one (above 1 is refused unless allowed). "
          "0.5: its error on E and R(t) is below 1e-4, `swellcheck study work-precision`.");
    entry("Integration", "allow unstable time step", text(dem.integration.allow_unstable_time_step), Patterns::Bool(),
          "Run a step above the stability limit anyway (for stability studies).");
    entry("Integration", "end time", text(dem.integration.end_time), Patterns::Double(0.0, 1e12),
          "Latest time of the DEM run.");
    entry("Integration", "end condition", dem::to_string(dem.integration.end_condition),
          Patterns::Selection("end time|first break|crack through"),
          "Stop at the end time, at the first broken bond, or once a crack runs through.");
    entry("Integration", "crack through centre radius", text(dem.integration.crack_through_centre_radius), Patterns::Double(0.0, 1.0),
          "A crack runs through once it joins a break within this r/R of the centre to the "
          "outer ring of disks.");
    entry("Integration", "neighbour skin", text(dem.integration.neighbour_skin), Patterns::Double(1e-6, 100.0),
          "Verlet skin of the neighbour search, in D_min.");
    entry("Integration", "series interval", text(dem.integration.series_interval), Patterns::Integer(1, int_max),
          "Time steps between two rows of dem/series.csv.");

    // --- Continuum: the elastic disk with metric change.
    entry("Continuum", "E", text(continuum.youngs_modulus), Patterns::Double(1e-300, 1e300),
          "Effective 2D Young's modulus (1 unless given or fitted).");
    entry("Continuum", "Poisson ratio", text(continuum.poisson_ratio), Patterns::Double(-0.999, 0.999),
          "Effective Poisson ratio nu: in (-1, 1) in plane stress (the 2D moduli of a disk network), "
          "in (-1, 0.5) in plane strain.");
    entry("Continuum", "use sample moduli", "true", Patterns::Bool(),
          "With a DEM run in the directory: E, nu and R0 of the sample (its elastic test) "
          "replace Continuum/E, Poisson ratio and R0.");
    entry("Continuum", "R0", text(continuum.initial_radius), Patterns::Double(1e-12, 1e12),
          "Initial radius of the disk, used when no sample gives one.");
    entry("Continuum", "end time", text(continuum.end_time), Patterns::Double(1e-12, 1e12),
          "Latest time of the continuum solution.");
    entry("Continuum", "output times", text(continuum.output_times), Patterns::Integer(1, 500),
          "Number of evenly spaced times in (0, end time] at which profiles are written.");
    entry("Continuum", "plane", continuum::to_string(continuum.plane),
          Patterns::Selection("plane stress|plane strain"),
          "Two-dimensional idealisation of the disk.");
    entry("Continuum", "element degree", text(continuum.element_degree), Patterns::Integer(1, 6),
          "Polynomial degree of the radial finite elements.");
    entry("Continuum", "refinements", text(continuum.refinements), Patterns::Integer(0, 14),
          "Global refinements of the radial mesh.");
    entry("Continuum", "time integrator", continuum::to_string(continuum.integrator),
          Patterns::Selection("arkode explicit|arkode implicit|ida"),
          "SUNDIALS integrator of the finite-element solve.");
    entry("Continuum", "relative tolerance", text(continuum.relative_tolerance), Patterns::Double(1e-15, 1.0),
          "Relative tolerance of the time integration.");
    entry("Continuum", "absolute tolerance", text(continuum.absolute_tolerance), Patterns::Double(1e-300, 1.0),
          "Absolute tolerance of the time integration (in units of E and R0).");
    entry("Continuum", "integrator order", text(continuum.integrator_order), Patterns::Integer(0, 8),
          "Order of the ARKode Butcher table; 0: deal.II's default (5). Not used by IDA.");
    entry("Continuum", "fixed step size", text(continuum.fixed_step_size), Patterns::Double(0.0, 1e12),
          "Above 0: fixed ARKode steps of this size, without error control. Not with IDA.");
    entry("Continuum", "minimum step size", text(continuum.minimum_step_size), Patterns::Double(0.0, 1e12),
          "ARKode refuses steps below this (0: no limit): a collapsing step stops the run. Not with IDA.");
    entry("Continuum", "max steps", text(continuum.max_steps), Patterns::Integer(1, int_max),
          "ARKode steps allowed per output interval.");
    entry("Continuum", "blowup radius ratio", text(continuum.blowup_radius_ratio), Patterns::Double(1.001, 1e12),
          "Swelling: the integration stops with an error once R exceeds this times R0.");
    entry("Continuum", "collocation points", text(continuum.collocation_points), Patterns::Integer(4, 40),
          "Chebyshev intervals of the rate-exact reference solution. Its explicit integration "
          "is stiff in them: 30 take 1.5 s, 40 6 s, 60 80 s.");
    entry("Continuum", "profile points", text(continuum.profile_points), Patterns::Integer(2, 10000),
          "Samples of r/R in [0, 1] per profile in continuum/profiles.csv.");
    entry("Continuum", "cost study", text(continuum.cost_study), Patterns::Bool(),
          "Also run the sweep of integrator settings whose cost and error are recorded.");

    // --- Compare: coarse graining, fits and checks.
    entry("Compare", "annulus width", text(compare.annulus_width), Patterns::Double(0.5, 1e6),
          "Width of the concentric annuli of the coarse-grained stress, in D_min; at least 0.5: "
          "a narrower annulus holds no disk in most of its sectors, and compare's cost grows with "
          "the number of annuli (1e-3 ran over 5 minutes).");
    entry("Compare", "inner radius", text(compare.inner_radius), Patterns::Double(1.0, 1e6),
          "The innermost region is a disk of this radius, in D_min; at least 1 (a disk of no "
          "radius holds no contact).");
    entry("Compare", "fit times", text(compare.fit_times), Patterns::Integer(1, 1000),
          "Number of snapshots before failure used by the fits of E.");
    entry("Compare", "independent test strain", text(compare.independent_test_strain), Patterns::Double(1e-12, 1e-1),
          "Strain imposed by the separate elastic test that measures E and nu.");
    entry("Compare", "elastic only", text(compare.elastic_only), Patterns::Bool(),
          "The scene breaks no bond by design: its crack and strength checks are listed as not "
          "applicable. Off: a gradient run that ends before its first break fails them as not "
          "reached.");

    // --- Output.
    entry("Output", "snapshot times", "",
          Patterns::List(Patterns::Double(0.0), 0, 100000, ","),
          "DEM snapshot times (comma separated), in addition to the snapshot interval.");
    entry("Output", "snapshot interval", "100", Patterns::Double(0.0, 1e12),
          "A DEM snapshot every this much time from t = 0 up to the end time; 0: none.");
    entry("Output", "write vtu", text(output.write_vtu), Patterns::Bool(),
          "Write VTU + PVD snapshots for ParaView beside the CSV ones.");
  }

  void declare_parameters(dealii::ParameterHandler &prm)
  {
    declare_scene_schema([&prm](const std::string &section, const std::string &name,
                                const std::string &default_value,
                                const Patterns::PatternBase &pattern,
                                const std::string &documentation) {
      prm.enter_subsection(section);
      prm.declare_entry(name, default_value, pattern, documentation);
      prm.leave_subsection();
    });
  }

  std::vector<ParameterEntry> Scene::declared_entries()
  {
    std::vector<ParameterEntry> entries;
    declare_scene_schema([&entries](const std::string &section, const std::string &name,
                                    const std::string &default_value,
                                    const Patterns::PatternBase &pattern,
                                    const std::string &documentation) {
      entries.push_back({section, name, default_value, pattern.description(), documentation});
    });
    return entries;
  }
} // namespace swellcheck::pipeline

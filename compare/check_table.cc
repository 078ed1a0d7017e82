#include "compare/check_table.h"

#include <cstdlib>
#include <tuple>

#include <stdexcept>

namespace swellcheck::compare
{
  namespace
  {
    using K = ToleranceKind;

    const std::vector<CheckSpec> table = {
      {"compare.analysis", "", K::absolute, "1 (the comparison completed)", "0",
       "1 when every step of the comparison ran. Fails, with the reason, when the sample's own moduli are no material (sample.elastic_test_admissible) or the run leaves nothing to compare (no snapshot between t = 0 "
       "and the first break, a continuum model that cannot be evaluated at the run's times): a "
       "run far from the model still gets a verdict.",
       "gradient"},
      {"sample.elastic_test_admissible", "", K::absolute, "1 (admissible)", "0",
       "The sample's independent elastic test gives an elastic material the continuum admits: "
       "E > 0, and -1 < nu < 1 in plane stress (the 2D, areal moduli of a disk network; a soft "
       "tangential spring gives nu near 0.6), -1 < nu < 1/2 in plane strain. Otherwise the "
       "discrete model has no continuum to be compared with: a failed check of the model, not bad "
       "input.",
       "gradient"},
      {"sample.reference_force_free", "", K::at_most, "0", "1e-9",
       "Largest bond tension at t = 0 (dem/series.csv's first row) over f_n^y: the paper's sample "
       "starts with the normal force exactly zero at all contacts, its reference state the "
       "prepared one reset; round-off leaves about 1e-13 of f_n^y, and 1e-9 is a millionth of a "
       "break. A reference state that carries forces (disks moved after bonding, bonds made with "
       "a prestress) adds a residual stress field no continuum here has, and breaks bonds early "
       "or late by chance. The elastic tension, not the snapshot's forces: those hold the "
       "damping of the swelling that starts at t = 0 (YADE's hook applies it at once: 1.6e-3 of "
       "f_n^y on small-swelling). Fails as not measured without a row at t = 0.",
       "gradient"},
      {"radius.max_relative_error", "", K::at_most, "0",
       "10% of the predicted radial strain R_pred/R0 - 1 at the last snapshot before the first break",
       "Max over the snapshots before the first break of |R/R(0) - 1/(1 - 2 alpha t/3)| / prediction. "
       "The continuum predicts R(t)/R0 without any parameter, and to first order in alpha t "
       "independently of E and nu (the integral of tr(sigma) over a traction-free body vanishes). "
       "The DEM radius (the edge ring) moves by the radial strain alone; 10% of it allows for the "
       "discreteness of the edge and the dynamic lag.",
       "gradient"},
      {"profile.sigma_rt_z_rms", "", K::at_most, "0", "2",
       "rms over annuli and fit snapshots of sigma_rt / its standard error: sigma_rt vanishes by "
       "symmetry, so 1 is expected for pure noise; 2 allows for standard errors estimated from 8 "
       "sectors.",
       "gradient"},
      {"fit.E_rate_exact_vs_independent", "", K::absolute, "0",
       "the fit's 95% half-width over E_independent, plus 0.05",
       "(E fitted against rate-exact - E_independent) / E_independent: the closed form that "
       "describes the sample gives an E that agrees with the sample's own modulus within the "
       "fit's 95% interval, plus 5% for what a homogeneous isotropic continuum cannot capture of "
       "a 1000-disk packing (the independent test's region choice moves it by 0.3%).",
       "gradient"},
      {"profile.sigma_tt_zero_crossing_r_over_R", "", K::absolute, "0.5", "0.1",
       "r/R where a line through sigma_tt/t (the fit snapshots' annuli) changes sign: the "
       "continuum's linear profile crosses at exactly 1/2 (the paper's R/2); 0.1 allows for the "
       "scatter of the annuli (about 10% of the profile's range in the DEM).",
       "gradient"},
      {"sigma_max.linearity_r_squared", "", K::at_least, "1", "0.05",
       "R^2 of a line through sigma_max(t) (each snapshot's own fit of E) before the first break: "
       "the elastic response is linear to O(alpha t) ~ 1e-3, and each snapshot's E scatters by "
       "its sector spread (a few per cent): R^2 >= 0.95. Needs three snapshots before the break.",
       "gradient"},
      {"sigma_max.slope_ratio", "", K::absolute, "1",
       "three standard errors of the fitted slope (relative) + the fit of E's relative 95% "
       "half-width + 0.05",
       "Slope of sigma_max(t) / (E_independent x the rate-exact slope at E = 1). Two "
       "uncertainties: the scatter of the snapshots' E in time (three standard errors of the "
       "slope), and the sample's frozen disorder, which moves every snapshot's E alike and which "
       "the time scatter cannot see (the fit of E's sector-ensemble half-width); plus the 5% "
       "allowed the continuum, as in the fit of E.",
       "gradient"},
      {"crack.initiation_r_over_R", "swelling", K::at_most, "0.3", "0",
       "r/R of the first broken bond. Swelling: the continuum's tension peaks at the centre, and "
       "the first bond breaks where the stress is at least 70% of that peak (r/R <= 0.3). Fails as "
       "not reached if no bond broke (unless Compare/elastic only).",
       "gradient"},
      {"crack.initiation_r_over_R", "shrinkage", K::at_least, "0.7", "0",
       "r/R of the first broken bond. Shrinkage: the continuum's tension peaks at the edge, and "
       "the first bond breaks where the stress is at least 40% of that peak (r/R >= 0.7). Fails as "
       "not reached if no bond broke (unless Compare/elastic only).",
       "gradient"},
      {"crack.propagation_r_over_R", "", K::at_least, "0.2", "0",
       "How far the main crack runs from its first break by the end of the run, in r/R: outward "
       "on swelling, inward on shrinkage, by a fifth of the radius at least. A crack is a cluster "
       "of adjacent broken bonds (sharing a particle, or bonded to each other's particles at t = "
       "0); the main crack is the one that ran farthest among those started in the initiation "
       "zone or within Compare/inner radius of the first break; other clusters do not count. "
       "Fails as not reached "
       "if no bond broke (unless Compare/elastic only).",
       "gradient"},
      {"uniform.max_force_over_startup_impulse", "", K::at_most, "0", "3",
       "Largest |f_n| over rho c |alpha| R0 D_max: a homothety loads no contact beyond the dynamic "
       "lag of its start (the edge reaches the speed |alpha| R0 from rest, which sends a stress "
       "rho c v through the sample, on a contact of width D_max); 3 of that impulse at most.",
       "uniform"},
      {"uniform.max_force_over_yield", "", K::at_most, "0", "0.1",
       "Largest |f_n| over f_n^y: a homothety stays far from failure, where a gradient goes.",
       "uniform"},
      {"single_particle.radial_bonds_with_expected_sign", "", K::at_least, "1", "0",
       "The fraction of the swelling (shrinking) particle's bonds that are compressive (tensile): "
       "all of them (the paper's Fig. 2).",
       "single-particle"},
      {"single_particle.ring_mean_force_over_radial", "", K::at_least, "0", "0",
       "-sign(alpha) <f_n ring> / <|f_n| radial>: the orthoradial bonds around the particle "
       "(within 2 D) are tensile (compressive) on average (the paper's Fig. 2).",
       "single-particle"},
      {"unloaded.broken_bonds", "", K::at_most, "0", "0",
       "Broken bonds by the end of a run at alpha = 0: nothing loads the sample, and the continuum "
       "says every stress stays zero, so no bond breaks.",
       "unloaded"},
      {"unloaded.max_radius_strain", "", K::at_most, "0", "1e-9",
       "Max over the snapshots of |R/R(0) - 1| at alpha = 0: the continuum's R(t) = R0, and a "
       "sample at rest moves its edge by round-off only (1e-16 a step, some 1e5 steps: 1e-11 at "
       "most; 0 measured on the paper's sample to t = 2000); 1e-9 is a millionth of the paper "
       "scenes' radial strain.",
       "unloaded"},
      {"unloaded.max_force_change_over_yield", "", K::at_most, "0", "1e-9",
       "Max over the snapshots and contacts of |f_n(t) - f_n(0)| / f_n^y at alpha = 0: a sample at "
       "rest keeps its contact forces (the prepared sample's, zero for its bonds) up to round-off "
       "(2.3e-13 of f_n^y measured on the paper's sample to t = 2000); 1e-9 is 4000 times that "
       "and a millionth of a break.",
       "unloaded"},
    };
  } // namespace

  std::string CheckSpec::note() const
  {
    return reasoning + " [reference " + reference + "; " + to_string(kind) + ", tolerance " +
           tolerance + "]";
  }

  const std::vector<CheckSpec> &check_table()
  {
    return table;
  }

  const CheckSpec &check_spec(const std::string &name, const std::string &variant)
  {
    for (const auto &spec : table)
      if (spec.name == name && spec.variant == variant)
        return spec;
    throw std::logic_error("no check '" + name + "'" + (variant.empty() ? "" : " (" + variant + ")") +
                           " in compare/check_table.cc");
  }

  Check make_table_check(const std::string &name, const double value, const double reference,
                         const double tolerance, const std::string &variant)
  {
    const CheckSpec &spec = check_spec(name, variant);
    // Where the table states a number, the check applies that number: the
    // note never states another band than the one applied.
    for (const auto &[text, applied, what] :
         {std::tuple<const std::string &, double, const char *>{spec.reference, reference, "reference"},
          {spec.tolerance, tolerance, "tolerance"}})
      {
        char        *end    = nullptr;
        const double stated = std::strtod(text.c_str(), &end);
        if (!text.empty() && end == text.c_str() + text.size() && stated != applied)
          throw std::logic_error("check '" + name + "': the table states the " + what + " " + text +
                                 ", the code applies " + std::to_string(applied));
      }
    return make_check(name, value, reference, tolerance, spec.kind, spec.note());
  }

  double table_number(const std::string &name, const std::string &variant)
  {
    return std::stod(check_spec(name, variant).reference);
  }

  Check failed_table_check(const std::string &name, const std::string &reason, const std::string &variant)
  {
    const CheckSpec &spec  = check_spec(name, variant);
    Check            check = failed_check(name, spec.note(), reason);
    check.kind             = spec.kind;
    return check;
  }

  Check not_applicable_table_check(const std::string &name, const std::string &reason,
                                   const std::string &variant)
  {
    const CheckSpec &spec  = check_spec(name, variant);
    Check            check = not_applicable_check(name, spec.note(), reason);
    check.kind             = spec.kind;
    return check;
  }

  std::vector<Check> checks_not_applicable_to(const std::string &field, const std::string &reason)
  {
    std::vector<Check> out;
    std::string        last;
    for (const auto &spec : table)
      if (spec.scenes != field && spec.name != last)
        {
          out.push_back(not_applicable_table_check(spec.name, reason, spec.variant));
          last = spec.name;
        }
    return out;
  }
} // namespace swellcheck::compare

#include "compare/scene_analysis.h"

#include "compare/paper_numbers.h"
#include "compare/sample_radius.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace swellcheck::compare
{
  namespace
  {
    constexpr unsigned int sectors = 8;

    std::string number(const double value)
    {
      std::ostringstream out;
      out << value;
      return out.str();
    }

    // Profile points of one snapshot for a fit against `model` (E = 1). The
    // outermost annulus is left out: the cut edge is packed more loosely
    // than the bulk, a boundary layer no continuum model describes.
    void add_points(const ProfileSnapshot &profile, const UnitStressModel &model,
                    std::vector<ProfilePoint> &points)
    {
      for (std::size_t a = 0; a + 1 < profile.annuli.size(); ++a)
        {
          const auto      &annulus = profile.annuli[a];
          const double     x       = annulus.r_mean / profile.radius;
          const UnitStress g       = model(profile.time, x);
          for (unsigned int s = 0; s < annulus.sector_polar.size(); ++s)
            {
              ProfilePoint p;
              p.time     = profile.time;
              p.r_over_R = x;
              p.sector   = s;
              p.sigma_rr = annulus.sector_polar[s].xx;
              p.sigma_tt = annulus.sector_polar[s].yy;
              p.model_rr = g.sigma_rr;
              p.model_tt = g.sigma_tt;
              points.push_back(p);
            }
        }
    }

    void validate(const SceneInput &in)
    {
      if (in.swelling_rate == 0.0)
        throw std::invalid_argument("compare: the swelling rate is zero: nothing to compare");
      if (in.snapshots.size() < 2)
        throw std::invalid_argument("compare: at least two DEM snapshots are needed (t = 0 and later)");
      if (in.snapshots.front().time != 0.0)
        throw std::invalid_argument("compare: the first DEM snapshot must be at t = 0 (the "
                                    "reference of R(t)); it is at t = " +
                                    number(in.snapshots.front().time));
      if (!in.rate_exact || !in.paper || !in.radius_ratio_prediction)
        throw std::invalid_argument("compare: the continuum models are missing");
    }
  } // namespace

  /// The comparison of one scene, step by step: run() reads as the
  /// algorithm, and each step fills its part of the SceneAnalysis.
  class SceneComparison
  {
  public:
    explicit SceneComparison(const SceneInput &input)
      : in(input)
    {
      validate(in);
      out.swelling    = in.swelling_rate > 0.0;
      out.independent = in.independent;
    }

    SceneAnalysis run()
    {
      measure_profiles_and_radius();
      select_snapshots_before_failure();
      fit_modulus_against_closed_forms();
      locate_sigma_tt_zero_crossing();
      follow_growth_of_tension();
      analyse_failure();
      check_radius();
      check_symmetry();
      check_modulus();
      check_sigma_tt_zero_crossing();
      check_growth_of_tension();
      check_crack_and_strength();
      state_findings();
      return std::move(out);
    }

  private:
    const SceneInput        &in;
    SceneAnalysis            out;
    double                   first_break = std::numeric_limits<double>::infinity();
    std::vector<std::size_t> before; ///< profiles after t = 0 and before the first break

    /// The radius and the stress profiles of every snapshot.
    void measure_profiles_and_radius()
    {
      const auto  &disks0  = in.snapshots.front().disks;
      const Point  centre0 = area_centroid(disks0);
      const double R_J0    = second_moment_radius(disks0, centre0);
      const double R_0     = in.snapshots.front().radius;
      if (!(R_0 > 0.0))
        throw std::invalid_argument("compare: the DEM's radius R at t = 0 is not positive (" +
                                    number(R_0) + ")");
      for (const auto &snapshot : in.snapshots)
        {
          const Point  centre = area_centroid(snapshot.disks);
          if (snapshot.disks.size() != disks0.size())
            throw std::invalid_argument("compare: the snapshots do not hold the same disks");
          // The edge ring's R(t)/R(0), as the DEM measured it.
          const double ratio  = snapshot.radius / R_0;
          ProfileSnapshot profile;
          profile.time   = snapshot.time;
          profile.radius = in.initial_radius * ratio;
          if (snapshot.time > 0.0)
            {
              AnnulusGrid grid;
              grid.centre       = centre;
              grid.inner_radius = in.parameters.inner_radius;
              grid.width        = in.parameters.annulus_width;
              grid.outer_radius = profile.radius;
              profile.annuli    = annulus_stress_profile(snapshot.contacts, grid, sectors);
            }
          out.profiles.push_back(std::move(profile));
          out.radius.push_back({snapshot.time, ratio,
                                second_moment_radius(snapshot.disks, centre) / R_J0,
                                in.radius_ratio_prediction(snapshot.time)});
        }
    }

    /// The first break, the snapshots before it, and the last of them for the fits.
    void select_snapshots_before_failure()
    {
      first_break = first_break_time(in.breaks);
      out.failed = !in.breaks.empty();
      for (std::size_t k = 0; k < out.profiles.size(); ++k)
        if (out.profiles[k].time > 0.0 && out.profiles[k].time < first_break)
          before.push_back(k);
      if (before.empty())
        throw std::invalid_argument("compare: no DEM snapshot between t = 0 and the first break "
                                    "at t = " + number(first_break) +
                                    " (lower Output/snapshot interval)");
      const std::size_t n_fit = std::min<std::size_t>(in.parameters.fit_times, before.size());
      out.fit_snapshots.assign(before.end() - n_fit, before.end());
    }

    /// The fits of E against both closed forms.
    void fit_modulus_against_closed_forms()
    {
      std::vector<ProfilePoint> rate_points, paper_points;
      for (const std::size_t k : out.fit_snapshots)
        {
          add_points(out.profiles[k], in.rate_exact, rate_points);
          add_points(out.profiles[k], in.paper, paper_points);
        }
      out.fit_rate_exact = fit_modulus(rate_points, sectors);
      out.fit_paper      = fit_modulus(paper_points, sectors);
    }

    /// Where sigma_tt changes sign: sigma_tt / t against r/R, one line through
    /// the fit snapshots' annuli (the outermost left out, as in the fits).
    void locate_sigma_tt_zero_crossing()
    {
      std::vector<double> x, y;
      for (const std::size_t k : out.fit_snapshots)
        {
          const auto &p = out.profiles[k];
          for (std::size_t a = 0; a + 1 < p.annuli.size(); ++a)
            {
              x.push_back(p.annuli[a].r_mean / p.radius);
              y.push_back(p.annuli[a].polar.yy / p.time);
            }
        }
      const LinearFit line       = fit_line(x, y);
      out.sigma_tt_zero_crossing = -line.intercept / line.slope;
    }

    /// The largest tension against time.
    void follow_growth_of_tension()
    {
      // times the rate-exact maximum at E = 1 (at the centre on swelling, at
      // the edge on shrinkage), and the tension read directly where the
      // continuum puts it.
      for (const std::size_t k : before)
        {
          const auto &p = out.profiles[k];
          std::vector<ProfilePoint> points;
          add_points(p, in.rate_exact, points);
          const double      E_t     = fit_modulus(points, sectors).E;
          const UnitStress  peak    = in.rate_exact(p.time, out.swelling ? 0.0 : 1.0);
          const double      unit    = out.swelling ? -peak.sigma_rr : -peak.sigma_tt;
          const std::size_t a       = out.swelling ? 0 : p.annuli.size() - 2;
          const double      direct  = out.swelling ? -p.annuli[a].polar.xx : -p.annuli[a].polar.yy;
          out.stress_growth.push_back({p.time, E_t * unit, E_t, direct, unit});
        }
    }

    /// Where the first bond broke, the crack front, the control volume and the strength.
    void analyse_failure()
    {
      const auto &last_before = in.snapshots[before.back()];
      if (out.failed)
        {
          out.crack       = crack_initiation(in.breaks);
          out.crack_front = crack_front(in.breaks, out.swelling);
          double d_max    = 0.0;
          for (const auto &d : last_before.disks)
            d_max = std::max(d_max, d.diameter);
          out.control_volume = contact_statistics(last_before.contacts, area_centroid(last_before.disks),
                                                  0.0, out.profiles[before.back()].radius - d_max);
          const UnitStress at_max = out.swelling ? in.rate_exact(first_break, 0.0)
                                                 : in.rate_exact(first_break, 1.0);
          const double sigma_y = out.fit_rate_exact.E *
                                 (out.swelling ? -at_max.sigma_rr : -at_max.sigma_tt);
          out.strength = tensile_strength(sigma_y, out.control_volume, in.normal_yield_force,
                                          in.tensile_forces_at_failure);
        }
    }

    /// R(t) against its parameter-free prediction.
    void check_radius()
    {
      // R(t): the continuum predicts R(t)/R0 without any parameter, and to
      // first order in alpha t independently of E and nu (the integral of
      // tr(sigma) over a traction-free body vanishes). The DEM radius (edge
      // ring, compare/sample_radius.h) moves by the radial strain alone; 10% of the
      // predicted strain at the last snapshot before failure allows for the
      // discreteness of the edge and the dynamic lag.
      double largest = 0.0;
      for (const std::size_t k : before)
        largest = std::max(largest, std::abs(out.radius[k].measured_ratio - out.radius[k].predicted_ratio) /
                                      out.radius[k].predicted_ratio);
      const double strain           = out.radius[before.back()].predicted_ratio - 1.0;
      out.radius_max_relative_error = largest;
      out.radius_predicted_strain   = strain;
      out.checks.push_back(make_check("radius.max_relative_error", largest, 0.0, 0.1 * std::abs(strain),
                                  ToleranceKind::at_most,
                                  "max over snapshots before the first break of |R/R(0) - 1/(1 - "
                                  "2 alpha t/3)| / prediction; tolerance 10% of the predicted "
                                  "radial strain at the last of them"));
    }

    /// sigma_rt vanishes by symmetry.
    void check_symmetry()
    {
      // sigma_rt vanishes by symmetry: its mean over an annulus should be
      // zero within the sector spread. Value: rms over annuli and fit
      // snapshots of sigma_rt / its standard error; 1 expected for pure
      // noise, 2 allows for standard errors estimated from 8 sectors.
      double sum = 0.0;
      std::size_t n = 0;
      for (const std::size_t k : out.fit_snapshots)
        for (const auto &a : out.profiles[k].annuli)
          if (a.error_rt > 0.0)
            {
              const double z = 0.5 * (a.polar.xy + a.polar.yx) / a.error_rt;
              sum += z * z;
              ++n;
            }
      out.checks.push_back(make_check("profile.sigma_rt_z_rms", n ? std::sqrt(sum / n) : NAN, 0.0, 2.0,
                                  ToleranceKind::at_most,
                                  "rms of sigma_rt / standard error over annuli: zero within "
                                  "the statistical uncertainty (symmetry)"));
    }

    /// The fitted E against the independent elastic test.
    void check_modulus()
    {
      // The fitted E against the independent elastic test: the closed form
      // that describes the sample gives an E that agrees with the sample's
      // own modulus within the fit's 95% interval, plus 5% for what a
      // homogeneous isotropic continuum cannot capture of a 1000-disk
      // packing (the independent test's region choice moves it by 0.3%).
      const double E_ind = in.independent.youngs;
      const double half  = 0.5 * (out.fit_rate_exact.ci95_high - out.fit_rate_exact.ci95_low);
      out.checks.push_back(make_check("fit.E_rate_exact_vs_independent",
                                  (out.fit_rate_exact.E - E_ind) / E_ind, 0.0, half / E_ind + 0.05,
                                  ToleranceKind::absolute,
                                  "(E fitted against rate-exact - E_independent) / E_independent; "
                                  "tolerance: the fit's 95% half-width plus 5%"));
    }

    /// The zero crossing of sigma_tt at R/2.
    void check_sigma_tt_zero_crossing()
    {
      // Zero crossing of sigma_tt at R/2 (paper): the continuum's linear
      // profile crosses at exactly 1/2; 0.1 allows for the scatter of the
      // annuli (about 10% of the profile's range in the DEM).
      out.checks.push_back(make_check("profile.sigma_tt_zero_crossing_r_over_R",
                                  out.sigma_tt_zero_crossing, 0.5, 0.1, ToleranceKind::absolute,
                                  "r/R where a line through sigma_tt/t changes sign"));
    }

    /// sigma_max(t): linear up to failure, with the continuum's slope.
    void check_growth_of_tension()
    {
      std::vector<double> times, measured, model;
      for (const auto &g : out.stress_growth)
        {
          times.push_back(g.time);
          measured.push_back(g.measured);
          model.push_back(g.model_unit);
        }
      if (times.size() >= 3)
        {
          const LinearFit measured_line = fit_line(times, measured);
          const LinearFit model_line    = fit_line(times, model);
          out.stress_growth_line        = measured_line;
          // Linear in t up to failure: the elastic response is linear to
          // O(alpha t) ~ 1e-3, and each snapshot's E_t scatters by its sector
          // spread (a few per cent): R^2 >= 0.95.
          out.checks.push_back(make_check("sigma_max.linearity_r_squared", measured_line.r_squared, 1.0,
                                      0.05, ToleranceKind::at_least,
                                      "R^2 of a line through sigma_max(t) (snapshot fits) before "
                                      "the first break"));
          // Its slope against the continuum with the independent E. Two
          // uncertainties: the scatter of the snapshots' E_t in time (three
          // standard errors of the fitted slope), and the sample's frozen
          // disorder, which moves every E_t alike and which the time scatter
          // cannot see: the fit of E's sector-ensemble half-width, relative.
          // Plus the 5% allowed the continuum, as in the fit of E.
          const double slope_ratio = measured_line.slope / (in.independent.youngs * model_line.slope);
          const double frozen =
            0.5 * (out.fit_rate_exact.ci95_high - out.fit_rate_exact.ci95_low) / out.fit_rate_exact.E;
          out.checks.push_back(make_check(
            "sigma_max.slope_ratio", slope_ratio, 1.0,
            3.0 * measured_line.slope_standard_error / std::abs(measured_line.slope) * std::abs(slope_ratio) +
              frozen + 0.05,
            ToleranceKind::absolute,
            "slope of sigma_max(t) / (E_independent x the rate-exact slope at E = 1)"));
        }
    }

    /// Where cracks start and where they run; the paper's strength numbers.
    void check_crack_and_strength()
    {
      if (out.failed)
        {
          // Where cracks start: the continuum's tension peaks at the centre
          // on swelling and at the edge on shrinkage; the first bond breaks
          // where the stress is at least 70% (swelling, r/R <= 0.3) or 40%
          // (shrinkage, r/R >= 0.7) of that peak.
          if (out.swelling)
            out.checks.push_back(make_check("crack.initiation_r_over_R", out.crack.r_over_R, 0.3, 0.0,
                                        ToleranceKind::at_most, "swelling: cracks start at the centre"));
          else
            out.checks.push_back(make_check("crack.initiation_r_over_R", out.crack.r_over_R, 0.7, 0.0,
                                        ToleranceKind::at_least, "shrinkage: cracks start at the edge"));
          // They run outward (swelling) or inward (shrinkage): by a fifth of
          // the radius at least before the run ends.
          const double advance = out.swelling
                                   ? out.crack_front.back().r_over_R - out.crack.r_over_R
                                   : out.crack.r_over_R - out.crack_front.back().r_over_R;
          out.checks.push_back(make_check("crack.propagation_r_over_R", advance, 0.2, 0.0,
                                      ToleranceKind::at_least,
                                      out.swelling ? "the crack front moves outward"
                                                   : "the crack front moves inward"));
          // The paper's strength numbers, from one sample and a contact law
          // whose f_t^y, M^y, E_t and E_gamma it does not give: a factor 1.5
          // either way is the band within which we call them reproduced.
          out.checks.push_back(make_check("strength.ratio", out.strength.ratio, paper::strength_ratio, 0.5,
                                      ToleranceKind::relative,
                                      "sigma_th / sigma_y; paper about 4.3"));
          out.checks.push_back(make_check("strength.force_ratio", out.strength.force_ratio, paper::force_ratio, 0.5,
                                      ToleranceKind::relative,
                                      "strongest / mean tensile force at failure; paper about 5"));
        }
    }

    /// What the numbers say about the closed forms.
    void state_findings()
    {
      out.findings.push_back({"E_paper_over_E_independent",
                              out.fit_paper.E / in.independent.youngs,
                              "E fitted against the paper's Eq. 8 over the sample's own modulus: "
                              "about 1/2 if Eq. 8 doubles the stress of the rate equations"});
      out.findings.push_back({"E_rate_exact_over_E_independent",
                              out.fit_rate_exact.E / in.independent.youngs,
                              "E fitted against the solution of the rate equations over the "
                              "sample's own modulus: about 1 if that solution describes the DEM"});
      out.findings.push_back({"fit_relative_rms_residual", out.fit_rate_exact.relative_rms_residual,
                              "rms residual of the rate-exact fit over the rms model stress "
                              "(sector resolution: the force-chain disorder)"});
    }
  };

  SceneAnalysis analyse_scene(const SceneInput &input)
  {
    return SceneComparison(input).run();
  }
} // namespace swellcheck::compare

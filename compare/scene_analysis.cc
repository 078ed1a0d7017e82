#include "compare/scene_analysis.h"

#include "compare/check_table.h"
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
                                    reason_number(in.snapshots.front().time));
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
      check_reference_state();
      check_radius();
      check_symmetry();
      check_modulus();
      check_sigma_tt_zero_crossing();
      check_growth_of_tension();
      check_crack();
      state_findings();
      out.checks.insert(out.checks.begin(), make_table_check("compare.analysis", 1.0, 1.0, 0.0));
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
                                    reason_number(R_0) + ")");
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
              // Compare/inner radius and annulus width are in D_min.
              grid.inner_radius = in.parameters.inner_radius * in.minimum_diameter;
              grid.width        = in.parameters.annulus_width * in.minimum_diameter;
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
                                    "at t = " + reason_number(first_break) +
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
      // Fewer than three annuli: no line, a NaN crossing, and its check
      // fails with the value's reason (not the whole comparison).
      if (x.size() < 3)
        {
          out.sigma_tt_zero_crossing = std::numeric_limits<double>::quiet_NaN();
          return;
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
          double d_max = 0.0;
          for (const auto &d : last_before.disks)
            d_max = std::max(d_max, d.diameter);
          out.crack  = crack_initiation(in.breaks);
          out.cracks = analyse_cracks(in.breaks, bond_neighbours(in.snapshots.front().contacts),
                                      {out.swelling, initiation_zone_bound(), 2.0 * d_max,
                                       in.parameters.inner_radius * in.minimum_diameter});
          out.control_volume = contact_statistics(last_before.contacts, area_centroid(last_before.disks),
                                                  0.0, out.profiles[before.back()].radius - d_max);
          const UnitStress at_max = out.swelling ? in.rate_exact(first_break, 0.0)
                                                 : in.rate_exact(first_break, 1.0);
          const double sigma_y = out.fit_rate_exact.E *
                                 (out.swelling ? -at_max.sigma_rr : -at_max.sigma_tt);
          out.failure_zone = failure_zone(last_before.contacts, out.crack.position,
                                          in.parameters.inner_radius * in.minimum_diameter);
          out.strength     = tensile_strength(sigma_y, out.control_volume, in.normal_yield_force,
                                              out.failure_zone, in.tensile_forces_at_failure);
        }
    }

    // The checks: references, tolerance rules and their reasoning are in
    // compare/check_table.cc; here only the numbers.

    /// The reference state carries no force.
    void check_reference_state()
    {
      const double value = in.reference_max_tensile_force / in.normal_yield_force;
      out.checks.push_back(make_table_check("sample.reference_force_free", value, 0.0, 1e-9));
      if (!std::isfinite(value))
        out.checks.back().reason = "dem/series.csv has no row at t = 0";
    }

    /// R(t) against its parameter-free prediction.
    void check_radius()
    {
      double largest = 0.0;
      for (const std::size_t k : before)
        {
          const double error = std::abs(out.radius[k].measured_ratio - out.radius[k].predicted_ratio) /
                               out.radius[k].predicted_ratio;
          if (!(error <= largest)) // a NaN radius is kept, and fails the check
            largest = error;
        }
      const double strain           = out.radius[before.back()].predicted_ratio - 1.0;
      out.radius_max_relative_error = largest;
      out.radius_predicted_strain   = strain;
      out.checks.push_back(
        make_table_check("radius.max_relative_error", largest, 0.0, 0.1 * std::abs(strain)));
    }

    /// sigma_rt vanishes by symmetry.
    void check_symmetry()
    {
      double      sum = 0.0;
      std::size_t n   = 0;
      for (const std::size_t k : out.fit_snapshots)
        for (const auto &a : out.profiles[k].annuli)
          if (a.error_rt > 0.0)
            {
              const double z = 0.5 * (a.polar.xy + a.polar.yx) / a.error_rt;
              sum += z * z;
              ++n;
            }
      out.checks.push_back(
        make_table_check("profile.sigma_rt_z_rms", n ? std::sqrt(sum / n) : NAN, 0.0, 2.0));
    }

    /// The fitted E against the independent elastic test.
    void check_modulus()
    {
      const double E_ind = in.independent.youngs;
      const double half  = 0.5 * (out.fit_rate_exact.ci95_high - out.fit_rate_exact.ci95_low);
      out.checks.push_back(make_table_check("fit.E_rate_exact_vs_independent",
                                            (out.fit_rate_exact.E - E_ind) / E_ind, 0.0,
                                            half / E_ind + 0.05));
    }

    /// The zero crossing of sigma_tt at R/2.
    void check_sigma_tt_zero_crossing()
    {
      out.checks.push_back(make_table_check("profile.sigma_tt_zero_crossing_r_over_R",
                                            out.sigma_tt_zero_crossing, 0.5, 0.1));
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
      if (times.size() < 3)
        {
          // Listed, never left out.
          const std::string reason = "fewer than three snapshots before the first break (" +
                                     std::to_string(times.size()) + "): lower Output/snapshot interval";
          out.checks.push_back(failed_table_check("sigma_max.linearity_r_squared", reason));
          out.checks.push_back(failed_table_check("sigma_max.slope_ratio", reason));
          return;
        }
      const LinearFit measured_line = fit_line(times, measured);
      const LinearFit model_line    = fit_line(times, model);
      out.stress_growth_line        = measured_line;
      out.checks.push_back(
        make_table_check("sigma_max.linearity_r_squared", measured_line.r_squared, 1.0, 0.05));
      const double slope_ratio = measured_line.slope / (in.independent.youngs * model_line.slope);
      const double frozen =
        0.5 * (out.fit_rate_exact.ci95_high - out.fit_rate_exact.ci95_low) / std::abs(out.fit_rate_exact.E);
      out.checks.push_back(make_table_check(
        "sigma_max.slope_ratio", slope_ratio, 1.0,
        3.0 * measured_line.slope_standard_error / std::abs(measured_line.slope) * std::abs(slope_ratio) +
          frozen + 0.05));
    }

    /// Where cracks start and where they run.
    void check_crack()
    {
      const std::string variant = out.swelling ? "swelling" : "shrinkage";
      if (!out.failed)
        {
          // A run that breaks nothing cannot say where cracks start: the
          // checks are listed, failed ("not reached") unless the scene is
          // elastic by design.
          out.not_reached = not_reached_reason();
          for (const auto &[name, name_variant] :
               {std::pair<std::string, std::string>{"crack.initiation_r_over_R", variant},
                {"crack.propagation_r_over_R", ""}})
            out.checks.push_back(in.parameters.elastic_only
                                   ? not_applicable_table_check(name, out.not_reached, name_variant)
                                   : failed_table_check(name, out.not_reached, name_variant));
          return;
        }
      out.checks.push_back(make_table_check("crack.initiation_r_over_R", out.crack.r_over_R,
                                            initiation_zone_bound(), 0.0, variant));
      // The main crack's advance: breaks elsewhere are other cracks. With
      // no cluster started in the initiation or failure zone, no crack ran
      // from there.
      if (out.cracks.main == CrackAnalysis::none)
        out.checks.push_back(failed_table_check(
          "crack.propagation_r_over_R", "no cluster of broken bonds started in the initiation zone or within Compare/inner radius of the first break"));
      else
        out.checks.push_back(make_table_check("crack.propagation_r_over_R",
                                              out.cracks.clusters[out.cracks.main].advance, 0.2, 0.0));
    }

    /// Where the continuum's tension peaks, so where cracks should start:
    /// the initiation check's reference (r/R <= 0.3 on swelling, >= 0.7 on
    /// shrinkage, compare/check_table.cc).
    double initiation_zone_bound() const
    {
      return table_number("crack.initiation_r_over_R", out.swelling ? "swelling" : "shrinkage");
    }

    std::string not_reached_reason() const
    {
      if (in.parameters.elastic_only)
        return "the scene is elastic only (Compare/elastic only = true): no bond is meant to break";
      return "not reached: no bond broke by t = " + reason_number(in.run_end_time) +
             (std::isfinite(in.expected_first_break_time)
                ? ", the first break was expected near t = " + reason_number(in.expected_first_break_time) +
                    " (the largest bond tension extrapolated to f_n^y)"
                : std::string(", and no bond was in tension")) +
             "; raise Integration/end time";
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

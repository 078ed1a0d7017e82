#include "reports/stress_charts.h"

#include "rundir/errors.h"

#include "compare/failure_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace swellcheck::reports
{
  namespace
  {
    std::string number(const double value)
    {
      char text[32];
      std::snprintf(text, sizeof text, "%.9g", value);
      return text;
    }

    bool same_time(const double a, const double b)
    {
      return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
    }

    // The row of stress_growth.csv at a snapshot time (the compare stage
    // wrote both tables from the same snapshots).
    std::size_t growth_row_at(const rundir::CsvTable &stress_growth, const double t)
    {
      for (std::size_t row = 0; row < stress_growth.rows(); ++row)
        if (same_time(stress_growth.number(row, "t"), t))
          return row;
      throw rundir::InputError(stress_growth.file() + ": no row at the fit time t = " + number(t) +
                       " of compare/profiles.csv (the two tables come from one compare run)");
    }

    const char *const series_colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd",
                                          "#8c564b", "#e377c2", "#17becf", "#bcbd22"};
    const int         series_points[]  = {7, 5, 9, 11, 13, 15, 6, 4};

    const std::string time_axis = "set xlabel 't (dimensionless: D_{min} = 1, density 1, E_n = 1)'\n";
  } // namespace

  double largest_tension(const rundir::CsvTable &continuum_profiles, const std::string &model, const double t)
  {
    double largest = 0.0;
    for (std::size_t row = 0; row < continuum_profiles.rows(); ++row)
      if (continuum_profiles.text(row, "model") == model &&
          same_time(continuum_profiles.number(row, "t"), t))
        largest = std::max({largest, -continuum_profiles.number(row, "sigma_rr"),
                            -continuum_profiles.number(row, "sigma_tt")});
    return largest;
  }

  ProfileChart stress_profile_chart(const rundir::CsvTable &dem_profiles, const rundir::CsvTable &model_profiles,
                                    const rundir::CsvTable &stress_growth, const double independent_E)
  {
    dem_profiles.require_columns(
      {"t", "r_over_R", "sigma_rr", "sigma_tt", "error_rr", "error_tt", "used_in_fit"});
    model_profiles.require_columns({"model", "t", "r_over_R", "sigma_rr", "sigma_tt"});
    stress_growth.require_columns({"t", "sigma_max_model_unit_E"});

    // DEM annuli of the fit, one data file per time.
    std::map<double, std::string> dem_series;
    for (std::size_t row = 0; row < dem_profiles.rows(); ++row)
      {
        if (dem_profiles.number(row, "used_in_fit") == 0.0)
          continue;
        const double t = dem_profiles.number(row, "t");
        const double sigma_max =
          independent_E *
          stress_growth.number(growth_row_at(stress_growth, t), "sigma_max_model_unit_E");
        if (!(sigma_max > 0.0))
          throw rundir::InputError(stress_growth.file() + ": the rate-exact sigma_max at t = " + number(t) +
                           " is not positive; the profiles cannot be normalised");
        dem_series[t] += number(dem_profiles.number(row, "r_over_R")) + ' ' +
                         number(dem_profiles.number(row, "sigma_rr") / sigma_max) + ' ' +
                         number(dem_profiles.number(row, "error_rr") / sigma_max) + ' ' +
                         number(dem_profiles.number(row, "sigma_tt") / sigma_max) + ' ' +
                         number(dem_profiles.number(row, "error_tt") / sigma_max) + '\n';
      }
    ProfileChart result;
    result.fit_times = dem_series.size();
    if (dem_series.empty())
      return result;

    // The fit time nearest the middle of the fit times: normalised, the
    // continuum profiles change only at order alpha t (1e-3) in time.
    const double middle = 0.5 * (dem_series.begin()->first + dem_series.rbegin()->first);
    double       best   = std::numeric_limits<double>::infinity();
    for (std::size_t row = 0; row < model_profiles.rows(); ++row)
      if (model_profiles.text(row, "model") == "rate-exact")
        {
          const double t = model_profiles.number(row, "t");
          if (std::abs(t - middle) < std::abs(best - middle))
            best = t;
        }
    if (!std::isfinite(best))
      throw rundir::InputError(model_profiles.file() + ": no rate-exact rows");
    result.continuum_time  = best;
    const double sigma_max = largest_tension(model_profiles, "rate-exact", best);
    if (!(sigma_max > 0.0))
      throw rundir::InputError(model_profiles.file() + ": the rate-exact model has no tension at t = " +
                       number(best));
    for (const std::string model : {"rate-exact", "paper"})
      {
        std::string curve;
        for (std::size_t row = 0; row < model_profiles.rows(); ++row)
          if (model_profiles.text(row, "model") == model &&
              same_time(model_profiles.number(row, "t"), best))
            curve += number(model_profiles.number(row, "r_over_R")) + ' ' +
                     number(model_profiles.number(row, "sigma_rr") / sigma_max) + ' ' +
                     number(model_profiles.number(row, "sigma_tt") / sigma_max) + '\n';
        result.chart.data[model + ".dat"] = curve;
      }

    GnuplotChart &chart = result.chart;
    chart.width         = 1000;
    chart.height        = 500;
    for (std::size_t k = 0; k < 2; ++k)
      {
        const bool        radial = k == 0;
        const std::string dem_columns = radial ? "1:2:3" : "1:4:5";
        const std::string model_columns = radial ? "1:2" : "1:3";
        std::string       plot = "plot ";
        std::size_t       s    = 0;
        for (const auto &[t, rows] : dem_series)
          {
            const std::string name = "dem-" + std::to_string(s) + ".dat";
            chart.data[name]       = rows;
            plot += "'" + name + "' using " + dem_columns + " with yerrorbars pt " +
                    std::to_string(series_points[s % 8]) + " ps 0.8 lc rgb '" +
                    series_colours[s % 8] + "' title 'DEM t = " + number(std::round(t)) + "', ";
            ++s;
          }
        plot += "'rate-exact.dat' using " + model_columns +
                " with lines lw 2 lc rgb 'black' title 'rate-exact', "
                "'paper.dat' using " + model_columns +
                " with lines lw 2 dt 2 lc rgb '#777777' title 'paper (Eq. 8)'\n";
        chart.script += std::string(k == 0 ? "set encoding utf8\nset multiplot layout 1,2\n"
                                             "set xrange [0:1]\nset grid\nset key below\n"
                                             "set xlabel 'r / R (dimensionless)'\n"
                                           : "") +
                        "set ylabel '" + (radial ? "σ_{rr} / σ_{max}" : "σ_{θθ} / σ_{max}") +
                        " (compression positive)'\n" + plot;
      }
    chart.script += "unset multiplot\n";
    return result;
  }

  GnuplotChart radius_chart(const rundir::CsvTable &radius, const double first_break)
  {
    radius.require_columns({"t", "R_over_R0_dem", "R_over_R0_dem_second_moment", "R_over_R0_prediction"});
    std::string rows;
    for (std::size_t row = 0; row < radius.rows(); ++row)
      rows += number(radius.number(row, "t")) + ' ' + number(radius.number(row, "R_over_R0_dem")) +
              ' ' + number(radius.number(row, "R_over_R0_dem_second_moment")) + ' ' +
              number(radius.number(row, "R_over_R0_prediction")) + '\n';
    GnuplotChart chart;
    chart.data["radius.dat"] = rows;
    chart.script = "set encoding utf8\nset grid\nset key top left Left reverse\n" + time_axis +
                   "set ylabel 'R(t) / R_0 (dimensionless)'\n"
                   "set format y '%.4f'\n";
    if (std::isfinite(first_break))
      chart.script += "set arrow 1 from " + number(first_break) + ", graph 0 to " +
                      number(first_break) +
                      ", graph 1 nohead dt 2 lc rgb '#d62728'\n"
                      "set label 1 'first break' at " + number(first_break) +
                      ", graph 0.05 offset 0.5,0 textcolor rgb '#d62728'\n";
    chart.script += "plot 'radius.dat' using 1:4 with lines lw 2 lc rgb 'black' "
                    "title 'prediction 1/(1 - 2αt/3) (no free parameter)', "
                    "'radius.dat' using 1:2 with points pt 7 lc rgb '#1f77b4' title 'DEM, edge ring', "
                    "'radius.dat' using 1:3 with points pt 6 lc rgb '#ff7f0e' "
                    "title 'DEM, second moment'\n";
    return chart;
  }

  GrowthChart stress_growth_chart(const rundir::CsvTable &stress_growth, const double independent_E)
  {
    stress_growth.require_columns({"t", "sigma_max_dem", "tension_direct", "sigma_max_model_unit_E"});
    std::vector<double> t, measured;
    std::string         rows;
    double              last = 0.0;
    for (std::size_t row = 0; row < stress_growth.rows(); ++row)
      {
        t.push_back(stress_growth.number(row, "t"));
        measured.push_back(stress_growth.number(row, "sigma_max_dem"));
        last = std::max(last, t.back());
        rows += number(t.back()) + ' ' + number(measured.back()) + ' ' +
                number(stress_growth.number(row, "tension_direct")) + ' ' +
                number(independent_E * stress_growth.number(row, "sigma_max_model_unit_E")) + '\n';
      }
    GrowthChart result;
    GnuplotChart &chart = result.chart;
    chart.data["growth.dat"] = rows;
    chart.script = "set encoding utf8\nset grid\nset key top left Left reverse\n" + time_axis +
                   "set ylabel 'σ_{max}, largest tension (dimensionless, E_n = 1)'\n"
                   "set xrange [0:" + number(1.05 * last) + "]\n"
                   "set yrange [0:*]\n";
    std::string plot = "plot 'growth.dat' using 1:2 with points pt 7 lc rgb '#1f77b4' "
                       "title 'DEM σ_{max} (each snapshot''s fit of E)', "
                       "'growth.dat' using 1:3 with points pt 6 lc rgb '#2ca02c' "
                       "title 'DEM, read in the annulus of the maximum', "
                       "'growth.dat' using 1:4 with lines lw 2 dt 2 lc rgb 'black' "
                       "title 'rate-exact at E_{independent}'";
    if (t.size() >= 3)
      {
        const compare::LinearFit line = compare::fit_line(t, measured);
        result.slope                  = line.slope;
        result.intercept              = line.intercept;
        result.r_squared              = line.r_squared;
        plot += ", " + number(line.intercept) + " + " + number(line.slope) +
                "*x with lines lw 2 lc rgb '#1f77b4' title 'least-squares line through the DEM σ_{max}'";
      }
    chart.script += plot + "\n";
    return result;
  }

  GnuplotChart engines_chart(const std::vector<EngineSeries> &series, const std::string &ylabel)
  {
    static const char *const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
    GnuplotChart chart;
    std::string  plot;
    for (std::size_t k = 0; k < series.size(); ++k)
      {
        std::string rows;
        for (std::size_t row = 0; row < series[k].t.size() && row < series[k].values.size(); ++row)
          rows += number(series[k].t[row]) + ' ' + number(series[k].values[row]) + '\n';
        const std::string file = "engine" + std::to_string(k) + ".dat";
        chart.data[file] = rows;
        plot += std::string(plot.empty() ? "plot " : ", ") + "'" + file + "' using 1:2 with linespoints lw " +
                (k == 0 ? "3" : "1") + " pt " + (k == 0 ? "6" : "7") + " lc rgb '" + colours[k % 4] + "' title " +
                gnuplot_quote(series[k].engine);
      }
    chart.script = "set encoding utf8\nset grid\nset key top left Left reverse\n" + time_axis +
                   "set ylabel " + gnuplot_quote(ylabel) + "\n" + plot + "\n";
    return chart;
  }
} // namespace swellcheck::reports

#include "compare/reproduction.h"

#include "compare/check.h"
#include "compare/paper_numbers.h"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace swellcheck::compare
{
  Claim make_claim(const std::string &claim, const double paper, const double value, const double low,
                   const double high, const std::string &interval_from, const std::string &reason)
  {
    Claim c{claim, paper, value, low, high, interval_from, false, reason};
    c.reproduced = std::isfinite(low) && std::isfinite(high) && low <= paper && paper <= high;
    return c;
  }

  std::pair<double, double> mean_interval(const double value, const std::vector<double> &v)
  {
    const std::size_t n = v.size();
    if (n < 2)
      return {NAN, NAN};
    double mean = 0.0;
    for (const double x : v)
      mean += x;
    mean /= double(n);
    double squares = 0.0;
    for (const double x : v)
      squares += (x - mean) * (x - mean);
    const double standard_error = std::sqrt(squares / double(n - 1) / double(n));
    const double half           = gsl_cdf_tdist_Pinv(0.975, double(n - 1)) * standard_error;
    return {value - half, value + half};
  }

  SectorStatistics sample_statistics_by_sector(const std::vector<Disk> &disks,
                                               const std::vector<ContactForce> &contacts,
                                               const Point &centre, const double radius,
                                               const unsigned sectors)
  {
    const auto sector_of = [&](const double x, const double y) -> int {
      const double dx = x - centre.x, dy = y - centre.y;
      if (std::hypot(dx, dy) > radius)
        return -1;
      const double angle = std::atan2(dy, dx) + M_PI; // [0, 2 pi]
      return std::min<int>(int(sectors) - 1, int(angle / (2.0 * M_PI) * sectors));
    };
    std::vector<double> area(sectors, 0.0), disk_count(sectors, 0.0), bond_count(sectors, 0.0);
    for (const auto &d : disks)
      if (const int s = sector_of(d.x, d.y); s >= 0)
        {
          area[s] += 0.25 * M_PI * d.diameter * d.diameter;
          disk_count[s] += 1.0;
        }
    for (const auto &c : contacts)
      if (c.bonded)
        if (const int s = sector_of(c.position.x, c.position.y); s >= 0)
          bond_count[s] += 1.0;
    SectorStatistics out;
    const double sector_area = M_PI * radius * radius / double(sectors);
    for (unsigned s = 0; s < sectors; ++s)
      if (disk_count[s] > 0.0)
        {
          out.solid_fraction.push_back(area[s] / sector_area);
          out.coordination.push_back(2.0 * bond_count[s] / disk_count[s]);
        }
    return out;
  }

  std::vector<Claim> reproduction_table(const ReproductionInput &in)
  {
    const std::string force_claim = "strongest / mean tensile force at failure, failure zone";
    std::vector<Claim> table;
    const auto [phi_low, phi_high] = mean_interval(in.solid_fraction, in.sectors.solid_fraction);
    table.push_back(make_claim(
      "solid fraction of the sample", paper::solid_fraction, in.solid_fraction, phi_low, phi_high,
      "the sample's value +- the 95% half-width of the scatter between 8 sectors",
      "The paper's 0.89 is out of reach of its own diameters (uniform in [D_min, 1.2 D_min]): a "
      "disordered packing jams at 0.84 (compaction friction 0.1) to 0.856 (frictionless), an "
      "annealed, nearly single hexagonal crystal stops at 0.867; 0.89 needs D_max/D_min <= 1.05."));
    const auto [z_low, z_high] = mean_interval(in.coordination, in.sectors.coordination);
    table.push_back(make_claim(
      "coordination of the sample (2 bonds / disks)", paper::coordination, in.coordination, z_low,
      z_high, "the sample's value +- the 95% half-width of the scatter between 8 sectors",
      "The paper gives one decimal; the coordination of a frictional 2D packing depends on the "
      "compaction friction (3.83 at 0.05 and 3.69 at 0.1 on 1133 disks)."));
    if (!in.failed)
      {
        for (const auto &[claim, paper] :
             {std::pair<std::string, double>{"sigma_th / sigma_y at crack initiation", paper::strength_ratio},
              {force_claim, paper::force_ratio}})
          table.push_back(make_claim(claim, paper, NAN, NAN, NAN, "-", in.not_reached));
        return table;
      }
    // sigma_y is the fitted E times the rate-exact tension: the ratio moves
    // inversely with E, over E's 95% interval.
    const double ratio = in.strength.ratio;
    const bool   E_interval = in.E_low > 0.0 && in.E_high > 0.0;
    table.push_back(make_claim(
      "sigma_th / sigma_y at crack initiation", paper::strength_ratio, ratio,
      E_interval ? ratio * in.E / in.E_high : NAN, E_interval ? ratio * in.E / in.E_low : NAN,
      "sigma_y over the 95% interval of the fitted E",
      "One sample, and a contact law whose f_t^y, M^y, E_t and E_gamma the paper does not give; "
      "the ratio grows with the sample size (`swellcheck study ensemble`: 2.67, 3.03, 3.45 at "
      "300, 1133, 4000 disks)."));
    // The sample's ratio, for the reason: its spread over the last tenth of
    // the time before the first break.
    double sample_low = in.strength.force_ratio_sample, sample_high = sample_low;
    for (const auto &[t, r] : in.force_ratio_history)
      if (t >= 0.9 * in.first_break && t < in.first_break && std::isfinite(r))
        {
          sample_low  = std::min(sample_low, r);
          sample_high = std::max(sample_high, r);
        }
    // The zone's mean tensile force over its 95% interval (the scatter of
    // its bonds in tension): the ratio moves inversely with it.
    const FailureZone &zone       = in.failure_zone;
    const double       mean       = zone.mean();
    const auto [mean_low, mean_high] = mean_interval(mean, zone.tensile_forces);
    table.push_back(make_claim(
      force_claim, paper::force_ratio, in.strength.force_ratio, zone.strongest / mean_high,
      mean_low > 0.0 ? zone.strongest / mean_low : NAN,
      "the strongest tensile force over the 95% interval of the failure zone's mean tensile force "
      "(the scatter of its " + std::to_string(zone.tensile_forces.size()) + " bonds in tension)",
      "The paper's argument sets f_n^y (sigma_th) against the forces where the sample fails "
      "(sigma_y), so its 5 is read as the strongest tensile force of the last snapshot before the "
      "first break over the mean tensile force of the failure zone: the intact bonds within "
      "Compare/inner radius = " + reason_number(zone.radius) + " of the first break. Over the whole "
      "sample the ratio is " + reason_number(in.strength.force_ratio_sample) + " (" + reason_number(sample_low) +
      " to " + reason_number(sample_high) + " over the last tenth of the time before the first break, "
      "dem/series.csv), which mostly measures the radial gradient of the mean tension. The failure "
      "zone's ratio does not grow with the sample size, the sample's does (`swellcheck study "
      "ensemble`: 2.11, 2.39, 2.33 and 3.47, 4.05, 4.59 at 300, 1133, 4000 disks)."));
    return table;
  }
} // namespace swellcheck::compare

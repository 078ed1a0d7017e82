#include "compare/coarse_grained_stress.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swellcheck::compare
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;

    // Index of the bin holding radius r; beyond the last edge: the last bin.
    std::size_t bin_of(const std::vector<double> &edges, const double r)
    {
      const auto upper = std::upper_bound(edges.begin(), edges.end(), r);
      const auto index = static_cast<std::size_t>(std::distance(edges.begin(), upper));
      return std::min(index == 0 ? 0 : index - 1, edges.size() - 2);
    }

    // Parameters s in (0, 1) where the segment start + s l crosses a circle
    // of radius rho about the centre.
    void add_crossings(const double dx, const double dy, const double lx, const double ly,
                       const double rho, std::vector<double> &s)
    {
      const double a    = lx * lx + ly * ly;
      const double b    = dx * lx + dy * ly; // half the linear coefficient
      const double c    = dx * dx + dy * dy - rho * rho;
      const double disc = b * b - a * c;
      if (a <= 0.0 || disc <= 0.0)
        return;
      const double root = std::sqrt(disc);
      for (const double value : {(-b - root) / a, (-b + root) / a})
        if (value > 0.0 && value < 1.0)
          s.push_back(value);
    }

    double standard_error(const std::vector<double> &values)
    {
      const double n    = static_cast<double>(values.size());
      double       mean = 0.0;
      for (const double v : values)
        mean += v;
      mean /= n;
      double sum2 = 0.0;
      for (const double v : values)
        sum2 += (v - mean) * (v - mean);
      return std::sqrt(sum2 / (n - 1.0) / n);
    }
  } // namespace

  Tensor2 contact_moment(const ContactForce &c)
  {
    return {c.fx * c.lx, c.fx * c.ly, c.fy * c.lx, c.fy * c.ly};
  }

  Tensor2 to_polar(const Tensor2 &s, const Point &at, const Point &centre)
  {
    const double theta = std::atan2(at.y - centre.y, at.x - centre.x);
    const double co = std::cos(theta), si = std::sin(theta);
    // e_r = (co, si), e_t = (-si, co); component ab = e_a . s . e_b.
    const auto component = [&](const double ax, const double ay, const double bx,
                               const double by) {
      return ax * (s.xx * bx + s.xy * by) + ay * (s.yx * bx + s.yy * by);
    };
    return {component(co, si, co, si), component(co, si, -si, co), component(-si, co, co, si),
            component(-si, co, -si, co)};
  }

  Tensor2 love_weber_stress(const std::vector<ContactForce> &contacts, const double area)
  {
    if (!(area > 0.0))
      throw std::invalid_argument("love_weber_stress: the area must be positive");
    Tensor2 sum;
    for (const auto &contact : contacts)
      sum += contact_moment(contact);
    return sum * (1.0 / area);
  }

  std::vector<double> AnnulusGrid::edges() const
  {
    if (!(inner_radius > 0.0) || !(width > 0.0) || !(outer_radius > inner_radius))
      throw std::invalid_argument("annulus grid: need 0 < inner radius < outer radius and a "
                                  "positive width");
    std::vector<double> e = {0.0, inner_radius};
    while (e.back() + width < outer_radius)
      e.push_back(e.back() + width);
    if (outer_radius - e.back() < 0.5 * width && e.size() > 2)
      e.back() = outer_radius;
    else
      e.push_back(outer_radius);
    return e;
  }

  std::vector<AnnulusStress> annulus_stress_profile(const std::vector<ContactForce> &contacts,
                                                    const AnnulusGrid               &grid,
                                                    const unsigned int               sectors)
  {
    if (sectors < 2)
      throw std::invalid_argument("annulus_stress_profile: at least two sectors are needed "
                                  "for an uncertainty");
    const std::vector<double> edges = grid.edges();
    const std::size_t         bins  = edges.size() - 1;

    std::vector<AnnulusStress> profile(bins);
    for (std::size_t k = 0; k < bins; ++k)
      {
        auto &a   = profile[k];
        a.r_inner = edges[k];
        a.r_outer = edges[k + 1];
        a.area    = pi * (a.r_outer * a.r_outer - a.r_inner * a.r_inner);
        a.r_mean  = 2.0 / 3.0 * (std::pow(a.r_outer, 3) - std::pow(a.r_inner, 3)) /
                   (a.r_outer * a.r_outer - a.r_inner * a.r_inner);
        a.sector_polar.assign(sectors, Tensor2{});
      }

    std::vector<double> s;
    for (const auto &contact : contacts)
      {
        const Tensor2 moment = contact_moment(contact);
        const Tensor2 polar  = to_polar(moment, contact.position, grid.centre);
        double angle = std::atan2(contact.position.y - grid.centre.y,
                                  contact.position.x - grid.centre.x);
        if (angle < 0.0)
          angle += 2.0 * pi;
        const auto sector = std::min<std::size_t>(
          sectors - 1, static_cast<std::size_t>(angle / (2.0 * pi) * sectors));

        // Share the segment between the annuli it crosses, by length.
        const double dx = contact.start.x - grid.centre.x, dy = contact.start.y - grid.centre.y;
        s.assign({0.0, 1.0});
        for (std::size_t e = 1; e + 1 < edges.size(); ++e)
          add_crossings(dx, dy, contact.lx, contact.ly, edges[e], s);
        std::sort(s.begin(), s.end());
        for (std::size_t piece = 0; piece + 1 < s.size(); ++piece)
          {
            const double share = s[piece + 1] - s[piece];
            if (share <= 0.0)
              continue;
            const double mid = 0.5 * (s[piece] + s[piece + 1]);
            const double r   = std::hypot(dx + mid * contact.lx, dy + mid * contact.ly);
            auto        &a   = profile[bin_of(edges, r)];
            a.cartesian += moment * share;
            a.polar += polar * share;
            a.sector_polar[sector] += polar * share;
            a.weight += share;
          }
      }

    for (auto &a : profile)
      {
        a.cartesian = a.cartesian * (1.0 / a.area);
        a.polar     = a.polar * (1.0 / a.area);
        std::vector<double> rr, tt, rt;
        for (auto &sector : a.sector_polar)
          {
            sector = sector * (sectors / a.area);
            rr.push_back(sector.xx);
            tt.push_back(sector.yy);
            rt.push_back(0.5 * (sector.xy + sector.yx));
          }
        a.error_rr = standard_error(rr);
        a.error_tt = standard_error(tt);
        a.error_rt = standard_error(rt);
      }
    return profile;
  }
} // namespace swellcheck::compare

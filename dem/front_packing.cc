#include "dem/front_packing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace swellcheck::dem
{
  namespace
  {
    constexpr std::uint32_t none = 0xffffffffu;
    // Overlap allowed between a new disk and the others, relative to the sum
    // of their radii: round-off of the tangent construction, not a gap.
    constexpr double overlap_tolerance = 1e-10;

    struct Point
    {
      double x, y;
    };

    // The centre of a disk of radius rc tangent to disks (p, rp) and (q, rq),
    // on the right of p -> q (the outside of a counter-clockwise front);
    // none if no such disk exists.
    std::optional<Point> tangent_centre(const Point p, const double rp, const Point q,
                                        const double rq, const double rc)
    {
      const double dx = q.x - p.x, dy = q.y - p.y;
      const double d2 = dx * dx + dy * dy, d = std::sqrt(d2);
      const double a = rp + rc, b = rq + rc;
      if (d > a + b || d < std::abs(a - b) || d == 0.0)
        return std::nullopt;
      const double along = (a * a - b * b + d2) / (2 * d);
      const double across = std::sqrt(std::max(0.0, a * a - along * along));
      const double ux = dx / d, uy = dy / d;
      return Point{p.x + along * ux + across * uy, p.y + along * uy - across * ux};
    }

    // Disks binned in square cells of side `cell` over a square that grows
    // (rebinned) when a disk lands outside it.
    class Bins
    {
    public:
      Bins(const double cell, const double half_width)
        : cell_(cell)
      {
        resize(half_width);
      }

      void add(const std::uint32_t k, const std::vector<Point> &centre)
      {
        if (!inside(centre[k]))
          {
            placed_.push_back(k);
            resize(2.0 * std::max(std::abs(centre[k].x), std::abs(centre[k].y)) + 2.0 * cell_);
            rebin(centre);
            return;
          }
        placed_.push_back(k);
        bins_[index(centre[k])].push_back(k);
      }

      /// Calls f(k) for every disk in the 3 x 3 cells about p.
      template <typename F>
      void near(const Point p, F &&f) const
      {
        const long cx = column(p.x), cy = column(p.y);
        for (long gx = std::max(0L, cx - 1); gx <= std::min(cells_ - 1, cx + 1); ++gx)
          for (long gy = std::max(0L, cy - 1); gy <= std::min(cells_ - 1, cy + 1); ++gy)
            for (const std::uint32_t k : bins_[std::size_t(gx * cells_ + gy)])
              f(k);
      }

    private:
      long column(const double v) const
      {
        return std::clamp(static_cast<long>(std::floor((v + half_width_) / cell_)), 0L, cells_ - 1);
      }
      bool inside(const Point p) const
      {
        return std::abs(p.x) < half_width_ - cell_ && std::abs(p.y) < half_width_ - cell_;
      }
      std::size_t index(const Point p) const
      {
        return std::size_t(column(p.x) * cells_ + column(p.y));
      }
      void resize(const double half_width)
      {
        half_width_ = half_width;
        cells_      = static_cast<long>(std::ceil(2.0 * half_width / cell_)) + 1;
        bins_.assign(std::size_t(cells_ * cells_), {});
      }
      void rebin(const std::vector<Point> &centre)
      {
        for (const std::uint32_t k : placed_)
          bins_[index(centre[k])].push_back(k);
      }

      double cell_, half_width_ = 0.0;
      long   cells_ = 0;
      std::vector<std::vector<std::uint32_t>> bins_;
      std::vector<std::uint32_t>              placed_;
    };
  } // namespace

  FrontPacking advancing_front_packing(const std::vector<double> &diameters)
  {
    const std::size_t n = diameters.size();
    if (n < 3)
      throw std::invalid_argument("advancing_front_packing: at least 3 disks are needed");
    std::vector<double> r(n);
    double d_max = 0.0, area = 0.0;
    for (std::size_t k = 0; k < n; ++k)
      {
        if (!(diameters[k] > 0.0) || !std::isfinite(diameters[k]))
          throw std::invalid_argument("advancing_front_packing: diameter " + std::to_string(k) +
                                      " is not a positive number");
        r[k] = 0.5 * diameters[k];
        d_max = std::max(d_max, diameters[k]);
        area += r[k] * r[k];
      }
    std::vector<Point> c(n);
    // The first three touch each other, counter-clockwise.
    c[0] = {0.0, 0.0};
    c[1] = {r[0] + r[1], 0.0};
    c[2] = *tangent_centre(c[1], r[1], c[0], r[0], r[2]);
    const Point g{(c[0].x + c[1].x + c[2].x) / 3, (c[0].y + c[1].y + c[2].y) / 3};
    for (int k = 0; k < 3; ++k)
      c[k] = {c[k].x - g.x, c[k].y - g.y};

    // Sized for a solid fraction of 0.7; it grows if the packing is looser.
    Bins bins(d_max, std::sqrt(area / 0.7) + 2.0 * d_max);
    std::vector<std::uint32_t> next(n, none), previous(n, none);
    std::vector<char>          in_front(n, 0);
    using Entry = std::pair<double, std::uint32_t>; // distance to the origin, disk
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> nearest;
    const auto join = [&](const std::uint32_t k) {
      in_front[k] = 1;
      nearest.emplace(std::hypot(c[k].x, c[k].y), k);
      bins.add(k, c);
    };
    next[0] = 1, next[1] = 2, next[2] = 0;
    previous[0] = 2, previous[1] = 0, previous[2] = 1;
    for (std::uint32_t k = 0; k < 3; ++k)
      join(k);
    std::size_t front_size = 3;
    // Drops the front disks strictly between a and b (forward), links a -> b.
    const auto drop_between = [&](const std::uint32_t a, const std::uint32_t b) {
      for (std::uint32_t k = next[a]; k != b; k = next[k])
        {
          in_front[k] = 0;
          --front_size;
        }
      next[a]     = b;
      previous[b] = a;
    };

    std::vector<std::uint32_t> overlapping;
    for (std::uint32_t k = 3; k < n; ++k)
      {
        while (!in_front[nearest.top().second])
          nearest.pop();
        std::uint32_t p = nearest.top().second, q = next[p];
        Point         centre{};
        for (;;)
          {
            const std::optional<Point> t = tangent_centre(c[p], r[p], c[q], r[q], r[k]);
            if (!t)
              {
                // The gap between p and q is wider than the disk: q leaves
                // the front (never seen with diameter ratios up to 1.2).
                drop_between(p, next[q]);
                q = next[p];
                continue;
              }
            centre = *t;
            overlapping.clear();
            bins.near(centre, [&](const std::uint32_t j) {
              if (j == p || j == q)
                return;
              const double dx = c[j].x - centre.x, dy = c[j].y - centre.y;
              const double s  = (r[j] + r[k]) * (1.0 - overlap_tolerance);
              if (dx * dx + dy * dy < s * s)
                overlapping.push_back(j);
            });
            if (overlapping.empty())
              break;
            const auto hits = [&](const std::uint32_t j) {
              return in_front[j] &&
                     std::find(overlapping.begin(), overlapping.end(), j) != overlapping.end();
            };
            if (std::none_of(overlapping.begin(), overlapping.end(),
                             [&](const std::uint32_t j) { return in_front[j] != 0; }))
              {
                // An overlap with a disk behind the front only: step q on.
                drop_between(p, next[q]);
                q = next[p];
                continue;
              }
            // The overlapping front disk nearest along the front, forward
            // from q or backward from p: the disks between leave the front.
            std::uint32_t forward = q, backward = p;
            for (std::size_t walked = 0;; ++walked)
              {
                if (walked > front_size)
                  throw std::logic_error("advancing_front_packing: front walk lost at disk " +
                                         std::to_string(k));
                forward = next[forward];
                if (hits(forward))
                  {
                    drop_between(p, forward);
                    q = forward;
                    break;
                  }
                backward = previous[backward];
                if (hits(backward))
                  {
                    drop_between(backward, q);
                    p = backward;
                    break;
                  }
              }
          }
        c[k]        = centre;
        next[p]     = k;
        previous[k] = p;
        next[k]     = q;
        previous[q] = k;
        ++front_size;
        join(k);
      }
    FrontPacking packing;
    packing.x.resize(n);
    packing.y.resize(n);
    for (std::size_t k = 0; k < n; ++k)
      {
        packing.x[k] = c[k].x;
        packing.y[k] = c[k].y;
      }
    return packing;
  }
} // namespace swellcheck::dem

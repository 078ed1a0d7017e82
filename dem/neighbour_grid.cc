#include "dem/neighbour_grid.h"

#include "dem/frictional_contacts.h"
#include "dem/numerical_instability.h"
#include "dem/system.h"
#include "dem/threads.h"

#include <algorithm>
#include <iterator>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swellcheck::dem
{
  NeighbourGrid::NeighbourGrid(const double skin) : skin_(skin)
  {
    if (!(skin > 0.0))
      throw std::invalid_argument("neighbour skin must be > 0");
  }

  const std::vector<std::uint64_t> &NeighbourGrid::build(const Particles &p)
  {
    ++builds_;
    const std::size_t n = p.size();
    x_at_build_ = p.x;
    y_at_build_ = p.y;
    radius_at_build_.resize(n);
    pairs_.clear();
    if (n == 0)
      return pairs_;
    double x_min = p.x[0], x_max = p.x[0], y_min = p.y[0], y_max = p.y[0], d_max = 0.0;
    for (std::size_t k = 0; k < n; ++k)
      {
        if (!std::isfinite(p.x[k]) || !std::isfinite(p.y[k]) || !std::isfinite(p.diameter[k]))
          throw NumericalInstability("neighbour search: particle " + std::to_string(p.id[k]) +
                                     " has a non-finite position or diameter");
        radius_at_build_[k] = 0.5 * p.diameter[k];
        x_min = std::min(x_min, p.x[k]);
        x_max = std::max(x_max, p.x[k]);
        y_min = std::min(y_min, p.y[k]);
        y_max = std::max(y_max, p.y[k]);
        d_max = std::max(d_max, p.diameter[k]);
      }
    // A cell is at least the largest reach, so neighbours are in the 3x3
    // block; for a scattered system it grows so that there are at most
    // ~16 cells per particle.
    const double area = (x_max - x_min + d_max) * (y_max - y_min + d_max);
    const double cell = std::max(d_max + skin_, std::sqrt(area / (16.0 * double(n))));
    const std::size_t nx = std::size_t((x_max - x_min) / cell) + 1;
    const std::size_t ny = std::size_t((y_max - y_min) / cell) + 1;
    const auto cell_of = [&](const std::size_t k, std::size_t &cx, std::size_t &cy) {
      cx = std::min(nx - 1, std::size_t((p.x[k] - x_min) / cell));
      cy = std::min(ny - 1, std::size_t((p.y[k] - y_min) / cell));
    };
    // Counting sort of the particles into cells.
    cell_start_.assign(nx * ny + 1, 0);
    for (std::size_t k = 0; k < n; ++k)
      {
        std::size_t cx, cy;
        cell_of(k, cx, cy);
        ++cell_start_[cy * nx + cx + 1];
      }
    for (std::size_t c = 0; c < nx * ny; ++c)
      cell_start_[c + 1] += cell_start_[c];
    cell_particles_.resize(n);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k)
      {
        std::size_t cx, cy;
        cell_of(k, cx, cy);
        cell_particles_[fill[cy * nx + cx]++] = std::uint32_t(k);
      }
    for (std::size_t k = 0; k < n; ++k)
      {
        std::size_t cx, cy;
        cell_of(k, cx, cy);
        for (std::size_t gy = (cy == 0 ? 0 : cy - 1); gy <= std::min(ny - 1, cy + 1); ++gy)
          for (std::size_t gx = (cx == 0 ? 0 : cx - 1); gx <= std::min(nx - 1, cx + 1); ++gx)
            for (std::uint32_t q = cell_start_[gy * nx + gx]; q < cell_start_[gy * nx + gx + 1]; ++q)
              {
                const std::uint32_t other = cell_particles_[q];
                if (other <= k)
                  continue;
                const double dx = p.x[other] - p.x[k], dy = p.y[other] - p.y[k];
                const double reach = radius_at_build_[k] + radius_at_build_[other] + skin_;
                if (dx * dx + dy * dy < reach * reach)
                  pairs_.push_back(pair_key(std::uint32_t(k), other));
              }
      }
    std::sort(pairs_.begin(), pairs_.end());
    return pairs_;
  }

  std::size_t NeighbourGrid::memory_bytes() const
  {
    return (x_at_build_.capacity() + y_at_build_.capacity() + radius_at_build_.capacity()) * sizeof(double) +
           (cell_start_.capacity() + cell_particles_.capacity()) * sizeof(std::uint32_t) +
           pairs_.capacity() * sizeof(std::uint64_t);
  }

  namespace
  {
    /// How many particles of [begin, end) moved or grew past half the skin
    /// (a function of its own, so that its restrict pointers let it
    /// vectorise).
    double count_moved(const std::size_t begin, const std::size_t end, const double half_skin,
                       const double *__restrict x, const double *__restrict y, const double *__restrict diameter,
                       const double *__restrict x_at_build, const double *__restrict y_at_build,
                       const double *__restrict radius_at_build)
    {
      double count = 0.0;
#pragma omp simd reduction(+ : count)
      for (std::size_t k = begin; k < end; ++k)
        {
          const double growth = std::max(0.0, 0.5 * diameter[k] - radius_at_build[k]);
          const double dx = x[k] - x_at_build[k], dy = y[k] - y_at_build[k];
          const double allowed = half_skin - growth;
          count += (allowed < 0.0) | (dx * dx + dy * dy > allowed * allowed) ? 1.0 : 0.0;
        }
      return count;
    }
  } // namespace

  bool NeighbourGrid::needs_rebuild(const Particles &p) const
  {
    if (x_at_build_.size() != p.size())
      return true;
    const double half_skin = 0.5 * skin_;
    // Whether any particle moved or grew past half the skin: a count, the
    // same for any thread count.
    const double moved = sum_over_blocks(p.size(), [&](const std::size_t begin, const std::size_t end) {
      return count_moved(begin, end, half_skin, p.x.data(), p.y.data(), p.diameter.data(), x_at_build_.data(),
                         y_at_build_.data(), radius_at_build_.data());
    });
    return moved > 0.0;
  }

  void update_frictional_contacts(System &system, NeighbourGrid &grid)
  {
    if (!grid.needs_rebuild(system.particles))
      return;
    const std::vector<std::uint64_t> &candidates = grid.build(system.particles);
    std::vector<std::uint64_t>        bonded(system.bonds.size());
    for (std::size_t k = 0; k < bonded.size(); ++k)
      bonded[k] = pair_key(system.bonds.i[k], system.bonds.j[k]);
    std::sort(bonded.begin(), bonded.end());
    std::vector<std::uint64_t> frictional;
    frictional.reserve(candidates.size());
    std::set_difference(candidates.begin(), candidates.end(), bonded.begin(), bonded.end(),
                        std::back_inserter(frictional));
    system.contacts.replace(frictional);
  }
} // namespace swellcheck::dem

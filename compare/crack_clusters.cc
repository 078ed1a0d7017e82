#include "compare/crack_clusters.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swellcheck::compare
{
  namespace
  {
    class UnionFind
    {
    public:
      explicit UnionFind(const std::size_t n)
        : parent_(n)
      {
        std::iota(parent_.begin(), parent_.end(), std::size_t(0));
      }
      std::size_t find(std::size_t p)
      {
        while (parent_[p] != p)
          p = parent_[p] = parent_[parent_[p]];
        return p;
      }
      /// Joins the sets of a and b under the older root (the smaller index).
      bool join(const std::size_t a, const std::size_t b)
      {
        const std::size_t ra = find(a), rb = find(b);
        if (ra == rb)
          return false;
        parent_[std::max(ra, rb)] = std::min(ra, rb);
        return true;
      }

    private:
      std::vector<std::size_t> parent_;
    };

    double distance(const Point &a, const Point &b) { return std::hypot(a.x - b.x, a.y - b.y); }

    /// Calls f(k) for every earlier break k (by `rank`) adjacent to the
    /// break of particles (a, b): sharing a particle, or bonded to one of
    /// them in the reference state.
    template <typename F>
    void for_adjacent(const std::uint64_t a, const std::uint64_t b, const BondNeighbours &neighbours,
                      const std::unordered_map<std::uint64_t, std::vector<std::size_t>> &by_particle, F f)
    {
      const auto visit = [&](const std::uint64_t p) {
        if (const auto found = by_particle.find(p); found != by_particle.end())
          for (const std::size_t k : found->second)
            f(k);
      };
      for (const std::uint64_t p : {a, b})
        {
          visit(p);
          if (const auto n = neighbours.find(p); n != neighbours.end())
            for (const std::uint64_t q : n->second)
              visit(q);
        }
    }
  } // namespace

  BondNeighbours bond_neighbours(const std::vector<ContactForce> &reference_contacts)
  {
    BondNeighbours n;
    for (const auto &c : reference_contacts)
      if (c.bonded)
        {
          n[c.first].insert(c.second);
          n[c.second].insert(c.first);
        }
    return n;
  }

  CrackAnalysis analyse_cracks(const std::vector<BreakEvent> &breaks, const BondNeighbours &neighbours,
                               const CrackGeometry &geometry)
  {
    CrackAnalysis out;
    if (breaks.empty())
      return out;
    // Breaks by time, ranked: rank r is the r-th break.
    std::vector<std::size_t> order(breaks.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return breaks[a].time < breaks[b].time; });
    const bool outward = geometry.outward;
    const auto further = [outward](const double a, const double b) { return outward ? std::max(a, b) : std::min(a, b); };

    // Grown one break at a time; each root keeps its front and size then.
    UnionFind                                                 clusters(order.size());
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> by_particle; // particle -> ranks
    std::vector<double>                                       front(order.size());
    std::vector<std::size_t>                                  size(order.size(), 1);
    std::size_t                                               count = 0;
    struct Row
    {
      double      time;
      std::size_t rank, breaks, clusters;
      double      front;
    };
    std::vector<Row> rows;
    for (std::size_t rank = 0; rank < order.size(); ++rank)
      {
        const BreakEvent &b = breaks[order[rank]];
        front[rank]         = b.r_over_R;
        ++count;
        for_adjacent(b.first, b.second, neighbours, by_particle, [&](const std::size_t k) {
          const std::size_t ra = clusters.find(rank), rk = clusters.find(k);
          if (clusters.join(ra, rk))
            {
              const std::size_t root = std::min(ra, rk);
              front[root]            = further(front[ra], front[rk]);
              size[root]             = size[ra] + size[rk];
              --count;
            }
        });
        by_particle[b.first].push_back(rank);
        by_particle[b.second].push_back(rank);
        const std::size_t root = clusters.find(rank);
        rows.push_back({b.time, rank, size[root], count, front[root]});
      }

    // The end's clusters, by first break (a root is its first break's rank).
    std::unordered_map<std::size_t, std::size_t> index_of_root;
    for (std::size_t rank = 0; rank < order.size(); ++rank)
      {
        const std::size_t root = clusters.find(rank);
        const auto [it, added] = index_of_root.emplace(root, out.clusters.size());
        if (added)
          {
            CrackCluster c;
            const BreakEvent &first = breaks[order[rank]];
            c.first_time     = first.time;
            c.first_position = first.position;
            c.first_r_over_R = c.r_over_R_min = c.r_over_R_max = first.r_over_R;
            out.clusters.push_back(c);
          }
        CrackCluster     &c = out.clusters[it->second];
        const BreakEvent &b = breaks[order[rank]];
        c.breaks.push_back(order[rank]);
        c.r_over_R_min = std::min(c.r_over_R_min, b.r_over_R);
        c.r_over_R_max = std::max(c.r_over_R_max, b.r_over_R);
        c.reach        = std::max(c.reach, distance(b.position, c.first_position));
      }
    for (std::size_t k = 0; k < out.clusters.size(); ++k)
      {
        CrackCluster &c = out.clusters[k];
        c.advance = outward ? c.r_over_R_max - c.first_r_over_R : c.first_r_over_R - c.r_over_R_min;
        // Arms: the pieces left without the start's neighbourhood.
        std::vector<std::size_t> kept;
        for (const std::size_t m : c.breaks)
          if (distance(breaks[m].position, c.first_position) > geometry.arm_radius)
            kept.push_back(m);
        UnionFind                                                 pieces(kept.size());
        std::unordered_map<std::uint64_t, std::vector<std::size_t>> kept_by_particle;
        std::size_t                                               arms = 0;
        for (std::size_t r = 0; r < kept.size(); ++r)
          {
            ++arms;
            for_adjacent(breaks[kept[r]].first, breaks[kept[r]].second, neighbours, kept_by_particle,
                         [&](const std::size_t q) { arms -= pieces.join(r, q) ? 1 : 0; });
            kept_by_particle[breaks[kept[r]].first].push_back(r);
            kept_by_particle[breaks[kept[r]].second].push_back(r);
          }
        c.arms = arms;
        const bool in_zone =
          (outward ? c.first_r_over_R <= geometry.zone_bound : c.first_r_over_R >= geometry.zone_bound) ||
          (geometry.failure_zone_radius > 0.0 &&
           distance(c.first_position, out.clusters.front().first_position) <= geometry.failure_zone_radius);
        if (in_zone && (out.main == CrackAnalysis::none || c.advance > out.clusters[out.main].advance))
          out.main = k;
      }
    for (const Row &row : rows)
      out.front.push_back({row.time, index_of_root.at(clusters.find(row.rank)), row.front, row.breaks,
                           row.clusters});
    return out;
  }
} // namespace swellcheck::compare

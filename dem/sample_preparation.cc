#include "dem/sample_preparation.h"

#include "dem/contact_forces.h"
#include "dem/front_packing.h"
#include "dem/neighbour_grid.h"
#include "dem/spatial_order.h"
#include "dem/static_relaxation.h"
#include "dem/system.h"

#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace swellcheck::dem
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;

    // Solid fraction the loose placement aims at, and the one assumed of the
    // compacted assembly when sizing it (a 2D polydisperse packing).
    constexpr double placement_solid_fraction = 0.45;
    constexpr double packed_solid_fraction    = 0.85;
    // Overlap at the centre of the compacted assembly that sets the body
    // force, relative to D_min: small against the disks, large against
    // round-off.
    constexpr double compaction_overlap = 1e-3;
    // Time step as a fraction of the critical one (dem/time_step.h): the
    // relaxations need only be stable, not accurate.
    constexpr double time_step_fraction = 0.9;
    // Contact damping during preparation: its dynamics are not the physics
    // under study, only their end state. The critical step shrinks with the
    // damping, and the slow modes it barely reaches are the drags' work:
    // 0.1 takes 18740 compaction and 1800 relaxation steps at 4000 disks
    // (front placement, means over 4 seeds) against 25425 and 4100 at 0.3
    // and 31490 and 6600 at 0.5, with the same statistics (solid fraction
    // 0.839, coordination 3.769 / 3.769 / 3.762); random placement 19525
    // and 1765 against 29325 and 4200 (0.8376 and 3.756 against 0.8359 and
    // 3.759); 20000 disks, front: 38650 and 3800 against 44700 and 8950.
    constexpr double preparation_damping_ratio = 0.1;
    // Unbalanced-force criterion of the compaction (the relaxation uses
    // Sample/equilibrium tolerance).
    constexpr double compaction_tolerance = 1e-3;

    double disk_area(const double D)
    {
      return 0.25 * pi * D * D;
    }

    // Area of the intersection of a disk (centre at distance d, radius a)
    // with the circle of radius R about the origin.
    double disk_circle_overlap_area(const double d, const double a, const double R)
    {
      if (d + a <= R)
        return pi * a * a;
      if (d >= R + a)
        return 0.0;
      if (d + R <= a)
        return pi * R * R;
      const double alpha = std::acos(std::clamp((d * d + a * a - R * R) / (2 * d * a), -1.0, 1.0));
      const double beta  = std::acos(std::clamp((d * d + R * R - a * a) / (2 * d * R), -1.0, 1.0));
      return a * a * (alpha - std::sin(2 * alpha) / 2) + R * R * (beta - std::sin(2 * beta) / 2);
    }

    ContactLaw preparation_law(const ContactParameters &contact, const double friction)
    {
      ContactLaw law = make_contact_law(contact);
      // The preparation's bonds hold whatever the relaxation asks of them.
      const double unbreakable = std::numeric_limits<double>::max();
      law.strength          = {unbreakable, unbreakable, unbreakable};
      law.friction.friction = friction;
      law.damping_ratio     = preparation_damping_ratio;
      return law;
    }
  } // namespace

  SampleStatistics sample_statistics(const Sample &sample, const std::size_t histogram_bins)
  {
    SampleStatistics s;
    const Particles &p = sample.particles;
    s.n_particles      = p.size();
    s.n_bonds          = sample.bonds.size();
    s.R0               = sample.initial_radius;
    if (p.size() == 0)
      return s;
    const double d_min = *std::min_element(p.diameter.begin(), p.diameter.end());
    const double d_max = *std::max_element(p.diameter.begin(), p.diameter.end());
    const double bulk  = std::max(s.R0 - d_max, 0.5 * s.R0);
    double inside_bulk = 0.0, inside_whole = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        const double d = std::hypot(p.x[k] - sample.centre_x, p.y[k] - sample.centre_y);
        inside_bulk += disk_circle_overlap_area(d, 0.5 * p.diameter[k], bulk);
        inside_whole += disk_circle_overlap_area(d, 0.5 * p.diameter[k], s.R0);
      }
    s.solid_fraction       = inside_bulk / (pi * bulk * bulk);
    s.solid_fraction_whole = inside_whole / (pi * s.R0 * s.R0);

    std::vector<std::size_t> bonds_of(p.size(), 0);
    for (std::size_t k = 0; k < sample.bonds.size(); ++k)
      {
        ++bonds_of[sample.bonds.i[k]];
        ++bonds_of[sample.bonds.j[k]];
      }
    s.coordination = 2.0 * s.n_bonds / double(p.size());
    // Rattlers: fewer than two bonds (a disk held by one contact is not held).
    std::size_t bonds_between_others = 0;
    for (std::size_t k = 0; k < sample.bonds.size(); ++k)
      bonds_between_others +=
        bonds_of[sample.bonds.i[k]] >= 2 && bonds_of[sample.bonds.j[k]] >= 2;
    for (const std::size_t n : bonds_of)
      s.rattlers += n < 2;
    const std::size_t others = p.size() - s.rattlers;
    s.coordination_without_rattlers = others ? 2.0 * bonds_between_others / double(others) : 0.0;

    const double width = (d_max - d_min) / double(histogram_bins);
    for (std::size_t b = 0; b <= histogram_bins; ++b)
      s.diameter_histogram_edges.push_back(d_min + b * width);
    s.diameter_histogram_counts.assign(histogram_bins, 0);
    for (const double D : p.diameter)
      {
        const std::size_t bin =
          width > 0.0 ? std::min(histogram_bins - 1, std::size_t((D - d_min) / width)) : 0;
        ++s.diameter_histogram_counts[bin];
      }
    return s;
  }

  SamplePreparation::SamplePreparation(const SampleParameters  &sample,
                                       const ContactParameters &contact)
    : sample_parameters_(sample)
    , contact_parameters_(contact)
  {
    if (sample.particles < 2)
      throw std::invalid_argument("Sample/particles: at least 2 disks are needed");
    if (!(sample.diameter_ratio >= 1.0) || !(sample.minimum_diameter > 0.0))
      throw std::invalid_argument("Sample: need minimum diameter > 0 and diameter ratio >= 1");
  }

  PreparedSample SamplePreparation::run()
  {
    place_disks();
    compact();
    cut_circle();
    switch_on_bonds();
    relax();
    reset_reference();
    result_.sample     = std::move(sample_);
    result_.statistics = sample_statistics(result_.sample);
    return std::move(result_);
  }

  void SamplePreparation::place_disks()
  {
    const SampleParameters &sp     = sample_parameters_;
    const double            d_min  = sp.minimum_diameter;
    const double            d_max  = sp.diameter_ratio * d_min;
    const double            d_mean = 0.5 * (d_min + d_max);
    const double mean_area = pi / 12.0 * (d_min * d_min + d_min * d_max + d_max * d_max);
    // Enough disks that the cut circle lies two D_max inside the assembly.
    const double R0_estimate = std::sqrt(sp.particles * mean_area / (packed_solid_fraction * pi));
    const auto   total       = static_cast<std::size_t>(
      std::ceil(sp.particles * std::pow((R0_estimate + 2.0 * d_max) / R0_estimate, 2)));

    std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                          gsl_rng_free);
    gsl_rng_set(rng.get(), static_cast<unsigned long>(sp.seed));
    std::vector<double> diameters(total);
    for (double &D : diameters)
      D = d_min + (d_max - d_min) * gsl_rng_uniform(rng.get());
    Particles &p = sample_.particles;
    p.reserve(total);
    if (sp.placement == Placement::front)
      {
        // In the order drawn (sorted, the sizes would segregate radially).
        const FrontPacking packing = advancing_front_packing(diameters);
        for (std::size_t n = 0; n < total; ++n)
          p.add(n, packing.x[n], packing.y[n], diameters[n], sp.density);
      }
    else
      place_at_random(diameters, std::sqrt(total * mean_area / (placement_solid_fraction * pi)), rng.get());
    // In Z-order of their places for the compaction's contact loop (the
    // random placement puts them largest first, anywhere): ids follow.
    p = reordered(p, z_order(p));
    std::iota(p.id.begin(), p.id.end(), std::uint64_t(0));
    // The gravity that gives the compaction overlap at the centre:
    // pressure ~ phi rho g R, contact force ~ pressure D_mean = E_n overlap.
    packed_radius_ = std::sqrt(total * mean_area / (packed_solid_fraction * pi));
    body_force_ = compaction_overlap * d_min * contact_parameters_.normal_stiffness /
                  (packed_solid_fraction * sp.density * packed_radius_ * d_mean);
  }

  void SamplePreparation::place_at_random(std::vector<double> diameters, const double placement_radius,
                                          gsl_rng *const rng)
  {
    const SampleParameters &sp    = sample_parameters_;
    const double            d_max = sp.diameter_ratio * sp.minimum_diameter;
    const std::size_t       total = diameters.size();
    // Largest first: random sequential addition then never stalls.
    std::sort(diameters.begin(), diameters.end(), std::greater<>());

    // A coarse grid of placed disks for the overlap test.
    const double cell  = d_max;
    const int    cells = static_cast<int>(std::ceil(2 * placement_radius / cell)) + 1;
    std::vector<std::vector<std::uint32_t>> grid(std::size_t(cells) * cells);
    const auto cell_of = [&](const double v) {
      return std::clamp(static_cast<int>((v + placement_radius) / cell), 0, cells - 1);
    };
    Particles &p = sample_.particles;
    for (std::size_t n = 0; n < total; ++n)
      {
        const double D      = diameters[n];
        bool         placed = false;
        for (int attempt = 0; attempt < 100000 && !placed; ++attempt)
          {
            const double r     = (placement_radius - 0.5 * D) * std::sqrt(gsl_rng_uniform(rng));
            const double angle = 2 * pi * gsl_rng_uniform(rng);
            const double x = r * std::cos(angle), y = r * std::sin(angle);
            const int    cx = cell_of(x), cy = cell_of(y);
            bool         free = true;
            for (int gx = std::max(0, cx - 1); gx <= std::min(cells - 1, cx + 1) && free; ++gx)
              for (int gy = std::max(0, cy - 1); gy <= std::min(cells - 1, cy + 1) && free; ++gy)
                for (const std::uint32_t other : grid[std::size_t(gx) * cells + gy])
                  if (std::hypot(p.x[other] - x, p.y[other] - y) < 0.5 * (D + p.diameter[other]))
                    {
                      free = false;
                      break;
                    }
            if (!free)
              continue;
            grid[std::size_t(cx) * cells + cy].push_back(std::uint32_t(p.size()));
            p.add(p.size(), x, y, D, sp.density);
            placed = true;
          }
        if (!placed)
          throw std::runtime_error("sample preparation: could not place disk " + std::to_string(n) +
                                   " without overlap");
      }
  }

  namespace
  {
    PreparationStage run_stage(System &system, const ContactLaw &law,
                               const ContactParameters &contact, const double body_force,
                               const double drag_rate, const double tolerance, const double d_min,
                               const std::string &name, const double rigid_motion_drag_rate = 0.0)
    {
      RelaxationSettings settings;
      settings.drag_rate          = drag_rate;
      settings.rigid_motion_drag_rate = rigid_motion_drag_rate;
      settings.time_step_fraction = time_step_fraction;
      settings.tolerance          = tolerance;
      settings.skin               = 0.2 * d_min;
      settings.body_force         = body_force;
      const RelaxationOutcome outcome =
        relax_to_equilibrium(system, law, contact, settings, "sample preparation: " + name);
      return {name, outcome.criterion, outcome.steps, outcome.time, outcome.unbalanced_ratio,
              outcome.kinetic_energy};
    }
  } // namespace

  void SamplePreparation::compact()
  {
    System system;
    system.particles = std::move(sample_.particles);
    const ContactLaw law = preparation_law(contact_parameters_, sample_parameters_.compaction_friction);
    // No drag: it would slow the fall and loosen the packing (1000 disks:
    // 12 times the steps, solid fraction 0.823 against 0.841). After a
    // front placement too: the dense packing must still rearrange to its
    // jammed state, and the drag made that 6.7 times slower at 4000 disks.
    // The body force is a fixed central field: the assembly as a whole
    // oscillates in it about the centre (a disk of radius R displaced by
    // delta feels -M g delta / R: angular frequency sqrt(g / R)), a rigid
    // mode the contact damping does not reach (4000 disks, random start:
    // its velocity was all the kinetic energy left in the last 2000
    // steps). After the front placement, which has no fall, a drag on the
    // rigid motion alone (translation and spin about the centre of mass),
    // critical for that mode, takes it out and no relative motion: 25425
    // against 27150 compaction steps at 4000 disks, 52450 against 57700 at
    // 20000 (means over 4 and 3 seeds). Not after the random placement:
    // there it cost steps (35660 against 29325 at 4000 disks, 4 seeds).
    const double rigid_motion_drag = sample_parameters_.placement == Placement::front ?
                                       2.0 * std::sqrt(body_force_ / packed_radius_) :
                                       0.0;
    result_.stages.push_back(run_stage(system, law, contact_parameters_, body_force_, 0.0,
                                       compaction_tolerance, sample_parameters_.minimum_diameter,
                                       "compaction", rigid_motion_drag));
    sample_.particles = std::move(system.particles);
  }

  void SamplePreparation::cut_circle()
  {
    Particles &p = sample_.particles;
    // The centre: the assembly's area-weighted centroid.
    double area = 0.0, cx = 0.0, cy = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        const double a = disk_area(p.diameter[k]);
        area += a;
        cx += a * p.x[k];
        cy += a * p.y[k];
      }
    cx /= area;
    cy /= area;
    std::vector<std::size_t> order(p.size());
    std::iota(order.begin(), order.end(), 0);
    const auto distance = [&](const std::size_t k) { return std::hypot(p.x[k] - cx, p.y[k] - cy); };
    std::stable_sort(order.begin(), order.end(),
                     [&](const std::size_t a, const std::size_t b) { return distance(a) < distance(b); });
    const std::size_t n = sample_parameters_.particles;
    if (order.size() <= n)
      throw std::logic_error("sample preparation: the assembly has no disk to cut away");
    // The circle between the last disk kept and the first removed.
    sample_.initial_radius = 0.5 * (distance(order[n - 1]) + distance(order[n]));
    sample_.centre_x       = 0.0;
    sample_.centre_y       = 0.0;
    Particles kept;
    kept.reserve(n);
    // Kept in order of distance; ids 0..N-1; the centre moved to the origin.
    for (std::size_t m = 0; m < n; ++m)
      {
        const std::size_t k = order[m];
        kept.add(m, p.x[k] - cx, p.y[k] - cy, p.diameter[k], sample_parameters_.density);
        kept.rotation.back() = p.rotation[k];
      }
    p = std::move(kept);
  }

  void SamplePreparation::switch_on_bonds()
  {
    // Every touching pair is bonded, with the touching state as reference:
    // edge points on the two surfaces along the line of centres (arms of
    // unit length), so each bond starts with the compaction's normal force
    // f_n = E_n overlap.
    const Particles &p = sample_.particles;
    NeighbourGrid    grid(1e-6 * sample_parameters_.minimum_diameter);
    const auto      &pairs = grid.build(p);
    Bonds           &b     = sample_.bonds;
    for (const std::uint64_t key : pairs)
      {
        const auto   i = std::uint32_t(key >> 32), j = std::uint32_t(key & 0xffffffffu);
        const double lx = p.x[j] - p.x[i], ly = p.y[j] - p.y[i];
        const double L  = std::hypot(lx, ly);
        if (L >= 0.5 * (p.diameter[i] + p.diameter[j]))
          continue;
        const double nx = lx / L, ny = ly / L;
        // The unit vectors along the normal, in each body's frame.
        const double ci = std::cos(p.rotation[i]), si = std::sin(p.rotation[i]);
        const double cj = std::cos(p.rotation[j]), sj = std::sin(p.rotation[j]);
        b.add(i, j, ci * nx + si * ny, -si * nx + ci * ny, -(cj * nx + sj * ny),
              -(-sj * nx + cj * ny), p.rotation[j] - p.rotation[i]);
      }
    body_force_ = 0.0;
  }

  void SamplePreparation::relax()
  {
    System system;
    system.particles = std::move(sample_.particles);
    system.bonds     = std::move(sample_.bonds);
    const ContactLaw law = preparation_law(contact_parameters_, contact_parameters_.friction);
    // Measured on 1000 disks: 2650 steps with the drag against 87900
    // without; 4200 and 4350 with half and twice its rate; 4000 disks: 4250.
    const double drag = slow_mode_drag_rate(system.particles,
                                            contact_parameters_.normal_stiffness,
                                            sample_.initial_radius);
    result_.stages.push_back(run_stage(system, law, contact_parameters_, 0.0, drag,
                                       sample_parameters_.equilibrium_tolerance,
                                       sample_parameters_.minimum_diameter, "relaxation"));
    result_.residual_unbalanced_ratio = result_.stages.back().unbalanced_ratio;
    sample_.particles = std::move(system.particles);
    sample_.bonds     = std::move(system.bonds);
  }

  void SamplePreparation::reset_reference()
  {
    // The reference state: at rest, unrotated, every bond formed anew in the
    // current configuration (Bonds::add puts both edge points on the
    // contact point), so every contact action is zero.
    Particles &p = sample_.particles;
    std::fill(p.vx.begin(), p.vx.end(), 0.0);
    std::fill(p.vy.begin(), p.vy.end(), 0.0);
    std::fill(p.omega.begin(), p.omega.end(), 0.0);
    std::fill(p.rotation.begin(), p.rotation.end(), 0.0);
    const Bonds old = std::move(sample_.bonds);
    sample_.bonds   = Bonds{};
    for (std::size_t k = 0; k < old.size(); ++k)
      sample_.bonds.add(p, old.i[k], old.j[k]);
    // Touching pairs that were not bonded (contacts made while relaxing)
    // would push on each other: they are bonded too, at zero action.
    NeighbourGrid grid(1e-6 * sample_parameters_.minimum_diameter);
    std::vector<std::uint64_t> bonded;
    for (std::size_t k = 0; k < sample_.bonds.size(); ++k)
      bonded.push_back(pair_key(sample_.bonds.i[k], sample_.bonds.j[k]));
    std::sort(bonded.begin(), bonded.end());
    for (const std::uint64_t key : grid.build(p))
      {
        const auto i = std::uint32_t(key >> 32), j = std::uint32_t(key & 0xffffffffu);
        if (std::binary_search(bonded.begin(), bonded.end(), key))
          continue;
        if (std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) < 0.5 * (p.diameter[i] + p.diameter[j]))
          sample_.bonds.add(p, i, j);
      }
  }
} // namespace swellcheck::dem

#include "compare/field_checks.h"

#include "compare/check_table.h"
#include "compare/elastic_moduli.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <stdexcept>

namespace swellcheck::compare
{
  std::vector<Check> uniform_field_checks(const UniformFieldInput &in)
  {
    if (in.snapshots.empty())
      throw std::invalid_argument("compare: no DEM snapshot");
    double largest = 0.0, d_max = 0.0;
    for (const auto &snapshot : in.snapshots)
      {
        for (const auto &c : snapshot.contacts)
          largest = std::max(largest, std::abs(c.normal_force));
        for (const auto &d : snapshot.disks)
          d_max = std::max(d_max, d.diameter);
      }
    // The start-up impulse: the edge must reach the speed |alpha| R0 from
    // rest, which sends a stress rho_eff c v through the sample (rho_eff the
    // areal density, c = sqrt(E / rho_eff)); on a contact of width D_max.
    const double rho     = in.density * in.solid_fraction;
    const double c       = wave_speed(in.youngs_modulus, rho);
    const double impulse = rho * c * std::abs(in.swelling_rate) * in.initial_radius * d_max;
    return {make_table_check("uniform.max_force_over_startup_impulse", largest / impulse, 0.0, 3.0),
            make_table_check("uniform.max_force_over_yield", largest / in.normal_yield_force, 0.0, 0.1)};
  }

  std::vector<Check> unloaded_checks(const std::vector<DemSnapshot> &snapshots, const std::size_t broken_bonds,
                                     const double normal_yield_force)
  {
    if (snapshots.empty())
      throw std::invalid_argument("compare: no DEM snapshot");
    const DemSnapshot &first = snapshots.front();
    std::map<std::pair<std::uint64_t, std::uint64_t>, double> initial;
    for (const auto &c : first.contacts)
      initial[{std::min(c.first, c.second), std::max(c.first, c.second)}] = c.normal_force;
    double radius_strain = 0.0, force_change = 0.0;
    for (const auto &snapshot : snapshots)
      {
        radius_strain = std::max(radius_strain, std::abs(snapshot.radius / first.radius - 1.0));
        for (const auto &c : snapshot.contacts)
          {
            // A contact that was not there at t = 0 started from no force.
            const auto found = initial.find({std::min(c.first, c.second), std::max(c.first, c.second)});
            force_change = std::max(force_change,
                                    std::abs(c.normal_force - (found == initial.end() ? 0.0 : found->second)));
          }
      }
    return {make_table_check("unloaded.broken_bonds", double(broken_bonds), 0.0, 0.0),
            make_table_check("unloaded.max_radius_strain", radius_strain, 0.0, 1e-9),
            make_table_check("unloaded.max_force_change_over_yield", force_change / normal_yield_force, 0.0, 1e-9)};
  }

  std::vector<Check> single_particle_checks(const DemSnapshot &final_state,
                                            const std::uint64_t particle, const double swelling_rate)
  {
    const double sign = swelling_rate > 0.0 ? 1.0 : -1.0; // expected sign of the radial forces
    std::set<std::uint64_t> neighbours;
    std::size_t radial = 0, radial_expected = 0;
    double      radial_sum = 0.0;
    for (const auto &c : final_state.contacts)
      if (c.bonded && (c.first == particle || c.second == particle))
        {
          neighbours.insert(c.first == particle ? c.second : c.first);
          ++radial;
          radial_expected += sign * c.normal_force > 0.0;
          radial_sum += std::abs(c.normal_force);
        }
    if (radial == 0)
      throw std::invalid_argument("compare: the swelling particle " + std::to_string(particle) +
                                  " has no bond");
    // The ring: bonds around the particle, not its own, whose contact point
    // lies within two diameters of its centre and whose normal is mostly
    // orthoradial (|n . e_r| < 1/2): the "rings of contiguous particles"
    // whose length the swelling increases.
    Point  centre;
    double diameter = 0.0;
    for (std::size_t k = 0; k < final_state.disks.size(); ++k)
      if (k < final_state.ids.size() && final_state.ids[k] == particle)
        centre = {final_state.disks[k].x, final_state.disks[k].y}, diameter = final_state.disks[k].diameter;
    double      ring_sum = 0.0;
    std::size_t ring     = 0;
    for (const auto &c : final_state.contacts)
      {
        if (!c.bonded || c.first == particle || c.second == particle)
          continue;
        const double rx = c.position.x - centre.x, ry = c.position.y - centre.y;
        const double r = std::hypot(rx, ry), l = std::hypot(c.lx, c.ly);
        if (r > 2.0 * diameter || r == 0.0 || l == 0.0)
          continue;
        if (std::abs((rx * c.lx + ry * c.ly) / (r * l)) < 0.5)
          {
            ring_sum += c.normal_force;
            ++ring;
          }
      }
    const double radial_mean = radial_sum / radial;
    // Fewer than three ring bonds: nothing to judge, the check fails (NaN).
    const double ring_mean = ring >= 3 ? ring_sum / ring : std::nan("");
    return {make_table_check("single_particle.radial_bonds_with_expected_sign",
                             double(radial_expected) / radial, 1.0, 0.0),
            make_table_check("single_particle.ring_mean_force_over_radial", -sign * ring_mean / radial_mean,
                             0.0, 0.0)};
  }
} // namespace swellcheck::compare

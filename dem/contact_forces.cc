#include "dem/contact_forces.h"

#include "dem/contact_damping.h"
#include "dem/series_expansions.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace swellcheck::dem
{
  ContactLaw make_contact_law(const ContactParameters &p)
  {
    ContactLaw law;
    law.stiffness     = {p.normal_stiffness, p.tangential_stiffness, p.rotational_stiffness};
    law.strength      = {p.normal_yield_force, p.tangential_yield_force, p.yield_moment};
    law.friction      = {p.normal_stiffness, p.tangential_stiffness, p.friction};
    law.damping_ratio = p.damping_ratio;
    return law;
  }

  namespace
  {
    void evaluate_frictional(System &s, const std::size_t k, const ContactLaw &law,
                             const double time_step, ContactEvaluation &e,
                             std::vector<ContactRecord> *records)
    {
      const Particles &p = s.particles;
      const std::uint32_t i = s.contacts.i[k], j = s.contacts.j[k];
      const double lx = p.x[j] - p.x[i], ly = p.y[j] - p.y[i];
      const double radius_i = 0.5 * p.diameter[i], radius_j = 0.5 * p.diameter[j];
      // Repulsion acts on the overlap beyond the reference of a broken bond
      // (frictional_contacts.h); it follows the radii.
      const double unloaded = 1.0 - s.contacts.reference_overlap[k];
      const double reach = unloaded * (radius_i + radius_j);
      double &history = s.contacts.tangential_displacement[k];
      const double length_squared = lx * lx + ly * ly;
      if (length_squared >= reach * reach && history == 0.0)
        return; // the common case: a candidate that does not touch
      const double length = std::sqrt(length_squared);
      const double nx = lx / length, ny = ly / length, tx = -ny, ty = nx;
      const double overlap = reach - length;
      // Contact point in the middle of the geometric overlap (or gap).
      const double geometric_overlap = radius_i + radius_j - length;
      const double arm_i = radius_i - 0.5 * geometric_overlap, arm_j = radius_j - 0.5 * geometric_overlap;

      // xi's increment: drift velocities of the material points at the
      // contact point, over the step that moved the positions.
      const double sliding_rate = (p.vx[j] - p.vx[i]) * tx + (p.vy[j] - p.vy[i]) * ty -
                                  p.omega[j] * arm_j - p.omega[i] * arm_i;
      const double overlap_rate =
        0.5 * unloaded * (s.swelling_rate[i] * p.diameter[i] + s.swelling_rate[j] * p.diameter[j]) -
        ((s.vx_predicted[j] - s.vx_predicted[i]) * nx + (s.vy_predicted[j] - s.vy_predicted[i]) * ny);
      const double damping =
        law.damping_ratio > 0.0 ?
          viscous_coefficient(law.damping_ratio, law.friction.normal_stiffness,
                              normal_mode_mass(p.mass[i], p.mass[j])) :
          0.0;
      const FrictionalAction a = evaluate_frictional_contact(
        overlap, overlap_rate, sliding_rate * time_step, history, damping, law.friction);
      history = a.tangential_displacement;
      e.friction_dissipation += a.dissipated;
      if (!a.touching)
        return;
      ++e.touching_contacts;
      e.elastic_frictional_energy += a.energy;

      const double fx = a.normal_force * nx + a.tangential_force * tx;
      const double fy = a.normal_force * ny + a.tangential_force * ty;
      ParticleLoads &loads = s.loads;
      loads.fx[j] += fx;
      loads.fy[j] += fy;
      loads.fx[i] -= fx;
      loads.fy[i] -= fy;
      // Arms along n: only f_t has a moment, about both centres.
      loads.torque[j] -= arm_j * a.tangential_force;
      loads.torque[i] -= arm_i * a.tangential_force;
      // U_n = E_n overlap^2 / 2 and d(overlap)/dD = (1 - reference)/2.
      loads.energy_per_diameter[i] += 0.5 * unloaded * a.elastic_normal_force;
      loads.energy_per_diameter[j] += 0.5 * unloaded * a.elastic_normal_force;
      const double damping_force = a.normal_force - a.elastic_normal_force;
      e.damping_power += damping_force * ((s.vx_predicted[j] - s.vx_predicted[i]) * nx +
                                          (s.vy_predicted[j] - s.vy_predicted[i]) * ny);
      if (records)
        records->push_back({p.id[i], p.id[j], false, a.elastic_normal_force, a.tangential_force, 0.0,
                            std::numeric_limits<double>::quiet_NaN(), fx, fy,
                            p.x[i] + arm_i * nx, p.y[i] + arm_i * ny, lx, ly});
    }
  } // namespace

  void refresh_bond_damping(System &s, const ContactLaw &law)
  {
    const Particles &p = s.particles;
    Bonds &b = s.bonds;
    for (std::size_t k = 0; k < b.size(); ++k)
      {
        const std::uint32_t i = b.i[k], j = b.j[k];
        // Edge-point arms: |arm| radii from the centres.
        const double arm_i = 0.5 * p.diameter[i] * std::hypot(b.arm_i_x[k], b.arm_i_y[k]);
        const double arm_j = 0.5 * p.diameter[j] * std::hypot(b.arm_j_x[k], b.arm_j_y[k]);
        b.damping_normal[k] = viscous_coefficient(law.damping_ratio, law.stiffness.normal,
                                                  normal_mode_mass(p.mass[i], p.mass[j]));
        b.damping_tangential[k] =
          viscous_coefficient(law.damping_ratio, law.stiffness.tangential,
                              tangential_mode_mass(p.mass[i], p.mass[j], p.inertia[i], p.inertia[j], arm_i, arm_j));
        b.damping_rotational[k] = viscous_coefficient(law.damping_ratio, law.stiffness.rotational,
                                                      normal_mode_mass(p.inertia[i], p.inertia[j]));
      }
    b.damping_current = true;
  }

  ContactEvaluation evaluate_contacts(System &s,
                                      const ContactLaw &law,
                                      const double time_step,
                                      const double time,
                                      const std::uint64_t step,
                                      std::vector<BreakRecord> &breaks,
                                      std::vector<ContactRecord> *records)
  {
    ContactEvaluation e;
    Particles &p = s.particles;
    ParticleLoads &loads = s.loads;
    const std::size_t n = p.size();
    s.packed.resize(n);
    s.packed_loads.assign(n, PackedLoad{0.0, 0.0, 0.0, 0.0});
    for (std::size_t k = 0; k < n; ++k)
      {
        PackedParticle &q = s.packed[k];
        q.x = p.x[k];
        q.y = p.y[k];
        sincos_of_small(p.rotation[k], q.sin_rotation, q.cos_rotation);
        q.rotation = p.rotation[k];
        q.radius = 0.5 * p.diameter[k];
        q.vx = s.vx_predicted[k];
        q.vy = s.vy_predicted[k];
        q.omega = s.omega_predicted[k];
        q.swelling_rate = s.swelling_rate[k];
      }
    loads.set_zero();
    if (!s.bonds.damping_current)
      refresh_bond_damping(s, law);

    std::vector<ContactRecord> frictional_records;
    std::vector<ContactRecord> *friction_out = records ? &frictional_records : nullptr;
    const std::size_t existing_contacts = s.contacts.size();
    for (std::size_t k = 0; k < existing_contacts; ++k)
      evaluate_frictional(s, k, law, time_step, e, friction_out);

    const bool damped = law.damping_ratio > 0.0;
    const YieldSurface surface(law.strength);
    std::vector<std::size_t> broken;
    std::vector<double>      broken_normal_displacement; // d_n of each broken bond at rupture
    Bonds &b = s.bonds;
    // Local sums (kept in registers, not in e, which the frictional
    // evaluation also writes).
    double max_zeta = e.max_zeta, max_tensile = 0.0, sum_tensile = 0.0, bond_energy = 0.0;
    double damping_power = 0.0, breaking_release = 0.0;
    std::uint64_t tensile_bonds = 0;
    for (std::size_t k = 0; k < b.size(); ++k)
      {
        const std::uint32_t i = b.i[k], j = b.j[k];
        const PackedParticle &P_i = s.packed[i], &P_j = s.packed[j];
        const BondEnd end_i{P_i.x, P_i.y, P_i.cos_rotation, P_i.sin_rotation, P_i.rotation, P_i.radius,
                            b.arm_i_x[k], b.arm_i_y[k]};
        const BondEnd end_j{P_j.x, P_j.y, P_j.cos_rotation, P_j.sin_rotation, P_j.rotation, P_j.radius,
                            b.arm_j_x[k], b.arm_j_y[k]};
        const BondAction a = evaluate_bond(end_i, end_j, b.rotation_reference[k], law.stiffness);
        // zeta on the spring actions, not on the (numerical) damping forces.
        const double zeta = bond_yield_function(a, surface);
        if (zeta >= 0.0)
          {
            // Irreversible rupture: recorded here, the only place bonds break.
            breaks.push_back({time, step, p.id[i], p.id[j], a.contact_x, a.contact_y, 0.0,
                              a.f_n, a.f_t, a.moment, zeta,
                              surface.dominant(a.f_n, a.f_t, a.moment)});
            breaking_release += a.energy;
            broken.push_back(k);
            broken_normal_displacement.push_back(a.d_n);
            continue;
          }
        max_zeta = std::max(max_zeta, zeta);
        if (a.f_n < 0.0)
          {
            ++tensile_bonds;
            max_tensile = std::max(max_tensile, -a.f_n);
            sum_tensile -= a.f_n;
          }
        bond_energy += a.energy;

        double fx = a.force_x, fy = a.force_y;
        double torque_i = a.torque_i, torque_j = a.torque_j;
        if (damped)
          {
            // Rate of the edge points' relative displacement, with the
            // velocities at the evaluation time and the swelling of the radii.
            const double vpi_x = P_i.vx - P_i.omega * a.edge_i_y + P_i.swelling_rate * a.edge_i_x;
            const double vpi_y = P_i.vy + P_i.omega * a.edge_i_x + P_i.swelling_rate * a.edge_i_y;
            const double vpj_x = P_j.vx - P_j.omega * a.edge_j_y + P_j.swelling_rate * a.edge_j_x;
            const double vpj_y = P_j.vy + P_j.omega * a.edge_j_x + P_j.swelling_rate * a.edge_j_y;
            const double rel_x = vpj_x - vpi_x, rel_y = vpj_y - vpi_y;
            const double tx = -a.ny, ty = a.nx;
            const double rate_n = rel_x * a.nx + rel_y * a.ny;
            const double rate_t = rel_x * tx + rel_y * ty;
            const double rate_rotation = P_j.omega - P_i.omega;
            const double c_n = b.damping_normal[k], c_t = b.damping_tangential[k], c_r = b.damping_rotational[k];
            const double dfx = -(c_n * rate_n * a.nx + c_t * rate_t * tx);
            const double dfy = -(c_n * rate_n * a.ny + c_t * rate_t * ty);
            const double damping_moment = c_r * rate_rotation; // on i; minus on j
            // Damping forces act at the contact point.
            const double cj_x = a.contact_x - P_j.x, cj_y = a.contact_y - P_j.y;
            const double ci_x = a.contact_x - P_i.x, ci_y = a.contact_y - P_i.y;
            const double dtorque_j = cj_x * dfy - cj_y * dfx - damping_moment;
            const double dtorque_i = -(ci_x * dfy - ci_y * dfx) + damping_moment;
            damping_power += dfx * (P_j.vx - P_i.vx) +
                               dfy * (P_j.vy - P_i.vy) +
                               dtorque_j * P_j.omega + dtorque_i * P_i.omega;
            fx += dfx;
            fy += dfy;
            torque_i += dtorque_i;
            torque_j += dtorque_j;
          }
        PackedLoad &L_i = s.packed_loads[i], &L_j = s.packed_loads[j];
        L_j.fx += fx;
        L_j.fy += fy;
        L_i.fx -= fx;
        L_i.fy -= fy;
        L_i.torque += torque_i;
        L_j.torque += torque_j;
        L_i.energy_per_diameter += a.energy_per_diameter_i;
        L_j.energy_per_diameter += a.energy_per_diameter_j;
        if (records)
          records->push_back({p.id[i], p.id[j], true, a.f_n, a.f_t, a.moment, zeta, fx, fy,
                              a.contact_x, a.contact_y, p.x[j] - p.x[i], p.y[j] - p.y[i]});
      }

    for (std::size_t k = 0; k < n; ++k)
      {
        const PackedLoad &L = s.packed_loads[k];
        loads.fx[k] += L.fx;
        loads.fy[k] += L.fy;
        loads.torque[k] += L.torque;
        loads.energy_per_diameter[k] += L.energy_per_diameter;
      }
    e.max_zeta = max_zeta;
    e.max_tensile_force = max_tensile;
    e.sum_tensile_force = sum_tensile;
    e.tensile_bonds = tensile_bonds;
    e.elastic_bond_energy = bond_energy;
    e.damping_power += damping_power;
    e.breaking_release += breaking_release;

    // Broken bonds become frictional contacts, evaluated in this same pass
    // with a fresh tangential history.
    const std::size_t first_new_contact = s.contacts.size();
    for (std::size_t m = broken.size(); m-- > 0;)
      {
        // The contact's reference: the centre distance at which the bond's
        // normal spring was unloaded at the moment of rupture, L + d_n, so
        // that its overlap beyond it is the bond's d_n and the normal force
        // is continuous. (The reference of the edge points alone, r_i (1 -
        // |arm_i|) + r_j (1 - |arm_j|), is the same for unrotated disks, but
        // rolling, which only E_gamma resists, turns the edge points off the
        // line of centres: the centres then come closer than the edge points
        // say, and a rupture released a repulsion that no spring had stored.)
        const std::size_t k = broken[m];
        const std::uint32_t i = b.i[k], j = b.j[k];
        const double radius_i = 0.5 * p.diameter[i], radius_j = 0.5 * p.diameter[j];
        const double length    = std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]);
        const double reference = radius_i + radius_j - length - broken_normal_displacement[m];
        s.contacts.add(i, j, 0.0, reference / (radius_i + radius_j), true);
        b.remove(k);
      }
    for (std::size_t k = first_new_contact; k < s.contacts.size(); ++k)
      {
        const double before = e.elastic_frictional_energy;
        evaluate_frictional(s, k, law, 0.0, e, friction_out);
        e.breaking_release -= e.elastic_frictional_energy - before;
      }
    if (records)
      records->insert(records->end(), frictional_records.begin(), frictional_records.end());
    return e;
  }
} // namespace swellcheck::dem

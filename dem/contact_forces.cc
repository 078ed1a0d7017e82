#include "dem/contact_forces.h"

#include "dem/contact_damping.h"
#include "dem/series_expansions.h"
#include "dem/simd.h"
#include "dem/threads.h"

#include <algorithm>
#include <cmath>
#include <cstring>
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
    /// evaluate_frictional's sums over a block of contacts.
    struct FrictionalSums
    {
      double        elastic_frictional_energy = 0.0;
      double        damping_power             = 0.0;
      double        friction_dissipation      = 0.0;
      std::uint64_t touching_contacts         = 0;
    };

    /// Contact k's action: advances its tangential history, adds to `sums`,
    /// appends its record, and returns whether it touches, with its loads
    /// on its two particles in `out`.
    bool evaluate_frictional(System &s, const std::size_t k, const ContactLaw &law,
                             const double time_step, FrictionalSums &sums, FrictionalLoad &out,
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
        return false; // the common case: a candidate that does not touch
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
      sums.friction_dissipation += a.dissipated;
      if (!a.touching)
        return false;
      ++sums.touching_contacts;
      sums.elastic_frictional_energy += a.energy;

      const double fx = a.normal_force * nx + a.tangential_force * tx;
      const double fy = a.normal_force * ny + a.tangential_force * ty;
      // Arms along n: only f_t has a moment, about both centres. U_n = E_n
      // overlap^2 / 2 and d(overlap)/dD = (1 - reference)/2.
      out = {fx, fy, arm_i * a.tangential_force, arm_j * a.tangential_force,
             0.5 * unloaded * a.elastic_normal_force};
      const double damping_force = a.normal_force - a.elastic_normal_force;
      sums.damping_power += damping_force * ((s.vx_predicted[j] - s.vx_predicted[i]) * nx +
                                             (s.vy_predicted[j] - s.vy_predicted[i]) * ny);
      if (records)
        records->push_back({p.id[i], p.id[j], false, a.elastic_normal_force, a.tangential_force, 0.0,
                            std::numeric_limits<double>::quiet_NaN(), fx, fy,
                            p.x[i] + arm_i * nx, p.y[i] + arm_i * ny, lx, ly});
      return true;
    }

    /// Contact k's loads added to its particles' (+ on j, - on i; both
    /// torques -), in the order a loop over the contacts adds them.
    void add_frictional_load(ParticleLoads &loads, const std::uint32_t i, const std::uint32_t j,
                             const FrictionalLoad &f)
    {
      loads.fx[j] += f.fx;
      loads.fy[j] += f.fy;
      loads.fx[i] -= f.fx;
      loads.fy[i] -= f.fy;
      loads.torque[j] -= f.torque_j;
      loads.torque[i] -= f.torque_i;
      loads.energy_per_diameter[i] += f.energy_per_diameter;
      loads.energy_per_diameter[j] += f.energy_per_diameter;
    }

    void add_sums(ContactEvaluation &e, const FrictionalSums &sums)
    {
      e.friction_dissipation += sums.friction_dissipation;
      e.touching_contacts += sums.touching_contacts;
      e.elastic_frictional_energy += sums.elastic_frictional_energy;
      e.damping_power += sums.damping_power;
    }

    /// Contact k's loads into its two slots of the particles' incidence:
    /// on i the opposite of f and i's torque, on j f and j's torque.
    void store_frictional_load(FrictionalContacts &c, const std::size_t k, const FrictionalLoad &f)
    {
      c.entry_load[c.slot[2 * k]]     = {-f.fx, -f.fy, -f.torque_i, f.energy_per_diameter};
      c.entry_load[c.slot[2 * k + 1]] = {f.fx, f.fy, -f.torque_j, f.energy_per_diameter};
    }

    void clear_frictional_load(FrictionalContacts &c, const std::size_t k)
    {
      c.entry_load[c.slot[2 * k]]     = {0.0, 0.0, 0.0, 0.0};
      c.entry_load[c.slot[2 * k + 1]] = {0.0, 0.0, 0.0, 0.0};
    }

    /// Adds each particle's frictional loads, in ascending contact order
    /// (the order of a serial loop over the contacts), to its loads: its
    /// slots are contiguous, those of contacts that do not act hold zeros.
    void gather_frictional_loads(const FrictionalContacts &c, ParticleLoads &loads, const std::size_t particle)
    {
      double fx = loads.fx[particle], fy = loads.fy[particle], torque = loads.torque[particle];
      double energy = loads.energy_per_diameter[particle];
      const EntryLoad *const slots = c.entry_load.data();
      for (std::uint32_t m = c.incidence.offsets[particle]; m < c.incidence.offsets[particle + 1]; ++m)
        {
          fx += slots[m].fx;
          fy += slots[m].fy;
          torque += slots[m].torque;
          energy += slots[m].energy_per_diameter;
        }
      loads.fx[particle]                  = fx;
      loads.fy[particle]                  = fy;
      loads.torque[particle]              = torque;
      loads.energy_per_diameter[particle] = energy;
    }

    /// Candidates of [begin, end) that may act (acting[k - begin] != 0): the
    /// test that opens evaluate_frictional, over many candidates at once so
    /// that it vectorises, and with a margin of 1e-12 of the reach so that
    /// it flags every candidate that test would let through (which then
    /// decides exactly).
    void flag_acting_candidates(const std::size_t begin, const std::size_t end, const std::uint32_t *__restrict ci,
                                const std::uint32_t *__restrict cj, const double *__restrict x,
                                const double *__restrict y, const double *__restrict diameter,
                                const double *__restrict reference_overlap, const double *__restrict history,
                                unsigned char *__restrict acting)
    {
#pragma omp simd
      for (std::size_t k = begin; k < end; ++k)
        {
          const std::uint32_t i = ci[k], j = cj[k];
          const double lx = x[j] - x[i], ly = y[j] - y[i];
          const double reach = (1.0 - reference_overlap[k]) * 0.5 * (diameter[i] + diameter[j]) * (1.0 + 1e-12);
          acting[k - begin] = (lx * lx + ly * ly < reach * reach) | (history[k] != 0.0);
        }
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

  namespace
  {
    /// Sums and extremes of one block of bonds.
    struct BondBlockSums
    {
      double bond_energy = 0.0, damping_power = 0.0, sum_tensile = 0.0, max_tensile = 0.0;
      double max_zeta_intact = -1.0;   ///< over the bonds that hold
      double max_zeta = -1.0;          ///< over all: >= 0 when one broke
      std::uint64_t tensile_bonds = 0;
    };

    /// A particle's fields as the bond law reads them, for one bond end
    /// (T = double) or for four (T = Double4, simd.h).
    template <typename T>
    struct ParticleLanes
    {
      T x, y, cos_rotation, sin_rotation, rotation, radius, vx, vy, omega, swelling_rate;
    };

    inline ParticleLanes<double> lanes_of(const PackedParticle &P)
    {
      return {P.x, P.y, P.cos_rotation, P.sin_rotation, P.rotation, P.radius, P.vx, P.vy, P.omega, P.swelling_rate};
    }

    /// The records of particles index[0..3], each loaded as its three groups
    /// of four and transposed into lanes (12 loads and 22 shuffles, where
    /// the compiler's field-by-field lane inserts took 40 scalar loads and
    /// about 30 inserts).
    inline ParticleLanes<Double4> lanes_of(const PackedParticle *const P, const std::uint32_t *const index)
    {
      const PackedParticle &p0 = P[index[0]], &p1 = P[index[1]], &p2 = P[index[2]], &p3 = P[index[3]];
      ParticleLanes<Double4> l;
      l.x = load4(&p0.x);
      l.y = load4(&p1.x);
      l.cos_rotation = load4(&p2.x);
      l.sin_rotation = load4(&p3.x);
      transpose4(l.x, l.y, l.cos_rotation, l.sin_rotation);
      l.rotation = load4(&p0.rotation);
      l.radius = load4(&p1.rotation);
      l.vx = load4(&p2.rotation);
      l.vy = load4(&p3.rotation);
      transpose4(l.rotation, l.radius, l.vx, l.vy);
      transpose4_first_two(load4(&p0.omega), load4(&p1.omega), load4(&p2.omega), load4(&p3.omega), l.omega,
                           l.swelling_rate);
      return l;
    }

    /// The law (bond_law.h) on two particles and a bond's body-frame arms
    /// and rotation reference: the one expression the bond loop (four bonds
    /// at a time, and one at a time for the rest) and bond_action() evaluate.
    template <typename T>
    inline BondActionOf<T> evaluate_lanes_bond(const ParticleLanes<T> &P_i, const ParticleLanes<T> &P_j,
                                               const T arm_i_x, const T arm_i_y, const T arm_j_x, const T arm_j_y,
                                               const T rotation_reference, const BondStiffness &stiffness)
    {
      const BondEndOf<T> end_i{P_i.x, P_i.y, P_i.cos_rotation, P_i.sin_rotation, P_i.rotation, P_i.radius,
                               arm_i_x, arm_i_y};
      const BondEndOf<T> end_j{P_j.x, P_j.y, P_j.cos_rotation, P_j.sin_rotation, P_j.rotation, P_j.radius,
                               arm_j_x, arm_j_y};
      return evaluate_bond(end_i, end_j, rotation_reference, stiffness);
    }

    /// What one bond (T = double) or four (T = Double4) exert in an
    /// evaluation, with the terms of the block's sums.
    template <typename T>
    struct BondOutcome
    {
      T zeta, tension, tensile, energy, damping_power;
      T on_i[4], on_j[4]; ///< EndLoad's fields: fx, fy, torque, energy_per_diameter
    };

    /// Whether any lane of a comparison holds (one bond: the bool itself).
    inline bool any_lane(const bool holds)
    {
      return holds;
    }
    template <typename Mask>
    inline bool any_lane(const Mask holds)
    {
      return (holds[0] | holds[1] | holds[2] | holds[3]) != 0;
    }

    /// Four bonds go as one: a rupture is a factor 0 on the bond's loads
    /// (the caller records it after the loop), applied only when a lane
    /// breaks (a factor 1 would leave every bit as it is).
    template <bool damped, typename T>
    inline BondOutcome<T> bond_outcome(const ParticleLanes<T> &P_i, const ParticleLanes<T> &P_j, const T arm_i_x,
                                       const T arm_i_y, const T arm_j_x, const T arm_j_y, const T reference,
                                       const T c_n, const T c_t, const T c_r, const BondStiffness &stiffness,
                                       const YieldSurface &surface)
    {
      const BondActionOf<T> a =
        evaluate_lanes_bond(P_i, P_j, arm_i_x, arm_i_y, arm_j_x, arm_j_y, reference, stiffness);
      const T zero = splat<T>(0.0), one = splat<T>(1.0);
      BondOutcome<T> o;
      // zeta on the spring actions, not on the (numerical) damping forces.
      o.zeta = bond_yield_function(a, surface);
      // A NaN is no rupture (the stability check stops the run) and no
      // tension.
      const auto breaking = o.zeta >= zero;
      o.tensile = a.f_n < zero ? one : zero;
      o.tension = a.f_n < zero ? -a.f_n : zero;
      o.energy = a.energy;
      o.damping_power = zero;

      T fx = a.force_x, fy = a.force_y;
      T torque_i = a.torque_i, torque_j = a.torque_j;
      if constexpr (damped)
        {
          // Rate of the edge points' relative displacement, with the
          // velocities at the evaluation time and the swelling of the radii.
          const T vpi_x = P_i.vx - P_i.omega * a.edge_i_y + P_i.swelling_rate * a.edge_i_x;
          const T vpi_y = P_i.vy + P_i.omega * a.edge_i_x + P_i.swelling_rate * a.edge_i_y;
          const T vpj_x = P_j.vx - P_j.omega * a.edge_j_y + P_j.swelling_rate * a.edge_j_x;
          const T vpj_y = P_j.vy + P_j.omega * a.edge_j_x + P_j.swelling_rate * a.edge_j_y;
          const T rel_x = vpj_x - vpi_x, rel_y = vpj_y - vpi_y;
          const T tx = -a.ny, ty = a.nx;
          const T rate_n = rel_x * a.nx + rel_y * a.ny;
          const T rate_t = rel_x * tx + rel_y * ty;
          const T rate_rotation = P_j.omega - P_i.omega;
          const T dfx = -(c_n * rate_n * a.nx + c_t * rate_t * tx);
          const T dfy = -(c_n * rate_n * a.ny + c_t * rate_t * ty);
          const T damping_moment = c_r * rate_rotation; // on i; minus on j
          // Damping forces act at the contact point.
          const T cj_x = a.contact_x - P_j.x, cj_y = a.contact_y - P_j.y;
          const T ci_x = a.contact_x - P_i.x, ci_y = a.contact_y - P_i.y;
          const T dtorque_j = cj_x * dfy - cj_y * dfx - damping_moment;
          const T dtorque_i = -(ci_x * dfy - ci_y * dfx) + damping_moment;
          const T power = dfx * (P_j.vx - P_i.vx) + dfy * (P_j.vy - P_i.vy) + dtorque_j * P_j.omega +
                          dtorque_i * P_i.omega;
          o.damping_power = power;
          fx += dfx;
          fy += dfy;
          torque_i += dtorque_i;
          torque_j += dtorque_j;
        }
      // On i: minus the force on j (x - y is x + (-y) exactly).
      o.on_i[0] = -fx;
      o.on_i[1] = -fy;
      o.on_i[2] = torque_i;
      o.on_i[3] = a.energy_per_diameter_i;
      o.on_j[0] = fx;
      o.on_j[1] = fy;
      o.on_j[2] = torque_j;
      o.on_j[3] = a.energy_per_diameter_j;
      if (any_lane(breaking))
        {
          const T keep = breaking ? zero : one;
          o.tensile *= keep;
          o.tension *= keep;
          o.energy *= keep;
          o.damping_power *= keep;
          for (int f = 0; f < 4; ++f)
            {
              o.on_i[f] *= keep;
              o.on_j[f] *= keep;
            }
        }
      return o;
    }

    /// The bond loop over bonds [begin, end): four bonds at a time (their
    /// particles' records transposed into lanes, their loads transposed back
    /// into EndLoad records), then one at a time for the rest. Writes every
    /// bond's loads into s.bond_loads.
    template <bool damped>
    BondBlockSums evaluate_bond_block(System &s, const BondStiffness &stiffness, const YieldSurface &surface,
                                      const std::size_t begin, const std::size_t end)
    {
      const PackedParticle *const P = s.packed.data();
      const Bonds &b = s.bonds;
      const std::uint32_t *const bond_i = b.i.data(), *const bond_j = b.j.data();
      const double *const arm_i_x = b.arm_i_x.data(), *const arm_i_y = b.arm_i_y.data();
      const double *const arm_j_x = b.arm_j_x.data(), *const arm_j_y = b.arm_j_y.data();
      const double *const reference = b.rotation_reference.data();
      const double *const c_normal = b.damping_normal.data(), *const c_tangential = b.damping_tangential.data();
      const double *const c_rotational = b.damping_rotational.data();
      BondLoads &out = s.bond_loads;
      EndLoad *const out_end = out.end.data();
      double *const out_zeta = out.zeta.data(), *const out_tension = out.tension.data();

      Double4 energy_4 = splat<Double4>(0.0), power_4 = energy_4, tension_4 = energy_4, tensile_4 = energy_4;
      std::size_t k = begin;
      for (; double4_is_native && k + 4 <= end; k += 4)
        {
          const BondOutcome<Double4> o = bond_outcome<damped>(
            lanes_of(P, bond_i + k), lanes_of(P, bond_j + k), load4(arm_i_x + k), load4(arm_i_y + k),
            load4(arm_j_x + k), load4(arm_j_y + k), load4(reference + k), load4(c_normal + k),
            load4(c_tangential + k), load4(c_rotational + k), stiffness, surface);
          energy_4 += o.energy;
          power_4 += o.damping_power;
          tension_4 += o.tension;
          tensile_4 += o.tensile; // a count, exact in a double
          store4(out_zeta + k, o.zeta);
          store4(out_tension + k, o.tension);
          Double4 i0 = o.on_i[0], i1 = o.on_i[1], i2 = o.on_i[2], i3 = o.on_i[3];
          Double4 j0 = o.on_j[0], j1 = o.on_j[1], j2 = o.on_j[2], j3 = o.on_j[3];
          transpose4(i0, i1, i2, i3); // row l: bond k + l's EndLoad on i
          transpose4(j0, j1, j2, j3);
          double *const records = &out_end[2 * k].fx;
          store4(records + 0, i0);
          store4(records + 4, j0);
          store4(records + 8, i1);
          store4(records + 12, j1);
          store4(records + 16, i2);
          store4(records + 20, j2);
          store4(records + 24, i3);
          store4(records + 28, j3);
        }
      double bond_energy = sum_of_lanes(energy_4), damping_power = sum_of_lanes(power_4);
      double sum_tensile = sum_of_lanes(tension_4), tensile_bonds = sum_of_lanes(tensile_4);
      for (; k < end; ++k)
        {
          const BondOutcome<double> o = bond_outcome<damped>(
            lanes_of(P[bond_i[k]]), lanes_of(P[bond_j[k]]), arm_i_x[k], arm_i_y[k], arm_j_x[k], arm_j_y[k],
            reference[k], c_normal[k], c_tangential[k], c_rotational[k], stiffness, surface);
          bond_energy += o.energy;
          damping_power += o.damping_power;
          sum_tensile += o.tension;
          tensile_bonds += o.tensile;
          out_zeta[k] = o.zeta;
          out_tension[k] = o.tension;
          out_end[2 * k] = {o.on_i[0], o.on_i[1], o.on_i[2], o.on_i[3]};
          out_end[2 * k + 1] = {o.on_j[0], o.on_j[1], o.on_j[2], o.on_j[3]};
        }
      // The extremes in a second, short pass.
      double max_tensile = 0.0, max_zeta_intact = -1.0, max_zeta = -1.0;
      for (std::size_t m = begin; m < end; ++m)
        {
          const double zeta = out_zeta[m];
          max_zeta = std::max(max_zeta, zeta);
          if (!(zeta >= 0.0))
            max_zeta_intact = std::max(max_zeta_intact, zeta);
          max_tensile = std::max(max_tensile, out_tension[m]);
        }
      BondBlockSums sums;
      sums.bond_energy = bond_energy;
      sums.damping_power = damping_power;
      sums.sum_tensile = sum_tensile;
      sums.max_tensile = max_tensile;
      sums.max_zeta_intact = max_zeta_intact;
      sums.max_zeta = max_zeta;
      sums.tensile_bonds = std::uint64_t(tensile_bonds);
      return sums;
    }

    /// The four doubles of an EndLoad as one vector (GCC's vector
    /// extension: one 256-bit add where the CPU has it, two 128-bit ones on
    /// plain x86-64), component by component the same sums as four scalars.
    typedef double EndLoadVector __attribute__((vector_size(sizeof(EndLoad))));
    static_assert(sizeof(EndLoad) == 4 * sizeof(double));

    /// Adds each particle's bond loads, in ascending bond order, to its loads.
    void gather_bond_loads(const Bonds &b, const BondLoads &in, ParticleLoads &loads, const std::size_t particle)
    {
      EndLoadVector sum = {0.0, 0.0, 0.0, 0.0};
      const EndLoad *const end = in.end.data();
      const std::uint32_t *const entries = b.incidence.entries.data();
      for (std::uint32_t m = b.incidence.offsets[particle]; m < b.incidence.offsets[particle + 1]; ++m)
        {
          EndLoadVector load;
          std::memcpy(&load, &end[entries[m]], sizeof load);
          sum += load;
        }
      loads.fx[particle] += sum[0];
      loads.fy[particle] += sum[1];
      loads.torque[particle] += sum[2];
      loads.energy_per_diameter[particle] += sum[3];
    }

    /// The bond loop's particle records over [begin, end): vectorised, the
    /// rotation's sine and cosine by the series for every particle, then by
    /// the library for the rare ones outside its range (series_expansions.h).
    void pack_particle_range(const std::size_t begin, const std::size_t end, const double *__restrict x,
                             const double *__restrict y, const double *__restrict rotation,
                             const double *__restrict diameter, const double *__restrict vx,
                             const double *__restrict vy, const double *__restrict omega,
                             const double *__restrict swelling_rate, PackedParticle *__restrict out)
    {
      double outside = 0.0;
      std::size_t k = begin;
      // Four particles at a time: the fields of four as lanes, transposed
      // into the records' groups of four, stored whole.
      for (; double4_is_native && k + 4 <= end; k += 4)
        {
          const Double4 theta = load4(rotation + k);
          Double4 a0 = load4(x + k), a1 = load4(y + k), a2 = cos_series(theta), a3 = sin_series(theta);
          Double4 b0 = theta, b1 = 0.5 * load4(diameter + k), b2 = load4(vx + k), b3 = load4(vy + k);
          Double4 c0 = load4(omega + k), c1 = load4(swelling_rate + k), c2 = splat<Double4>(0.0), c3 = c2;
          transpose4(a0, a1, a2, a3);
          transpose4(b0, b1, b2, b3);
          transpose4(c0, c1, c2, c3);
          const Double4 rows[12] = {a0, b0, c0, a1, b1, c1, a2, b2, c2, a3, b3, c3};
          for (int r = 0; r < 12; ++r)
            store4(&out[k].x + 4 * r, rows[r]);
          for (int l = 0; l < 4; ++l)
            outside += sincos_series_holds(theta[l]) ? 0.0 : 1.0;
        }
      // The rare rotations outside the series' range, by the library.
      if (outside > 0.0)
        for (std::size_t m = begin; m < k; ++m)
          if (!sincos_series_holds(rotation[m]))
            sincos_of_small(rotation[m], out[m].sin_rotation, out[m].cos_rotation);
      for (; k < end; ++k)
        {
          out[k] = {x[k], y[k], 0.0, 0.0, rotation[k], 0.5 * diameter[k], vx[k], vy[k], omega[k], swelling_rate[k]};
          sincos_of_small(rotation[k], out[k].sin_rotation, out[k].cos_rotation);
        }
    }

    /// The bond's full action, recomputed for the rare consumers of more
    /// than the loads (breaks, records) by the loop's expression.
    BondAction bond_action(const System &s, const std::size_t k, const BondStiffness &stiffness)
    {
      const Bonds &b = s.bonds;
      return evaluate_lanes_bond(lanes_of(s.packed[b.i[k]]), lanes_of(s.packed[b.j[k]]), b.arm_i_x[k], b.arm_i_y[k],
                                 b.arm_j_x[k], b.arm_j_y[k], b.rotation_reference[k], stiffness);
    }
  } // namespace

  void convert_broken_bond(System &s, const std::size_t k, const double normal_displacement)
  {
    // The contact's reference: the centre distance at which the bond's
    // normal spring was unloaded at the moment of rupture, L + d_n, so
    // that its overlap beyond it is the bond's d_n and the normal force
    // is continuous. (The reference of the edge points alone, r_i (1 -
    // |arm_i|) + r_j (1 - |arm_j|), is the same for unrotated disks, but
    // rolling, which only E_gamma resists, turns the edge points off the
    // line of centres: the centres then come closer than the edge points
    // say, and a rupture released a repulsion that no spring had stored.)
    Particles &p = s.particles;
    Bonds &b = s.bonds;
    const std::uint32_t i = b.i[k], j = b.j[k];
    const double radius_i = 0.5 * p.diameter[i], radius_j = 0.5 * p.diameter[j];
    const double length    = std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]);
    const double reference = radius_i + radius_j - length - normal_displacement;
    s.contacts.add(i, j, 0.0, reference / (radius_i + radius_j), true);
    b.remove(k);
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
    Bonds &b = s.bonds;
    const std::size_t n = p.size(), bond_count = b.size();
    s.packed.resize(n);
    s.bond_loads.resize(bond_count);
    loads.set_zero();
    if (!b.damping_current)
      refresh_bond_damping(s, law);
    if (!b.incidence.valid_for(n))
      b.incidence.build(b.i, b.j, n);

    // The frictional contacts by blocks of a fixed size: each block's
    // contacts' loads and sums on its own (on the DEM's threads), the sums
    // added in block order and the loads gathered particle by particle in
    // contact order: the same bits for any thread count, and the same loads
    // as a serial loop over the contacts.
    FrictionalContacts &c = s.contacts;
    const std::size_t existing_contacts = c.size();
    const std::size_t contact_blocks = reduction_blocks(existing_contacts);
    if (!c.incidence.valid_for(n))
      {
        // A new list of pairs: its incidence, each contact's two slots in
        // it, and every slot empty (no contact acted yet).
        c.incidence.build(c.i, c.j, n);
        c.slot.resize(2 * existing_contacts);
        for (std::uint32_t m = 0; m < c.incidence.entries.size(); ++m)
          c.slot[c.incidence.entries[m]] = m;
        c.entry_load.assign(2 * existing_contacts, EntryLoad{0.0, 0.0, 0.0, 0.0});
        c.acting.assign(existing_contacts, 0);
      }
    std::vector<FrictionalSums> contact_sums(contact_blocks);
    std::vector<std::vector<ContactRecord>> block_records(records ? contact_blocks : 0);
    const auto contact_block = [&](const std::size_t block) {
      const std::size_t begin = block * reduction_block;
      const std::size_t end   = std::min(existing_contacts, begin + reduction_block);
      std::vector<ContactRecord> *out = records ? &block_records[block] : nullptr;
      constexpr std::size_t candidate_block = 64;
      unsigned char may_act[candidate_block];
      for (std::size_t first = begin; first < end; first += candidate_block)
        {
          const std::size_t last = std::min(end, first + candidate_block);
          flag_acting_candidates(first, last, c.i.data(), c.j.data(), p.x.data(), p.y.data(), p.diameter.data(),
                                 c.reference_overlap.data(), c.tangential_displacement.data(), may_act);
          for (std::size_t k = first; k < last; ++k)
            {
              FrictionalLoad load;
              const bool acts = may_act[k - first] &&
                                evaluate_frictional(s, k, law, time_step, contact_sums[block], load, out);
              if (acts)
                store_frictional_load(c, k, load);
              else if (c.acting[k])
                clear_frictional_load(c, k); // acted at the last evaluation
              c.acting[k] = acts;
            }
        }
    };
    for_each_block(contact_blocks, run_in_parallel(n), contact_block);
    for (const FrictionalSums &sums : contact_sums)
      add_sums(e, sums);
    if (existing_contacts > 0)
      for_each_index(n, [&](const std::size_t k) { gather_frictional_loads(c, loads, k); });
    std::vector<ContactRecord> frictional_records; // empty unless records: no allocation
    for (auto &block : block_records)
      frictional_records.insert(frictional_records.end(), block.begin(), block.end());
    std::vector<ContactRecord> *friction_out = records ? &frictional_records : nullptr;

    const bool damped = law.damping_ratio > 0.0;
    const YieldSurface surface(law.strength);
    const std::size_t blocks = reduction_blocks(bond_count);
    std::vector<BondBlockSums> block_sums(blocks);
    // The records only the bond loop reads: none without bonds (a sample's
    // compaction, whose rolling disks would also take the library's sincos).
    if (bond_count > 0)
      for_each_range(n, [&](const std::size_t begin, const std::size_t end) {
        pack_particle_range(begin, end, p.x.data(), p.y.data(), p.rotation.data(), p.diameter.data(),
                            s.vx_predicted.data(), s.vy_predicted.data(), s.omega_predicted.data(),
                            s.swelling_rate.data(), s.packed.data());
      });
    // Blocks of bonds (their count, not the thread count, fixes the sums).
    const bool parallel_blocks = run_in_parallel(n);
    const long long block_count = (long long)blocks;
#pragma omp parallel for schedule(static) if (parallel_blocks)
    for (long long block = 0; block < block_count; ++block)
      {
        const std::size_t begin = std::size_t(block) * reduction_block;
        const std::size_t end = std::min(bond_count, begin + reduction_block);
        block_sums[block] = damped ? evaluate_bond_block<true>(s, law.stiffness, surface, begin, end) :
                                     evaluate_bond_block<false>(s, law.stiffness, surface, begin, end);
      }
    for_each_index(n, [&](const std::size_t k) { gather_bond_loads(b, s.bond_loads, loads, k); });

    // Block results in block order: the same sums for any thread count.
    double max_zeta = e.max_zeta, max_tensile = 0.0, sum_tensile = 0.0, bond_energy = 0.0;
    double damping_power = 0.0, max_zeta_all = -1.0;
    std::uint64_t tensile_bonds = 0;
    for (const BondBlockSums &sums : block_sums)
      {
        max_zeta = std::max(max_zeta, sums.max_zeta_intact);
        max_zeta_all = std::max(max_zeta_all, sums.max_zeta);
        max_tensile = std::max(max_tensile, sums.max_tensile);
        sum_tensile += sums.sum_tensile;
        bond_energy += sums.bond_energy;
        damping_power += sums.damping_power;
        tensile_bonds += sums.tensile_bonds;
      }
    e.max_zeta = max_zeta;
    e.max_tensile_force = max_tensile;
    e.sum_tensile_force = sum_tensile;
    e.tensile_bonds = tensile_bonds;
    e.elastic_bond_energy = bond_energy;
    e.damping_power += damping_power;

    // Irreversible rupture: recorded here, the only place bonds break, in
    // bond order.
    std::vector<std::size_t> broken;
    std::vector<double>      broken_normal_displacement; // d_n of each broken bond at rupture
    if (max_zeta_all >= 0.0)
      for (std::size_t k = 0; k < bond_count; ++k)
        {
          const double zeta = s.bond_loads.zeta[k];
          if (!(zeta >= 0.0))
            continue;
          const BondAction a = bond_action(s, k, law.stiffness);
          breaks.push_back({time, step, p.id[b.i[k]], p.id[b.j[k]], a.contact_x, a.contact_y, 0.0, a.f_n, a.f_t,
                            a.moment, zeta, surface.dominant(a.f_n, a.f_t, a.moment)});
          e.breaking_release += a.energy;
          broken.push_back(k);
          broken_normal_displacement.push_back(a.d_n);
        }
    if (records)
      for (std::size_t k = 0; k < bond_count; ++k)
        {
          const double zeta = s.bond_loads.zeta[k];
          if (zeta >= 0.0)
            continue; // broke in this evaluation
          const std::uint32_t i = b.i[k], j = b.j[k];
          const BondAction a = bond_action(s, k, law.stiffness);
          records->push_back({p.id[i], p.id[j], true, a.f_n, a.f_t, a.moment, zeta, s.bond_loads.end[2 * k + 1].fx,
                              s.bond_loads.end[2 * k + 1].fy, a.contact_x, a.contact_y, p.x[j] - p.x[i], p.y[j] - p.y[i]});
        }

    // Broken bonds become frictional contacts, evaluated in this same pass
    // with a fresh tangential history.
    const std::size_t first_new_contact = s.contacts.size();
    for (std::size_t m = broken.size(); m-- > 0;)
      convert_broken_bond(s, broken[m], broken_normal_displacement[m]);
    for (std::size_t k = first_new_contact; k < s.contacts.size(); ++k)
      {
        FrictionalSums sums;
        FrictionalLoad load;
        if (evaluate_frictional(s, k, law, 0.0, sums, load, friction_out))
          add_frictional_load(loads, s.contacts.i[k], s.contacts.j[k], load);
        add_sums(e, sums);
        e.breaking_release -= sums.elastic_frictional_energy;
      }
    if (records)
      records->insert(records->end(), frictional_records.begin(), frictional_records.end());
    return e;
  }
} // namespace swellcheck::dem

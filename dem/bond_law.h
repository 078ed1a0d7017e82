// Elastic law of a cohesive bond (paper: f_n = E_n d_n, f_t = E_t d_t,
// M = E_gamma gamma), on the relative displacement of the two body-fixed edge
// points that coincided with the contact point when the bond formed.
//
// The law derives from the potential
//   U = E_n d_n^2 / 2 + E_t d_t^2 / 2 + E_gamma gamma^2 / 2,
//   Delta = p_j - p_i,  d_n = -Delta.n,  d_t = -Delta.t,
//   gamma = theta_j - theta_i - (theta_j - theta_i)_bonding,
// with n the unit vector from the centre of i to the centre of j and
// t = z x n. Forces and torques are minus its exact gradient, so the bond
// conserves energy and angular momentum under Verlet, and its normal
// component is exactly f_n = E_n d_n. Because n turns with the centres, the
// gradient adds a tangential "geometric" force -(E_n - E_t) d_n d_t / L,
// applied at the centres; relative to f_t it is (1 - E_t/E_n) f_n/(E_t L),
// second order in the displacements: below 1e-3 in tension for the default
// parameters (|f_n| <= f_n^y = 1e-3, E_t = 0.5, L ~ 1), growing with
// compression; it vanishes in pure shear and pure bending. f_t reported and
// used in the yield function is the spring's E_t d_t.
//
// Swapping i and j flips n, t, Delta and gamma: d_n, d_t, U and the force on
// each particle are unchanged (cf. LAMMPS issue 4945).
#pragma once

#include "dem/yield_surface.h"

#include <cmath>

namespace swellcheck::dem
{
  struct BondStiffness
  {
    double normal;     ///< E_n
    double tangential; ///< E_t
    double rotational; ///< E_gamma
  };

  /// Functions of the law's number type, lane by lane: double here, four
  /// doubles in simd.h (a specialisation found when the law is instantiated,
  /// so that only the vectorised loop's file sees the vector type).
  template <typename T>
  struct LaneMath;
  template <>
  struct LaneMath<double>
  {
    static double square_root(const double x) { return std::sqrt(x); }
  };

  /// Current state of one end of a bond; T = double for one bond, Double4
  /// (simd.h) for four bonds at once, lane by lane.
  template <typename T>
  struct BondEndOf
  {
    T x, y;                 ///< centre
    T cos_rotation, sin_rotation;
    T rotation;             ///< theta (unwrapped)
    T radius;               ///< current D/2
    T arm_x, arm_y;         ///< body-frame edge point, per radius (Bonds)
  };

  template <typename T>
  struct BondActionOf
  {
    T d_n, d_t, gamma;      ///< relative displacements (compression: d_n > 0)
    T f_n, f_t, moment;     ///< E_n d_n, E_t d_t, E_gamma gamma
    T nx, ny;               ///< unit normal, i towards j
    T force_x, force_y;     ///< total elastic force exerted on j (minus on i)
    T torque_i, torque_j;   ///< elastic torques on i and j
    T edge_i_x, edge_i_y;   ///< lab-frame offset of i's edge point from its centre
    T edge_j_x, edge_j_y;   ///< same for j
    T contact_x, contact_y; ///< midpoint of the two edge points
    T energy;               ///< U
    T energy_per_diameter_i, energy_per_diameter_j; ///< dU/dD at fixed positions
  };

  using BondEnd    = BondEndOf<double>;
  using BondAction = BondActionOf<double>;

  /// The law on one bond (T = double) or on four (T = Double4): one
  /// expression, so that the vectorised bond loop and the scalar
  /// evaluations of a bond give the same numbers.
  template <typename T>
  inline BondActionOf<T> evaluate_bond(const BondEndOf<T> &i, const BondEndOf<T> &j, const T rotation_reference,
                                       const BondStiffness &stiffness)
  {
    BondActionOf<T> a;
    // Body-frame arms turned into the lab frame (per radius), then scaled.
    const T turned_i_x = i.cos_rotation * i.arm_x - i.sin_rotation * i.arm_y;
    const T turned_i_y = i.sin_rotation * i.arm_x + i.cos_rotation * i.arm_y;
    const T turned_j_x = j.cos_rotation * j.arm_x - j.sin_rotation * j.arm_y;
    const T turned_j_y = j.sin_rotation * j.arm_x + j.cos_rotation * j.arm_y;
    a.edge_i_x = i.radius * turned_i_x;
    a.edge_i_y = i.radius * turned_i_y;
    a.edge_j_x = j.radius * turned_j_x;
    a.edge_j_y = j.radius * turned_j_y;
    const T lx = j.x - i.x, ly = j.y - i.y;
    // 1/L as L / L^2: the square root and the division run in parallel
    // (a shorter dependency chain than 1 / sqrt(L^2) in the hot loop).
    const T length_squared = lx * lx + ly * ly;
    const T inverse_length = LaneMath<T>::square_root(length_squared) * (1.0 / length_squared);
    a.nx = lx * inverse_length;
    a.ny = ly * inverse_length;
    const T tx = -a.ny, ty = a.nx;
    // Delta = p_j - p_i, written so that it is exactly zero when the edge
    // points coincide (no cancellation of the large centre coordinates).
    const T delta_x = lx + a.edge_j_x - a.edge_i_x;
    const T delta_y = ly + a.edge_j_y - a.edge_i_y;
    a.d_n   = -(delta_x * a.nx + delta_y * a.ny);
    a.d_t   = -(delta_x * tx + delta_y * ty);
    a.gamma = j.rotation - i.rotation - rotation_reference;
    a.f_n    = stiffness.normal * a.d_n;
    a.f_t    = stiffness.tangential * a.d_t;
    a.moment = stiffness.rotational * a.gamma;

    // -dU/dDelta, applied at the edge point of j (and its opposite at i's).
    const T spring_x = a.f_n * a.nx + a.f_t * tx;
    const T spring_y = a.f_n * a.ny + a.f_t * ty;
    // Turning of n with the centres: applied at the centres.
    const T geometric = (stiffness.normal - stiffness.tangential) * a.d_n * a.d_t * inverse_length;
    a.force_x = spring_x - geometric * tx;
    a.force_y = spring_y - geometric * ty;
    a.torque_j = a.edge_j_x * spring_y - a.edge_j_y * spring_x - a.moment;
    a.torque_i = -(a.edge_i_x * spring_y - a.edge_i_y * spring_x) + a.moment;
    a.contact_x = i.x + 0.5 * (lx + a.edge_i_x + a.edge_j_x);
    a.contact_y = i.y + 0.5 * (ly + a.edge_i_y + a.edge_j_y);
    a.energy = 0.5 * (a.f_n * a.d_n + a.f_t * a.d_t + a.moment * a.gamma);
    // p_i moves with D_i as edge_i / D_i = turned_i / 2; dU/dp_j = -spring.
    a.energy_per_diameter_i = 0.5 * (spring_x * turned_i_x + spring_y * turned_i_y);
    a.energy_per_diameter_j = -0.5 * (spring_x * turned_j_x + spring_y * turned_j_y);
    return a;
  }

  /// zeta of a bond's action (yield_surface.h).
  template <typename T>
  inline T bond_yield_function(const BondActionOf<T> &action, const YieldSurface &surface)
  {
    return surface.zeta(action.f_n, action.f_t, action.moment);
  }
} // namespace swellcheck::dem

// One evaluation of every contact action: bonds (bond_law.h + damping),
// their rupture (yield_surface.h), and frictional contacts (friction_law.h).
// Each pair is evaluated once and its force is applied to both particles
// with opposite signs in the same place, so action equals reaction in every
// step, including the step in which bonds break (cf. CabanaPD issue 118):
// a bond that reaches zeta >= 0 is removed and its pair is evaluated as a
// frictional contact in the same evaluation.
#pragma once

#include "dem/bond_law.h"
#include "dem/friction_law.h"
#include "dem/parameters.h"
#include "dem/records.h"
#include "dem/system.h"
#include "dem/yield_surface.h"

#include <cstdint>
#include <vector>

namespace swellcheck::dem
{
  struct ContactLaw
  {
    BondStiffness stiffness;
    YieldStrength strength;
    FrictionLaw   friction;
    double        damping_ratio;
  };

  ContactLaw make_contact_law(const ContactParameters &parameters);

  /// Sums and extremes of one evaluation.
  struct ContactEvaluation
  {
    double elastic_bond_energy       = 0.0;
    double elastic_frictional_energy = 0.0;
    /// Power of the damping forces and moments on the particles, computed
    /// with the velocities the damping used (<= 0 when it dissipates).
    double damping_power             = 0.0;
    double friction_dissipation      = 0.0; ///< lost by slip in this evaluation
    double breaking_release          = 0.0; ///< bond energy lost by ruptures
    double max_zeta                  = -1.0; ///< -1 when no bond is left
    std::uint64_t tensile_bonds      = 0;
    double max_tensile_force         = 0.0;
    double sum_tensile_force         = 0.0;
    std::uint64_t touching_contacts  = 0;
  };

  /// Recomputes the bonds' viscous coefficients from the current masses.
  void refresh_bond_damping(System &system, const ContactLaw &law);

  /// Evaluates all contacts of the system in its current state and fills
  /// system.loads. `time_step` is the step that led to this state: the
  /// tangential histories advance with the drift velocities (the particles'
  /// current velocities, the half-step ones in Verlet) times it (0: static
  /// evaluation, histories unchanged). Damping uses system.*_predicted.
  /// Broken bonds are appended to `breaks` (r_over_R left for the caller);
  /// if `records` is given it receives one ContactRecord per intact bond and
  /// touching frictional contact. Refreshes the bond damping cache first if
  /// it is not current.
  /// Bond k broke with the normal relative displacement d_n: it becomes a
  /// frictional contact (fresh tangential history) whose repulsion starts
  /// where the bond's normal spring was unloaded, so the normal force is
  /// continuous, and the bond is removed (the last bond moves into k).
  /// evaluate_contacts does this for every bond that reaches zeta >= 0; the
  /// quasi-static solver for the one bond it breaks.
  void convert_broken_bond(System &system, std::size_t k, double normal_displacement);

  ContactEvaluation evaluate_contacts(System &system,
                                      const ContactLaw &law,
                                      double time_step,
                                      double time,
                                      std::uint64_t step,
                                      std::vector<BreakRecord> &breaks,
                                      std::vector<ContactRecord> *records = nullptr);
} // namespace swellcheck::dem

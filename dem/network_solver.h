// The quasi-static network solver (DESIGN.md: Integration/method =
// quasi-static): the static equilibrium of the disks of a System under their
// current diameters, solved directly instead of by damped dynamics.
//
// Unknowns: (x, y, theta) of every disk. The residual is the DEM's own force
// evaluation at rest (evaluate_contacts with no velocity, so no damping and
// no tangential slip: broken bonds and new contacts repel without friction),
// and the disks move by Newton steps K du = f on the linearised network
// (network_stiffness.h: the bonds' normal, tangential and rotational springs
// and the touching contacts' normal ones, at the current geometry), until
// every disk's unbalanced force and torque / radius is below the tolerance.
// K leaves out the geometric stiffness of the carried actions, of relative
// size f / (E L) ~ 1e-3 here: each Newton step gains about three digits.
//
// The steps are solved by conjugate gradients preconditioned by a sparse
// Cholesky (LDL^T, METIS ordering) factorisation M of K + shift I, kept while
// the network changes. A broken bond changes K by a rank-3 term: the bonds
// broken since the factorisation are taken out of it exactly by Woodbury's
// identity (M - U U^T)^-1 = M^-1 + Z (I - U^T Z)^-1 U^T M^-1, Z = M^-1 U, U
// their scaled rows, three solves a bond, up to 30 bonds; a contact that
// closes or opens, and the geometry's drift, are left to the iterations. A
// new factorisation is made when a solve takes more than 10 iterations or
// more bonds have broken; its analysis (the ordering) is kept while the
// pattern of bonds, acting contacts and broken bonds' pairs stays.
//
// The rigid-body modes: the residual of a rotation-invariant law has no
// component along them, but K's own near-null mode is a rigid rotation only
// to O(the bonds' deformations), so a Newton step on K alone turns the
// whole sample by amounts that the next residual must undo (the iteration
// then gains a factor 2, not 1000). The solved operator is therefore
// K + E_n C C^T + 1e-12 E_n I, C the three momenta of a step (linear along
// x and y, angular about the centre of mass; orthonormal): the steps keep
// the sample's centre of mass and its angular momentum at zero, as the
// dynamics from rest do (the gradient field is fixed in space: a sample
// that drifted against it would carry a different load), and the tiny
// shift keeps a loose disk's mechanisms (zero residual) from moving. The
// factorised preconditioner is K + 1e-6 E_n I (sparse; the three rigid
// directions are a few extra iterations). These terms set the steps,
// never the equilibrium, which the exact residual
// alone decides.
//
// Each step is safeguarded: the contacts that it closes act in it (the
// step is solved again with them), it moves no disk by more than a quarter
// of the neighbour skin, and it is halved until the energy or the residual
// decreases. Near a loss of stability (a fragment the frictionless contacts
// barely hold) Newton can stall; a damped dynamic relaxation
// (static_relaxation.h) then brings the disks into its reach.
#pragma once

#include "dem/contact_forces.h"
#include "dem/neighbour_grid.h"
#include "dem/records.h"
#include "dem/system.h"

#include <cstdint>
#include <memory>

namespace swellcheck::dem
{
  /// Bond k's action in the system's current state (the law of bond_law.h).
  BondAction bond_action_of(const System &system, std::size_t k, const BondStiffness &stiffness);

  /// The intact bond nearest its yield surface: its index and zeta (-1 and
  /// no bond when none is left).
  struct MostLoadedBond
  {
    std::size_t bond = 0;
    double      zeta = -1.0;
    bool        found = false;
  };
  MostLoadedBond most_loaded_bond(const System &system, const ContactLaw &law);

  class NetworkSolver
  {
  public:
    /// `contact`: the run's; its stiffnesses are used, not its rupture, and
    /// its damping only in a stalled iteration's relaxation.
    /// `force_tolerance`: the largest unbalanced force (and torque / radius)
    /// on a disk at equilibrium.
    NetworkSolver(const ContactParameters &contact, double force_tolerance);
    ~NetworkSolver();
    NetworkSolver(const NetworkSolver &) = delete;
    NetworkSolver &operator=(const NetworkSolver &) = delete;

    /// Moves the disks (positions and rotations; diameters as they are) to
    /// the static equilibrium nearest their current state, keeping the
    /// frictional contacts up to date through `grid`. Returns the forces'
    /// evaluation at equilibrium (energies and contacts; no bond breaks
    /// here and its max_zeta is not the run's). system.loads then holds the
    /// residual loads. Throws NumericalInstability if equilibrium is not
    /// reached.
    ContactEvaluation equilibrate(System &system, NeighbourGrid &grid);

    const EquilibriumStatistics &statistics() const { return statistics_; }

  private:
    struct Factorisation;
    void relax(System &system);
    /// The bonds broken since the factorisation, taken out of it (Woodbury).
    void take_out_broken_bonds(const System &system);
    std::size_t broken_since_factorisation(const System &system) const;
    static std::size_t most_bonds_taken_out(std::size_t particles);
    ContactParameters contact_;
    ContactLaw law_at_rest_; ///< the run's stiffnesses, no damping, no rupture
    double     force_tolerance_;
    double     shift_;                ///< on the diagonal of the solved operator
    double     preconditioner_shift_; ///< on the diagonal of the factorised one
    std::unique_ptr<Factorisation> factorisation_;
    EquilibriumStatistics statistics_;
    unsigned    last_linear_iterations_ = 0; ///< of the last solve
  };
} // namespace swellcheck::dem

#include "dem/network_solver.h"

#include "dem/network_stiffness.h"
#include "dem/numerical_instability.h"
#include "dem/static_relaxation.h"

#include <iostream> // Eigen 3.4's MetisSupport uses std::cerr without including it
#include <Eigen/MetisSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace swellcheck::dem
{
  namespace
  {
    // Newton iterations before an equilibrium counts as not reached (a
    // well-posed increment takes two to five).
    constexpr unsigned most_newton_iterations = 100;
    // Each Newton step's linear solve: relative residual, and the
    // iterations after which a solve counts as failed (a new factorisation
    // then, and the solve again). An inexact Newton step: the iteration's
    // own contraction with this stiffness is about a tenth a step (the
    // linearisation leaves out the bonds' geometric terms), so a solve
    // tighter than 1e-2 buys nothing. Measured on a 20000-disk sample to
    // its first 158 breaks (the same bonds in the same order, break times
    // within 2e-11): 1e-2 took 2982 CG and 977 Newton iterations and 72
    // factorisations, 0.58 of the wall time of 1e-8 (7681, 864 and 56).
    constexpr double   linear_tolerance = 1e-2;
    constexpr unsigned most_linear_iterations   = 200;
    constexpr unsigned refactorising_iterations = 5;
    // A strength no action reaches: the residual evaluations never break a
    // bond (the run breaks them, one event at a time). 1e100, not the
    // largest double, so that its inverse and squares stay normal numbers.
    constexpr double unbreakable = 1e100;
    // The line search: the largest rotation of a disk in one step, and the
    // halvings of a step that does not lower the residual.
    constexpr double   most_turn     = 0.05;
    constexpr unsigned most_halvings = 10;
    // A Newton iteration is stalled when its line search halves the step
    // this often; after stalled_iterations of them a damped relaxation to
    // relaxation_tolerance (unbalanced over mean contact force) takes over
    // for a while, most_relaxations times per equilibrium at most.
    constexpr unsigned stalled_halvings   = 6;
    constexpr unsigned stalled_iterations = 3;
    constexpr unsigned most_relaxations   = 3;
    constexpr double   relaxation_tolerance = 1e-3;
    // Passes of a step's contact set (each a linear solve).
    constexpr unsigned most_contact_passes = 5;

    /// The sample's rigid motions over the unknowns (u, v, w of each disk):
    /// translations along x and y and the turn about the centre of mass r_c
    /// (every disk moving z x (r - r_c) and turning by 1). They load no bond
    /// and no contact.
    Eigen::Matrix<double, Eigen::Dynamic, 3> rigid_motions(const Particles &p)
    {
      const std::size_t n = p.size();
      double mass = 0.0, cx = 0.0, cy = 0.0;
      for (std::size_t k = 0; k < n; ++k)
        {
          mass += p.mass[k];
          cx += p.mass[k] * p.x[k];
          cy += p.mass[k] * p.y[k];
        }
      cx /= mass;
      cy /= mass;
      Eigen::Matrix<double, Eigen::Dynamic, 3> r = Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(3 * n, 3);
      for (std::size_t k = 0; k < n; ++k)
        {
          const Eigen::Index d = Eigen::Index(3 * k);
          r(d, 0)     = 1.0;
          r(d + 1, 1) = 1.0;
          r(d, 2)     = -(p.y[k] - cy);
          r(d + 1, 2) = p.x[k] - cx;
          r(d + 2, 2) = 1.0;
        }
      return r;
    }

    /// The three momenta of the disks' steps, as unit vectors c_m over the
    /// unknowns: the rigid motions weighted by each disk's mass (u, v) and
    /// moment of inertia (w), so that c_x.du = sum m du_x (linear momentum
    /// along x), c_y, and c_r.du = sum (m (r - r_c) x du + I w) (angular
    /// momentum about the centre of mass r_c), orthonormalised. The dynamic
    /// run, from rest and without external force, keeps all three at zero:
    /// its centre of mass stays and it does not turn; a quasi-static step
    /// keeps them too. (The gradient field is fixed in space, so a drift of
    /// the sample against it would change the load.)
    Eigen::Matrix<double, Eigen::Dynamic, 3> momentum_directions(const Particles &p,
                                                                 const Eigen::Matrix<double, Eigen::Dynamic, 3> &motions)
    {
      Eigen::Matrix<double, Eigen::Dynamic, 3> c = motions;
      for (std::size_t k = 0; k < p.size(); ++k)
        {
          const Eigen::Index d = Eigen::Index(3 * k);
          c.row(d) *= p.mass[k];
          c.row(d + 1) *= p.mass[k];
          c.row(d + 2) *= p.inertia[k];
        }
      // Gram-Schmidt (the columns are independent: three different momenta).
      for (int m = 0; m < 3; ++m)
        {
          for (int l = 0; l < m; ++l)
            c.col(m) -= c.col(l).dot(c.col(m)) * c.col(l);
          c.col(m).normalize();
        }
      return c;
    }

    /// Takes the rigid motion out of a step that carries momentum (c^T step
    /// != 0, as an inexact linear solve leaves it): step -= R a with
    /// c^T (step - R a) = 0. A rigid motion changes no force, so the
    /// residual the step was solved for is kept, and the sample's momenta
    /// stay zero to round-off however loosely each step was solved.
    void remove_momentum(Eigen::VectorXd &step, const Eigen::Matrix<double, Eigen::Dynamic, 3> &momenta,
                         const Eigen::Matrix<double, Eigen::Dynamic, 3> &motions)
    {
      const Eigen::Matrix3d pairing = momenta.transpose() * motions;
      const Eigen::Vector3d a       = pairing.partialPivLu().solve(momenta.transpose() * step);
      step -= motions * a;
    }
  } // namespace

  BondAction bond_action_of(const System &s, const std::size_t k, const BondStiffness &stiffness)
  {
    const Particles &p = s.particles;
    const Bonds &b = s.bonds;
    const auto end = [&](const std::uint32_t q, const double arm_x, const double arm_y) {
      return BondEnd{p.x[q], p.y[q], std::cos(p.rotation[q]), std::sin(p.rotation[q]), p.rotation[q],
                     0.5 * p.diameter[q], arm_x, arm_y};
    };
    return evaluate_bond(end(b.i[k], b.arm_i_x[k], b.arm_i_y[k]), end(b.j[k], b.arm_j_x[k], b.arm_j_y[k]),
                         b.rotation_reference[k], stiffness);
  }

  MostLoadedBond most_loaded_bond(const System &s, const ContactLaw &law)
  {
    const YieldSurface surface(law.strength);
    MostLoadedBond most;
    for (std::size_t k = 0; k < s.bonds.size(); ++k)
      {
        const double zeta = bond_yield_function(bond_action_of(s, k, law.stiffness), surface);
        if (!most.found || zeta > most.zeta)
          most = {k, zeta, true};
      }
    return most;
  }

  struct NetworkSolver::Factorisation
  {
    // Eigen's simplicial LDL^T in METIS's nested-dissection order (on a
    // 100000-disk lattice 37.0 M entries in L and 8.4 s against AMD's 46.3 M
    // and 14.8 s): no BLAS, so its results do not depend on a BLAS's threads. (CHOLMOD's supernodal LL^T, measured
    // on a 3200-disk network: 26 ms a factorisation against 33, but with
    // Debian's threaded OpenBLAS its bits changed with OPENBLAS_NUM_THREADS.)
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::MetisOrdering<int>> cholesky;
    std::vector<std::uint64_t> pattern; ///< the sorted pairs of the analysed pattern

    // The bonds the factorised matrix holds (sorted keys), with their scaled
    // rows then, so that the bonds broken since can be taken out of it
    // exactly: M_now = M - U U^T, U the broken bonds' scaled rows (three
    // columns a bond), solved by Woodbury's identity
    //   M_now^-1 = M^-1 + Z (I - U^T Z)^-1 U^T M^-1,  Z = M^-1 U.
    std::vector<std::uint64_t> bond_keys;
    std::vector<std::array<Eigen::Index, 6>> bond_dofs;
    std::vector<std::array<std::array<double, 6>, 3>> bond_rows;
    std::vector<char>   removed;        ///< per bond_keys entry: taken out
    std::vector<std::size_t> taken_out; ///< their indices, in order
    Eigen::MatrixXd     Z;              ///< M^-1 U, a column per row of a broken bond
    Eigen::PartialPivLU<Eigen::MatrixXd> capacitance; ///< of I - U^T Z

    /// U^T v.
    Eigen::VectorXd transposed_times(const Eigen::VectorXd &v) const
    {
      Eigen::VectorXd w(Eigen::Index(3 * taken_out.size()));
      for (std::size_t b = 0; b < taken_out.size(); ++b)
        for (int m = 0; m < 3; ++m)
          {
            double sum = 0.0;
            for (int a = 0; a < 6; ++a)
              sum += bond_rows[taken_out[b]][std::size_t(m)][std::size_t(a)] * v[bond_dofs[taken_out[b]][std::size_t(a)]];
            w[Eigen::Index(3 * b) + m] = sum;
          }
      return w;
    }

    /// M_now^-1 r.
    void solve(const Eigen::VectorXd &r, Eigen::VectorXd &z) const
    {
      z = cholesky.solve(r);
      if (!taken_out.empty())
        z += Z * capacitance.solve(transposed_times(z));
    }
  };

  NetworkSolver::NetworkSolver(const ContactParameters &contact, const double force_tolerance)
    : contact_(contact)
    , law_at_rest_(make_contact_law(contact))
    , force_tolerance_(force_tolerance)
    , shift_(1e-12 * contact.normal_stiffness)
    , preconditioner_shift_(1e-6 * contact.normal_stiffness)
  {
    if (!(force_tolerance > 0.0))
      throw std::invalid_argument("NetworkSolver: the force tolerance must be > 0");
    law_at_rest_.damping_ratio = 0.0;
    law_at_rest_.strength      = {unbreakable, unbreakable, unbreakable};
  }

  NetworkSolver::~NetworkSolver() = default;

  ContactEvaluation NetworkSolver::equilibrate(System &s, NeighbourGrid &grid)
  {
    ++statistics_.solves;
    Particles &p = s.particles;
    const std::size_t n = p.size();
    const Eigen::Index dofs = Eigen::Index(3 * n);
    Eigen::VectorXd force(dofs), step(dofs);
    std::vector<BreakRecord> none;
    const auto factorise = [&](const LinearisedNetwork &network) {
      const auto start = std::chrono::steady_clock::now();
      if (!factorisation_)
        factorisation_ = std::make_unique<Factorisation>();
      // The pattern is that of the bonds, the acting contacts and the
      // broken bonds' pairs (kept as zeros when they do not act, so that a
      // break leaves the pattern as it was): the analysis (METIS's ordering,
      // the elimination tree) is kept until a contact starts or stops acting.
      // (All candidate pairs in the pattern kept it longer but grew L by 65%
      // on a 20000-disk sample.)
      std::vector<std::uint64_t> pairs = network.pattern_keys();
      const Eigen::SparseMatrix<double> matrix = network.assemble(preconditioner_shift_);
      if (pairs != factorisation_->pattern)
        {
          factorisation_->cholesky.analyzePattern(matrix);
          factorisation_->pattern = std::move(pairs);
          ++statistics_.analyses;
        }
      factorisation_->cholesky.factorize(matrix);
      if (factorisation_->cholesky.info() != Eigen::Success)
        throw NumericalInstability("quasi-static solver: the factorisation of the network's stiffness failed");
      ++statistics_.factorisations;
      statistics_.factor_nonzeros = std::size_t(factorisation_->cholesky.matrixL().nestedExpression().nonZeros());
      // Its bonds, sorted by pair, with their rows.
      Factorisation &f = *factorisation_;
      std::vector<std::size_t> order(network.bonds());
      for (std::size_t k = 0; k < order.size(); ++k)
        order[k] = k;
      std::sort(order.begin(), order.end(), [&](const std::size_t a, const std::size_t b) {
        return pair_key(s.bonds.i[a], s.bonds.j[a]) < pair_key(s.bonds.i[b], s.bonds.j[b]);
      });
      f.bond_keys.resize(order.size());
      f.bond_dofs.resize(order.size());
      f.bond_rows.resize(order.size());
      for (std::size_t k = 0; k < order.size(); ++k)
        {
          f.bond_keys[k] = pair_key(s.bonds.i[order[k]], s.bonds.j[order[k]]);
          network.bond_scaled_rows(order[k], f.bond_dofs[k], f.bond_rows[k]);
        }
      f.removed.assign(order.size(), 0);
      f.taken_out.clear();
      f.Z.resize(0, 0);

      statistics_.factorisation_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    // One evaluation of the exact residual: the forces into `force`, the
    // largest (torques per radius) and the sum of squares, the line search's merit.
    struct Residual
    {
      ContactEvaluation evaluation;
      double            largest, merit;
    };
    const auto evaluate = [&]() {
      update_frictional_contacts(s, grid);
      Residual r{evaluate_contacts(s, law_at_rest_, 0.0, 0.0, 0, none), 0.0, 0.0};
      if (!none.empty())
        throw std::logic_error("quasi-static solver: a residual evaluation broke a bond");
      const ParticleLoads &loads = s.loads;
      for (std::size_t k = 0; k < n; ++k)
        {
          const double torque_per_radius = loads.torque[k] / (0.5 * p.diameter[k]);
          force[Eigen::Index(3 * k)]     = loads.fx[k];
          force[Eigen::Index(3 * k + 1)] = loads.fy[k];
          force[Eigen::Index(3 * k + 2)] = loads.torque[k];
          r.largest = std::max({r.largest, std::abs(loads.fx[k]), std::abs(loads.fy[k]), std::abs(torque_per_radius)});
          r.merit += loads.fx[k] * loads.fx[k] + loads.fy[k] * loads.fy[k] + torque_per_radius * torque_per_radius;
        }
      return r;
    };
    Residual current = evaluate();
    std::vector<double> x0, y0, rotation0;
    unsigned stalled = 0, relaxations = 0;
    for (unsigned iteration = 0;; ++iteration)
      {
        const double largest = current.largest;
        if (!std::isfinite(largest))
          throw NumericalInstability("quasi-static solver: the unbalanced forces are no longer finite");
        if (largest <= force_tolerance_)
          return current.evaluation;
        if (iteration == most_newton_iterations)
          {
            std::ostringstream message;
            message << "quasi-static solver: no equilibrium after " << most_newton_iterations
                    << " Newton iterations (largest unbalanced force " << largest << ", tolerance "
                    << force_tolerance_ << "): the network may have lost its stability "
                                           "(Integration/equilibrium tolerance, or the dynamic method)";
            throw EquilibriumLost(message.str());
          }
        ++statistics_.newton_iterations;

        // The contacts' overlaps (< 0: a gap) and normals now, and which
        // act in the step: the touching ones at first, then those whose
        // overlap the step leaves positive (a semi-smooth Newton step on
        // the piecewise-linear repulsion, E_n max(0, overlap): a step that
        // closes a gap meets the contact instead of passing through it).
        const FrictionalContacts &c = s.contacts;
        const double kn = law_at_rest_.stiffness.normal;
        std::vector<double> overlap(c.size()), normal_x(c.size()), normal_y(c.size());
        std::vector<char> acting(c.size());
        for (std::size_t k = 0; k < c.size(); ++k)
          {
            const std::uint32_t i = c.i[k], j = c.j[k];
            const double lx = p.x[j] - p.x[i], ly = p.y[j] - p.y[i], length = std::hypot(lx, ly);
            overlap[k]  = (1.0 - c.reference_overlap[k]) * 0.5 * (p.diameter[i] + p.diameter[j]) - length;
            normal_x[k] = lx / length;
            normal_y[k] = ly / length;
            acting[k]   = overlap[k] > 0.0;
          }
        LinearisedNetwork network(p, s.bonds, law_at_rest_.stiffness);
        const Eigen::Matrix<double, Eigen::Dynamic, 3> motions = rigid_motions(p);
        const Eigen::Matrix<double, Eigen::Dynamic, 3> rigid   = momentum_directions(p, motions);
        const double penalty = kn;
        const auto apply = [&](const Eigen::VectorXd &v, Eigen::VectorXd &y) {
          network.apply(v, y);
          y += shift_ * v + penalty * (rigid * (rigid.transpose() * v));
        };
        const auto precondition = [&](const Eigen::VectorXd &r, Eigen::VectorXd &z) {
          factorisation_->solve(r, z);
        };
        step.setZero();
        Eigen::VectorXd rhs(dofs);
        for (unsigned pass = 0; pass < most_contact_passes; ++pass)
          {
            network.clear_contacts();
            rhs = force;
            for (std::size_t k = 0; k < c.size(); ++k)
              {
                const bool touching = overlap[k] > 0.0;
                if (acting[k])
                  network.add_contact(c.i[k], c.j[k], normal_x[k], normal_y[k]);
                else if (c.broken_bond[k])
                  network.add_pattern_pair(c.i[k], c.j[k]);
                if (bool(acting[k]) == touching)
                  continue;
                // The model's force E_n (overlap - c.du) differs from the
                // residual's by E_n overlap c: added for a gap that closes,
                // removed for a touching contact that opens.
                const double f = (acting[k] ? 1.0 : -1.0) * kn * overlap[k];
                const Eigen::Index di = 3 * Eigen::Index(c.i[k]), dj = 3 * Eigen::Index(c.j[k]);
                rhs[dj] += f * normal_x[k];
                rhs[dj + 1] += f * normal_y[k];
                rhs[di] -= f * normal_x[k];
                rhs[di + 1] -= f * normal_y[k];
              }
            // A new factorisation when the last solve on the old one took
            // more than refactorising_iterations (each break since adds about
            // three); counts, not timings, so that the bits do not depend on
            // the machine. (Measured at the solve tolerance 1e-8: a budget
            // of 10 spent before each new factorisation, then the solve
            // again, wasted it at every one; a threshold of 20 halved the
            // factorisations but added 70% of iterations; a threshold from
            // the factorisation's operation count overrated it against the
            // memory-bound solves. At 1e-2, thresholds 3 / 5 / 7 / 10 took
            // 269 / 72 / 22 / 15 factorisations and 0.92 / 0.58 / 0.66 /
            // 0.78 of 1e-8's wall time.)
            if (!factorisation_ || last_linear_iterations_ > refactorising_iterations ||
                broken_since_factorisation(s) > most_bonds_taken_out(n))
              factorise(network);
            take_out_broken_bonds(s);
            ConjugateGradientsOutcome solve =
              conjugate_gradients(apply, precondition, rhs, step, linear_tolerance, most_linear_iterations);
            statistics_.linear_iterations += solve.iterations;
            if (!(solve.relative_residual <= linear_tolerance))
              {
                // The network has drifted far from the factorised one.
                factorise(network);
                solve = conjugate_gradients(apply, precondition, rhs, step, linear_tolerance, most_linear_iterations);
                statistics_.linear_iterations += solve.iterations;
              }
            last_linear_iterations_ = solve.iterations;
            remove_momentum(step, rigid, motions);
            bool changed = false;
            for (std::size_t k = 0; k < c.size(); ++k)
              {
                const Eigen::Index di = 3 * Eigen::Index(c.i[k]), dj = 3 * Eigen::Index(c.j[k]);
                const double after = overlap[k] + normal_x[k] * (step[di] - step[dj]) +
                                     normal_y[k] * (step[di + 1] - step[dj + 1]);
                if ((after > 0.0) != bool(acting[k]))
                  {
                    acting[k] = after > 0.0;
                    changed   = true;
                  }
              }
            if (!changed)
              break;
          }
        // A step moves no disk by more than a quarter of the neighbour skin
        // nor turns one by more than 0.05 rad (the linearisation's range:
        // a step on a mechanism, a loose disk or fragment that the contacts
        // alone hold, may be far larger), and is halved until the residual
        // decreases (at most most_halvings times: then taken as it is).
        double largest_move = 0.0, largest_turn = 0.0;
        for (std::size_t k = 0; k < n; ++k)
          {
            largest_move = std::max(largest_move, std::hypot(step[Eigen::Index(3 * k)], step[Eigen::Index(3 * k + 1)]));
            largest_turn = std::max(largest_turn, std::abs(step[Eigen::Index(3 * k + 2)]));
          }
        double scale = std::min({1.0, 0.25 * grid.skin() / largest_move, most_turn / largest_turn});
        x0 = p.x;
        y0 = p.y;
        rotation0 = p.rotation;
        for (unsigned halving = 0;; ++halving)
          {
            for (std::size_t k = 0; k < n; ++k)
              {
                p.x[k]        = x0[k] + scale * step[Eigen::Index(3 * k)];
                p.y[k]        = y0[k] + scale * step[Eigen::Index(3 * k + 1)];
                p.rotation[k] = rotation0[k] + scale * step[Eigen::Index(3 * k + 2)];
              }
            Residual trial = evaluate();
            const double energy = current.evaluation.elastic_bond_energy + current.evaluation.elastic_frictional_energy;
            const double trial_energy = trial.evaluation.elastic_bond_energy + trial.evaluation.elastic_frictional_energy;
            // The energy decides far from equilibrium (where the residual
            // may rise along a descent direction: a contact closes), the
            // residual near it (where the energy's change is round-off).
            if (trial.merit < current.merit || trial_energy < energy - 1e-12 * std::abs(energy) ||
                halving == most_halvings)
              {
                current = trial;
                break;
              }
            ++statistics_.halvings;
            scale *= 0.5;
            if (halving + 1 == stalled_halvings)
              ++stalled;
          }
        // Newton has stalled: the network near a loss of stability (a
        // fragment that the frictionless contacts barely hold, a chain
        // that buckles), where the nearest equilibrium is not in reach of
        // its steps. Damped dynamics find it, as the dynamic method would;
        // Newton then finishes.
        if (stalled >= stalled_iterations && relaxations < most_relaxations)
          {
            relax(s);
            ++relaxations;
            stalled = 0;
            current = evaluate();
          }
      }
  }

  void NetworkSolver::relax(System &s)
  {
    ++statistics_.relaxations;
    const Particles &p = s.particles;
    double cx = 0.0, cy = 0.0, radius = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        cx += p.x[k] / double(p.size());
        cy += p.y[k] / double(p.size());
      }
    for (std::size_t k = 0; k < p.size(); ++k)
      radius = std::max(radius, std::hypot(p.x[k] - cx, p.y[k] - cy) + 0.5 * p.diameter[k]);
    RelaxationSettings settings;
    settings.tolerance = relaxation_tolerance;
    settings.drag_rate = slow_mode_drag_rate(p, contact_.normal_stiffness, radius);
    // Damped, and unbreakable: the run breaks bonds, one event at a time.
    ContactLaw law = law_at_rest_;
    law.damping_ratio = contact_.damping_ratio;
    try
      {
        relax_to_equilibrium(s, law, contact_, settings, "quasi-static solver (damped relaxation of a stalled Newton iteration)");
      }
    catch (const std::runtime_error &error)
      {
        throw EquilibriumLost(error.what());
      }
    Particles &q = s.particles;
    std::fill(q.vx.begin(), q.vx.end(), 0.0);
    std::fill(q.vy.begin(), q.vy.end(), 0.0);
    std::fill(q.omega.begin(), q.omega.end(), 0.0);
    s.set_predicted_velocities_to_current();
  }

  std::size_t NetworkSolver::most_bonds_taken_out(const std::size_t particles)
  {
    // Z's columns: at most 30 bonds, and at most 64 MB.
    return std::max<std::size_t>(1, std::min<std::size_t>(30, std::size_t(64e6) / (72 * std::max<std::size_t>(1, particles))));
  }

  std::size_t NetworkSolver::broken_since_factorisation(const System &s) const
  {
    return factorisation_ ? factorisation_->bond_keys.size() - s.bonds.size() : 0;
  }

  void NetworkSolver::take_out_broken_bonds(const System &s)
  {
    Factorisation &f = *factorisation_;
    if (f.bond_keys.size() == s.bonds.size())
      return; // none broken since
    // Bonds only break between factorisations: those of then not in the
    // system now.
    std::vector<std::uint64_t> now(s.bonds.size());
    for (std::size_t k = 0; k < s.bonds.size(); ++k)
      now[k] = pair_key(s.bonds.i[k], s.bonds.j[k]);
    std::sort(now.begin(), now.end());
    const std::size_t before = f.taken_out.size();
    std::size_t at = 0;
    for (std::size_t k = 0; k < f.bond_keys.size(); ++k)
      {
        while (at < now.size() && now[at] < f.bond_keys[k])
          ++at;
        const bool present = at < now.size() && now[at] == f.bond_keys[k];
        if (!present && !f.removed[k])
          {
            f.removed[k] = 1;
            f.taken_out.push_back(k);
          }
      }
    if (f.taken_out.size() == before)
      return;
    // Z's new columns, M^-1 u for each row of each newly broken bond.
    const Eigen::Index dofs = f.cholesky.rows();
    const Eigen::Index columns = Eigen::Index(3 * f.taken_out.size());
    f.Z.conservativeResize(dofs, columns);
    Eigen::VectorXd u(dofs);
    for (std::size_t b = before; b < f.taken_out.size(); ++b)
      for (int m = 0; m < 3; ++m)
        {
          u.setZero();
          for (int a = 0; a < 6; ++a)
            u[f.bond_dofs[f.taken_out[b]][std::size_t(a)]] += f.bond_rows[f.taken_out[b]][std::size_t(m)][std::size_t(a)];
          f.Z.col(Eigen::Index(3 * b) + m) = f.cholesky.solve(u);
        }
    // I - U^T Z.
    Eigen::MatrixXd C = Eigen::MatrixXd::Identity(columns, columns);
    for (Eigen::Index c = 0; c < columns; ++c)
      C.col(c) -= f.transposed_times(f.Z.col(c));
    f.capacitance.compute(C);
    statistics_.bonds_taken_out += f.taken_out.size() - before;
  }
} // namespace swellcheck::dem

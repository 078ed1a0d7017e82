// The deal.II radial finite-element solve of the rate problem (see
// continuum/rate_exact.md for the equations). The only deal.II translation
// unit of the continuum library.
//
// Formulation (updated Lagrangian, the mesh follows the material):
//   state y = [sigma_rr at the quadrature points, sigma_tt at the quadrature
//              points, current positions x of the nodes].
// At each right-hand-side evaluation the current geometry is the
// isoparametric map r(X) = sum_j x_j phi_j(X) of the reference mesh, so the
// quadrature points are material points. The linear rate-equilibrium problem
//   int [C (v' w' + nu v w'/r + nu v' w/r + v w/r^2)
//        - sigma_rr w' v/r - sigma_tt w v'/r] r dr
//     = int C (1 + nu) s_dot (w' + w/r) r dr,         v(0) = 0,
// (the time derivative of the weak equilibrium along material points: the
// last two terms of the left-hand side are the convective terms the paper's
// Eq. 7 drops) is solved for the velocity v; then
//   d sigma_rr/dt = -C (v' + nu v/r) + C (1 + nu) s_dot,
//   d sigma_tt/dt = -C (v/r + nu v') + C (1 + nu) s_dot,   dx/dt = v,
// with s_dot = alpha r / R0 and (C, nu) the plane stiffness and Poisson
// ratio of continuum/plane_moduli.h.

#include "continuum/plane_moduli.h"
#include "continuum/radial_fe_solver.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>
#include <deal.II/sundials/arkode.h>
#include <deal.II/sundials/ida.h>

#include <arkode/arkode_arkstep.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace swellcheck::continuum
{
  namespace
  {
    // The stop handler of both time-integration drivers, ARKode
    // (RadialFESolver::integrate) and IDA (RadialFESolver::integrate_ida).
    // A right-hand-side or residual evaluation that finds the state unusable
    // records why with stop() and hands its status back to SUNDIALS; each
    // driver's solver_should_restart callback calls stop_if_short(), which
    // turns a recorded stop, or a solve that ended short of its target, into
    // the std::runtime_error the run reports.
    struct StopHandler
    {
      // How blowup_reason() prints R and the guard ratio, as each caller
      // always has: std::to_string (fixed, 6 decimals; evaluate_rates) or the
      // stream default (6 significant digits; dae_residual).
      enum class NumberFormat
      {
        fixed,
        general
      };

      const Parameters &parameters;
      std::string       failure; ///< why the run stopped; empty while it goes on

      // Empty while R is finite and within blowup_radius_ratio * R0,
      // otherwise the reason to stop.
      std::string blowup_reason(double R, NumberFormat format) const;

      // Records the stop at time t in `failure`; returns the status that is
      // unrecoverable for ARKode and IDA.
      int stop(double t, const std::string &why);

      // For solver_should_restart: false (no restart) if nothing was recorded
      // and the solve reached target; otherwise throws std::runtime_error with
      // the recorded reason or, failing that, "fe: <driver> stopped at t = ...
      // before t = <target>" followed by what `detail` writes.
      bool stop_if_short(const char *driver, double t, double target,
                         const std::function<void(std::ostream &)> &detail) const;
    };

    std::string StopHandler::blowup_reason(const double R, const NumberFormat format) const
    {
      if (std::isfinite(R) && !(R > parameters.blowup_radius_ratio * parameters.initial_radius))
        return {};
      const auto number = [format](const double x) {
        if (format == NumberFormat::fixed)
          return std::to_string(x);
        std::ostringstream text;
        text << x;
        return text.str();
      };
      return "the sample radius R = " + number(R) + " exceeds the blow-up guard " +
             number(parameters.blowup_radius_ratio) +
             " R0: R(t) blows up at a finite time for swelling";
    }

    int StopHandler::stop(const double t, const std::string &why)
    {
      std::ostringstream message;
      message.precision(10);
      message << "fe: integration stopped at t = " << t
              << " (alpha t = " << parameters.swelling_rate * t << "): " << why;
      failure = message.str();
      return -1; // unrecoverable for ARKode and IDA
    }

    bool StopHandler::stop_if_short(const char *driver, const double t, const double target,
                                    const std::function<void(std::ostream &)> &detail) const
    {
      if (failure.empty() && t >= target * (1.0 - 1e-12))
        return false;
      std::ostringstream message;
      message.precision(10);
      if (!failure.empty())
        message << failure;
      else
        {
          message << "fe: " << driver << " stopped at t = " << t
                  << " (alpha t = " << parameters.swelling_rate * t << ") before t = " << target;
          detail(message);
        }
      if (parameters.swelling_rate > 0.0)
        message << " (swelling: the paper's R(t) blows up at t* = 3/(2 alpha) = "
                << paper_blowup_time(parameters) << ")";
      throw std::runtime_error(message.str());
    }

    class RadialFESolver
    {
    public:
      explicit RadialFESolver(const Parameters &parameters);

      FESolution run(const std::vector<double> &output_times);

      ManufacturedVelocityErrors run_manufactured(const ManufacturedVelocityProblem &problem);

    private:
      void make_grid();
      void setup_system();
      void cache_reference_shape_data();
      dealii::Vector<double> initial_state() const;
      bool assemble_rate_system(const dealii::Vector<double>        &state,
                                const ManufacturedVelocityProblem *manufactured);
      void solve_velocity();
      // The stop checks of evaluate_rates and dae_residual: the blow-up guard
      // on R, then assemble_rate_system (false: the mesh folded). 0, or
      // stop_handler.stop()'s status.
      int  check_state(double t, const dealii::Vector<double> &state,
                       StopHandler::NumberFormat format);
      int  evaluate_rates(double t, const dealii::Vector<double> &state,
                          dealii::Vector<double> &rates);
      void rates_from_velocity(const dealii::Vector<double> &state,
                               const dealii::Vector<double> &nodal_velocity,
                               dealii::Vector<double>       &rates) const;
      int  dae_residual(double t, const dealii::Vector<double> &y,
                        const dealii::Vector<double> &y_dot, dealii::Vector<double> &residual);
      void integrate_ida(const std::vector<double> &output_times, FESolution &solution);
      void integrate(const std::vector<double> &output_times, FESolution &solution);
      FESnapshot sample(double t, const dealii::Vector<double> &state) const;

      std::size_t sigma_tt_index(const std::size_t point) const { return n_points + point; }
      std::size_t position_index(const dealii::types::global_dof_index dof) const
      {
        return 2 * n_points + dof;
      }

      const Parameters  parameters;
      const PlaneModuli moduli;

      dealii::Triangulation<1>          triangulation;
      const dealii::FE_Q<1>             fe;
      dealii::DoFHandler<1>             dof_handler;
      const dealii::QGauss<1>           quadrature;
      dealii::AffineConstraints<double> constraints;
      dealii::SparsityPattern           sparsity_pattern;
      dealii::SparseMatrix<double>      rate_matrix;
      dealii::Vector<double>            rate_rhs;
      dealii::Vector<double>            velocity;
      dealii::SparseDirectUMFPACK       direct_solver;

      // Reference-mesh data: the quadrature points are material points.
      unsigned int n_cells = 0, n_q = 0, dofs_per_cell = 0;
      std::size_t  n_points = 0;
      std::vector<dealii::types::global_dof_index> cell_dofs;
      std::vector<double> shape_value, shape_dX; // [(cell * n_q + q) * dofs_per_cell + i]
      std::vector<double> reference_JxW, reference_X;
      std::vector<double> vertex_X;
      std::vector<dealii::Point<1>> support_points;

      long        velocity_solves = 0;
      long        residual_evaluations = 0;
      StopHandler stop_handler{parameters, {}};
      dealii::LAPACKFullMatrix<double> dae_jacobian; // IDA: dense difference-quotient Jacobian
    };

    RadialFESolver::RadialFESolver(const Parameters &parameters)
      : parameters(parameters)
      , moduli(plane_moduli(parameters))
      , fe(parameters.element_degree)
      , dof_handler(triangulation)
      , quadrature(parameters.element_degree + 1)
    {
      // In a Debug build deal.II's SUNDIALS wrappers assert on a negative
      // solver status, which by default aborts the process; thrown instead,
      // it becomes the stop integrate() and integrate_ida() report, as in
      // Release. Process-wide: every failed deal.II assertion throws.
      dealii::deal_II_exceptions::disable_abort_on_exception();
      validate(parameters);
      make_grid();
      setup_system();
      cache_reference_shape_data();
    }

    void RadialFESolver::make_grid()
    {
      dealii::GridGenerator::hyper_cube(triangulation, 0.0, parameters.initial_radius);
      triangulation.refine_global(parameters.refinements);
    }

    void RadialFESolver::setup_system()
    {
      dof_handler.distribute_dofs(fe);
      constraints.clear();
      // u(0) = 0, hence v(0) = 0 at the centre (boundary id 0 in 1D).
      dealii::VectorTools::interpolate_boundary_values(dof_handler, 0,
                                                       dealii::Functions::ZeroFunction<1>(),
                                                       constraints);
      constraints.close();
      dealii::DynamicSparsityPattern dsp(dof_handler.n_dofs());
      dealii::DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
      sparsity_pattern.copy_from(dsp);
      rate_matrix.reinit(sparsity_pattern);
      rate_rhs.reinit(dof_handler.n_dofs());
      velocity.reinit(dof_handler.n_dofs());
      support_points.resize(dof_handler.n_dofs());
      dealii::DoFTools::map_dofs_to_support_points(dealii::MappingQ1<1>(), dof_handler,
                                                   support_points);
    }

    void RadialFESolver::cache_reference_shape_data()
    {
      n_cells       = triangulation.n_active_cells();
      n_q           = quadrature.size();
      dofs_per_cell = fe.n_dofs_per_cell();
      n_points      = std::size_t(n_cells) * n_q;
      cell_dofs.resize(std::size_t(n_cells) * dofs_per_cell);
      shape_value.resize(n_points * dofs_per_cell);
      shape_dX.resize(n_points * dofs_per_cell);
      reference_JxW.resize(n_points);
      reference_X.resize(n_points);

      // Cells sorted by position, centre first, so that snapshots are ordered.
      std::vector<typename dealii::DoFHandler<1>::active_cell_iterator> cells;
      for (const auto &cell : dof_handler.active_cell_iterators())
        cells.push_back(cell);
      std::sort(cells.begin(), cells.end(), [](const auto &a, const auto &b) {
        return a->vertex(0)[0] < b->vertex(0)[0];
      });

      dealii::FEValues<1> fe_values(fe, quadrature,
                                    dealii::update_values | dealii::update_gradients |
                                      dealii::update_quadrature_points |
                                      dealii::update_JxW_values);
      std::vector<dealii::types::global_dof_index> local_dofs(dofs_per_cell);
      vertex_X.clear();
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          fe_values.reinit(cells[c]);
          cells[c]->get_dof_indices(local_dofs);
          vertex_X.push_back(cells[c]->vertex(0)[0]);
          for (unsigned int i = 0; i < dofs_per_cell; ++i)
            cell_dofs[c * dofs_per_cell + i] = local_dofs[i];
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const std::size_t point = std::size_t(c) * n_q + q;
              reference_JxW[point]    = fe_values.JxW(q);
              reference_X[point]      = fe_values.quadrature_point(q)[0];
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  shape_value[point * dofs_per_cell + i] = fe_values.shape_value(i, q);
                  shape_dX[point * dofs_per_cell + i]    = fe_values.shape_grad(i, q)[0];
                }
            }
        }
      vertex_X.push_back(cells.back()->vertex(1)[0]);
    }

    dealii::Vector<double> RadialFESolver::initial_state() const
    {
      // Stress free, every node at its material position.
      dealii::Vector<double> state(2 * n_points + dof_handler.n_dofs());
      for (dealii::types::global_dof_index dof = 0; dof < dof_handler.n_dofs(); ++dof)
        state[position_index(dof)] = support_points[dof][0];
      return state;
    }

    bool RadialFESolver::assemble_rate_system(const dealii::Vector<double>        &state,
                                              const ManufacturedVelocityProblem *manufactured)
    {
      const double C = moduli.stiffness, nu = moduli.poisson;
      const double metric_gradient = parameters.swelling_rate / parameters.initial_radius;
      rate_matrix = 0.0;
      rate_rhs    = 0.0;
      dealii::FullMatrix<double> cell_matrix(dofs_per_cell, dofs_per_cell);
      dealii::Vector<double>     cell_rhs(dofs_per_cell);
      std::vector<dealii::types::global_dof_index> local_dofs(dofs_per_cell);
      std::vector<double> test_r(dofs_per_cell), test_over_r(dofs_per_cell);
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          cell_matrix = 0.0;
          cell_rhs    = 0.0;
          for (unsigned int i = 0; i < dofs_per_cell; ++i)
            local_dofs[i] = cell_dofs[c * dofs_per_cell + i];
          for (unsigned int q = 0; q < n_q; ++q)
            {
              const std::size_t point = std::size_t(c) * n_q + q;
              const double     *phi   = &shape_value[point * dofs_per_cell];
              const double     *dphi  = &shape_dX[point * dofs_per_cell];
              double r = 0.0, r_X = 0.0;
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  r += state[position_index(local_dofs[i])] * phi[i];
                  r_X += state[position_index(local_dofs[i])] * dphi[i];
                }
              if (!(r_X > 0.0) || !(r > 0.0))
                return false;
              const double weight = r * r_X * reference_JxW[point]; // r dr
              const double s_rr   = state[point];
              const double s_tt   = state[sigma_tt_index(point)];
              const double s_dot  = metric_gradient * r;
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  test_r[i]      = dphi[i] / r_X;
                  test_over_r[i] = phi[i] / r;
                }
              for (unsigned int i = 0; i < dofs_per_cell; ++i)
                {
                  for (unsigned int j = 0; j < dofs_per_cell; ++j)
                    cell_matrix(i, j) +=
                      (C * (test_r[j] * test_r[i] + nu * test_over_r[j] * test_r[i] +
                            nu * test_r[j] * test_over_r[i] + test_over_r[j] * test_over_r[i]) -
                       s_rr * test_r[i] * test_over_r[j] - s_tt * test_over_r[i] * test_r[j]) *
                      weight;
                  cell_rhs(i) += C * (1.0 + nu) * s_dot * (test_r[i] + test_over_r[i]) * weight;
                  if (manufactured)
                    cell_rhs(i) -= manufactured->body_force_rate(r) * phi[i] * weight;
                }
            }
          constraints.distribute_local_to_global(cell_matrix, cell_rhs, local_dofs, rate_matrix,
                                                 rate_rhs);
        }
      if (manufactured)
        {
          // Traction-rate term R P_R w(R) of the outer node (w = 1 there).
          const auto outer = cell_dofs[(n_cells - 1) * dofs_per_cell + 1];
          rate_rhs[outer] -= state[position_index(outer)] * manufactured->boundary_traction_rate;
        }
      return true;
    }

    void RadialFESolver::solve_velocity()
    {
      direct_solver.initialize(rate_matrix);
      direct_solver.vmult(velocity, rate_rhs);
      constraints.distribute(velocity);
      ++velocity_solves;
    }

    int RadialFESolver::check_state(const double t, const dealii::Vector<double> &state,
                                    const StopHandler::NumberFormat format)
    {
      const auto   outer_dof = cell_dofs[(n_cells - 1) * dofs_per_cell + 1];
      const double R         = state[position_index(outer_dof)];
      if (const std::string why = stop_handler.blowup_reason(R, format); !why.empty())
        return stop_handler.stop(t, why);
      if (!assemble_rate_system(state, nullptr))
        return stop_handler.stop(t, "the mesh folded over (dr/dX <= 0 at a quadrature point)");
      return 0;
    }

    int RadialFESolver::evaluate_rates(const double t, const dealii::Vector<double> &state,
                                       dealii::Vector<double> &rates)
    {
      if (const int status = check_state(t, state, StopHandler::NumberFormat::fixed); status != 0)
        return status;
      solve_velocity();
      rates_from_velocity(state, velocity, rates);
      for (const double rate : rates)
        if (!std::isfinite(rate))
          return stop_handler.stop(t, "the rates are not finite");
      return 0;
    }

    void RadialFESolver::rates_from_velocity(const dealii::Vector<double> &state,
                                             const dealii::Vector<double> &nodal_velocity,
                                             dealii::Vector<double>       &rates) const
    {
      // Rate Hooke law (R1 of rate_exact.md) at the quadrature points, dx/dt = v.
      const double C = moduli.stiffness, nu = moduli.poisson;
      const double metric_gradient = parameters.swelling_rate / parameters.initial_radius;
      for (unsigned int c = 0; c < n_cells; ++c)
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const std::size_t point = std::size_t(c) * n_q + q;
            const double     *phi   = &shape_value[point * dofs_per_cell];
            const double     *dphi  = &shape_dX[point * dofs_per_cell];
            double r = 0.0, r_X = 0.0, v = 0.0, v_X = 0.0;
            for (unsigned int i = 0; i < dofs_per_cell; ++i)
              {
                const auto dof = cell_dofs[c * dofs_per_cell + i];
                r += state[position_index(dof)] * phi[i];
                r_X += state[position_index(dof)] * dphi[i];
                v += nodal_velocity[dof] * phi[i];
                v_X += nodal_velocity[dof] * dphi[i];
              }
            const double v_r      = v_X / r_X;
            const double v_over_r = v / r;
            const double metric   = C * (1.0 + nu) * metric_gradient * r;
            rates[point]                 = -C * (v_r + nu * v_over_r) + metric;
            rates[sigma_tt_index(point)] = -C * (v_over_r + nu * v_r) + metric;
          }
      for (dealii::types::global_dof_index dof = 0; dof < dof_handler.n_dofs(); ++dof)
        rates[position_index(dof)] = nodal_velocity[dof];
    }

    void RadialFESolver::integrate(const std::vector<double> &output_times, FESolution &solution)
    {
      using ARKode = dealii::SUNDIALS::ARKode<dealii::Vector<double>>;
      const bool   fixed_steps = parameters.fixed_step_size > 0.0;
      const double t_end       = output_times.back();
      ARKode::AdditionalData data(0.0, t_end,
                                  fixed_steps ? parameters.fixed_step_size : 1e-6 * t_end,
                                  t_end, parameters.minimum_step_size, 5, 10, false, false, true,
                                  3, parameters.absolute_tolerance, parameters.relative_tolerance);
      ARKode ode(data);

      // Absolute tolerances in units of the stress scale E and the length R0.
      dealii::Vector<double> absolute_tolerances(2 * n_points + dof_handler.n_dofs());
      for (std::size_t k = 0; k < absolute_tolerances.size(); ++k)
        absolute_tolerances[k] = parameters.absolute_tolerance *
                                 (k < 2 * n_points ? parameters.youngs_modulus : parameters.initial_radius);
      ode.get_local_tolerances = [&]() -> dealii::Vector<double> & { return absolute_tolerances; };

      const auto rates = [this](const double t, const dealii::Vector<double> &y,
                                dealii::Vector<double> &f) { return evaluate_rates(t, y, f); };
      const bool implicit = parameters.integrator == TimeIntegrator::arkode_implicit;
      if (implicit)
        {
          ode.implicit_function = rates;
          // Newton-Krylov (SUNDIALS SPGMR, the wrapper's default, 5 Krylov
          // vectors, no preconditioner) with a difference-quotient
          // Jacobian-vector product. Adequate for the adaptive steps of this
          // non-stiff problem; with large fixed steps on fine meshes Newton
          // fails to converge and the run stops with an exception.
          ode.jacobian_times_vector = [this](const dealii::Vector<double> &v,
                                             dealii::Vector<double> &Jv, const double t,
                                             const dealii::Vector<double> &y,
                                             const dealii::Vector<double> &fy) {
            const double norm = v.l2_norm();
            if (norm == 0.0)
              {
                Jv = 0.0;
                return 0;
              }
            const double epsilon =
              std::sqrt(std::numeric_limits<double>::epsilon()) * (1.0 + y.l2_norm()) / norm;
            dealii::Vector<double> shifted(y);
            shifted.add(epsilon, v);
            const int status = evaluate_rates(t, shifted, Jv);
            Jv -= fy;
            Jv /= epsilon;
            return status;
          };
        }
      else
        ode.explicit_function = rates;

      // SUNDIALS reports why it stopped through its error handler; keep the
      // message for the exception.
      std::string sundials_message;
      ode.custom_setup = [this, &sundials_message, &output_times](void *arkode_mem) {
        ARKStepSetMaxNumSteps(arkode_mem, parameters.max_steps);
        // deal.II 9.4 keeps AdditionalData's minimum step size without
        // passing it on; ARKode's default is no lower bound.
        if (parameters.minimum_step_size > 0.0)
          ARKStepSetMinStep(arkode_mem, parameters.minimum_step_size);
        // deal.II sets the stop time to the final time here, so the first
        // interval could step past its own output time; every later call
        // then set a stop time behind ARKode's time (ARK_ILL_INPUT, -22:
        // ignored in Release, an abort in a Debug build). Stop at the first
        // output time, as deal.II does for every later one.
        ARKStepSetStopTime(arkode_mem, output_times.front());
        if (parameters.integrator_order > 0)
          ARKStepSetOrder(arkode_mem, parameters.integrator_order);
        if (parameters.fixed_step_size > 0.0)
          ARKStepSetFixedStep(arkode_mem, parameters.fixed_step_size);
        ARKStepSetErrHandlerFn(
          arkode_mem,
          [](int, const char *, const char *function, char *message, void *data) {
            *static_cast<std::string *>(data) = std::string(function) + ": " + message;
          },
          &sundials_message);
      };

      // deal.II 9.4's wrapper ignores ARKStepEvolve's return code in Release
      // and would retry a failed interval forever. It calls
      // solver_should_restart() after every ARKStepEvolve, from C++ code:
      // that is where a stop short of the requested time becomes an
      // exception that says why and when.
      double     target         = 0.0;
      const auto stop_if_short = [&](const double t) {
        return stop_handler.stop_if_short("ARKode", t, target, [&](std::ostream &message) {
          double last_step = 0.0;
          ARKStepGetLastStep(ode.get_arkode_memory(), &last_step);
          message << ", last step size " << last_step << ": "
                  << (sundials_message.empty() ? std::string("step size collapse or too many steps")
                                               : sundials_message);
          if (sundials_message.find("mxstep") != std::string::npos)
            message << " (at most " << parameters.max_steps << " per output interval: Continuum/max steps)";
        });
      };
      ode.solver_should_restart = [&](const double t, dealii::Vector<double> &) -> bool {
        return stop_if_short(t);
      };

      dealii::Vector<double> state = initial_state();
      for (const double output_time : output_times)
        {
          target = output_time;
          try
            {
              ode.solve_ode_incrementally(state, target);
            }
          catch (const dealii::SUNDIALS::ExcARKodeError &)
            {
              // A Debug build's wrapper asserts on ARKStepEvolve's negative
              // status before it calls solver_should_restart (Release goes
              // on to that call): the same stop, from ARKode's own time.
              double t = 0.0;
              ARKStepGetCurrentTime(ode.get_arkode_memory(), &t);
              stop_if_short(t);
              throw std::runtime_error("fe: ARKode failed at t = " + std::to_string(t) + ": " +
                                       sundials_message);
            }
          solution.snapshots.push_back(sample(target, state));
        }

      long int steps = 0, explicit_rhs = 0, implicit_rhs = 0, newton = 0, krylov = 0;
      void    *memory = ode.get_arkode_memory();
      ARKStepGetNumSteps(memory, &steps);
      ARKStepGetNumRhsEvals(memory, &explicit_rhs, &implicit_rhs);
      if (implicit)
        {
          ARKStepGetNumNonlinSolvIters(memory, &newton);
          ARKStepGetNumLinIters(memory, &krylov);
        }
      auto &statistics             = solution.statistics;
      statistics.steps             = steps;
      statistics.rhs_evaluations   = explicit_rhs + implicit_rhs;
      statistics.newton_iterations = newton;
      statistics.krylov_iterations = krylov;
    }

    int RadialFESolver::dae_residual(const double t, const dealii::Vector<double> &y,
                                     const dealii::Vector<double> &y_dot,
                                     dealii::Vector<double>       &residual)
    {
      // DAE form of the same problem for IDA: y = [state, nodal velocity v];
      //   state' - rates(state, v) = 0   (differential),
      //   K(state) v - l(state)    = 0   (algebraic: the rate equilibrium).
      ++residual_evaluations;
      const std::size_t      n_state = 2 * n_points + dof_handler.n_dofs();
      dealii::Vector<double> state(n_state), v(dof_handler.n_dofs()), rates(n_state);
      for (std::size_t k = 0; k < n_state; ++k)
        state[k] = y[k];
      for (std::size_t k = 0; k < v.size(); ++k)
        v[k] = y[n_state + k];
      if (const int status = check_state(t, state, StopHandler::NumberFormat::general); status != 0)
        return status;
      rates_from_velocity(state, v, rates);
      dealii::Vector<double> equilibrium(v.size());
      rate_matrix.vmult(equilibrium, v);
      equilibrium -= rate_rhs;
      for (std::size_t k = 0; k < n_state; ++k)
        residual[k] = y_dot[k] - rates[k];
      for (std::size_t k = 0; k < v.size(); ++k)
        residual[n_state + k] = constraints.is_constrained(k) ? v[k] : equilibrium[k];
      return 0;
    }

    void RadialFESolver::integrate_ida(const std::vector<double> &output_times, FESolution &solution)
    {
      using IDA = dealii::SUNDIALS::IDA<dealii::Vector<double>>;
      const std::size_t n_state = 2 * n_points + dof_handler.n_dofs();
      const std::size_t n       = n_state + dof_handler.n_dofs();
      const double      t_end   = output_times.back();

      // Consistent initial values: v from the rate problem, y' from the rates.
      dealii::Vector<double> state = initial_state(), rates(n_state);
      if (evaluate_rates(0.0, state, rates) != 0)
        throw std::runtime_error(stop_handler.failure);
      dealii::Vector<double> y(n), y_dot(n);
      for (std::size_t k = 0; k < n_state; ++k)
        {
          y[k]     = state[k];
          y_dot[k] = rates[k];
        }
      for (std::size_t k = 0; k < dof_handler.n_dofs(); ++k)
        y[n_state + k] = velocity[k];

      // Scales: stresses E, positions R0, velocities |alpha| R0 (at alpha =
      // 0, nothing moves: R0 over the run's time, so that the tolerance on
      // a velocity stays a length per time; 1e-300 R0 made IDA's corrector
      // fail at t = 0).
      const double velocity_scale = parameters.swelling_rate != 0.0
                                      ? std::abs(parameters.swelling_rate) * parameters.initial_radius
                                      : parameters.initial_radius / output_times.back();
      const auto scale = [&](const std::size_t k) {
        return k < 2 * n_points ? parameters.youngs_modulus :
               k < n_state      ? parameters.initial_radius :
                                  velocity_scale;
      };
      dealii::Vector<double> absolute_tolerances(n);
      for (std::size_t k = 0; k < n; ++k)
        absolute_tolerances[k] = parameters.absolute_tolerance * scale(k);

      long   attempted_steps = 0;
      double last_time       = 0.0;
      double t_previous      = 0.0;
      for (const double target : output_times)
        {
          // One IDA run per output interval (deal.II 9.4's IDA has no
          // incremental solve); restarted from consistent y, y'.
          IDA::AdditionalData data(t_previous, target,
                                   parameters.fixed_step_size > 0.0 ? parameters.fixed_step_size :
                                                                      1e-6 * t_end,
                                   target - t_previous, parameters.minimum_step_size, 5, 10, 0.0,
                                   parameters.absolute_tolerance, parameters.relative_tolerance,
                                   true, IDA::AdditionalData::none, IDA::AdditionalData::none, 5);
          IDA ida(data);
          ida.reinit_vector = [n](dealii::Vector<double> &v) { v.reinit(n); };
          ida.residual = [&](const double t, const dealii::Vector<double> &yy,
                             const dealii::Vector<double> &yp, dealii::Vector<double> &res) {
            if (t != last_time)
              {
                ++attempted_steps;
                last_time = t;
              }
            return dae_residual(t, yy, yp, res);
          };
          // Dense difference-quotient Jacobian dF/dy + alpha dF/dy' and LAPACK
          // LU: the system is small in 1D, and IDA sets it up rarely.
          ida.setup_jacobian = [&](const double t, const dealii::Vector<double> &yy,
                                   const dealii::Vector<double> &yp, const double alpha) {
            dealii::Vector<double> base(n), shifted_residual(n), shifted(yy);
            if (dae_residual(t, yy, yp, base) != 0)
              return -1;
            dae_jacobian.reinit(n, n);
            for (std::size_t j = 0; j < n; ++j)
              {
                const double step = std::sqrt(std::numeric_limits<double>::epsilon()) *
                                    std::max(std::abs(yy[j]), scale(j));
                shifted[j] = yy[j] + step;
                if (dae_residual(t, shifted, yp, shifted_residual) != 0)
                  return -1;
                shifted[j] = yy[j];
                for (std::size_t i = 0; i < n; ++i)
                  dae_jacobian(i, j) = (shifted_residual[i] - base[i]) / step;
                if (j < n_state)
                  dae_jacobian(j, j) += alpha;
              }
            dae_jacobian.compute_lu_factorization();
            return 0;
          };
          ida.solve_with_jacobian = [&](const dealii::Vector<double> &rhs,
                                        dealii::Vector<double> &dst, const double) {
            dst = rhs;
            dae_jacobian.solve(dst);
            ++velocity_solves;
            return 0;
          };
          ida.differential_components = [n, n_state]() {
            dealii::IndexSet differential(n);
            differential.add_range(0, n_state);
            return differential;
          };
          ida.get_local_tolerances = [&]() -> dealii::Vector<double> & { return absolute_tolerances; };
          ida.output_step = [](const double, const dealii::Vector<double> &,
                               const dealii::Vector<double> &, const unsigned int) {};
          // As for ARKode: deal.II 9.4 ignores IDASolve's status in Release
          // and would loop; a stop short of the target becomes an exception.
          const auto stop_if_short = [&](const double t) {
            return stop_handler.stop_if_short("IDA", t, target, [](std::ostream &message) {
              message << ": step size collapse, Newton failure or too many steps";
            });
          };
          ida.solver_should_restart = [&](const double t, dealii::Vector<double> &,
                                          dealii::Vector<double> &) -> bool { return stop_if_short(t); };
          try
            {
              ida.solve_dae(y, y_dot);
            }
          catch (const IDA::ExcIDAError &)
            {
              // As for ARKode: a Debug build asserts on IDASolve's negative
              // status before solver_should_restart. The wrapper keeps IDA's
              // memory to itself; the last time a residual was asked for is
              // where IDA stopped.
              stop_if_short(last_time);
              throw std::runtime_error("fe: IDA failed at t = " + std::to_string(last_time) +
                                       ": step size collapse, Newton failure or too many steps");
            }
          for (std::size_t k = 0; k < n_state; ++k)
            state[k] = y[k];
          solution.snapshots.push_back(sample(target, state));
          t_previous = target;
        }
      auto &statistics           = solution.statistics;
      statistics.steps           = attempted_steps;
      statistics.rhs_evaluations = residual_evaluations;
    }

    FESnapshot RadialFESolver::sample(const double t, const dealii::Vector<double> &state) const
    {
      FESnapshot snapshot;
      snapshot.t               = t;
      snapshot.points_per_cell = n_q;
      snapshot.R               = state[position_index(cell_dofs[(n_cells - 1) * dofs_per_cell + 1])];
      snapshot.vertex_X        = vertex_X;
      for (unsigned int c = 0; c < n_cells; ++c)
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const std::size_t point = std::size_t(c) * n_q + q;
            double r = 0.0, r_X = 0.0;
            for (unsigned int i = 0; i < dofs_per_cell; ++i)
              {
                const auto dof = cell_dofs[c * dofs_per_cell + i];
                r += state[position_index(dof)] * shape_value[point * dofs_per_cell + i];
                r_X += state[position_index(dof)] * shape_dX[point * dofs_per_cell + i];
              }
            snapshot.X.push_back(reference_X[point]);
            snapshot.r.push_back(r);
            snapshot.weight.push_back(r * r_X * reference_JxW[point]);
            snapshot.sigma_rr.push_back(state[point]);
            snapshot.sigma_tt.push_back(state[sigma_tt_index(point)]);
          }
      return snapshot;
    }

    FESolution RadialFESolver::run(const std::vector<double> &output_times)
    {
      if (output_times.empty())
        throw std::invalid_argument("fe: no output times");
      for (std::size_t k = 0; k < output_times.size(); ++k)
        if (!(output_times[k] > (k == 0 ? 0.0 : output_times[k - 1])))
          throw std::invalid_argument("fe: output times must be positive and increasing");
      if (parameters.integrator == TimeIntegrator::ida && parameters.fixed_step_size > 0.0)
        throw std::invalid_argument("fe: fixed step sizes are an ARKode setting, not available with ida");
      // deal.II 9.4's IDA wrapper neither passes a minimum step size on nor
      // lets us reach IDA's memory to set one.
      if (parameters.integrator == TimeIntegrator::ida && parameters.minimum_step_size > 0.0)
        throw std::invalid_argument("fe: a minimum step size is an ARKode setting, not available with ida");

      const auto start = std::chrono::steady_clock::now();
      FESolution solution;
      if (parameters.integrator == TimeIntegrator::ida)
        integrate_ida(output_times, solution);
      else
        integrate(output_times, solution);

      auto &statistics              = solution.statistics;
      statistics.model              = fe_model_name;
      statistics.relative_tolerance = parameters.fixed_step_size > 0.0 ? 0.0 : parameters.relative_tolerance;
      statistics.fixed_step_size    = parameters.fixed_step_size;
      statistics.cells              = n_cells;
      statistics.degree             = parameters.element_degree;
      statistics.linear_solves      = velocity_solves;
      std::ostringstream setting;
      setting << to_string(parameters.integrator);
      if (parameters.integrator_order > 0)
        setting << " order " << parameters.integrator_order;
      if (parameters.fixed_step_size > 0.0)
        setting << ", fixed step " << parameters.fixed_step_size;
      else
        setting << ", rtol " << parameters.relative_tolerance;
      setting << ", " << n_cells << " cells P" << parameters.element_degree;
      statistics.setting = setting.str();
      statistics.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return solution;
    }

    ManufacturedVelocityErrors
    RadialFESolver::run_manufactured(const ManufacturedVelocityProblem &problem)
    {
      dealii::Vector<double> state = initial_state();
      for (std::size_t point = 0; point < n_points; ++point)
        {
          state[point]                 = problem.sigma_rr(reference_X[point]);
          state[sigma_tt_index(point)] = problem.sigma_tt(reference_X[point]);
        }
      if (!assemble_rate_system(state, &problem))
        throw std::logic_error("manufactured problem: undeformed mesh cannot fold");
      solve_velocity();

      // Errors with a higher-order Gauss rule than the one of the state.
      const dealii::QGauss<1> error_quadrature(parameters.element_degree + 3);
      dealii::FEValues<1>     fe_values(fe, error_quadrature,
                                    dealii::update_values | dealii::update_gradients |
                                      dealii::update_quadrature_points |
                                      dealii::update_JxW_values);
      std::vector<double>                 v_h(error_quadrature.size());
      std::vector<dealii::Tensor<1, 1>>   v_h_grad(error_quadrature.size());
      double l2 = 0.0, h1 = 0.0, h = 0.0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fe_values.reinit(cell);
          fe_values.get_function_values(velocity, v_h);
          fe_values.get_function_gradients(velocity, v_h_grad);
          h = std::max(h, cell->diameter());
          for (unsigned int q = 0; q < error_quadrature.size(); ++q)
            {
              const double r      = fe_values.quadrature_point(q)[0];
              const double weight = r * fe_values.JxW(q);
              l2 += std::pow(v_h[q] - problem.exact_velocity(r), 2) * weight;
              h1 += std::pow(v_h_grad[q][0] - problem.exact_velocity_derivative(r), 2) * weight;
            }
        }
      return {n_cells, h, std::sqrt(l2), std::sqrt(h1)};
    }
  } // namespace

  FESolution solve_radial_fe(const Parameters &parameters, const std::vector<double> &times)
  {
    RadialFESolver solver(parameters);
    return solver.run(times);
  }

  ManufacturedVelocityErrors solve_manufactured_velocity(const Parameters &parameters,
                                                         const ManufacturedVelocityProblem &problem)
  {
    RadialFESolver solver(parameters);
    return solver.run_manufactured(problem);
  }
} // namespace swellcheck::continuum

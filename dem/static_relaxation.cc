#include "dem/static_relaxation.h"

#include "dem/threads.h"
#include "dem/time_step.h"
#include "dem/velocity_verlet.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace swellcheck::dem
{
  namespace
  {
    class Relaxation
    {
    public:
      Relaxation(System &system, const ContactLaw &law, const ContactParameters &contact,
                 const RelaxationSettings &settings)
        : system_(system)
        , law_(law)
        , settings_(settings)
        , grid_(settings.skin)
      {
        if (!(settings_.drag_rate >= 0.0) || !std::isfinite(settings_.drag_rate))
          throw std::invalid_argument("RelaxationSettings::drag_rate: expected a finite rate >= 0, got " +
                                      std::to_string(settings_.drag_rate));
        if (!(settings_.rigid_motion_drag_rate >= 0.0) || !std::isfinite(settings_.rigid_motion_drag_rate))
          throw std::invalid_argument(
            "RelaxationSettings::rigid_motion_drag_rate: expected a finite rate >= 0, got " +
            std::to_string(settings_.rigid_motion_drag_rate));
        free_.assign(system_.particles.size(), 1);
        for (const std::uint32_t k : settings_.held)
          free_[k] = 0;
        // Held particles at rest before the work arrays take the predicted
        // velocities from the current ones.
        for (const std::uint32_t k : settings_.held)
          system_.particles.vx[k] = system_.particles.vy[k] = system_.particles.omega[k] = 0.0;
        system_.resize_work_arrays();
        refresh_contacts();
        ContactParameters damped = contact;
        damped.damping_ratio     = law.damping_ratio;
        // The drags add their rates to the modes' damping rates.
        const FrequencyBounds bounds = frequency_bounds(system_, damped);
        time_step_ = settings_.time_step_fraction *
                     stable_time_step(bounds.stiffness, bounds.damping + settings_.drag_rate +
                                                          settings_.rigid_motion_drag_rate);
        evaluate(nullptr);
        add_drag();
      }

      RelaxationOutcome run(const std::string &stage)
      {
        RelaxationOutcome outcome;
        double            ratio = std::numeric_limits<double>::infinity();
        std::uint64_t     step  = 0;
        std::vector<ContactRecord> records;
        while (step < settings_.step_budget)
          {
            kick_and_drift(system_, time_step_);
            refresh_contacts();
            const bool check = (step + 1) % settings_.check_interval == 0;
            records.clear();
            evaluate(check ? &records : nullptr);
            // The criterion is on the static loads, before the drag.
            if (check)
              ratio = unbalanced_force_ratio(system_.loads, records);
            add_drag();
            outcome.kinetic_energy = finish_kick(system_, time_step_);
            ++step;
            if (check && ratio < settings_.tolerance)
              break;
          }
        outcome.steps            = step;
        outcome.time             = step * time_step_;
        outcome.unbalanced_ratio = ratio;
        std::ostringstream criterion;
        criterion << "largest unbalanced force / mean contact force = " << ratio << " < "
                  << settings_.tolerance;
        outcome.criterion = criterion.str();
        if (!(ratio < settings_.tolerance))
          {
            std::ostringstream message;
            message << "stage '" << stage << "' did not reach equilibrium in "
                    << settings_.step_budget
                    << " steps: largest unbalanced force / mean contact force = " << ratio
                    << ", needed < " << settings_.tolerance;
            throw std::runtime_error(message.str());
          }
        outcome.contacts = std::move(records);
        return outcome;
      }

    private:
      void refresh_contacts() { update_frictional_contacts(system_, grid_); }

      void evaluate(std::vector<ContactRecord> *records)
      {
        std::vector<BreakRecord> breaks;
        evaluate_contacts(system_, law_, time_step_, 0.0, 0, breaks, records);
        if (!breaks.empty())
          throw std::logic_error("static relaxation: a bond broke");
        Particles &p = system_.particles;
        if (settings_.body_force != 0.0)
          {
            // sqrt, not hypot: the centres are far from overflow, and the
            // loop vectorises (hypot's calls were 5% of a compaction).
            const double g = settings_.body_force, cx = settings_.centre_x, cy = settings_.centre_y;
            const double *__restrict x = p.x.data(), *__restrict y = p.y.data();
            const double *__restrict D = p.diameter.data(), *__restrict m = p.mass.data();
            double *__restrict fx = system_.loads.fx.data(), *__restrict fy = system_.loads.fy.data();
            for_each_range(p.size(), [&](const std::size_t begin, const std::size_t end) {
              for (std::size_t k = begin; k < end; ++k)
                {
                  const double dx = x[k] - cx, dy = y[k] - cy;
                  const double r  = std::sqrt(std::max(dx * dx + dy * dy, 0.25 * D[k] * D[k]));
                  const double a  = m[k] * g / r;
                  fx[k] -= a * dx;
                  fy[k] -= a * dy;
                }
            });
          }
        zero_held_loads();
      }

      // Held particles take no step: no load moves them.
      void zero_held_loads()
      {
        for (const std::uint32_t k : settings_.held)
          system_.loads.fx[k] = system_.loads.fy[k] = system_.loads.torque[k] = 0.0;
      }

      void add_drag()
      {
        add_rigid_motion_drag();
        if (settings_.drag_rate == 0.0)
          return;
        const Particles &p    = system_.particles;
        ParticleLoads   &l    = system_.loads;
        const double     rate = settings_.drag_rate;
        for_each_range(p.size(), [&](const std::size_t begin, const std::size_t end) {
          for (std::size_t k = begin; k < end; ++k)
            {
              l.fx[k] -= rate * p.mass[k] * system_.vx_predicted[k];
              l.fy[k] -= rate * p.mass[k] * system_.vy_predicted[k];
              l.torque[k] -= rate * p.inertia[k] * system_.omega_predicted[k];
            }
        });
        zero_held_loads();
      }

      void add_rigid_motion_drag()
      {
        const double rate = settings_.rigid_motion_drag_rate;
        if (rate == 0.0)
          return;
        const Particles &p = system_.particles;
        ParticleLoads   &l = system_.loads;
        const std::size_t n = p.size();
        const double *__restrict vx = system_.vx_predicted.data(), *__restrict vy = system_.vy_predicted.data();
        const double *__restrict w = system_.omega_predicted.data();
        const double *__restrict x = p.x.data(), *__restrict y = p.y.data();
        const double *__restrict m = p.mass.data(), *__restrict I = p.inertia.data();
        const char *__restrict is_free = free_.data();
        // Moments about the origin in one pass, by blocks of a fixed size
        // added in block order (the same bits for any thread count); those
        // about the centre of mass follow (L_c = L_0 - M c x V, J_c = J_0 -
        // M |c|^2).
        struct Moments
        {
          double mass = 0.0, mx = 0.0, my = 0.0, px = 0.0, py = 0.0, L0 = 0.0, J0 = 0.0;
        };
        const std::size_t    blocks = reduction_blocks(n);
        std::vector<Moments> partial(blocks);
        const auto           block_moments = [&](const std::size_t block) {
          Moments           b;
          const std::size_t end = std::min(n, (block + 1) * reduction_block);
          for (std::size_t k = block * reduction_block; k < end; ++k)
            {
              const double mk = is_free[k] ? m[k] : 0.0, Ik = is_free[k] ? I[k] : 0.0;
              b.mass += mk;
              b.mx += mk * x[k];
              b.my += mk * y[k];
              b.px += mk * vx[k];
              b.py += mk * vy[k];
              b.L0 += mk * (x[k] * vy[k] - y[k] * vx[k]) + Ik * w[k];
              b.J0 += mk * (x[k] * x[k] + y[k] * y[k]) + Ik;
            }
          partial[block] = b;
        };
        for_each_block(blocks, run_in_parallel(n), block_moments);
        double mass = 0.0, mx = 0.0, my = 0.0, px = 0.0, py = 0.0, L0 = 0.0, J0 = 0.0;
        for (const Moments &b : partial)
          {
            mass += b.mass;
            mx += b.mx;
            my += b.my;
            px += b.px;
            py += b.py;
            L0 += b.L0;
            J0 += b.J0;
          }
        if (!(mass > 0.0))
          return;
        const double cx = mx / mass, cy = my / mass;
        const double angular_momentum = L0 - (cx * py - cy * px);
        const double inertia          = J0 - mass * (cx * cx + cy * cy);
        const double ax = rate * px / mass, ay = rate * py / mass;
        const double spin = inertia > 0.0 ? rate * angular_momentum / inertia : 0.0;
        double *__restrict fx = l.fx.data(), *__restrict fy = l.fy.data(), *__restrict torque = l.torque.data();
        for_each_range(n, [&](const std::size_t begin, const std::size_t end) {
          for (std::size_t k = begin; k < end; ++k)
            {
              const double on = is_free[k] ? 1.0 : 0.0;
              fx[k] -= on * m[k] * (ax - spin * (y[k] - cy));
              fy[k] -= on * m[k] * (ay + spin * (x[k] - cx));
              torque[k] -= on * I[k] * spin;
            }
        });
      }

      System                   &system_;
      std::vector<char>         free_; ///< 1 for a free particle, 0 for a held one
      const ContactLaw         &law_;
      const RelaxationSettings &settings_;
      NeighbourGrid             grid_;
      double                    time_step_ = 0.0;
    };
  } // namespace

  double unbalanced_force_ratio(const ParticleLoads &loads, const std::vector<ContactRecord> &contacts)
  {
    double      sum = 0.0;
    std::size_t n   = 0;
    for (const auto &c : contacts)
      if (c.normal_force != 0.0)
        {
          sum += std::abs(c.normal_force);
          ++n;
        }
    if (n == 0 || sum == 0.0)
      return std::numeric_limits<double>::infinity();
    double largest = 0.0;
    for (std::size_t k = 0; k < loads.fx.size(); ++k)
      largest = std::max(largest, std::hypot(loads.fx[k], loads.fy[k]));
    return largest / (sum / double(n));
  }

  double slow_mode_drag_rate(const Particles &p, const double normal_stiffness, const double R)
  {
    if (p.size() == 0 || !(R > 0.0) || !(normal_stiffness > 0.0))
      throw std::invalid_argument("slow_mode_drag_rate: expected particles, a radius > 0 and a normal "
                                  "stiffness > 0, got " + std::to_string(p.size()) + " particles, R = " +
                                  std::to_string(R) + ", E_n = " + std::to_string(normal_stiffness));
    double D = 0.0, m = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k)
      {
        D += p.diameter[k];
        m += p.mass[k];
      }
    D /= double(p.size());
    m /= double(p.size());
    return 2.0 * D * std::sqrt(normal_stiffness / m) / R;
  }

  RelaxationOutcome relax_to_equilibrium(System &system, const ContactLaw &law,
                                         const ContactParameters  &contact,
                                         const RelaxationSettings &settings,
                                         const std::string        &stage)
  {
    Relaxation relaxation(system, law, contact, settings);
    return relaxation.run(stage);
  }
} // namespace swellcheck::dem

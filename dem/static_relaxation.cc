#include "dem/static_relaxation.h"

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
        if (!(settings_.centre_of_mass_drag_rate >= 0.0) || !std::isfinite(settings_.centre_of_mass_drag_rate))
          throw std::invalid_argument(
            "RelaxationSettings::centre_of_mass_drag_rate: expected a finite rate >= 0, got " +
            std::to_string(settings_.centre_of_mass_drag_rate));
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
                                                          settings_.centre_of_mass_drag_rate);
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
          for (std::size_t k = 0; k < p.size(); ++k)
            {
              const double dx = p.x[k] - settings_.centre_x, dy = p.y[k] - settings_.centre_y;
              const double r  = std::max(std::hypot(dx, dy), 0.5 * p.diameter[k]);
              system_.loads.fx[k] -= p.mass[k] * settings_.body_force * dx / r;
              system_.loads.fy[k] -= p.mass[k] * settings_.body_force * dy / r;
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
        add_centre_of_mass_drag();
        if (settings_.drag_rate == 0.0)
          return;
        const Particles &p = system_.particles;
        ParticleLoads   &l = system_.loads;
        for (std::size_t k = 0; k < p.size(); ++k)
          {
            l.fx[k] -= settings_.drag_rate * p.mass[k] * system_.vx_predicted[k];
            l.fy[k] -= settings_.drag_rate * p.mass[k] * system_.vy_predicted[k];
            l.torque[k] -= settings_.drag_rate * p.inertia[k] * system_.omega_predicted[k];
          }
        zero_held_loads();
      }

      void add_centre_of_mass_drag()
      {
        const double rate = settings_.centre_of_mass_drag_rate;
        if (rate == 0.0)
          return;
        const Particles &p = system_.particles;
        ParticleLoads   &l = system_.loads;
        double           mass = 0.0, px = 0.0, py = 0.0;
        for (std::size_t k = 0; k < p.size(); ++k)
          if (free_[k])
            {
              mass += p.mass[k];
              px += p.mass[k] * system_.vx_predicted[k];
              py += p.mass[k] * system_.vy_predicted[k];
            }
        if (!(mass > 0.0))
          return;
        const double ax = rate * px / mass, ay = rate * py / mass;
        for (std::size_t k = 0; k < p.size(); ++k)
          if (free_[k])
            {
              l.fx[k] -= ax * p.mass[k];
              l.fy[k] -= ay * p.mass[k];
            }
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

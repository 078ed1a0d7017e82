#include "dem/energy.h"

namespace swellcheck::dem
{
  void EnergyLedger::start(const double kinetic_energy, const ContactEvaluation &e)
  {
    *this = EnergyLedger{};
    kinetic            = kinetic_energy;
    elastic_bonds      = e.elastic_bond_energy;
    elastic_frictional = e.elastic_frictional_energy;
    initial_total      = mechanical();
  }

  void EnergyLedger::book_step(const double kinetic_energy,
                               const ContactEvaluation &previous,
                               const ContactEvaluation &current,
                               const double time_step,
                               const double work_of_swelling_step,
                               const double added_kinetic)
  {
    kinetic            = kinetic_energy;
    elastic_bonds      = current.elastic_bond_energy;
    elastic_frictional = current.elastic_frictional_energy;
    dissipated_by_damping -= 0.5 * time_step * (previous.damping_power + current.damping_power);
    dissipated_by_friction += current.friction_dissipation;
    released_by_breaking += current.breaking_release;
    work_of_swelling += work_of_swelling_step;
    kinetic_of_mass_change += added_kinetic;
  }
} // namespace swellcheck::dem

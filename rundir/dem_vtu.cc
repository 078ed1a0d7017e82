// DEM snapshots as VTU + PVD for ParaView, written by deal.II's DataOutBase:
// disks as Patch<0,2> points (radius, velocity, angular velocity, id),
// contacts as Patch<1,2> segments between the centres (forces, bonded).
// The CSV snapshots stay the machine-readable truth: VTU data is Float32.
#include "rundir/dem_files.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/point.h>

#include <ostream>
#include <tuple>

namespace swellcheck::rundir
{
  namespace DOB = dealii::DataOutBase;
  using Interpretation = dealii::DataComponentInterpretation::DataComponentInterpretation;

  void write_particles_vtu(std::ostream &out, const dem::Snapshot &snapshot, const unsigned cycle)
  {
    const auto &p = snapshot.particles;
    std::vector<DOB::Patch<0, 2>> patches(p.x.size());
    for (std::size_t k = 0; k < p.x.size(); ++k)
      {
        auto &patch       = patches[k];
        patch.vertices[0] = dealii::Point<2>(p.x[k], p.y[k]);
        patch.patch_index = k;
        patch.data.reinit(6, 1);
        patch.data(0, 0) = 0.5 * p.diameter[k];
        patch.data(1, 0) = p.vx[k];
        patch.data(2, 0) = p.vy[k];
        patch.data(3, 0) = p.omega[k];
        patch.data(4, 0) = p.rotation[k];
        patch.data(5, 0) = static_cast<float>(p.id[k]);
      }
    const std::vector<std::string> names = {"radius", "velocity", "velocity", "omega",
                                            "rotation", "id"};
    const std::vector<std::tuple<unsigned, unsigned, std::string, Interpretation>> vectors = {
      {1, 2, "velocity", dealii::DataComponentInterpretation::component_is_part_of_vector}};
    DOB::write_vtu(patches, names, vectors, DOB::VtkFlags(snapshot.time, cycle, false), out);
  }

  void write_contacts_vtu(std::ostream &out, const dem::Snapshot &snapshot, const unsigned cycle)
  {
    std::vector<DOB::Patch<1, 2>> patches(snapshot.contacts.size());
    for (std::size_t k = 0; k < snapshot.contacts.size(); ++k)
      {
        const auto &c     = snapshot.contacts[k];
        auto       &patch = patches[k];
        // The branch vector through the contact point: i's centre to j's.
        const double half_x = 0.5 * c.branch_x, half_y = 0.5 * c.branch_y;
        patch.vertices[0]    = dealii::Point<2>(c.contact_x - half_x, c.contact_y - half_y);
        patch.vertices[1]    = dealii::Point<2>(c.contact_x + half_x, c.contact_y + half_y);
        patch.patch_index    = k;
        patch.reference_cell = dealii::ReferenceCells::Line;
        patch.data.reinit(5, 2);
        for (unsigned point = 0; point < 2; ++point)
          {
            patch.data(0, point) = c.normal_force;
            patch.data(1, point) = c.tangential_force;
            patch.data(2, point) = c.moment;
            patch.data(3, point) = c.bonded ? 1.0f : 0.0f;
            patch.data(4, point) = c.bonded ? c.zeta : 0.0;
          }
      }
    const std::vector<std::string> names = {"normal_force", "tangential_force", "moment", "bonded",
                                            "zeta"};
    DOB::write_vtu(patches, names, {}, DOB::VtkFlags(snapshot.time, cycle, false), out);
  }

  void write_pvd(std::ostream &out, const std::vector<std::pair<double, std::string>> &records)
  {
    DOB::write_pvd_record(out, records);
  }
} // namespace swellcheck::rundir

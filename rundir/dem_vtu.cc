// DEM snapshots as VTU + PVD for ParaView, written by deal.II's DataOutBase:
// disks as Patch<0,2> points (radius, velocity, angular velocity, id),
// contacts as Patch<1,2> segments between the centres (forces, bonded).
// The CSV snapshots stay the machine-readable truth: VTU data is Float32.
#include "rundir/dem_files.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/point.h>

#include <algorithm>
#include <ostream>
#include <sstream>
#include <tuple>

namespace swellcheck::rundir
{
  namespace DOB = dealii::DataOutBase;
  using Interpretation = dealii::DataComponentInterpretation::DataComponentInterpretation;

  namespace
  {
    /// Patches in one <Piece> of a VTU file: the writer holds one piece's
    /// patches at a time (about 3 MB), not a whole snapshot's (a
    /// 100000-disk sample's 300000 contacts took 86 MB in 2.8 million
    /// allocations). ParaView reads the pieces of a file as one grid.
    constexpr std::size_t vtu_piece_patches = 16384;

    /// Header, one <Piece> per vtu_piece_patches items (one, empty, for
    /// none) made by patches_of(begin, end), footer.
    template <typename MakePatches>
    void write_vtu_in_pieces(std::ostream &out, const std::size_t items, const DOB::VtkFlags &flags,
                             const std::vector<std::string> &names,
                             const std::vector<std::tuple<unsigned, unsigned, std::string, Interpretation>> &vectors,
                             MakePatches &&patches_of)
    {
      DOB::write_vtu_header(out, flags);
      std::size_t begin = 0;
      do
        {
          const std::size_t end = std::min(items, begin + vtu_piece_patches);
          DOB::write_vtu_main(patches_of(begin, end), names, vectors, flags, out);
          begin = end;
        }
      while (begin < items);
      DOB::write_vtu_footer(out);
    }
  } // namespace

  void write_particles_vtu(std::ostream &out, const dem::Snapshot &snapshot, const unsigned cycle)
  {
    const auto &p = snapshot.particles;
    const std::vector<std::string> names = {"radius", "velocity", "velocity", "omega",
                                            "rotation", "id"};
    const std::vector<std::tuple<unsigned, unsigned, std::string, Interpretation>> vectors = {
      {1, 2, "velocity", dealii::DataComponentInterpretation::component_is_part_of_vector}};
    write_vtu_in_pieces(out, p.x.size(), DOB::VtkFlags(snapshot.time, cycle, false), names, vectors,
                        [&](const std::size_t begin, const std::size_t end) {
                          std::vector<DOB::Patch<0, 2>> patches(end - begin);
                          for (std::size_t k = begin; k < end; ++k)
                            {
                              auto &patch       = patches[k - begin];
                              patch.vertices[0] = dealii::Point<2>(p.x[k], p.y[k]);
                              patch.patch_index = k - begin;
                              patch.data.reinit(6, 1);
                              patch.data(0, 0) = 0.5 * p.diameter[k];
                              patch.data(1, 0) = p.vx[k];
                              patch.data(2, 0) = p.vy[k];
                              patch.data(3, 0) = p.omega[k];
                              patch.data(4, 0) = p.rotation[k];
                              patch.data(5, 0) = static_cast<float>(p.id[k]);
                            }
                          return patches;
                        });
  }

  void write_contacts_vtu(std::ostream &out, const dem::Snapshot &snapshot, const unsigned cycle)
  {
    const std::vector<std::string> names = {"normal_force", "tangential_force", "moment", "bonded",
                                            "zeta"};
    write_vtu_in_pieces(
      out, snapshot.contacts.size(), DOB::VtkFlags(snapshot.time, cycle, false), names, {},
      [&](const std::size_t begin, const std::size_t end) {
        std::vector<DOB::Patch<1, 2>> patches(end - begin);
        for (std::size_t k = begin; k < end; ++k)
          {
            const auto &c     = snapshot.contacts[k];
            auto       &patch = patches[k - begin];
            // The branch vector through the contact point: i's centre to j's.
            const double half_x = 0.5 * c.branch_x, half_y = 0.5 * c.branch_y;
            patch.vertices[0]    = dealii::Point<2>(c.contact_x - half_x, c.contact_y - half_y);
            patch.vertices[1]    = dealii::Point<2>(c.contact_x + half_x, c.contact_y + half_y);
            patch.patch_index    = k - begin;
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
        return patches;
      });
  }

  void write_pvd(std::ostream &out, const std::vector<std::pair<double, std::string>> &records)
  {
    // deal.II stamps the record with the wall-clock date; without it two
    // identical runs write identical files.
    std::ostringstream record;
    DOB::write_pvd_record(record, records);
    std::string       text = record.str();
    const std::string stamp = "#This file was generated by the deal.II library on ";
    if (const auto at = text.find(stamp); at != std::string::npos)
      {
        const auto end = text.find('\n', at);
        text.replace(at, end == std::string::npos ? std::string::npos : end - at,
                     "#This file was generated by the deal.II library.");
      }
    out << text;
  }
} // namespace swellcheck::rundir

// From a scene to each module's parameter struct: the only place that reads
// the scene's keys by name for the modules.
#include "pipeline/scene.h"

#include "rundir/errors.h"

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <algorithm>
#include <cmath>

namespace swellcheck::pipeline
{
  namespace
  {
    namespace Patterns = dealii::Patterns;
  } // namespace

  dem::Parameters Scene::dem_parameters() const
  {
    const auto &p = *prm_;
    dem::Parameters out;
    out.sample.particles             = p.get_integer({"Sample"}, "particles");
    out.sample.minimum_diameter      = p.get_double({"Sample"}, "minimum diameter");
    out.sample.diameter_ratio        = p.get_double({"Sample"}, "diameter ratio");
    out.sample.compaction_friction   = p.get_double({"Sample"}, "compaction friction");
    out.sample.density               = p.get_double({"Sample"}, "density");
    out.sample.seed                  = p.get_integer({"Sample"}, "seed");
    out.sample.equilibrium_tolerance = p.get_double({"Sample"}, "equilibrium tolerance");
    out.sample.placement             = dem::placement_from_string(p.get({"Sample"}, "placement"));

    out.contact.normal_stiffness       = p.get_double({"Contact"}, "normal stiffness");
    out.contact.tangential_stiffness   = p.get_double({"Contact"}, "tangential stiffness");
    out.contact.rotational_stiffness   = p.get_double({"Contact"}, "rotational stiffness");
    out.contact.normal_yield_force     = p.get_double({"Contact"}, "normal yield force");
    out.contact.tangential_yield_force = p.get_double({"Contact"}, "tangential yield force");
    out.contact.yield_moment           = p.get_double({"Contact"}, "yield moment");
    out.contact.damping_ratio          = p.get_double({"Contact"}, "damping ratio");
    out.contact.friction               = p.get_double({"Contact"}, "friction");

    out.loading.swelling_rate = p.get_double({"Loading"}, "swelling rate");
    out.loading.field = dem::swelling_field_from_string(p.get({"Loading"}, "swelling field"));
    out.loading.particle              = p.get_integer({"Loading"}, "particle");
    out.loading.mass_follows_diameter = p.get_bool({"Loading"}, "mass follows diameter");

    out.integration.time_step_fraction = p.get_double({"Integration"}, "time step fraction");
    out.integration.allow_unstable_time_step =
      p.get_bool({"Integration"}, "allow unstable time step");
    out.integration.end_time = p.get_double({"Integration"}, "end time");
    out.integration.method   = dem::integration_method_from_string(p.get({"Integration"}, "method"));
    out.integration.load_step = p.get_double({"Integration"}, "load step");
    out.integration.equilibrium_tolerance = p.get_double({"Integration"}, "equilibrium tolerance");
    out.integration.end_condition =
      dem::end_condition_from_string(p.get({"Integration"}, "end condition"));
    out.integration.neighbour_skin  = p.get_double({"Integration"}, "neighbour skin");
    out.integration.crack_through_centre_radius =
      p.get_double({"Integration"}, "crack through centre radius");
    out.integration.series_interval = p.get_integer({"Integration"}, "series interval");

    const auto times = dealii::Patterns::Tools::Convert<std::vector<double>>::to_value(
      p.get({"Output"}, "snapshot times"), Patterns::List(Patterns::Double(0.0), 0, 100000, ","));
    out.integration.snapshot_times = times;
    const double interval = p.get_double({"Output"}, "snapshot interval");
    if (interval > 0.0)
      {
        // Each snapshot is a pair of files: a grid of millions would fill
        // the disk (and t += interval below t's resolution never ends).
        const double count = std::floor(out.integration.end_time * (1.0 + 1e-12) / interval) + 1.0;
        if (count > double(largest_snapshot_count))
          throw rundir::InputError(
            "Output/snapshot interval = " + p.get({"Output"}, "snapshot interval") +
            " with Integration/end time = " + p.get({"Integration"}, "end time") + " gives " +
            std::to_string(static_cast<long long>(std::min(count, 1e18))) + " snapshots; at most " +
            std::to_string(largest_snapshot_count) + " (raise the interval or lower the end time)");
        for (long k = 0; k < long(count); ++k)
          out.integration.snapshot_times.push_back(double(k) * interval);
      }
    if (out.integration.snapshot_times.size() > largest_snapshot_count)
      throw rundir::InputError("Output/snapshot times and interval give " +
                               std::to_string(out.integration.snapshot_times.size()) +
                               " snapshots; at most " + std::to_string(largest_snapshot_count));
    std::sort(out.integration.snapshot_times.begin(), out.integration.snapshot_times.end());
    out.integration.snapshot_times.erase(
      std::unique(out.integration.snapshot_times.begin(), out.integration.snapshot_times.end()),
      out.integration.snapshot_times.end());
    return out;
  }

  continuum::Parameters Scene::continuum_parameters() const
  {
    const auto &p = *prm_;
    continuum::Parameters out;
    out.youngs_modulus     = p.get_double({"Continuum"}, "E");
    out.poisson_ratio      = p.get_double({"Continuum"}, "Poisson ratio");
    out.swelling_rate      = p.get_double({"Loading"}, "swelling rate");
    out.initial_radius     = p.get_double({"Continuum"}, "R0");
    out.end_time           = p.get_double({"Continuum"}, "end time");
    out.output_times       = p.get_integer({"Continuum"}, "output times");
    out.plane              = continuum::plane_model_from_string(p.get({"Continuum"}, "plane"));
    out.element_degree     = p.get_integer({"Continuum"}, "element degree");
    out.refinements        = p.get_integer({"Continuum"}, "refinements");
    out.integrator         = continuum::time_integrator_from_string(
      p.get({"Continuum"}, "time integrator"));
    out.relative_tolerance = p.get_double({"Continuum"}, "relative tolerance");
    out.absolute_tolerance = p.get_double({"Continuum"}, "absolute tolerance");
    out.integrator_order    = p.get_integer({"Continuum"}, "integrator order");
    out.fixed_step_size     = p.get_double({"Continuum"}, "fixed step size");
    out.minimum_step_size   = p.get_double({"Continuum"}, "minimum step size");
    out.max_steps           = p.get_integer({"Continuum"}, "max steps");
    out.blowup_radius_ratio = p.get_double({"Continuum"}, "blowup radius ratio");
    out.collocation_points  = p.get_integer({"Continuum"}, "collocation points");
    out.profile_points      = p.get_integer({"Continuum"}, "profile points");
    out.cost_study          = p.get_bool({"Continuum"}, "cost study");
    return out;
  }

  compare::Parameters Scene::compare_parameters() const
  {
    const auto &p = *prm_;
    compare::Parameters out;
    out.annulus_width           = p.get_double({"Compare"}, "annulus width");
    out.inner_radius            = p.get_double({"Compare"}, "inner radius");
    out.fit_times               = p.get_integer({"Compare"}, "fit times");
    out.independent_test_strain = p.get_double({"Compare"}, "independent test strain");
    out.elastic_only            = p.get_bool({"Compare"}, "elastic only");
    return out;
  }

  OutputParameters Scene::output_parameters() const
  {
    OutputParameters out;
    out.write_vtu = prm_->get_bool({"Output"}, "write vtu");
    return out;
  }
} // namespace swellcheck::pipeline

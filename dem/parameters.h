// Plain parameter structs of the discrete-element model. Their defaults are
// the scene defaults (the paper's swelling scene): pipeline/scene_schema.cc
// declares every scene key with these values, and fills the structs from a
// scene in pipeline/scene_mapping.cc; dem/ itself reads no files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swellcheck::dem
{
  /// How particle diameters change (DESIGN.md section 1).
  enum class SwellingField
  {
    gradient,        ///< s_i = alpha r_i / R0
    uniform,         ///< s_i = alpha for every particle: a homothety
    single_particle  ///< one particle swells (alpha > 0) or shrinks
  };

  /// When a DEM run stops.
  enum class EndCondition
  {
    end_time,      ///< at Integration/end time
    first_break,   ///< at the first broken bond (or the end time)
    crack_through  ///< when the crack has run through the sample (or the end time)
  };

  /// How a run advances the load (DESIGN.md: Integration/method).
  enum class IntegrationMethod
  {
    dynamic,     ///< explicit DEM: velocity-Verlet with damping (simulation.cc)
    quasi_static ///< static equilibrium at each load (network_solver.h), breaks event by event
  };

  std::string       to_string(IntegrationMethod method);
  IntegrationMethod integration_method_from_string(const std::string &name);

  std::string   to_string(SwellingField field);
  SwellingField swelling_field_from_string(const std::string &name);
  std::string   to_string(EndCondition condition);
  EndCondition  end_condition_from_string(const std::string &name);

  /// How the disks are placed before the compaction (sample_preparation.h).
  enum class Placement
  {
    random, ///< at random without overlap in a loose disk, which falls together
    front   ///< a dense touching packing grown by an advancing front
  };

  std::string to_string(Placement placement);
  Placement   placement_from_string(const std::string &name);

  struct SampleParameters
  {
    unsigned int  particles            = 1133;
    double        minimum_diameter     = 1.0;
    double        diameter_ratio       = 1.2; ///< D_max / D_min
    double        compaction_friction  = 0.1; ///< friction while compacting
    double        density              = 1.0;
    std::uint64_t seed                 = 1;
    double        equilibrium_tolerance = 1e-4; ///< max unbalanced / mean contact force
    Placement     placement            = Placement::random;
  };

  struct ContactParameters
  {
    double normal_stiffness       = 1.0;  ///< E_n
    double tangential_stiffness   = 0.5;  ///< E_t
    double rotational_stiffness   = 0.1;  ///< E_gamma
    double normal_yield_force     = 1e-3; ///< f_n^y (tensile strength of a bond)
    double tangential_yield_force = 1e-3; ///< f_t^y
    double yield_moment           = 1e-3; ///< M^y
    double damping_ratio          = 0.1;  ///< viscous damping, fraction of critical
    double friction               = 0.1;  ///< mu of frictional contacts
  };

  struct LoadingParameters
  {
    double        swelling_rate = 2e-6; ///< alpha; > 0 swelling, < 0 shrinkage (the paper's)
    SwellingField field         = SwellingField::gradient;
    int           particle      = -1;   ///< single-particle: id, -1 = nearest the centre
    /// Not a scene key: a wrong model for `swellcheck study mutants` only.
    /// Each rate is multiplied by (D_i / D_ref)^exponent, D_ref = 1: the
    /// swelling then depends on the diameter and the homothety is broken.
    double        diameter_exponent = 0.0;
    bool          mass_follows_diameter = false;
  };

  struct IntegrationParameters
  {
    IntegrationMethod method              = IntegrationMethod::dynamic;
    /// Quasi-static: the largest load (time) increment between two
    /// equilibria; breaks are located exactly inside it.
    double       load_step                = 10.0;
    /// Quasi-static: equilibrium when every disk's unbalanced force (and
    /// torque / radius) is below this fraction of f_n^y.
    double       equilibrium_tolerance    = 1e-9;
    double       time_step_fraction       = 0.5; ///< of the critical time step
    bool         allow_unstable_time_step = false;
    double       end_time                 = 2000.0;
    EndCondition end_condition            = EndCondition::crack_through;
    double       neighbour_skin           = 0.1; ///< Verlet skin, in D_min
    unsigned int series_interval          = 100; ///< steps between series rows
    std::vector<double> snapshot_times;
    /// crack_through: a crack joins a break at r/R <= this (at least
    /// D_max/R0) to the outer ring of particles (crack_tracker.h).
    double       crack_through_centre_radius = 0.1;
  };

  struct Parameters
  {
    SampleParameters      sample;
    ContactParameters     contact;
    LoadingParameters     loading;
    IntegrationParameters integration;
  };

  /// Throws std::invalid_argument naming the first field out of range
  /// (stiffnesses and strengths > 0 except E_t, E_gamma >= 0, damping ratio
  /// in [0, 1), friction >= 0, skin > 0, finite rate and end time).
  void validate(const Parameters &parameters);
} // namespace swellcheck::dem

#include "dem/parameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace swellcheck::dem
{
  std::string to_string(const SwellingField field)
  {
    switch (field)
      {
        case SwellingField::gradient:
          return "gradient";
        case SwellingField::uniform:
          return "uniform";
        case SwellingField::single_particle:
          return "single-particle";
      }
    throw std::logic_error("unhandled SwellingField");
  }

  SwellingField swelling_field_from_string(const std::string &name)
  {
    for (const auto field : {SwellingField::gradient,
                             SwellingField::uniform,
                             SwellingField::single_particle})
      if (to_string(field) == name)
        return field;
    throw std::invalid_argument("unknown swelling field '" + name +
                                "': expected gradient, uniform or single-particle");
  }

  std::string to_string(const IntegrationMethod method)
  {
    return method == IntegrationMethod::dynamic ? "dynamic" : "quasi-static";
  }

  IntegrationMethod integration_method_from_string(const std::string &name)
  {
    for (const auto method : {IntegrationMethod::dynamic, IntegrationMethod::quasi_static})
      if (to_string(method) == name)
        return method;
    throw std::invalid_argument("unknown integration method '" + name + "': expected dynamic or quasi-static");
  }

  std::string to_string(const EndCondition condition)
  {
    switch (condition)
      {
        case EndCondition::end_time:
          return "end time";
        case EndCondition::first_break:
          return "first break";
        case EndCondition::crack_through:
          return "crack through";
      }
    throw std::logic_error("unhandled EndCondition");
  }

  EndCondition end_condition_from_string(const std::string &name)
  {
    for (const auto condition : {EndCondition::end_time,
                                 EndCondition::first_break,
                                 EndCondition::crack_through})
      if (to_string(condition) == name)
        return condition;
    throw std::invalid_argument("unknown end condition '" + name +
                                "': expected end time, first break or crack through");
  }

  std::string to_string(const Placement placement)
  {
    return placement == Placement::random ? "random" : "front";
  }

  Placement placement_from_string(const std::string &name)
  {
    for (const auto placement : {Placement::random, Placement::front})
      if (to_string(placement) == name)
        return placement;
    throw std::invalid_argument("unknown placement '" + name + "': expected random or front");
  }

  void validate(const Parameters &p)
  {
    const auto require = [](const bool ok, const char *field, const double value, const char *expected) {
      if (ok)
        return;
      std::ostringstream message;
      message << field << " = " << value << ": expected " << expected;
      throw std::invalid_argument(message.str());
    };
    const ContactParameters &c = p.contact;
    require(c.normal_stiffness > 0.0 && std::isfinite(c.normal_stiffness), "ContactParameters::normal_stiffness",
            c.normal_stiffness, "a finite number > 0");
    require(c.tangential_stiffness >= 0.0 && std::isfinite(c.tangential_stiffness),
            "ContactParameters::tangential_stiffness", c.tangential_stiffness, "a finite number >= 0");
    require(c.rotational_stiffness >= 0.0 && std::isfinite(c.rotational_stiffness),
            "ContactParameters::rotational_stiffness", c.rotational_stiffness, "a finite number >= 0");
    require(c.normal_yield_force > 0.0, "ContactParameters::normal_yield_force", c.normal_yield_force, "> 0");
    require(c.tangential_yield_force > 0.0, "ContactParameters::tangential_yield_force", c.tangential_yield_force, "> 0");
    require(c.yield_moment > 0.0, "ContactParameters::yield_moment", c.yield_moment, "> 0");
    require(c.damping_ratio >= 0.0 && c.damping_ratio < 1.0, "ContactParameters::damping_ratio", c.damping_ratio,
            "a fraction of critical in [0, 1)");
    require(c.friction >= 0.0 && std::isfinite(c.friction), "ContactParameters::friction", c.friction, ">= 0");
    require(std::isfinite(p.loading.swelling_rate), "LoadingParameters::swelling_rate", p.loading.swelling_rate,
            "a finite number");
    require(p.integration.neighbour_skin > 0.0, "IntegrationParameters::neighbour_skin", p.integration.neighbour_skin,
            "> 0");
    require(std::isfinite(p.integration.end_time), "IntegrationParameters::end_time", p.integration.end_time,
            "a finite number");
    require(p.integration.load_step > 0.0 && std::isfinite(p.integration.load_step),
            "IntegrationParameters::load_step", p.integration.load_step, "a finite number > 0");
    require(p.integration.equilibrium_tolerance > 0.0 && p.integration.equilibrium_tolerance < 1.0,
            "IntegrationParameters::equilibrium_tolerance", p.integration.equilibrium_tolerance,
            "a fraction of f_n^y in (0, 1)");
    for (const double t : p.integration.snapshot_times)
      require(std::isfinite(t), "IntegrationParameters::snapshot_times", t, "finite times");
  }
} // namespace swellcheck::dem

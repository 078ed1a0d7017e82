#include "dem/parameters.h"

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
} // namespace swellcheck::dem

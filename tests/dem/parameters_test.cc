#include "dem/parameters.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swellcheck::dem
{
  TEST(DemParameters, SwellingFieldNamesRoundTrip)
  {
    for (const auto field : {SwellingField::gradient,
                             SwellingField::uniform,
                             SwellingField::single_particle})
      EXPECT_EQ(swelling_field_from_string(to_string(field)), field);
    EXPECT_THROW(swelling_field_from_string("radial"), std::invalid_argument);
  }

  TEST(DemParameters, EndConditionNamesRoundTrip)
  {
    for (const auto condition : {EndCondition::end_time,
                                 EndCondition::first_break,
                                 EndCondition::crack_through})
      EXPECT_EQ(end_condition_from_string(to_string(condition)), condition);
    EXPECT_THROW(end_condition_from_string("never"), std::invalid_argument);
  }
} // namespace swellcheck::dem

#include "dem/parameters.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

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

  TEST(DemParameters, ValidateNamesTheFieldOutOfRange)
  {
    EXPECT_NO_THROW(validate(Parameters{}));
    Parameters p;
    p.contact.damping_ratio = 1.0;
    try
      {
        validate(p);
        FAIL() << "damping ratio 1 accepted";
      }
    catch (const std::invalid_argument &error)
      {
        EXPECT_NE(std::string(error.what()).find("ContactParameters::damping_ratio"), std::string::npos)
          << error.what();
      }
    p = Parameters{};
    p.contact.normal_stiffness = 0.0;
    EXPECT_THROW(validate(p), std::invalid_argument);
    p = Parameters{};
    p.integration.neighbour_skin = -1.0;
    EXPECT_THROW(validate(p), std::invalid_argument);
  }
} // namespace swellcheck::dem

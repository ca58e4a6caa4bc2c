// SlamConfig's field table, bounds and rules between fields.

#include "engine/slam/slam_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "engine/common/aggregate_fields.h"
#include "engine/slam/slam_2d.h"

namespace classmate::slam {
namespace {

// The error Validate() throws, or a failure when it throws none.
ConfigError ErrorOf(const SlamConfig& c) {
  try {
    c.Validate();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", "");
}

// Assigns to a field directly, past ConfigField::Set's checks, as code would.
void Assign(SlamConfig* c, const ConfigField& f, double value) {
  std::visit([&](auto m) { c->*m = static_cast<std::remove_reference_t<decltype(c->*m)>>(value); },
             f.member);
}

TEST(SlamConfig, DefaultsAreValid) { EXPECT_NO_THROW(SlamConfig().Validate()); }

TEST(AggregateFieldCount, CountsTheMembersOfAPlainStruct) {
  struct Three {
    int a = 1;
    double b = 2.0;
    bool c = false;
  };
  EXPECT_EQ(AggregateFieldCount<Three>(), 3u);
}

// The table has as many rows as the struct has members (slam_config.cc also
// static_asserts this), and each row reaches a different member: setting one
// row changes that row's value and no other's. Together: every field is in
// the table exactly once.
TEST(SlamConfig, EveryFieldIsInTheTable) {
  const std::vector<ConfigField>& fields = SlamConfigFields();
  ASSERT_EQ(fields.size(), AggregateFieldCount<SlamConfig>());
  std::set<std::string> names;
  for (const ConfigField& f : fields) {
    SCOPED_TRACE(f.name);
    EXPECT_TRUE(names.insert(f.name).second) << "listed twice";
    EXPECT_LE(f.min, f.max);
    EXPECT_GT(std::string(f.doc).size(), 5u);
    const SlamConfig defaults;
    SlamConfig changed;
    const double other = f.Get(defaults) == f.max ? f.min : f.max;
    f.Set(&changed, other);
    for (const ConfigField& g : fields) {
      if (&g == &f) {
        EXPECT_EQ(g.Get(changed), other);
      } else {
        EXPECT_EQ(g.Get(changed), g.Get(defaults)) << g.name << " changed with " << f.name;
      }
    }
  }
}

TEST(SlamConfig, EveryDefaultIsWithinItsBounds) {
  const SlamConfig c;
  for (const ConfigField& f : SlamConfigFields()) {
    EXPECT_GE(f.Get(c), f.min) << f.name;
    EXPECT_LE(f.Get(c), f.max) << f.name;
  }
}

TEST(SlamConfig, GridLevelsOfFortyIsRejectedNamingTheField) {
  SlamConfig c;
  c.grid_levels = 40;
  const ConfigError e = ErrorOf(c);
  EXPECT_EQ(e.field(), "grid_levels");
  EXPECT_STREQ(e.what(), "grid_levels: 40 is outside the allowed range [1, 8]");
}

TEST(SlamConfig, ZeroResolutionIsRejected) {
  SlamConfig c;
  c.resolution = 0.0;
  EXPECT_EQ(ErrorOf(c).field(), "resolution");
}

TEST(SlamConfig, ZeroScansPerSubmapIsRejected) {
  SlamConfig c;
  c.scans_per_submap = 0;
  EXPECT_EQ(ErrorOf(c).field(), "scans_per_submap");
}

TEST(SlamConfig, EveryFieldRejectsValuesJustOutsideItsBounds) {
  for (const ConfigField& f : SlamConfigFields()) {
    if (f.type() == FieldType::kBool) continue;
    const bool integer = f.type() == FieldType::kInt;
    const double below = integer ? f.min - 1 : std::nextafter(f.min, -1e300);
    const double above = integer ? f.max + 1 : std::nextafter(f.max, 1e300);
    for (const double v : {below, above}) {
      SlamConfig c;
      Assign(&c, f, v);
      const ConfigError e = ErrorOf(c);
      EXPECT_EQ(e.field(), f.name) << e.what();
      EXPECT_NE(std::string(e.what()).find("allowed range"), std::string::npos) << e.what();
    }
  }
}

TEST(SlamConfig, NanAndInfinityAreRejectedInEveryNumber) {
  for (const ConfigField& f : SlamConfigFields()) {
    if (f.type() != FieldType::kDouble) continue;
    for (const double v :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()}) {
      SlamConfig c;
      Assign(&c, f, v);
      EXPECT_EQ(ErrorOf(c).field(), f.name) << v;
      EXPECT_THROW(f.Set(&c, v), ConfigError) << f.name << " " << v;
    }
  }
}

TEST(SlamConfig, MinRangeMustBeBelowMaxRange) {
  SlamConfig c;
  c.min_range = 40.0;
  c.max_range = 30.0;
  const ConfigError e = ErrorOf(c);
  EXPECT_EQ(e.field(), "min_range");
  EXPECT_NE(std::string(e.what()).find("must be below max_range (30)"), std::string::npos)
      << e.what();
}

TEST(SlamConfig, AcceptScoreAboveTheSearchScoreIsRejected) {
  SlamConfig c;
  c.match_min_accept_score = 0.5;
  c.correlative_min_score = 0.4;
  EXPECT_EQ(ErrorOf(c).field(), "match_min_accept_score");
  c.match_min_accept_score = 0.4;
  EXPECT_NO_THROW(c.Validate());
}

TEST(SlamConfig, CoarsestGridOfMoreThanTwoMetresIsRejected) {
  SlamConfig c;
  c.resolution = 0.2;
  c.grid_levels = 4;  // 1.6 m
  EXPECT_NO_THROW(c.Validate());
  c.grid_levels = 5;  // 3.2 m
  const ConfigError e = ErrorOf(c);
  EXPECT_EQ(e.field(), "grid_levels");
  EXPECT_NE(std::string(e.what()).find("grid_levels in [1, 4] at resolution 0.2"),
            std::string::npos)
      << e.what();
}

TEST(SlamConfig, MaxRangeOfMoreThanTwoThousandCellsIsRejected) {
  SlamConfig c;
  c.resolution = 0.01;
  c.max_range = 20.0;
  EXPECT_NO_THROW(c.Validate());
  c.max_range = 30.0;
  EXPECT_EQ(ErrorOf(c).field(), "max_range");
}

TEST(SlamConfig, HitAndMissProbabilitiesMustChangeTheOdds) {
  SlamConfig c;
  c.hit_probability = 0.5;
  EXPECT_EQ(ErrorOf(c).field(), "hit_probability");
  c = SlamConfig();
  c.miss_probability = 0.5;
  EXPECT_EQ(ErrorOf(c).field(), "miss_probability");
}

TEST(SlamConfig, SetFieldByNameChecksNameTypeAndBounds) {
  SlamConfig c;
  SetField(&c, "grid_levels", 3);
  SetField(&c, "max_range", 25.5);
  EXPECT_EQ(c.grid_levels, 3);
  EXPECT_EQ(c.max_range, 25.5);
  EXPECT_THROW(SetField(&c, "grid_levels", 2.5), ConfigError);
  EXPECT_THROW(SetField(&c, "grid_levels", 9), ConfigError);
  EXPECT_EQ(c.grid_levels, 3);  // unchanged by a rejected value
  try {
    SetField(&c, "gird_levels", 3);
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "gird_levels");
    EXPECT_NE(std::string(e.what()).find("did you mean 'grid_levels'?"), std::string::npos)
        << e.what();
  }
}

TEST(Slam2D, ConstructorRejectsAnInvalidConfig) {
  SlamConfig c;
  c.grid_levels = 40;  // hung the engine before it was validated
  EXPECT_THROW(Slam2D slam(c), ConfigError);
  c = SlamConfig();
  c.resolution = 0.0;  // died in std::vector
  EXPECT_THROW(Slam2D slam(c), ConfigError);
}

}  // namespace
}  // namespace classmate::slam

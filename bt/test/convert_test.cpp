#include "dmsnav/bt/convert.hpp"

#include <gtest/gtest.h>

#include "dmsnav/bt/node_status.hpp"

namespace dmsnav::bt {
namespace {

TEST(Convert, BoolAcceptsExactlyBtcppSpellings) {
  for (const char* yes : {"1", "true", "TRUE", "True"}) EXPECT_TRUE(convertFromString<bool>(yes));
  for (const char* no : {"0", "false", "FALSE", "False"}) EXPECT_FALSE(convertFromString<bool>(no));
  for (const char* bad : {"yes", "tRue", "", "2", "on"}) {
    EXPECT_THROW(convertFromString<bool>(bad), ConversionError) << bad;
  }
}

TEST(Convert, IntegersMustBeWholeAndInRange) {
  EXPECT_EQ(convertFromString<int>("-12"), -12);
  EXPECT_EQ(convertFromString<int>("+7"), 7);
  EXPECT_THROW(convertFromString<int>("1.5"), ConversionError);
  EXPECT_THROW(convertFromString<int>("12abc"), ConversionError);
  EXPECT_THROW(convertFromString<uint8_t>("300"), ConversionError);
  EXPECT_THROW(convertFromString<unsigned>("-1"), ConversionError);
}

TEST(Convert, DoublesRejectTrailingText) {
  EXPECT_DOUBLE_EQ(convertFromString<double>("1.57"), 1.57);
  EXPECT_DOUBLE_EQ(convertFromString<double>("5"), 5.0);
  EXPECT_DOUBLE_EQ(convertFromString<double>("-2e-3"), -0.002);
  EXPECT_THROW(convertFromString<double>("1.5m"), ConversionError);
  EXPECT_THROW(convertFromString<double>("nan"), ConversionError);
}

TEST(Convert, VectorsSplitAtSemicolons) {
  EXPECT_EQ(convertFromString<std::vector<int>>("1;2;3"), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(convertFromString<std::vector<std::string>>("a;b"),
            (std::vector<std::string>{"a", "b"}));
  EXPECT_THROW(convertFromString<std::vector<double>>("1;x"), ConversionError);
}

TEST(Convert, DurationsTakeUnitsAndDefaultToMilliseconds) {
  EXPECT_EQ(convertFromString<Duration>("250").ns, 250'000'000);
  EXPECT_EQ(convertFromString<Duration>("1.5s").ns, 1'500'000'000);
  EXPECT_EQ(convertFromString<std::chrono::milliseconds>("20").count(), 20);
  EXPECT_THROW(convertFromString<Duration>("3h"), ConversionError);
}

TEST(Convert, PosesAreXYTheta) {
  EXPECT_EQ(convertFromString<Pose2D>("1.0;-2;0.5"), (Pose2D{1.0, -2.0, 0.5}));
  EXPECT_THROW(convertFromString<Pose2D>("1;2"), ConversionError);
}

enum class Color { RED = 1, GREEN = 2 };

TEST(Convert, EnumsReadTheirNumbersAndNodeStatusItsNames) {
  EXPECT_EQ(convertFromString<Color>("2"), Color::GREEN);
  EXPECT_EQ(convertFromString<NodeStatus>("SKIPPED"), NodeStatus::SKIPPED);
  EXPECT_THROW(convertFromString<NodeStatus>("DONE"), ConversionError);
}

struct Opaque {
  int value{0};
};

TEST(Convert, TypesWithoutConversionFailAtRunTime) {
  EXPECT_THROW(convertFromString<Opaque>("1"), ConversionError);
}

}  // namespace
}  // namespace dmsnav::bt

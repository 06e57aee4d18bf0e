#include "dmsnav/core/yaml.hpp"

#include <gtest/gtest.h>

namespace dmsnav {
namespace {

TEST(Yaml, UnknownKeyNamesFileLineAndKey) {
  auto root = loadYamlString("name: a\nspeeed: 1.0\n", "s.yaml");
  try {
    root.expectKeys({"name", "speed"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "speeed");
    EXPECT_NE(std::string(e.what()).find("s.yaml:2: speeed"), std::string::npos) << e.what();
  }
}

TEST(Yaml, RangeAndTypeErrorsCarryThePath) {
  auto root = loadYamlString("robot:\n  start: [1, 2, abc]\nspeed: -1\nv: .nan\n", "f.yaml");
  EXPECT_THROW(root["robot"]["start"].asDoubles(3), InputError);
  try {
    root["speed"].asDoubleIn(0.0, 2.0, "m/s");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.yaml:3: speed: expected a number in [0, 2] m/s, got -1");
  }
  EXPECT_THROW(root["v"].asDouble(), InputError);  // NaN is not a finite number
  EXPECT_THROW(root["missing"], InputError);
}

TEST(Yaml, SyntaxErrorHasALine) {
  try {
    loadYamlString("a: [1, 2\nb: 3\n", "bad.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_GT(e.line(), 0);
  }
}

TEST(Yaml, MissingFileIsInputError) {
  EXPECT_THROW(loadYamlFile("/nonexistent/x.yaml"), InputError);
}

}  // namespace
}  // namespace dmsnav

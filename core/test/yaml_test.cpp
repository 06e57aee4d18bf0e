#include "dmsnav/core/yaml.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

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

std::string messageOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Yaml, ADuplicateKeyIsAnErrorNamingBothLines) {
  // yaml-cpp keeps both pairs and a lookup finds the first: the second would be ignored silently.
  EXPECT_EQ(messageOf([] { loadYamlString("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
            "d.yaml:3: a: expected each key once in a mapping (first at line 1), got 'a' again");
  EXPECT_EQ(messageOf([] {
              loadYamlString("peds:\n  - {speed: 1}\n  - speed: 1\n    speed: 2\n", "n.yaml");
            }),
            "n.yaml:4: peds[1].speed: expected each key once in a mapping (first at line 3), got "
            "'speed' again");
  EXPECT_EQ(messageOf([] { loadYamlString("a: 1\nb: {a: 2}\n", "ok.yaml"); }), "no error");
}

TEST(Yaml, AFileThatIsNotARegularFileSaysWhatItIs) {
  EXPECT_NE(messageOf([] { loadYamlFile("/tmp"); }).find("got a folder"), std::string::npos);
  EXPECT_NE(messageOf([] { loadYamlFile("/dev/null"); }).find("got a device (/dev/null)"),
            std::string::npos);
  EXPECT_NE(messageOf([] { loadYamlFile("/nonexistent/x.yaml"); }).find("got no such file"),
            std::string::npos);
}

TEST(Yaml, WhatWasFoundIsAtMostOneShortLine) {
  // A binary or huge file read as YAML is one long scalar: the message shows its start only.
  std::string blob(5000, 'x');
  blob[3] = '\t';
  const std::string message = messageOf([&] { loadYamlString(blob, "big.yaml").fail("a map"); });
  EXPECT_LT(message.size(), 120U) << message;
  EXPECT_NE(message.find("got \"xxx\\txxxx"), std::string::npos) << message;
  EXPECT_NE(message.find("...\""), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

// Found while writing the fuzz targets (docs/fuzzing.md): yaml-cpp turns an alias inside the
// collection its anchor names into a node that contains itself, and the loader's own walk over
// the document never ended on `map: &a [*a]` (minutes, gigabytes; before the fix this test did
// not finish). Aliases to a closed collection stay legal.
TEST(Yaml, AnAliasInsideItsOwnAnchorIsAnErrorWithItsLine) {
  EXPECT_EQ(messageOf([] { loadYamlString("name: x\nmap: &a [*a]\n", "c.yaml"); }),
            "c.yaml:2: expected an alias outside the collection its anchor names, got an alias "
            "inside it (a node that contains itself)");
  for (const char* text : {"&a {k: *a}", "a: &x [1, {b: [2, *x]}]", "- &x\n  - y: *x\n"}) {
    EXPECT_NE(messageOf([&] { loadYamlString(text, "c.yaml"); }).find("contains itself"),
              std::string::npos)
        << text;
  }
  const YamlNode ok =
      loadYamlString("a: &x [1, 2]\nb: *x\nc: &y {d: *x}\ne: [*y, *y]\n", "ok.yaml");
  EXPECT_EQ(ok["b"].asDoubles(2), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(ok["e"].items()[1]["d"].asDoubles(2), (std::vector<double>{1.0, 2.0}));
}

}  // namespace
}  // namespace dmsnav

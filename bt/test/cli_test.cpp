#include "dmsnav/bt/cli.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace dmsnav::bt {
namespace {

struct CliRun {
  int code{0};
  std::string out;
  std::string err;
};

CliRun run(const std::vector<std::string>& args) {
  BtFactory factory;
  registerNav2NodeModels(factory);
  std::ostringstream out;
  std::ostringstream err;
  CliRun r;
  r.code = runBtCommand(args, factory, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::string data(const std::string& name) { return std::string(DMSNAV_TEST_DATA_DIR) + "/" + name; }

TEST(BtCli, ModelsPrintsTheCatalogue) {
  const CliRun r = run({"models"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("<Action ID=\"ComputePathToPose\">"), std::string::npos);
  EXPECT_EQ(r.out.find("ID=\"Sequence\""), std::string::npos);
  EXPECT_NE(run({"models", "--all"}).out.find("ID=\"Sequence\""), std::string::npos);
}

// Every file is checked, as `dmsnav validate` does: a bad one does not hide the next.
TEST(BtCli, ValidateChecksEveryFileAndExitsTwoIfOneIsBad) {
  const CliRun good = run({"validate", data("cli/good.xml")});
  EXPECT_EQ(good.code, 0) << good.err;
  EXPECT_NE(good.out.find("good.xml: ok"), std::string::npos);
  const CliRun bad =
      run({"validate", data("cli/good.xml"), data("cli/bad_port.xml"), data("cli/good.xml")});
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err.rfind("error: " + data("cli/bad_port.xml") + ":4: <Spin>.spin_distance", 0), 0U)
      << bad.err;
  EXPECT_EQ(bad.out, data("cli/good.xml") + ": ok\n" + data("cli/good.xml") + ": ok\n");
}

TEST(BtCli, PrintShowsAnIndentedOutline) {
  const CliRun r = run({"print", data("cli/good.xml")});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("BehaviorTree Main (main)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n  Sequence \"root\"  (line 3)\n    Spin spin_dist=1.57  (line 4)\n"),
            std::string::npos)
      << r.out;
}

TEST(BtCli, UsageErrorsExitTwo) {
  EXPECT_EQ(run({}).code, 2);
  EXPECT_EQ(run({"validate"}).code, 2);
  EXPECT_EQ(run({"frobnicate"}).code, 2);
  EXPECT_EQ(run({"print", data("cli/missing.xml")}).code, 2);
}

}  // namespace
}  // namespace dmsnav::bt

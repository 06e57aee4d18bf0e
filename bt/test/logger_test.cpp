#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "dmsnav/bt/file_logger2.hpp"
#include "dmsnav/bt/loggers.hpp"
#include "dmsnav/bt/tree_nodes_model.hpp"
#include "support/test_nodes.hpp"

namespace dmsnav::bt {
namespace {

using testing::TreeFixture;

const char* kBody =
    "<Sequence name=\"seq\"><TestAsync name=\"run\"/><TestAction name=\"a\"/></Sequence>";

TEST(JsonLinesLogger, WritesOneObjectPerTransitionWithSimulatedTime) {
  TreeFixture f(kBody);
  f.async("run").setRunningTicks(1);
  std::ostringstream out;
  JsonLinesLogger logger(f.tree, out);
  f.tree.tickOnce();
  f.tree.manualClock()->advance(Duration::fromMilliseconds(250));
  f.tree.tickOnce();
  std::istringstream lines(out.str());
  std::vector<std::string> all;
  for (std::string line; std::getline(lines, line);) all.push_back(line);
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.front(),
            "{\"t\":0,\"t_ns\":0,\"uid\":1,\"node\":\"seq\",\"from\":\"IDLE\",\"to\":\"RUNNING\"}");
  bool saw_late_success = false;
  for (const auto& l : all) {
    saw_late_success |= l.find("\"t_ns\":250000000") != std::string::npos &&
                        l.find("\"node\":\"run\"") != std::string::npos &&
                        l.find("\"to\":\"SUCCESS\"") != std::string::npos;
  }
  EXPECT_TRUE(saw_late_success) << out.str();
}

TEST(ConsoleLogger, PrintsPathAndTransition) {
  TreeFixture f(kBody);
  std::ostringstream out;
  {
    ConsoleLogger logger(f.tree, out);
    logger.setShowTransitionToIdle(false);
    f.tree.tickOnce();
  }
  EXPECT_NE(out.str().find("run: IDLE -> RUNNING"), std::string::npos) << out.str();
  EXPECT_EQ(out.str().find("-> IDLE"), std::string::npos);
  f.tree.tickOnce();  // the logger is gone: nothing more, no crash
}

TEST(StatusChangeLogger, OutlivingTheTreeIsSafe) {
  std::ostringstream out;
  auto f = std::make_unique<TreeFixture>(kBody);
  JsonLinesLogger logger(f->tree, out);
  f.reset();
  SUCCEED();
}

std::filesystem::path tempBtlog(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         (name + "_" + std::to_string(::getpid()) + ".btlog");
}

TEST(FileLogger2, WritesTheDocumentedLayoutAndDecodesBack) {
  TreeFixture f(kBody);
  f.async("run").setRunningTicks(1);
  f.tree.manualClock()->set(Time::fromSeconds(2.0));
  const auto path = tempBtlog("btlog_layout");
  std::vector<BtlogTransition> expected;
  {
    FileLogger2 logger(f.tree, path);
    // A second observer records what the file should contain.
    f.tree.addObserver([&](Time t, const TreeNode& node, NodeStatus, NodeStatus status) {
      expected.push_back({(t.ns - Time::fromSeconds(2.0).ns) / 1000, node.uid(), status});
    });
    f.tree.tickOnce();
    f.tree.manualClock()->advance(Duration::fromMilliseconds(5));
    f.tree.tickOnce();
  }
  // Raw layout: magic, protocol byte, XML length + XML, start time, 9-byte records.
  std::ifstream in(path, std::ios::binary);
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(raw.size(), 31U);
  EXPECT_EQ(raw.substr(0, 18), "BTCPP4-FileLogger2");
  EXPECT_EQ(raw[18], '\x01');
  const uint32_t xml_size = static_cast<uint8_t>(raw[19]) | static_cast<uint8_t>(raw[20]) << 8 |
                            static_cast<uint8_t>(raw[21]) << 16 |
                            static_cast<uint32_t>(static_cast<uint8_t>(raw[22])) << 24;
  EXPECT_EQ(raw.compare(23, 5, "<root"), 0);
  const size_t records = raw.size() - 23 - xml_size - 8;
  EXPECT_EQ(records % 9, 0U);

  const BtlogContent content = readBtlog(path);
  EXPECT_EQ(content.protocol, 1);
  EXPECT_EQ(content.xml.size(), xml_size);
  EXPECT_NE(content.xml.find("_uid=\"2\""), std::string::npos);
  EXPECT_EQ(content.start_time_us, 2'000'000);
  EXPECT_EQ(records / 9, content.transitions.size());
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(content.transitions, expected);
  std::filesystem::remove(path);
}

TEST(FileLogger2, RejectsAnotherExtensionAndATruncatedFile) {
  TreeFixture f(kBody);
  EXPECT_THROW(FileLogger2(f.tree, std::filesystem::temp_directory_path() / "x.log"), InputError);
  const auto path = tempBtlog("btlog_truncated");
  {
    std::ofstream out(path, std::ios::binary);
    out << "BTCPP4-FileLogger2" << '\x01' << "\x10\x00\x00\x00"
        << "<root/>";
  }
  EXPECT_THROW(readBtlog(path), InputError);
  std::filesystem::remove(path);
}

TEST(TreeNodesModel, ExportsRegisteredNodesWithPortTypesAndDefaults) {
  BtFactory factory;
  factory.registerSimpleAction("Drive", [](TreeNode&) { return NodeStatus::SUCCESS; },
                               {InputPort<double>("speed", 0.5, "m/s"), OutputPort<int>("count")});
  const std::string xml = writeTreeNodesModelXml(factory);
  EXPECT_NE(xml.find("<Action ID=\"Drive\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<input_port name=\"speed\" type=\"double\" default=\"0.5\">m/s</input_port>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<output_port name=\"count\" type=\"int\"/>"), std::string::npos) << xml;
  EXPECT_EQ(xml.find("\"Sequence\""), std::string::npos);
  EXPECT_NE(writeTreeNodesModelXml(factory, true).find("<Control ID=\"Sequence\"/>"),
            std::string::npos);
  // The export reads back as a valid model file.
  EXPECT_NO_THROW(factory.registerBehaviorTreeFromText(xml));
}

TEST(TreeToXml, WritesEverySubtreeInstanceAndReloads) {
  BtFactory factory;
  factory.registerBehaviorTreeFromText(R"(<root BTCPP_format="4">
    <BehaviorTree ID="Main"><Sequence><SubTree ID="Inner" x="{a}"/><Inverter><AlwaysFailure/></Inverter></Sequence></BehaviorTree>
    <BehaviorTree ID="Inner"><Script code="x := 1"/></BehaviorTree></root>)");
  Tree tree = factory.createTree("Main");
  const std::string xml = writeTreeToXml(tree, false);
  BtFactory again;
  again.registerBehaviorTreeFromText(xml);
  EXPECT_EQ(again.createTree("Main").tickOnce(), NodeStatus::SUCCESS);
}

}  // namespace
}  // namespace dmsnav::bt

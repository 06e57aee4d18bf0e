#include <gtest/gtest.h>

#include "dmsnav/bt/factory.hpp"
#include "support/test_nodes.hpp"

namespace dmsnav::bt {
namespace {

using testing::mainTree;

InputError loadError(const std::string& xml) {
  BtFactory factory;
  testing::registerTestNodes(factory);
  try {
    factory.createTreeFromText(xml);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << xml;
  return InputError("", 0, "", "");
}

TEST(XmlErrors, UnknownNodeNamesLineAndTag) {
  const InputError e = loadError(
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Sequence>\n"
      "<inverter><AlwaysSuccess/></inverter>\n</Sequence></BehaviorTree></root>");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.found(), "inverter");
  EXPECT_NE(std::string(e.what()).find("did you mean <Inverter>"), std::string::npos);
}

TEST(XmlErrors, UnknownPortIsRejectedAtItsAttribute) {
  const InputError e =
      loadError(mainTree("<Timeout timeout_ms=\"1000\"><AlwaysSuccess/></Timeout>"));
  EXPECT_EQ(e.field(), "<Timeout>.timeout_ms");
  EXPECT_NE(e.expected().find("msec"), std::string::npos);
}

TEST(XmlErrors, ConstantThatDoesNotConvertFailsAtLoad) {
  const InputError e = loadError(mainTree(
      "<RetryUntilSuccessful num_attempts=\"three\"><AlwaysSuccess/></RetryUntilSuccessful>"));
  EXPECT_EQ(e.field(), "<RetryUntilSuccessful>.num_attempts");
  EXPECT_EQ(e.line(), 1);
}

TEST(XmlErrors, WrongChildrenCounts) {
  EXPECT_EQ(loadError(mainTree("<Inverter/>")).expected(), "exactly 1 child");
  EXPECT_EQ(loadError(mainTree("<Sequence/>")).expected(), "1 or more children");
  EXPECT_NE(loadError(mainTree("<AlwaysSuccess><AlwaysSuccess/></AlwaysSuccess>"))
                .expected()
                .find("no children"),
            std::string::npos);
}

TEST(XmlErrors, MalformedXmlReportsTheParserLine) {
  const InputError e =
      loadError("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Sequence>\n</root>");
  EXPECT_EQ(e.field(), "xml");
  EXPECT_GT(e.line(), 0);
}

TEST(XmlErrors, UnknownSubtreeAndRecursiveSubtree) {
  EXPECT_EQ(loadError(mainTree("<SubTree ID=\"Nope\"/>")).found(), "Nope");
  const InputError e = loadError(R"(<root BTCPP_format="4" main_tree_to_execute="A">
    <BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
    <BehaviorTree ID="B"><SubTree ID="A"/></BehaviorTree></root>)");
  EXPECT_EQ(e.expected(), "no recursive subtree");
}

TEST(XmlErrors, OutputPortNeedsABlackboardReference) {
  BtFactory factory;
  factory.registerSimpleAction("Out", [](TreeNode&) { return NodeStatus::SUCCESS; },
                               {OutputPort<int>("result")});
  EXPECT_THROW(factory.createTreeFromText(mainTree("<Out result=\"5\"/>")), InputError);
  EXPECT_NO_THROW(factory.createTreeFromText(mainTree("<Out result=\"{r}\"/>")));
}

TEST(XmlErrors, BlackboardEntryUsedWithTwoTypes) {
  BtFactory factory;
  factory.registerSimpleAction("OutInt", [](TreeNode&) { return NodeStatus::SUCCESS; },
                               {OutputPort<int>("v")});
  factory.registerSimpleAction("InPose", [](TreeNode&) { return NodeStatus::SUCCESS; },
                               {InputPort<Pose2D>("v")});
  EXPECT_THROW(factory.createTreeFromText(
                   mainTree("<Sequence><OutInt v=\"{x}\"/><InPose v=\"{x}\"/></Sequence>")),
               InputError);
}

}  // namespace
}  // namespace dmsnav::bt

namespace dmsnav::bt {
namespace {

struct BadXmlCase {
  const char* xml;
  const char* field;  // the InputError's field
};

// One case per class of malformed document (STYLE 7: a test per class of bad input).
const BadXmlCase kBadDocuments[] = {
    {"<rooot/>", "root"},
    {"<root BTCPP_format=\"5\"/>", "root.BTCPP_format"},
    {"<root BTCPP_format=\"4\"><Tree ID=\"x\"/></root>", "<Tree>"},
    {"<root BTCPP_format=\"4\"><BehaviorTree><AlwaysSuccess/></BehaviorTree>"
     "<BehaviorTree><AlwaysSuccess/></BehaviorTree></root>",
     "BehaviorTree.ID"},
    {"<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"/></root>", "BehaviorTree[A]"},
    {"<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>"
     "<BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree></root>",
     "BehaviorTree.ID"},
    {"<root BTCPP_format=\"4\"><BehaviorTree "
     "ID=\"Sequence\"><AlwaysSuccess/></BehaviorTree></root>",
     "BehaviorTree.ID"},
    {"<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><Action/></BehaviorTree></root>",
     "<Action>.ID"},
    {"<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><AlwaysSuccess "
     "ID=\"x\"/></BehaviorTree></root>",
     "<AlwaysSuccess>.ID"},
    {"<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><SubTree ID=\"B\"><AlwaysSuccess/></SubTree>"
     "</BehaviorTree></root>",
     "<SubTree>"},
    {"<root BTCPP_format=\"4\"><TreeNodesModel><Widget ID=\"W\"/></TreeNodesModel></root>",
     "TreeNodesModel.<Widget>"},
    {"<root BTCPP_format=\"4\"><TreeNodesModel><Action/></TreeNodesModel></root>", "<Action>.ID"},
    {"<root BTCPP_format=\"4\"><TreeNodesModel/><TreeNodesModel/></root>", "<TreeNodesModel>"},
    {"<root BTCPP_format=\"4\"><include/></root>", "include.path"},
    {"<root BTCPP_format=\"4\"><include path=\"x.xml\" ros_pkg=\"nav2\"/></root>",
     "include.ros_pkg"},
    {"<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><SubTree ID=\"B\" _autoremap=\"yes\"/>"
     "</BehaviorTree><BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree></root>",
     "<SubTree>._autoremap"},
    {"<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><SubTree ID=\"B\" _x=\"2\"/>"
     "</BehaviorTree><BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree></root>",
     "<SubTree>._x"},
};

TEST(XmlErrors, EveryClassOfMalformedDocumentIsAnInputError) {
  for (const BadXmlCase& c : kBadDocuments) {
    BtFactory factory;
    try {
      factory.registerBehaviorTreeFromText(c.xml);
      Tree tree = factory.createTree(factory.registeredBehaviorTrees().at(0));
      ADD_FAILURE() << "accepted: " << c.xml;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), c.field) << c.xml << "\n" << e.what();
    }
  }
}

TEST(XmlErrors, SeveralTreesNeedMainTreeToExecute) {
  BtFactory factory;
  EXPECT_THROW(factory.createTreeFromText(
                   "<root BTCPP_format=\"4\"><BehaviorTree ID=\"A\"><AlwaysSuccess/></BehaviorTree>"
                   "<BehaviorTree ID=\"B\"><AlwaysSuccess/></BehaviorTree></root>"),
               InputError);
  EXPECT_THROW(factory.createTree("Unknown"), InputError);
}

}  // namespace
}  // namespace dmsnav::bt

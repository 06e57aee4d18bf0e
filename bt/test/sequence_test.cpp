#include <gtest/gtest.h>

#include "dmsnav/bt/factory.hpp"

namespace dmsnav::bt {
namespace {

TEST(Sequence, SucceedsWhenAllChildrenSucceed) {
  BtFactory factory;
  Tree tree = factory.createTreeFromText(R"(
    <root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence><AlwaysSuccess/><AlwaysSuccess/></Sequence>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

}  // namespace
}  // namespace dmsnav::bt

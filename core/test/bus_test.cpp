#include "dmsnav/core/bus.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dmsnav/core/executor.hpp"

namespace dmsnav {
namespace {

TEST(Bus, LatestAndPollingSubscription) {
  Bus bus;
  auto sub = bus.subscription<msg::Twist>("/cmd_vel", 2);
  EXPECT_EQ(bus.latest<msg::Twist>("/cmd_vel"), nullptr);
  for (int i = 1; i <= 3; ++i) {
    msg::Twist t;
    t.linear.x = i;
    bus.publish("/cmd_vel", t);
  }
  ASSERT_NE(bus.latest<msg::Twist>("/cmd_vel"), nullptr);
  EXPECT_EQ(bus.latest<msg::Twist>("/cmd_vel")->linear.x, 3);
  auto got = sub.take();
  ASSERT_EQ(got.size(), 2U);  // depth 2 keeps the newest two
  EXPECT_EQ(got[0].linear.x, 2);
  EXPECT_EQ(got[1].linear.x, 3);
  EXPECT_TRUE(sub.take().empty());
}

TEST(Bus, RejectsNaNAndReportsIt) {
  Bus bus;
  int delivered = 0;
  std::string reason;
  bus.subscribe<msg::Twist>("/cmd_vel", [&](const msg::Twist&) { ++delivered; });
  bus.subscribe<RejectedMessage>(Bus::kRejectedTopic,
                                 [&](const RejectedMessage& r) { reason = r.topic; });
  msg::Twist bad;
  bad.linear.x = std::nan("");
  EXPECT_FALSE(bus.publish("/cmd_vel", bad));
  EXPECT_EQ(delivered, 0);
  EXPECT_EQ(reason, "/cmd_vel");
  EXPECT_EQ(bus.rejectedCount("/cmd_vel"), 1U);
}

TEST(Bus, NaNRangeInScanIsNoReturnNotAnError) {
  Bus bus;
  msg::LaserScan scan;
  scan.angle_min = 0.0F;
  scan.angle_increment = 0.5F;
  scan.angle_max = 1.0F;
  scan.range_min = 0.1F;
  scan.range_max = 8.0F;
  scan.ranges = {1.0F, std::nanf(""), INFINITY};
  EXPECT_TRUE(bus.publish("/scan", scan));
  scan.ranges.clear();
  EXPECT_FALSE(bus.publish("/scan", scan));
}

TEST(Bus, WrongTypeOnTopicIsAProgrammerError) {
  Bus bus;
  bus.publish("/x", msg::Twist{});
  EXPECT_THROW(bus.publish("/x", msg::Imu{}), std::logic_error);
}

TEST(Bus, ServicesAreSynchronousAndMayBeAbsent) {
  Bus bus;
  EXPECT_FALSE((bus.call<int, int>("/double", 2)));
  bus.advertiseService<int, int>("/double", [](const int& x) { return 2 * x; });
  EXPECT_EQ((bus.call<int, int>("/double", 21)), 42);
}

struct Counter : Component {
  Counter(std::string n, Duration p, std::vector<std::string>& log)
      : n_(std::move(n)), p_(p), log_(log) {}
  std::string_view name() const override { return n_; }
  Duration period() const override { return p_; }
  void tick(Time now) override { log_.push_back(n_ + "@" + std::to_string(now.ns / 1'000'000)); }
  std::string n_;
  Duration p_;
  std::vector<std::string>& log_;
};

TEST(Executor, RunsAtRatesInPriorityThenRegistrationOrder) {
  Bus bus;
  Executor exec(bus);
  std::vector<std::string> log;
  Counter slow("slow", Duration::fromMilliseconds(20), log);
  Counter fast("fast", Duration::fromMilliseconds(10), log);
  Counter first("first", Duration::fromMilliseconds(20), log);
  exec.add(slow);
  exec.add(fast);
  exec.add(first, -1);
  exec.runUntil(Time::fromSeconds(0.02));
  const std::vector<std::string> expected{"first@0",  "slow@0",  "fast@0", "fast@10",
                                          "first@20", "slow@20", "fast@20"};
  EXPECT_EQ(log, expected);
  EXPECT_EQ(exec.now(), Time::fromSeconds(0.02));
}

}  // namespace
}  // namespace dmsnav

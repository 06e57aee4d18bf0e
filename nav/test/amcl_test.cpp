#include "dmsnav/nav/amcl.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "amcl/kld_histogram.hpp"
#include "amcl/laser_model.hpp"
#include "amcl/likelihood_field.hpp"
#include "amcl/motion_model.hpp"
#include "dmsnav/core/error.hpp"
#include "dmsnav/core/executor.hpp"
#include "dmsnav/core/yaml.hpp"
#include "support/unicycle_sim.hpp"

namespace dmsnav::nav {
namespace {

/// An 8 x 6 m room with two wall stubs and two boxes, so that no two poses look alike. The outer
/// walls are 0.15 m thick as in a real map: a one-cell wall at the map edge makes the likelihood
/// field fall off steeply behind the wall (off-map counts as max distance) and biases the filter.
msg::OccupancyGrid room() {
  return test::makeGrid(8.0, 6.0, 0.05,
                        {{2.6, 0.0, 2.8, 1.2},
                         {5.0, 4.2, 5.2, 6.0},
                         {6.2, 1.0, 6.8, 1.6},
                         {1.0, 4.4, 1.4, 4.8},
                         {0.0, 0.0, 8.0, 0.15},
                         {0.0, 5.85, 8.0, 6.0},
                         {0.0, 0.0, 0.15, 6.0},
                         {7.85, 0.0, 8.0, 6.0}});
}

/// Start of a counter-clockwise circle of radius 1.25 m around (4, 3) that clears every wall.
constexpr Pose2D kStart{4.0, 1.75, 0.0};
constexpr double kSpeed = 0.25;  ///< m/s
constexpr double kTurn = 0.2;    ///< rad/s

/// The unicycle test double (exact /odom, ray-cast /scan), odometry corrupted with a constant
/// yaw-rate bias on its way to the filter, and AMCL on top.
class Harness {
 public:
  Harness(const AmclParams& params, uint64_t seed, double yaw_bias, Pose2D initial_offset = {},
          msg::OccupancyGrid map = room(), Pose2D start = kStart)
      : start_(start), sim_(bus_, map, simOptions(start)), yaw_bias_(yaw_bias) {
    exec_.add(sim_);
    bus_.publish("/map", map);
    msg::PoseStamped initial;
    initial.header.frame_id = "map";
    initial.pose = msg::toPose(start_.compose(initial_offset));
    bus_.publish("/initialpose", initial);
    amcl_ = std::make_unique<AmclLocalization>(params, bus_, seed);
    bus_.subscribe<msg::Odometry>("/odom", [this](const msg::Odometry& o) { onExactOdom(o); });
  }

  void drive(double linear, double angular, double seconds) {
    msg::Twist cmd;
    cmd.linear.x = linear;
    cmd.angular.z = angular;
    bus_.publish("/cmd_vel", cmd);
    exec_.runFor(Duration::fromSeconds(seconds));
  }

  /// The robot's map pose by AMCL (map -> odom applied to the drifting odometry).
  std::optional<Pose2D> amclPose() const {
    const auto t = amcl_->mapToOdom();
    if (!t) return std::nullopt;
    return t->compose(biased_);
  }
  /// The robot's map pose by odometry alone (the initial pose's map -> odom).
  Pose2D odometryPose() const { return start_.compose(biased_); }
  const Pose2D& truth() const { return sim_.pose(); }
  AmclLocalization& amcl() { return *amcl_; }
  Bus& bus() { return bus_; }
  Executor& exec() { return exec_; }
  const Pose2D& biasedOdom() const { return biased_; }

 private:
  static test::UnicycleSimOptions simOptions(const Pose2D& start) {
    test::UnicycleSimOptions o;
    o.start = start;
    return o;
  }
  void onExactOdom(const msg::Odometry& exact) {
    const Pose2D pose = msg::toPose2D(exact.pose.pose);
    if (has_last_) {
      const Pose2D delta = last_exact_.inverse().compose(pose);
      const double dt = (exact.header.stamp - last_stamp_).seconds();
      const bool moving = std::hypot(delta.x, delta.y) > 1e-9 || std::fabs(delta.theta) > 1e-9;
      biased_ = biased_.compose({delta.x, delta.y, delta.theta + (moving ? yaw_bias_ * dt : 0.0)});
    }
    has_last_ = true;
    last_exact_ = pose;
    last_stamp_ = exact.header.stamp;
    msg::Odometry biased = exact;
    biased.pose.pose = msg::toPose(biased_);
    amcl_->onOdometry(biased);
  }

  Pose2D start_;
  Bus bus_;
  Executor exec_{bus_};
  test::UnicycleSim sim_;
  std::unique_ptr<AmclLocalization> amcl_;
  double yaw_bias_;
  bool has_last_{false};
  Pose2D last_exact_{};
  Time last_stamp_{};
  Pose2D biased_{};
};

double positionError(const Pose2D& a, const Pose2D& b) {
  return distance(a.position(), b.position());
}
double yawError(const Pose2D& a, const Pose2D& b) { return std::fabs(angleDiff(a.theta, b.theta)); }

TEST(Amcl, TracksTheRobotWhileBiasedOdometryDrifts) {
  // 0.01 rad/s is five times the simulator's yaw_bias_sigma: odometry alone ends far off.
  Harness h(AmclParams{}, 7, 0.01);
  double worst_position = 0.0;
  double worst_yaw = 0.0;
  double sum_position = 0.0;
  double sum_yaw = 0.0;
  int samples = 0;
  for (int second = 0; second < 60; ++second) {
    h.drive(kSpeed, kTurn, 1.0);
    const auto pose = h.amclPose();
    ASSERT_TRUE(pose.has_value());
    if (second < 5) continue;  // converging
    const double position = positionError(*pose, h.truth());
    const double yaw = yawError(*pose, h.truth());
    worst_position = std::max(worst_position, position);
    worst_yaw = std::max(worst_yaw, yaw);
    sum_position += position;
    sum_yaw += yaw;
    ++samples;
  }
  // With Nav2's noisy default alphas (0.2) the cloud stays ~0.1 m wide and its mean lags a few
  // cm along a curved path; docs/amcl.md has the measured figures.
  EXPECT_LT(sum_position / samples, 0.1);
  EXPECT_LT(sum_yaw / samples, 0.05);
  EXPECT_LT(worst_position, 0.2);
  EXPECT_LT(worst_yaw, 0.1);
  EXPECT_LT(positionError(*h.amclPose(), h.truth()), 0.1);
  EXPECT_LT(yawError(*h.amclPose(), h.truth()), 0.05);
  EXPECT_GT(positionError(h.odometryPose(), h.truth()), 0.3);
  EXPECT_GT(h.amcl().updateCount(), 40);
}

TEST(Amcl, CorrectsAWrongInitialPose) {
  Harness h(AmclParams{}, 3, 0.0, {0.3, 0.0, 0.0});
  const Pose2D believed = *h.amcl().estimate();
  EXPECT_NEAR(positionError(believed, h.truth()), 0.3, 1e-9);
  for (int i = 0; i < 8; ++i) h.drive(kSpeed, kTurn, 1.0);  // a few updates
  EXPECT_GE(h.amcl().updateCount(), 5);
  EXPECT_LT(positionError(*h.amclPose(), h.truth()), 0.1);
  EXPECT_LT(yawError(*h.amclPose(), h.truth()), 0.05);
}

TEST(Amcl, PublishesEachEstimateOnAmclPoseWithTheFilterCovariance) {
  Harness h(AmclParams{}, 11, 0.0);
  std::vector<msg::PoseWithCovarianceStamped> published;
  h.bus().subscribe<msg::PoseWithCovarianceStamped>(
      "/amcl_pose", [&](const msg::PoseWithCovarianceStamped& p) { published.push_back(p); });
  for (int i = 0; i < 10; ++i) h.drive(kSpeed, kTurn, 1.0);
  ASSERT_GE(published.size(), 5U);
  const auto& last = published.back();
  EXPECT_EQ(last.header.frame_id, "map");
  const Pose2D pose = msg::toPose2D(last.pose.pose);
  EXPECT_NEAR(pose.x, h.amcl().estimate()->x, 1e-12);
  EXPECT_NEAR(pose.y, h.amcl().estimate()->y, 1e-12);
  // The covariance is the whole cloud's spread (Nav2's default alphas keep it decimetres wide),
  // and it is consistent with the estimate's true error.
  const auto& cov = last.pose.covariance;
  const amcl::Cluster cloud = amcl::clusterStatistics(h.amcl().particles()).set;
  EXPECT_DOUBLE_EQ(cov[0], cloud.var_x);
  EXPECT_DOUBLE_EQ(cov[7], cloud.var_y);
  EXPECT_DOUBLE_EQ(cov[35], cloud.var_yaw);
  EXPECT_GT(cov[0], 1e-5);
  EXPECT_LT(cov[0], 0.25);
  EXPECT_GT(cov[7], 1e-5);
  EXPECT_LT(cov[7], 0.25);
  EXPECT_DOUBLE_EQ(cov[1], cov[6]);
  EXPECT_GT(cov[35], 0.0);
  EXPECT_LT(cov[35], 0.25);
  EXPECT_LT(std::fabs(pose.x - h.truth().x), 3.0 * std::sqrt(cov[0]));
  EXPECT_LT(std::fabs(pose.y - h.truth().y), 3.0 * std::sqrt(cov[7]));
  EXPECT_EQ(cov[14], 0.0);  // z is not estimated
  // Stamped with the scan it came from: not later than the bus clock, strictly increasing.
  for (std::size_t i = 1; i < published.size(); ++i) {
    EXPECT_LT(published[i - 1].header.stamp, published[i].header.stamp);
  }
  EXPECT_LE(last.header.stamp, h.bus().now());
}

TEST(AmclKld, SetCovarianceSpansEveryClusterAsAmclPublishesIt) {
  // A cloud split in two 2 m apart: the heaviest cluster is tight, the filter's covariance (what
  // amcl puts on /amcl_pose) is wide: var x = (0.7 * 0.3) * 2^2 = 0.84.
  std::vector<AmclParticle> ps = {
      {{1.0, 1.0, 0.0}, 0.35}, {{1.0, 1.0, 0.0}, 0.35}, {{3.0, 1.0, 0.0}, 0.3}};
  const auto clusters = amcl::clusterStatistics(ps).clusters;
  ASSERT_EQ(clusters.size(), 2U);
  const auto& best = clusters[static_cast<std::size_t>(amcl::heaviestCluster(clusters))];
  EXPECT_NEAR(best.var_x, 0.0, 1e-12);
  const amcl::Cluster set = amcl::clusterStatistics(ps).set;
  EXPECT_NEAR(set.weight, 1.0, 1e-12);
  EXPECT_EQ(set.count, 3);
  EXPECT_NEAR(set.mean.x, 1.6, 1e-12);
  EXPECT_NEAR(set.var_x, 0.84, 1e-12);
  EXPECT_NEAR(set.var_y, 0.0, 1e-12);
}

TEST(AmclKld, ClusterCovarianceIsTheWeightedSecondMoment) {
  // Two equally weighted particles 0.2 m apart in x, in one bin: var x = 0.1^2, var y = 0.
  std::vector<AmclParticle> ps = {{{1.1, 1.2, 0.1}, 0.5}, {{1.3, 1.2, -0.1}, 0.5}};
  const auto clusters = amcl::clusterStatistics(ps).clusters;
  ASSERT_EQ(clusters.size(), 1U);
  EXPECT_NEAR(clusters[0].var_x, 0.01, 1e-12);
  EXPECT_NEAR(clusters[0].var_y, 0.0, 1e-12);
  EXPECT_NEAR(clusters[0].cov_xy, 0.0, 1e-12);
  // Circular variance -2 ln |mean unit vector| = -2 ln cos(0.1).
  EXPECT_NEAR(clusters[0].var_yaw, -2.0 * std::log(std::cos(0.1)), 1e-12);
}

TEST(Amcl, UpdatesOnlyAfterUpdateMinDOrA) {
  Harness h(AmclParams{}, 5, 0.0);
  h.drive(0.0, 0.0, 0.5);
  EXPECT_EQ(h.amcl().updateCount(), 1);  // the first scan after the initial pose
  const Pose2D after_first = *h.amcl().mapToOdom();
  h.drive(0.1, 0.0, 2.0);  // 0.2 m < update_min_d
  EXPECT_EQ(h.amcl().updateCount(), 1);
  EXPECT_EQ(*h.amcl().mapToOdom(), after_first);  // held between updates
  h.drive(0.1, 0.0, 1.0);                         // 0.3 m in total
  EXPECT_EQ(h.amcl().updateCount(), 2);
  h.drive(0.0, 0.1, 1.5);  // 0.15 rad < update_min_a
  EXPECT_EQ(h.amcl().updateCount(), 2);
  h.drive(0.0, 0.1, 1.0);  // 0.25 rad
  EXPECT_EQ(h.amcl().updateCount(), 3);
}

TEST(Amcl, NoPoseBeforeAnInitialPose) {
  Bus bus;
  bus.publish("/map", room());
  AmclLocalization amcl(AmclParams{}, bus, 1);
  msg::Odometry odom;
  amcl.onOdometry(odom);
  EXPECT_FALSE(amcl.mapToOdom().has_value());
  EXPECT_FALSE(amcl.estimate().has_value());
  EXPECT_TRUE(amcl.hasMap());
}

TEST(Amcl, SetInitialPoseParameterInitialisesWithoutTopic) {
  Bus bus;
  bus.publish("/map", room());
  AmclParams p;
  p.set_initial_pose = true;
  p.initial_pose = {1.0, 2.0, 0.5};
  AmclLocalization amcl(p, bus, 1);
  msg::Odometry odom;
  odom.pose.pose = msg::toPose({0.5, 0.0, 0.0});
  amcl.onOdometry(odom);
  const Pose2D t = *amcl.mapToOdom();
  const Pose2D robot = t.compose({0.5, 0.0, 0.0});
  EXPECT_NEAR(robot.x, 1.0, 1e-12);
  EXPECT_NEAR(robot.y, 2.0, 1e-12);
  EXPECT_EQ(amcl.particleCount(), 2000u);
}

msg::Odometry odomAt(double seconds, const Pose2D& pose) {
  msg::Odometry o;
  o.header.stamp = Time::fromSeconds(seconds);
  o.pose.pose = msg::toPose(pose);
  return o;
}

TEST(Amcl, InitialPoseAddsTheOdometrySinceItsStamp) {
  Bus bus;
  bus.publish("/map", room());
  AmclLocalization amcl(AmclParams{}, bus, 1);
  amcl.onOdometry(odomAt(0.0, {0.0, 0.0, 0.0}));
  amcl.onOdometry(odomAt(1.0, {1.0, 0.0, 0.0}));
  msg::PoseStamped initial;
  initial.header.frame_id = "map";
  initial.header.stamp = Time::fromSeconds(0.0);  // where the robot was at t = 0
  initial.pose = msg::toPose({3.0, 2.0, kPi / 2});
  bus.publish("/initialpose", initial);
  // amcl_node handleInitialPose: the 1 m driven since then (along the robot's x) is added.
  const Pose2D now = amcl.mapToOdom()->compose({1.0, 0.0, 0.0});
  EXPECT_NEAR(now.x, 3.0, 1e-9);
  EXPECT_NEAR(now.y, 3.0, 1e-9);
  EXPECT_NEAR(amcl.estimate()->y, 3.0, 1e-9);
  // Initial poses in another frame are ignored, as amcl does.
  initial.header.frame_id = "odom";
  initial.pose = msg::toPose({0.0, 0.0, 0.0});
  bus.publish("/initialpose", initial);
  EXPECT_NEAR(amcl.estimate()->y, 3.0, 1e-9);
}

TEST(Amcl, AScanWaitsForOdometryCoveringItsStamp) {
  Harness h(AmclParams{}, 8, 0.0);
  h.drive(0.0, 0.0, 0.3);
  ASSERT_EQ(h.amcl().updateCount(), 1);
  // A scan stamped after the newest odometry (the robot turned 0.5 rad meanwhile).
  msg::LaserScan scan = *h.bus().latest<msg::LaserScan>("/scan");
  const Time later = h.bus().now() + Duration::fromSeconds(0.5);
  scan.header.stamp = later;
  h.bus().publish("/scan", scan);
  EXPECT_EQ(h.amcl().updateCount(), 1);  // deferred, not processed with stale odometry
  msg::Odometry odom = odomAt(later.seconds(), {0.0, 0.0, 0.5});
  h.amcl().onOdometry(odom);
  EXPECT_EQ(h.amcl().updateCount(), 2);
}

void runFixedEpisode(Harness& h) {
  for (int i = 0; i < 12; ++i) h.drive(kSpeed, kTurn, 1.0);
}

TEST(Amcl, SameSeedSameParticlesBitForBit) {
  Harness a(AmclParams{}, 11, 0.02);
  Harness b(AmclParams{}, 11, 0.02);
  Harness c(AmclParams{}, 12, 0.02);
  runFixedEpisode(a);
  runFixedEpisode(b);
  runFixedEpisode(c);
  ASSERT_EQ(a.amcl().particleCount(), b.amcl().particleCount());
  const auto& pa = a.amcl().particles();
  const auto& pb = b.amcl().particles();
  EXPECT_EQ(std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(AmclParticle)), 0);
  const Pose2D ea = *a.amcl().estimate();
  const Pose2D eb = *b.amcl().estimate();
  EXPECT_EQ(std::memcmp(&ea, &eb, sizeof(Pose2D)), 0);
  const auto& pc = c.amcl().particles();
  bool differs = pc.size() != pa.size();
  for (std::size_t i = 0; !differs && i < pa.size(); ++i) differs = !(pa[i].pose == pc[i].pose);
  EXPECT_TRUE(differs);
}

TEST(Amcl, NoReturnReadingsAreIgnored) {
  Harness h(AmclParams{}, 9, 0.02);
  // Corrupt every scan before AMCL sees it: the filter subscribed first, so re-publish a
  // damaged copy on a second topic the filter reads instead.
  AmclParams p;
  p.scan_topic = "scan_damaged";
  Bus& bus = h.bus();
  auto damaged_filter = std::make_unique<AmclLocalization>(p, bus, 9);
  bus.subscribe<msg::LaserScan>("/scan", [&bus](const msg::LaserScan& s) {
    msg::LaserScan d = s;
    // Of the 60 beams amcl uses (every 6th), four in six carry no return; the rest suffice.
    for (std::size_t i = 0; i < d.ranges.size(); ++i) {
      const std::size_t used = i / 6;
      if (used % 6 == 0) d.ranges[i] = std::numeric_limits<float>::quiet_NaN();
      if (used % 6 == 1) d.ranges[i] = std::numeric_limits<float>::infinity();
      if (used % 6 == 2) d.ranges[i] = -std::numeric_limits<float>::infinity();
      if (used % 6 == 3) d.ranges[i] = 0.01F;  // below range_min
    }
    bus.publish("/scan_damaged", d);
  });
  bus.subscribe<msg::Odometry>("/odom", [&](const msg::Odometry& exact) {
    msg::Odometry o;
    o.header.stamp = exact.header.stamp;
    o.pose.pose = msg::toPose(h.biasedOdom());
    damaged_filter->onOdometry(o);
  });
  for (int i = 0; i < 30; ++i) h.drive(kSpeed, kTurn, 1.0);
  ASSERT_GT(damaged_filter->updateCount(), 10);
  const Pose2D robot = damaged_filter->mapToOdom()->compose(h.biasedOdom());
  EXPECT_TRUE(std::isfinite(robot.x) && std::isfinite(robot.y) && std::isfinite(robot.theta));
  EXPECT_LT(positionError(robot, h.truth()), 0.1);
}

TEST(Amcl, AllBeamsWithoutReturnKeepUniformWeights) {
  Harness h(AmclParams{}, 2, 0.0);
  h.drive(0.0, 0.0, 0.1);
  msg::LaserScan s = *h.bus().latest<msg::LaserScan>("/scan");
  for (auto& r : s.ranges) r = std::numeric_limits<float>::quiet_NaN();
  const amcl::BeamSet beams = amcl::selectBeams(s, AmclParams{});
  EXPECT_TRUE(beams.range.empty());
  EXPECT_EQ(beams.evaluated, 60);
  // The weight update then multiplies every particle by the same p = 1, wherever it is: the
  // weights stay as they were (uniform stays uniform).
  const AmclParams params;
  const amcl::LikelihoodField field(room(), params.laser_likelihood_max_dist, params.sigma_hit);
  std::vector<AmclParticle> ps = {{{1.0, 1.0, 0.0}, 0.25},
                                  {{4.0, 3.0, 1.0}, 0.25},
                                  {{6.5, 1.3, -2.0}, 0.25},    // inside a box
                                  {{20.0, 20.0, 0.0}, 0.25}};  // off the map
  const double total = amcl::applyLikelihoodField(beams, field, params, ps);
  EXPECT_DOUBLE_EQ(total, 1.0);
  for (const auto& p : ps) EXPECT_DOUBLE_EQ(p.weight, 0.25);
}

TEST(Amcl, SubsamplesMaxBeamsEvenlyAsAmcl) {
  msg::LaserScan s;
  s.angle_increment = static_cast<float>(2.0 * kPi / 360.0);
  s.angle_max = s.angle_increment * 359.0F;
  s.range_min = 0.12F;
  s.range_max = 3.5F;
  s.ranges.assign(360, 1.0F);
  const amcl::BeamSet beams = amcl::selectBeams(s, AmclParams{});
  // step = (360 - 1) / (60 - 1) = 6: beams 0, 6, ..., 354.
  ASSERT_EQ(beams.range.size(), 60u);
  EXPECT_NEAR(std::atan2(beams.sin_bearing[1], beams.cos_bearing[1]), 6 * s.angle_increment, 1e-6);
  AmclParams capped;
  capped.laser_max_range = 0.9;  // below every reading: all are max-range
  EXPECT_TRUE(amcl::selectBeams(s, capped).range.empty());
  AmclParams floor;
  floor.laser_min_range = 1.5;  // above every reading: short readings become max range
  EXPECT_TRUE(amcl::selectBeams(s, floor).range.empty());
}

TEST(Amcl, ParticleCountDropsTowardMinWhenConverged) {
  Harness h(AmclParams{}, 4, 0.0);
  EXPECT_EQ(h.amcl().particleCount(), 2000u);
  h.drive(0.0, 0.3, 20.0);  // turning in place: the cloud converges to a few KLD bins
  // pf.c stops one sample past the KLD limit, which is min_particles for few bins.
  EXPECT_GE(h.amcl().particleCount(), 500u);
  EXPECT_LE(h.amcl().particleCount(), 520u);
  AmclParams wide;
  wide.min_particles = 100;
  Harness w(wide, 4, 0.0);
  w.drive(0.0, 0.3, 20.0);
  EXPECT_LT(w.amcl().particleCount(), 500u);
}

double fractionFartherThan(Harness& h, double radius) {
  int far = 0;
  for (const auto& q : h.amcl().particles()) far += positionError(q.pose, h.truth()) > radius;
  return static_cast<double>(far) / static_cast<double>(h.amcl().particleCount());
}

void kidnap(Harness& h) {
  for (int i = 0; i < 6; ++i) h.drive(kSpeed, kTurn, 1.0);
  // The filter now scores the scans against a different map: the likelihood falls.
  h.bus().publish("/map", test::makeGrid(8.0, 6.0, 0.05, {{0.5, 0.5, 7.5, 0.9}}));
  for (int i = 0; i < 10; ++i) h.drive(kSpeed, kTurn, 1.0);
}

TEST(Amcl, RecoveryInjectsRandomParticlesWhenLikelihoodFalls) {
  AmclParams p;
  p.recovery_alpha_slow = 0.001;
  p.recovery_alpha_fast = 0.5;
  Harness h(p, 6, 0.0);
  kidnap(h);
  const double with_recovery = fractionFartherThan(h, 2.0);
  Harness off(AmclParams{}, 6, 0.0);
  kidnap(off);
  const double without = fractionFartherThan(off, 2.0);
  // w_fast < w_slow: uniform particles from anywhere in the free space (measured 0.098 vs 0.012).
  EXPECT_GT(with_recovery, 0.05);
  EXPECT_GT(with_recovery, 3.0 * without);
}

// --- parts ---

TEST(AmclLikelihoodField, DistanceMatchesBruteForceAndIsCapped) {
  msg::OccupancyGrid g;
  g.info.resolution = 0.1F;
  g.info.width = 23;
  g.info.height = 17;
  g.info.origin.position.x = -1.0;
  g.data.assign(23 * 17, 0);
  for (uint32_t i : {5u, 40u, 41u, 200u, 333u, 390u}) g.data[i] = 100;
  g.data[100] = -1;  // unknown is not an obstacle
  const double max_dist = 0.8;
  const amcl::LikelihoodField field(g, max_dist, 0.2);
  for (uint32_t j = 0; j < 17; ++j) {
    for (uint32_t i = 0; i < 23; ++i) {
      double best = 1e9;
      for (uint32_t k = 0; k < g.data.size(); ++k) {
        if (g.data[k] != 100) continue;
        const double dx = static_cast<double>(k % 23) - i;
        const double dy = static_cast<double>(k / 23) - j;
        best = std::min(best, std::hypot(dx, dy) * static_cast<double>(g.info.resolution));
      }
      EXPECT_NEAR(field.distance(i, j), std::min(best, max_dist), 1e-9) << i << "," << j;
    }
  }
  // Cell (5, 0) is occupied: its centre scores exp(0) = 1; off the map scores max_dist.
  EXPECT_DOUBLE_EQ(field.hitGaussian(-1.0 + 0.55, 0.05), 1.0);
  EXPECT_DOUBLE_EQ(field.hitGaussian(-5.0, 0.0), std::exp(-(0.8 * 0.8) / (2 * 0.2 * 0.2)));
  EXPECT_EQ(field.freeCellCount(), 23u * 17u - 7u);
}

TEST(AmclKld, SampleLimitFollowsFox) {
  EXPECT_EQ(amcl::kldSampleLimit(1, 500, 2000, 0.05, 0.99), 2000);
  EXPECT_EQ(amcl::kldSampleLimit(10, 500, 2000, 0.05, 0.99), 500);
  // k = 101: (100 / 0.1) * (1 - 2/900 + sqrt(2/900) * 0.99)^3 = 1139.37 -> 1140.
  EXPECT_EQ(amcl::kldSampleLimit(101, 500, 2000, 0.05, 0.99), 1140);
  EXPECT_EQ(amcl::kldSampleLimit(1000, 500, 2000, 0.05, 0.99), 2000);
}

TEST(AmclKld, ClustersJoinNeighbourBinsAndWrapTheHeading) {
  std::vector<AmclParticle> ps = {{{0.1, 0.1, kPi - 0.01}, 0.3},
                                  {{0.1, 0.1, -kPi + 0.01}, 0.3},
                                  {{0.6, 0.1, 0.0}, 0.1},  // neighbour bin of neither (yaw 0)
                                  {{5.0, 5.0, 0.0}, 0.3}};
  const auto clusters = amcl::clusterStatistics(ps).clusters;
  ASSERT_EQ(clusters.size(), 3u);
  const int best = amcl::heaviestCluster(clusters);
  ASSERT_GE(best, 0);
  const auto& c = clusters[static_cast<std::size_t>(best)];
  EXPECT_NEAR(c.weight, 0.6, 1e-12);
  EXPECT_EQ(c.count, 2);
  EXPECT_NEAR(std::fabs(c.mean.theta), kPi, 1e-9);
}

TEST(AmclMotion, ZeroNoiseAppliesOdometryInEachParticlesFrame) {
  Rng rng(1);
  std::vector<AmclParticle> ps = {{{1.0, 1.0, kPi / 2}, 1.0}};
  // Odometry: from (0, 0, 0) forward 1 m and a quarter turn left.
  const Pose2D odom_pose{1.0, 0.0, kPi / 2};
  amcl::sampleDifferentialMotion({0.0, 0.0, 0.0, 0.0}, odom_pose, odom_pose, ps, rng);
  EXPECT_NEAR(ps[0].pose.x, 1.0, 1e-12);
  EXPECT_NEAR(ps[0].pose.y, 2.0, 1e-12);
  EXPECT_NEAR(angleDiff(ps[0].pose.theta, kPi), 0.0, 1e-12);
}

TEST(AmclMotion, NoiseGrowsWithTravel) {
  Rng rng(1);
  std::vector<AmclParticle> ps(2000, {{0.0, 0.0, 0.0}, 1.0});
  // alpha2 = 0: no heading noise from translation, so x is the sampled translation itself.
  amcl::sampleDifferentialMotion({0.2, 0.0, 0.2, 0.2}, {1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, ps, rng);
  double mean = 0.0, var = 0.0;
  for (const auto& p : ps) mean += p.pose.x / 2000.0;
  for (const auto& p : ps) var += (p.pose.x - mean) * (p.pose.x - mean) / 2000.0;
  EXPECT_NEAR(mean, 1.0, 0.05);
  EXPECT_NEAR(var, 0.2, 0.03);  // alpha3 * trans^2
}

// --- parameters ---

AmclParams readText(const std::string& text, ParamReport& report) {
  const YamlNode root = loadYamlString(text, "amcl.yaml");
  ParamSection section({root}, "amcl", report);
  AmclParams out;
  readAmclParams(section, out);
  return out;
}

void expectErrorAt(const std::string& text, const std::string& field) {
  ParamReport report;
  try {
    readText(text, report);
    FAIL() << "expected InputError for " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "amcl.yaml");
    EXPECT_GT(e.line(), 0);
    EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
  }
}

TEST(AmclParamsReader, Nav2HumbleFileGivesTheDefaults) {
  const std::filesystem::path file =
      std::filesystem::path(DMSNAV_SHARED_DIR) / "external/nav2/humble/params/nav2_params.yaml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  const YamlNode root = loadYamlFile(file);
  ParamReport report;
  ParamSection section({root["amcl"]["ros__parameters"]}, "amcl", report);
  AmclParams read;
  readAmclParams(section, read);
  const AmclParams d;
  EXPECT_EQ(read.alpha1, d.alpha1);
  EXPECT_EQ(read.max_particles, d.max_particles);
  EXPECT_EQ(read.min_particles, d.min_particles);
  EXPECT_EQ(read.max_beams, d.max_beams);
  EXPECT_EQ(read.pf_z, d.pf_z);
  EXPECT_EQ(read.sigma_hit, d.sigma_hit);
  EXPECT_EQ(read.laser_max_range, d.laser_max_range);
  EXPECT_EQ(read.update_min_d, d.update_min_d);
  EXPECT_EQ(read.scan_topic, "scan");
  const auto& u = report.unsupported;
  EXPECT_NE(std::find(u.begin(), u.end(), "amcl.tf_broadcast"), u.end());
}

TEST(AmclParamsReader, ReadsValuesAndNestedInitialPose) {
  ParamReport report;
  const AmclParams p = readText(
      "max_particles: 800\nmin_particles: 100\nz_hit: 0.9\nset_initial_pose: true\n"
      "initial_pose: {x: 1.5, y: -2.0, z: 0.0, yaw: 0.25}\n",
      report);
  EXPECT_EQ(p.max_particles, 800);
  EXPECT_EQ(p.min_particles, 100);
  EXPECT_EQ(p.z_hit, 0.9);
  EXPECT_TRUE(p.set_initial_pose);
  EXPECT_EQ(p.initial_pose, (Pose2D{1.5, -2.0, 0.25}));
}

TEST(AmclParamsReader, BadValuesNameTheKey) {
  expectErrorAt("laser_model_type: beam\n", "laser_model_type");
  expectErrorAt("laser_model_type: likelihood_field_prob\n", "laser_model_type");
  expectErrorAt("robot_model_type: nav2_amcl::OmniMotionModel\n", "robot_model_type");
  expectErrorAt("min_particles: -5\n", "min_particles");
  expectErrorAt("alpha1: 0.2\nmin_particles: 3000\n", "min_particles");
  expectErrorAt("max_particles: 100\n", "max_particles");  // below the default min 500
  expectErrorAt("sigma_hit: 0.0\n", "sigma_hit");
  expectErrorAt("z_rand: .nan\n", "z_rand");
  expectErrorAt("max_beams: 1\n", "max_beams");
  expectErrorAt("resample_interval: 0\n", "resample_interval");
  expectErrorAt("initial_pose: {x: 1.0, roll: 2.0}\n", "initial_pose");
  expectErrorAt("alpha6: 0.2\n", "alpha6");
}

}  // namespace
}  // namespace dmsnav::nav

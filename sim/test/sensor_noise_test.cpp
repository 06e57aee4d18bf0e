#include "sensor_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dmsnav/core/error.hpp"
#include "support/sim_fixture.hpp"

namespace dmsnav::sim {
namespace {

TEST(SensorNoise, InverseCdfMatchesTheNormalCdf) {
  for (double p : {1e-4, 0.01, 0.02425, 0.1, 0.5, 0.8, 0.975, 0.999}) {
    const double z = inverseNormalCdf(p);
    EXPECT_NEAR(0.5 * std::erfc(-z / std::sqrt(2.0)), p, 1e-8) << p;
  }
  EXPECT_NEAR(inverseNormalCdf(0.975), 1.959964, 1e-6);
}

TEST(SensorNoise, SamplesHaveUnitVarianceAndAreSeeded) {
  const NormalTable table;
  SensorNoise a(42, table), b(42, table), c(43, table);
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  bool same = true, different = false;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = a.gaussian();
    same = same && x == b.gaussian();
    different = different || x != c.gaussian();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(different);
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);  // Gaussian kurtosis, not a uniform's 1.8
}

TEST(Simulation, RejectsAMapWithARotatedOriginAndAPedestrianWithoutAPath) {
  Bus bus;
  Executor executor(bus);
  WorldConfig rotated = testing::dynamicWorld();
  rotated.map.info.origin.orientation = quaternionFromRpy(0.0, 0.0, 0.3);
  EXPECT_THROW(Simulation(rotated, bus, executor), InputError);
  WorldConfig lost = testing::dynamicWorld();
  lost.pedestrians.push_back(PedestrianConfig{});
  EXPECT_THROW(Simulation(lost, bus, executor), InputError);
  WorldConfig slow = testing::dynamicWorld();
  slow.lidar.rate_hz = 0.0;
  EXPECT_THROW(Simulation(slow, bus, executor), InputError);
}

}  // namespace
}  // namespace dmsnav::sim

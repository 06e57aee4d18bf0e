#pragma once
// nav2_amcl's DifferentialMotionModel: sample_motion_model_odometry (Probabilistic Robotics,
// p. 136) with amcl's symmetric treatment of backward motion.

#include <vector>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/core/random.hpp"
#include "dmsnav/nav/amcl.hpp"

namespace dmsnav::nav::amcl {

struct DifferentialNoise {
  double alpha1{0.2};
  double alpha2{0.2};
  double alpha3{0.2};
  double alpha4{0.2};
};

/// Moves every particle by the odometry motion `delta` (odom-frame dx, dy and the yaw change)
/// that ended at `odom_pose`, with sampled noise.
void sampleDifferentialMotion(const DifferentialNoise& noise, const Pose2D& odom_pose,
                              const Pose2D& delta, std::vector<AmclParticle>& particles, Rng& rng);

}  // namespace dmsnav::nav::amcl

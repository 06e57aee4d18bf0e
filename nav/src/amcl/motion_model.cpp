#include "amcl/motion_model.hpp"

#include <algorithm>
#include <cmath>

namespace dmsnav::nav::amcl {

void sampleDifferentialMotion(const DifferentialNoise& noise, const Pose2D& odom_pose,
                              const Pose2D& delta, std::vector<AmclParticle>& particles, Rng& rng) {
  const double old_yaw = odom_pose.theta - delta.theta;
  const double trans = std::hypot(delta.x, delta.y);
  // A bearing between two nearly equal poses is noise (in-place rotation): amcl's 1 cm rule.
  const double rot1 = trans < 0.01 ? 0.0 : angleDiff(std::atan2(delta.y, delta.x), old_yaw);
  const double rot2 = angleDiff(delta.theta, rot1);
  // Backward motion is treated like forward motion for the noise (amcl).
  const double rot1_noise =
      std::min(std::fabs(angleDiff(rot1, 0.0)), std::fabs(angleDiff(rot1, kPi)));
  const double rot2_noise =
      std::min(std::fabs(angleDiff(rot2, 0.0)), std::fabs(angleDiff(rot2, kPi)));
  const double sigma_rot1 =
      std::sqrt(noise.alpha1 * rot1_noise * rot1_noise + noise.alpha2 * trans * trans);
  const double sigma_trans =
      std::sqrt(noise.alpha3 * trans * trans + noise.alpha4 * rot1_noise * rot1_noise +
                noise.alpha4 * rot2_noise * rot2_noise);
  const double sigma_rot2 =
      std::sqrt(noise.alpha1 * rot2_noise * rot2_noise + noise.alpha2 * trans * trans);
  for (auto& particle : particles) {
    // Drawn in amcl's order: rot1, trans, rot2.
    const double rot1_hat = angleDiff(rot1, rng.normal(0.0, sigma_rot1));
    const double trans_hat = trans - rng.normal(0.0, sigma_trans);
    const double rot2_hat = angleDiff(rot2, rng.normal(0.0, sigma_rot2));
    Pose2D& p = particle.pose;
    p.x += trans_hat * std::cos(p.theta + rot1_hat);
    p.y += trans_hat * std::sin(p.theta + rot1_hat);
    p.theta = normalizeAngle(p.theta + rot1_hat + rot2_hat);
  }
}

}  // namespace dmsnav::nav::amcl

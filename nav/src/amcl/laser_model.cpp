#include "amcl/laser_model.hpp"

#include <algorithm>
#include <cmath>

namespace dmsnav::nav::amcl {

BeamSet selectBeams(const msg::LaserScan& scan, const AmclParams& params) {
  BeamSet out;
  const double scan_max = scan.range_max;
  out.range_max =
      params.laser_max_range > 0.0 ? std::min(scan_max, params.laser_max_range) : scan_max;
  const double range_min =
      params.laser_min_range > 0.0
          ? std::max(static_cast<double>(scan.range_min), params.laser_min_range)
          : static_cast<double>(scan.range_min);
  const int count = static_cast<int>(scan.ranges.size());
  const int step = params.max_beams > 1 ? std::max(1, (count - 1) / (params.max_beams - 1)) : 1;
  for (int i = 0; i < count; i += step) {
    ++out.evaluated;
    const double r = scan.ranges[static_cast<std::size_t>(i)];
    // r <= range_min becomes range_max in amcl and is then skipped like a max-range reading;
    // the negated test also drops NaN.
    if (!(r > range_min && r < out.range_max)) continue;
    const double bearing = params.laser_pose.theta + static_cast<double>(scan.angle_min) +
                           i * static_cast<double>(scan.angle_increment);
    out.range.push_back(r);
    out.cos_bearing.push_back(std::cos(bearing));
    out.sin_bearing.push_back(std::sin(bearing));
  }
  return out;
}

double applyLikelihoodField(const BeamSet& beams, const LikelihoodField& field,
                            const AmclParams& params, std::vector<AmclParticle>& particles) {
  const double z_rand_term = params.z_rand / beams.range_max;
  const std::size_t n = beams.range.size();
  double total = 0.0;
  for (auto& particle : particles) {
    const Pose2D& pose = particle.pose;
    const double c = std::cos(pose.theta);
    const double s = std::sin(pose.theta);
    // Laser origin: the base pose composed with the laser mount (pf_vector_coord_add).
    const double lx = pose.x + c * params.laser_pose.x - s * params.laser_pose.y;
    const double ly = pose.y + s * params.laser_pose.x + c * params.laser_pose.y;
    double p = 1.0;
    for (std::size_t b = 0; b < n; ++b) {
      // Beam direction in the map: particle heading plus bearing, by the angle-sum identity.
      const double dx = c * beams.cos_bearing[b] - s * beams.sin_bearing[b];
      const double dy = s * beams.cos_bearing[b] + c * beams.sin_bearing[b];
      const double r = beams.range[b];
      const double pz = params.z_hit * field.hitGaussian(lx + r * dx, ly + r * dy) + z_rand_term;
      p += pz * pz * pz;
    }
    particle.weight *= p;
    total += particle.weight;
  }
  return total;
}

}  // namespace dmsnav::nav::amcl

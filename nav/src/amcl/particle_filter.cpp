#include "amcl/particle_filter.hpp"

#include <algorithm>
#include <set>

#include "dmsnav/core/error.hpp"

namespace dmsnav::nav::amcl {

ParticleFilter::ParticleFilter(const FilterConfig& config, uint64_t seed)
    : config_(config), rng_(seed) {
  DMSNAV_ASSERT(config.min_samples >= 1 && config.min_samples <= config.max_samples);
}

void ParticleFilter::initGaussian(const Pose2D& mean, double sigma_xy, double sigma_yaw) {
  const auto n = static_cast<std::size_t>(config_.max_samples);
  particles_.resize(n);
  const double weight = 1.0 / static_cast<double>(n);
  for (auto& p : particles_) {
    // pf_pdf_gaussian_sample draws x, y, yaw in this order for a diagonal covariance.
    const double x = rng_.normal(mean.x, sigma_xy);
    const double y = rng_.normal(mean.y, sigma_xy);
    const double yaw = rng_.normal(mean.theta, sigma_yaw);
    p = {{x, y, normalizeAngle(yaw)}, weight};
  }
  w_slow_ = w_fast_ = 0.0;
  stats_ = clusterStatistics(particles_);
}

void ParticleFilter::normalizeWeights(double total) {
  if (particles_.empty()) return;
  if (!(total > 0.0)) {
    const double uniform = 1.0 / static_cast<double>(particles_.size());
    for (auto& p : particles_) p.weight = uniform;
    return;
  }
  double w_avg = 0.0;
  for (auto& p : particles_) {
    w_avg += p.weight;
    p.weight /= total;
  }
  w_avg /= static_cast<double>(particles_.size());
  // Running averages of the measurement likelihood (Probabilistic Robotics p. 258).
  w_slow_ = w_slow_ == 0.0 ? w_avg : w_slow_ + config_.alpha_slow * (w_avg - w_slow_);
  w_fast_ = w_fast_ == 0.0 ? w_avg : w_fast_ + config_.alpha_fast * (w_avg - w_fast_);
}

void ParticleFilter::resample(const std::function<std::optional<Pose2D>()>& random_pose) {
  const std::size_t n = particles_.size();
  if (n == 0) return;
  cumulative_.assign(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) cumulative_[i + 1] = cumulative_[i] + particles_[i].weight;
  std::size_t last_positive = n - 1;
  while (last_positive > 0 && !(particles_[last_positive].weight > 0.0)) --last_positive;
  // pf.c divides by w_slow unguarded; with w_slow == 0 its w_diff is NaN and never draws.
  const double w_diff = w_slow_ > 0.0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  scratch_.clear();
  std::set<BinKey> bins;
  const auto max_samples = static_cast<std::size_t>(config_.max_samples);
  while (scratch_.size() < max_samples) {
    std::optional<Pose2D> pose;
    if (w_diff > 0.0 && rng_.uniform() < w_diff) pose = random_pose();
    if (!pose) {
      const double r = rng_.uniform();
      // The sample i with c[i] <= r < c[i+1] (pf.c's linear scan, by bisection).
      auto it = std::upper_bound(cumulative_.begin() + 1, cumulative_.end(), r);
      std::size_t i = static_cast<std::size_t>(it - (cumulative_.begin() + 1));
      if (i >= n) i = last_positive;  // r beyond a rounded-down total
      pose = particles_[i].pose;
    }
    scratch_.push_back({*pose, 1.0});
    bins.insert(binKey(*pose));
    const int limit = kldSampleLimit(static_cast<int>(bins.size()), config_.min_samples,
                                     config_.max_samples, config_.pop_err, config_.pop_z);
    if (scratch_.size() > static_cast<std::size_t>(limit)) break;
  }
  // Reset the averages so recovery does not spiral into complete randomness (pf.c).
  if (w_diff > 0.0) w_slow_ = w_fast_ = 0.0;
  const double weight = 1.0 / static_cast<double>(scratch_.size());
  for (auto& p : scratch_) p.weight = weight;
  particles_.swap(scratch_);
  stats_ = clusterStatistics(particles_);
}

std::optional<Pose2D> ParticleFilter::estimate() const {
  const int best = heaviestCluster(stats_.clusters);
  if (best < 0) return std::nullopt;
  return stats_.clusters[static_cast<std::size_t>(best)].mean;
}

}  // namespace dmsnav::nav::amcl

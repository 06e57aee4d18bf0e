#pragma once
// pf.c: the particle set, its initialisation from a Gaussian, the sensor-weight normalisation
// with the slow/fast likelihood averages, KLD-adaptive resampling and the cluster estimate.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "amcl/kld_histogram.hpp"
#include "dmsnav/core/random.hpp"
#include "dmsnav/nav/amcl.hpp"

namespace dmsnav::nav::amcl {

struct FilterConfig {
  int min_samples{500};
  int max_samples{2000};
  double pop_err{0.05};
  double pop_z{0.99};
  double alpha_slow{0.0};
  double alpha_fast{0.0};
};

class ParticleFilter {
 public:
  ParticleFilter(const FilterConfig& config, uint64_t seed);

  /// pf_init: max_samples particles drawn around `mean` with independent Gaussian noise.
  void initGaussian(const Pose2D& mean, double sigma_xy, double sigma_yaw);
  /// pf_update_sensor after the model multiplied the weights to sum `total`: normalises them
  /// (uniform when total is 0) and updates w_slow / w_fast.
  void normalizeWeights(double total);
  /// pf_update_resample: draws up to max_samples from the weights (independent draws, as pf.c:
  /// "can't easily combine low-variance sampler with KLD"), with probability
  /// max(0, 1 - w_fast / w_slow) a `random_pose()` instead, stopping at the KLD limit.
  void resample(const std::function<std::optional<Pose2D>()>& random_pose);

  std::vector<AmclParticle>& particles() { return particles_; }
  const std::vector<AmclParticle>& particles() const { return particles_; }
  Rng& rng() { return rng_; }
  /// Clusters as of the last init / resample (pf_cluster_stats).
  const std::vector<Cluster>& clusters() const { return stats_.clusters; }
  /// The whole set's mean and covariance as of the last init / resample (set->cov).
  const Cluster& setStatistics() const { return stats_.set; }
  /// Mean of the heaviest cluster, if any cluster has weight.
  std::optional<Pose2D> estimate() const;

 private:
  FilterConfig config_;
  Rng rng_;
  std::vector<AmclParticle> particles_;
  std::vector<AmclParticle> scratch_;
  std::vector<double> cumulative_;
  ClusterStats stats_;
  double w_slow_{0.0};
  double w_fast_{0.0};
};

}  // namespace dmsnav::nav::amcl

#pragma once
// pf_kdtree.c's histogram of particle poses: bins of 0.5 m x 0.5 m x 10 deg, used twice, as in
// pf.c: the number of occupied bins sets the KLD sample limit while resampling, and connected
// bins (26-neighbourhood) form the clusters whose heaviest one is the pose estimate. An ordered
// std::set/std::map replaces the kd-tree: same bins, deterministic iteration.

#include <array>
#include <set>
#include <vector>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/nav/amcl.hpp"

namespace dmsnav::nav::amcl {

using BinKey = std::array<int, 3>;

inline constexpr double kBinSizeXy = 0.5;                  ///< m (pf_kdtree_alloc)
inline constexpr double kBinSizeYaw = 10.0 * kPi / 180.0;  ///< rad
inline constexpr int kYawBins = 36;

/// The bin of a pose; the yaw index wraps (dmsnav: pf_kdtree does not wrap, which splits a
/// cloud facing +-pi into two clusters).
BinKey binKey(const Pose2D& pose);

/// The KLD bound of Fox (pf_resample_limit): particles needed for `bins` occupied bins, clamped
/// to [min_samples, max_samples]; max_samples when bins <= 1.
int kldSampleLimit(int bins, int min_samples, int max_samples, double pop_err, double pop_z);

/// Statistics of one cluster (pf_cluster_t): total weight and weighted mean pose (circular mean
/// for the heading).
struct Cluster {
  double weight{0.0};
  Pose2D mean{};
  int count{0};
  /// pf_cluster_stats' covariance: x / y from the weighted second moments, yaw as the circular
  /// variance -2 ln |mean unit vector| (pf.c takes the length of the unnormalised cos / sin
  /// sums, the same for the whole set, whose weights sum to 1).
  double var_x{0.0};
  double cov_xy{0.0};
  double var_y{0.0};
  double var_yaw{0.0};
};

/// pf_cluster_stats: the connected components of the occupied bins, labelled in ascending bin
/// order, with the weighted statistics of their particles, and the same statistics over the
/// whole set (its mean and set->cov), all from one pass over the particles.
struct ClusterStats {
  std::vector<Cluster> clusters{};
  Cluster set{};
};
ClusterStats clusterStatistics(const std::vector<AmclParticle>& particles);

/// Index of the heaviest cluster (the first on ties), or -1 when none has positive weight
/// (amcl_node getMaxWeightHyp).
int heaviestCluster(const std::vector<Cluster>& clusters);

}  // namespace dmsnav::nav::amcl

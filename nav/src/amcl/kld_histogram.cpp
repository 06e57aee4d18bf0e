#include "amcl/kld_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace dmsnav::nav::amcl {
namespace {

int wrapYawIndex(int k) {
  const int m = ((k + kYawBins / 2) % kYawBins + kYawBins) % kYawBins;
  return m - kYawBins / 2;
}

/// pf_cluster_stats' weighted sums over some particles.
struct Sums {
  double w{0.0}, x{0.0}, y{0.0}, c{0.0}, s{0.0}, xx{0.0}, xy{0.0}, yy{0.0};
  int n{0};

  /// `cos_t`, `sin_t`: of the particle's heading.
  void add(const AmclParticle& p, double cos_t, double sin_t) {
    w += p.weight;
    x += p.weight * p.pose.x;
    y += p.weight * p.pose.y;
    c += p.weight * cos_t;
    s += p.weight * sin_t;
    xx += p.weight * p.pose.x * p.pose.x;
    xy += p.weight * p.pose.x * p.pose.y;
    yy += p.weight * p.pose.y * p.pose.y;
    ++n;
  }

  Cluster statistics() const {
    Cluster out;
    out.weight = w;
    out.count = n;
    if (w <= 0.0) return out;
    const double mx = x / w;
    const double my = y / w;
    out.mean = {mx, my, std::atan2(s, c)};
    out.var_x = std::max(0.0, xx / w - mx * mx);
    out.cov_xy = xy / w - mx * my;
    out.var_y = std::max(0.0, yy / w - my * my);
    const double r = std::hypot(c / w, s / w);
    out.var_yaw = r > 0.0 ? -2.0 * std::log(std::min(r, 1.0)) : 0.0;
    return out;
  }
};

}  // namespace

BinKey binKey(const Pose2D& pose) {
  return {static_cast<int>(std::floor(pose.x / kBinSizeXy)),
          static_cast<int>(std::floor(pose.y / kBinSizeXy)),
          wrapYawIndex(static_cast<int>(std::floor(normalizeAngle(pose.theta) / kBinSizeYaw)))};
}

int kldSampleLimit(int bins, int min_samples, int max_samples, double pop_err, double pop_z) {
  if (bins <= 1) return max_samples;
  const double k1 = static_cast<double>(bins - 1);
  const double b = 2.0 / (9.0 * k1);
  const double c = std::sqrt(2.0 / (9.0 * k1)) * pop_z;
  const double x = 1.0 - b + c;
  const double n = std::ceil(k1 / (2.0 * pop_err) * x * x * x);
  if (n < min_samples) return min_samples;
  if (n > max_samples) return max_samples;
  return static_cast<int>(n);
}

ClusterStats clusterStatistics(const std::vector<AmclParticle>& particles) {
  // Bin -> cluster label (-1 = not yet labelled).
  std::map<BinKey, int> labels;
  for (const auto& p : particles) labels.emplace(binKey(p.pose), -1);
  int cluster_count = 0;
  std::vector<BinKey> stack;
  for (auto& [key, label] : labels) {
    if (label >= 0) continue;
    label = cluster_count;
    stack.assign(1, key);
    while (!stack.empty()) {
      const BinKey bin = stack.back();
      stack.pop_back();
      for (int i = 0; i < 27; ++i) {
        const BinKey next{bin[0] + i / 9 - 1, bin[1] + (i % 9) / 3 - 1,
                          wrapYawIndex(bin[2] + i % 3 - 1)};
        auto it = labels.find(next);
        if (it == labels.end() || it->second >= 0) continue;
        it->second = cluster_count;
        stack.push_back(next);
      }
    }
    ++cluster_count;
  }
  // One pass, as pf_cluster_stats: every particle adds to its cluster's sums and to the set's.
  std::vector<Sums> sums(static_cast<std::size_t>(cluster_count));
  Sums set;
  for (const auto& p : particles) {
    const double c = std::cos(p.pose.theta);
    const double s = std::sin(p.pose.theta);
    sums[static_cast<std::size_t>(labels.at(binKey(p.pose)))].add(p, c, s);
    set.add(p, c, s);
  }
  ClusterStats out;
  out.clusters.reserve(sums.size());
  for (const Sums& s : sums) out.clusters.push_back(s.statistics());
  out.set = set.statistics();
  return out;
}

int heaviestCluster(const std::vector<Cluster>& clusters) {
  int best = -1;
  double best_weight = 0.0;
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    if (clusters[i].weight > best_weight) {
      best_weight = clusters[i].weight;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace dmsnav::nav::amcl

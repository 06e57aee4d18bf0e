#pragma once
// The likelihood field of nav2_amcl's LikelihoodFieldModel: for every map cell, the distance to
// the nearest occupied cell (map_cspace.cpp's occ_dist, capped at laser_likelihood_max_dist),
// stored as the unnormalised hit Gaussian exp(-d^2 / (2 sigma_hit^2)) so a beam costs one lookup.

#include <cstdint>
#include <vector>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/core/messages.hpp"

namespace dmsnav::nav::amcl {

class LikelihoodField {
 public:
  /// Cells with value 100 are occupied and 0 free, anything else unknown (amcl convertMap). The
  /// map origin's yaw is ignored, as nav2_amcl does.
  LikelihoodField(const msg::OccupancyGrid& map, double max_dist, double sigma_hit);

  /// exp(-d^2 / (2 sigma^2)) of the cell containing the map-frame point; off the map d is
  /// max_dist (nav2_amcl penalises off-map endpoints as max distance).
  double hitGaussian(double x, double y) const {
    const double fx = (x - origin_x_) * inv_resolution_;
    const double fy = (y - origin_y_) * inv_resolution_;
    // The range test on the float value first: a far endpoint must not overflow the int cast.
    if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return off_map_;
    const auto i = static_cast<std::size_t>(fx);
    const auto j = static_cast<std::size_t>(fy);
    return gaussian_[j * static_cast<std::size_t>(width_) + i];
  }
  /// Distance (m) from the cell centre to the nearest occupied cell centre, capped at max_dist.
  double distance(uint32_t i, uint32_t j) const { return distance_[j * width_ + i]; }
  /// Centre of free cell number `index` (< freeCellCount()), for uniform recovery particles.
  Vec2 freeCellCentre(uint64_t index) const;
  std::size_t freeCellCount() const { return free_cells_.size(); }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }

 private:
  uint32_t width_{0};
  uint32_t height_{0};
  double resolution_{0.05};
  double inv_resolution_{20.0};
  double origin_x_{0.0};
  double origin_y_{0.0};
  double off_map_{0.0};
  std::vector<double> distance_;
  std::vector<double> gaussian_;
  std::vector<uint32_t> free_cells_;
};

/// Exact squared Euclidean distance transform (Felzenszwalb & Huttenlocher) of a width x height
/// grid in cell units: 0 at `occupied` cells. Cells with no occupied cell get a huge value.
std::vector<double> squaredDistanceTransform(const std::vector<bool>& occupied, uint32_t width,
                                             uint32_t height);

}  // namespace dmsnav::nav::amcl

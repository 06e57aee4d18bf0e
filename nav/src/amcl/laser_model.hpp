#pragma once
// nav2_amcl's LikelihoodFieldModel (likelihood_field_model.cpp): the beams amcl uses from one
// scan, and the particle weights they give.

#include <vector>

#include "amcl/likelihood_field.hpp"
#include "dmsnav/core/messages.hpp"
#include "dmsnav/nav/amcl.hpp"

namespace dmsnav::nav::amcl {

/// The usable beams of a scan, in the laser frame.
struct BeamSet {
  std::vector<double> range{};  ///< m
  std::vector<double> cos_bearing{};
  std::vector<double> sin_bearing{};
  double range_max{0.0};  ///< m, after laser_max_range
  int evaluated{0};       ///< beams looked at (every step-th), usable or not
};

/// Every step-th beam, step = (n - 1) / (max_beams - 1) (at least 1), as amcl. Readings at or
/// below the effective range_min are mapped to range_max (amcl_node updateFilter), and readings
/// at or beyond range_max, NaN and +-inf are "no return": the likelihood field ignores them, so
/// they are left out here.
BeamSet selectBeams(const msg::LaserScan& scan, const AmclParams& params);

/// Multiplies each particle's weight by the likelihood-field score of the beams,
/// p = 1 + sum (z_hit * exp(-d^2 / 2 sigma^2) + z_rand / range_max)^3 (amcl's ad-hoc
/// combination), and returns the sum of the new weights.
double applyLikelihoodField(const BeamSet& beams, const LikelihoodField& field,
                            const AmclParams& params, std::vector<AmclParticle>& particles);

}  // namespace dmsnav::nav::amcl

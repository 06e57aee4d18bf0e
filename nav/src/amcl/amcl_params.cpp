#include <algorithm>
#include <string>

#include "dmsnav/nav/amcl.hpp"

namespace dmsnav::nav {
namespace {

constexpr double kBig = 1e9;

void readModels(ParamSection& p) {
  const std::string laser = p.text("laser_model_type", "likelihood_field");
  if (laser != "likelihood_field") {
    p.raw("laser_model_type")
        ->fail("\"likelihood_field\" (the only laser model implemented)", laser);
  }
  const std::string robot = p.text("robot_model_type", "nav2_amcl::DifferentialMotionModel");
  if (robot != "nav2_amcl::DifferentialMotionModel" &&
      robot != "nav2_amcl/DifferentialMotionModel" && robot != "differential") {
    p.raw("robot_model_type")
        ->fail("\"nav2_amcl::DifferentialMotionModel\" (the only motion model implemented)", robot);
  }
}

/// Keys that do not change what the filter computes here: frames (dmsnav has one map, odom and
/// base frame), and the beam / likelihood_field_prob model's parameters, which nav2_amcl's
/// likelihood_field model does not read either.
void readInert(ParamSection& p) {
  p.flag("use_sim_time", true);
  p.text("base_frame_id", "base_footprint");
  p.text("global_frame_id", "map");
  p.text("odom_frame_id", "odom");
  p.flag("do_beamskip", false);
  p.number("beam_skip_distance", 0.5, 0.0, kBig, "m");
  p.number("beam_skip_error_threshold", 0.9, 0.0, 1.0);
  p.number("beam_skip_threshold", 0.3, 0.0, 1.0);
  p.number("lambda_short", 0.1, 0.0, kBig);
  p.number("z_max", 0.05, 0.0, 1.0);
  p.number("z_short", 0.05, 0.0, 1.0);
  p.unsupported(
      {"tf_broadcast", "transform_tolerance", "save_pose_rate", "always_reset_initial_pose"});
}

/// Nav2 declares initial_pose.{x, y, z, yaw}: written nested in YAML, or as flat dotted keys.
void readInitialPose(ParamSection& p, Pose2D& pose) {
  pose.x = p.number("initial_pose.x", pose.x, -kBig, kBig, "m");
  pose.y = p.number("initial_pose.y", pose.y, -kBig, kBig, "m");
  p.number("initial_pose.z", 0.0, -kBig, kBig, "m");
  pose.theta = p.number("initial_pose.yaw", pose.theta, -kBig, kBig, "rad");
  for (const YamlNode& node : p.child("initial_pose")) {  // lowest priority first
    node.expectKeys({"x", "y", "z", "yaw"});
    if (node.has("x")) pose.x = node["x"].asDoubleIn(-kBig, kBig, "m");
    if (node.has("y")) pose.y = node["y"].asDoubleIn(-kBig, kBig, "m");
    if (node.has("z")) node["z"].asDoubleIn(-kBig, kBig, "m");
    if (node.has("yaw")) pose.theta = node["yaw"].asDoubleIn(-kBig, kBig, "rad");
  }
}

}  // namespace

void readAmclParams(ParamSection& p, AmclParams& out) {
  readModels(p);
  readInert(p);
  out.alpha1 = p.number("alpha1", out.alpha1, 0.0, kBig);
  out.alpha2 = p.number("alpha2", out.alpha2, 0.0, kBig);
  out.alpha3 = p.number("alpha3", out.alpha3, 0.0, kBig);
  out.alpha4 = p.number("alpha4", out.alpha4, 0.0, kBig);
  out.alpha5 = p.number("alpha5", out.alpha5, 0.0, kBig);
  out.laser_likelihood_max_dist =
      p.number("laser_likelihood_max_dist", out.laser_likelihood_max_dist, 0.0, 1e3, "m");
  out.laser_max_range = p.number("laser_max_range", out.laser_max_range, -kBig, kBig, "m");
  out.laser_min_range = p.number("laser_min_range", out.laser_min_range, -kBig, kBig, "m");
  out.max_beams = static_cast<int>(p.integer("max_beams", out.max_beams, 2, 100000));
  out.min_particles = static_cast<int>(p.integer("min_particles", out.min_particles, 1, 1000000));
  out.max_particles = static_cast<int>(p.integer("max_particles", out.max_particles, 1, 1000000));
  if (out.min_particles > out.max_particles) {
    const std::string found = "min_particles " + std::to_string(out.min_particles) +
                              " > max_particles " + std::to_string(out.max_particles);
    // Blame the key the user wrote (the project defaults may hold the other one).
    const auto user = p.userKeys();
    const bool user_min = std::find(user.begin(), user.end(), "min_particles") != user.end();
    const bool user_max = std::find(user.begin(), user.end(), "max_particles") != user.end();
    const char* key =
        user_min || (!user_max && p.has("min_particles")) ? "min_particles" : "max_particles";
    p.raw(key)->fail("min_particles <= max_particles", found);
  }
  out.pf_err = p.number("pf_err", out.pf_err, 1e-6, 1.0);
  out.pf_z = p.number("pf_z", out.pf_z, 1e-6, 10.0);
  out.recovery_alpha_fast = p.number("recovery_alpha_fast", out.recovery_alpha_fast, 0.0, 1.0);
  out.recovery_alpha_slow = p.number("recovery_alpha_slow", out.recovery_alpha_slow, 0.0, 1.0);
  out.resample_interval =
      static_cast<int>(p.integer("resample_interval", out.resample_interval, 1, 1000000));
  out.sigma_hit = p.number("sigma_hit", out.sigma_hit, 1e-6, kBig, "m");
  out.update_min_a = p.number("update_min_a", out.update_min_a, 0.0, kBig, "rad");
  out.update_min_d = p.number("update_min_d", out.update_min_d, 0.0, kBig, "m");
  out.z_hit = p.number("z_hit", out.z_hit, 0.0, 1.0);
  out.z_rand = p.number("z_rand", out.z_rand, 0.0, 1.0);
  out.scan_topic = p.text("scan_topic", out.scan_topic);
  out.map_topic = p.text("map_topic", out.map_topic);
  out.first_map_only = p.flag("first_map_only", out.first_map_only);
  out.set_initial_pose = p.flag("set_initial_pose", out.set_initial_pose);
  readInitialPose(p, out.initial_pose);
  p.finish();
}

}  // namespace dmsnav::nav

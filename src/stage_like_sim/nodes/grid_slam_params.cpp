#include "grid_slam_params.h"

#include <string>

#include <ros/console.h>

namespace slam = stage_like_sim::slam;

namespace grid_slam_params {

double probabilityParam(ros::NodeHandle& pnh, const std::string& name, double fallback, double lo, double hi) {
  const double v = pnh.param(name, fallback);
  if (v > lo && v < hi) return v;
  ROS_WARN("grid_slam: ~%s must be in (%g, %g), using %g", name.c_str(), lo, hi, fallback);
  return fallback;
}

slam::GridSlamParams readSlamParams(ros::NodeHandle& pnh) {
  slam::GridSlamParams p;
  p.resolution = positiveParam(pnh, "resolution", p.resolution);
  p.linear_update = pnh.param("linear_update", p.linear_update);
  p.angular_update = pnh.param("angular_update", p.angular_update);
  p.temporal_update = pnh.param("temporal_update", p.temporal_update);
  p.max_usable_range = pnh.param("max_usable_range", p.max_usable_range);
  p.beam.log_odds_hit = static_cast<float>(
      slam::logOddsFromProbability(probabilityParam(pnh, "prob_hit", 0.7, 0.5, 1.0)));
  p.beam.log_odds_miss = static_cast<float>(
      slam::logOddsFromProbability(probabilityParam(pnh, "prob_miss", 0.4, 0.0, 0.5)));
  p.clamp_min = slam::logOddsFromProbability(probabilityParam(pnh, "prob_clamp_min", 0.12, 0.0, 0.5));
  p.clamp_max = slam::logOddsFromProbability(probabilityParam(pnh, "prob_clamp_max", 0.97, 0.5, 1.0));
  p.matcher.linear_window = pnh.param("match_linear_window", p.matcher.linear_window);
  p.matcher.angular_window = pnh.param("match_angular_window", p.matcher.angular_window);
  p.matcher.angular_step = pnh.param("match_angular_step", p.matcher.angular_step);
  p.matcher.coarse_block = pnh.param("match_coarse_block", p.matcher.coarse_block);
  p.matcher.sigma = positiveParam(pnh, "match_sigma", p.matcher.sigma);
  p.matcher.min_score = pnh.param("match_min_score", p.matcher.min_score);
  p.matcher.min_points = pnh.param("match_min_points", p.matcher.min_points);
  p.matcher.point_spacing = pnh.param("match_point_spacing", p.matcher.point_spacing);
  p.matcher.prior_weight = pnh.param("match_prior_weight", p.matcher.prior_weight);
  p.matcher.refine = pnh.param("match_refine", p.matcher.refine);
  p.matcher.wall_fit_over_neighbours = pnh.param("match_wall_fit_over_neighbours", p.matcher.wall_fit_over_neighbours);
  p.match_observed_only = pnh.param("match_observed_only", p.match_observed_only);
  p.loop.detector.match_observed_only = p.match_observed_only;
  // Loop closure (doc/grid_slam.md, "Loop closure"); ~loop_closure false gives the plain front end.
  slam::LoopClosureParams& lc = p.loop;
  lc.enabled = pnh.param("loop_closure", true);
  lc.search_interval = positiveParam(pnh, "loop_search_interval", lc.search_interval);
  lc.verify = pnh.param("loop_verify", lc.verify);
  lc.verify_xy = positiveParam(pnh, "loop_verify_xy", lc.verify_xy);
  lc.verify_yaw = positiveParam(pnh, "loop_verify_yaw", lc.verify_yaw);
  lc.verify_path = positiveParam(pnh, "loop_verify_path", lc.verify_path);
  lc.detector.min_translation_constraint =
      pnh.param("loop_min_translation_constraint", lc.detector.min_translation_constraint);
  lc.max_duty = probabilityParam(pnh, "loop_max_duty", lc.max_duty, 0.0, 1.0 + 1e-9);
  // Lockstep (README "Lockstep"): a closure lands at a scan fixed by the scan stamps, not by the worker's speed.
  lc.apply_after = pnh.param("loop_apply_after", pnh.param("lockstep", false) ? 2.0 : -1.0);
  lc.min_correction = pnh.param("loop_min_correction", lc.min_correction);
  lc.loop_sigma_xy = positiveParam(pnh, "loop_sigma_xy", lc.loop_sigma_xy);
  lc.loop_sigma_yaw = positiveParam(pnh, "loop_sigma_yaw", lc.loop_sigma_yaw);
  lc.detector.min_path_gap = positiveParam(pnh, "loop_min_path_gap", lc.detector.min_path_gap);
  lc.detector.search_radius = positiveParam(pnh, "loop_search_radius", lc.detector.search_radius);
  lc.detector.submap_radius = positiveParam(pnh, "loop_submap_radius", lc.detector.submap_radius);
  lc.detector.submap_path = positiveParam(pnh, "loop_submap_path", lc.detector.submap_path);
  lc.detector.query_path = pnh.param("loop_query_path", lc.detector.query_path);
  lc.detector.matcher.linear_window = positiveParam(pnh, "loop_linear_window", lc.detector.matcher.linear_window);
  lc.detector.matcher.angular_window =
      positiveParam(pnh, "loop_angular_window", lc.detector.matcher.angular_window);
  lc.detector.matcher.min_score = probabilityParam(pnh, "loop_min_score", lc.detector.matcher.min_score, 0.0, 1.0);
  lc.detector.matcher.min_points = positiveParam(pnh, "loop_min_points", lc.detector.matcher.min_points);
  lc.detector.matcher.ambiguity_ratio =
      probabilityParam(pnh, "loop_ambiguity_ratio", lc.detector.matcher.ambiguity_ratio, 0.0, 1.0 + 1e-9);
  lc.detector.matcher.ambiguity_radius =
      pnh.param("loop_ambiguity_radius", lc.detector.matcher.ambiguity_radius);
  // Scan thinning (doc/grid_slam.md, "Loop closure", 1): 0 keeps every scan.
  lc.thin_distance = pnh.param("loop_thin_distance", lc.thin_distance);
  lc.thin_angle = positiveParam(pnh, "loop_thin_angle", lc.thin_angle);
  lc.thin_age = positiveParam(pnh, "loop_thin_age", lc.thin_age);
  lc.compact_batch = pnh.param("loop_compact_batch", lc.compact_batch);
  lc.detector.matcher.sigma = p.matcher.sigma;
  lc.detector.matcher.coarse_block = p.matcher.coarse_block;
  lc.detector.matcher.refine = p.matcher.refine;
  return p;
}

slam::ExportParams readExportParams(ros::NodeHandle& pnh) {
  slam::ExportParams e;
  e.occupied_threshold = probabilityParam(pnh, "occupied_threshold", e.occupied_threshold, 0.5, 1.0);
  e.probabilities = pnh.param("publish_probabilities", e.probabilities);
  return e;
}

}  // namespace grid_slam_params

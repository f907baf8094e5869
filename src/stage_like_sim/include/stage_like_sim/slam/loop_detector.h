// Loop closure detection by scan-to-submap matching. When the current keyframe's estimated
// pose is near keyframes recorded long before (more than min_path_gap metres of travel ago; the
// oldest such visit is chosen),
// the last few metres of scans (the query, in the current keyframe's frame) are matched
// against a submap rendered from the *old* keyframes of that place only (those within
// submap_path of travel of the nearest old keyframe, so the submap is one locally consistent
// visit), with a window wide enough for the drift accumulated since (Olson 2009: the branch
// and bound of CorrelativeScanMatcher keeps a +-1.5 m window affordable). Acceptance is
// strict: a high mean likelihood, enough points, and no other distant pose scoring almost as
// well (corridors and repeated rooms are ambiguous). The result is a relative-pose constraint
// between the old keyframe and the current one.
#pragma once

#include <vector>

#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/correlative_scan_matcher.h"
#include "stage_like_sim/slam/keyframe.h"
#include "stage_like_sim/slam/map_renderer.h"

namespace stage_like_sim {
namespace slam {

struct LoopDetectorParams {
  double min_path_gap = 15.0;     // an old keyframe is at least this far back along the path [m]
  double search_radius = 3.0;     // ... and within this distance of the current estimate [m]
  double submap_radius = 8.0;     // submap keyframes: within this distance of the old keyframe [m]
  double submap_path = 12.0;      // ... and within this much travel of it (one visit) [m]
  int submap_max_keyframes = 60;  // evenly subsampled beyond this
  double query_path = 2.0;        // the query: the current keyframe and those this much travel before [m]
  // Refuse matches whose walls leave a direction loose (ScanMatch::translation_constraint below
  // this): along a corridor the best offset is wherever the noise puts it, and a loop constraint
  // there would drag the map along the corridor.
  double min_translation_constraint = 0.1;
  // Match only the query endpoints the submap can explain (observed_endpoints.h): the rest would pull
  // the loop constraint onto the submap's mapped part, shortening it as they shorten tracking's moves.
  bool match_observed_only = true;
  ScanMatcherParams matcher = defaultMatcher();

  static ScanMatcherParams defaultMatcher() {
    ScanMatcherParams m;
    m.linear_window = 1.5;
    m.angular_window = 0.08;   // whole env03 explorations drift by 0.035 rad at most
    m.prior_weight = 0.0;      // the prediction is what is in doubt: no pull towards it
    m.min_score = 0.55;
    m.min_points = 150;        // query endpoints after the voxel filter
    m.point_spacing = 0.05;    // the query has several overlapping scans: even out their weight
    m.ambiguity_radius = 0.4;
    m.ambiguity_angle = 0.05;
    m.ambiguity_ratio = 0.9;
    // A loop query overlays the scans of 2 m of travel against a submap of another visit: with the
    // neighbour fit the gtest GridSlamClosesLoopsAndCorrectsDrift ended 0.59 m off instead of 0.23 m.
    m.wall_fit_over_neighbours = false;
    return m;
  }
};

struct LoopDetection {
  bool candidate = false;   // an old place was near enough to try
  bool accepted = false;    // the match passed every test
  int query = -1;           // current keyframe
  int anchor = -1;          // the old keyframe the constraint is attached to
  Pose2D pose;              // matched pose of the query keyframe (map frame, old keyframes' poses)
  Pose2D measurement;       // pose of the query in the anchor's frame: the loop constraint
  ScanMatch match;
  int submap_keyframes = 0;
  int query_keyframes = 0;
};

class LoopDetector {
 public:
  LoopDetector(const LoopDetectorParams& params, const MapParams& map);

  // keyframes[i] at poses[i]; query: the keyframe to close a loop from (usually the newest).
  LoopDetection detect(const std::vector<KeyframePtr>& keyframes, const std::vector<Pose2D>& poses, int query);

  const LoopDetectorParams& params() const { return params_; }

 private:
  LoopDetectorParams params_;
  MapParams map_;
  BeamUpdater updater_;
  CorrelativeScanMatcher matcher_;
};

}  // namespace slam
}  // namespace stage_like_sim

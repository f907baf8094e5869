// Scan-to-map matching by a multi-resolution correlative search (Olson,
// "Real-time correlative scan matching", ICRA 2009) around the odometry
// prediction, on a likelihood field of the map built so far:
//  1. every rotation of a window around the predicted yaw is tried, with a step
//     such that the farthest endpoint moves by at most one cell;
//  2. translations are searched branch-and-bound: blocks of k x k cell offsets
//     are ranked by an upper bound computed on the max-pooled field, and only
//     the blocks whose bound beats the best exact score are evaluated cell by cell
//     (the result is the exact optimum of the fine search, at a fraction of its cost);
//  3. the best pose is refined to sub-cell accuracy by Gauss-Newton point-to-line
//     alignment of the endpoints to the wall surfels (mean and normal of the
//     returns in each wall cell), with a weak prior so directions the walls do not constrain
//     (along a corridor) stay at the grid-search value.
// A small penalty on the distance from the prediction resolves ties (corridors)
// in favour of odometry. A weak match (mean likelihood below min_score, or too
// few endpoints) is rejected and the caller keeps the odometry prediction.
#pragma once

#include <vector>

#include "stage_like_sim/slam/laser_scan.h"
#include "stage_like_sim/slam/likelihood_field.h"
#include "stage_like_sim/slam/log_odds_grid.h"
#include "stage_like_sim/geometry/pose2d.h"
#include "stage_like_sim/slam/wall_surfels.h"

namespace stage_like_sim {
namespace slam {

struct ScanMatcherParams {
  double linear_window = 0.3;     // half-width of the translation search [m]
  double angular_window = 0.2;    // half-width of the rotation search [rad]
  double angular_step = 0.0;      // [rad]; 0 = resolution / farthest endpoint
  int coarse_block = 4;           // low-resolution block side [cells]
  double sigma = 0.1;             // likelihood-field standard deviation [m]
  float occupied_log_odds = 0.0f; // cells above this count as walls (p > 0.5)
  double prior_weight = 0.05;     // score penalty at the edge of the search window
  double min_score = 0.25;        // minimum mean likelihood of an accepted match
  int min_points = 20;            // minimum endpoints to attempt a match
  double point_spacing = 0.0;     // voxel size of an endpoint filter [m]; 0 = every endpoint (default:
                                  // any thinning measurably biased the heading, see doc/grid_slam.md)
  bool refine = true;             // sub-cell point-to-line refinement after the grid search
  int refine_iterations = 10;     // Gauss-Newton iterations at most
  // Refine against the wall line fitted over the 3 x 3 cells around each endpoint
  // (WallSurfels::blockSurfel) where that is a line, instead of the nearest cell's own surfel: a wall
  // along a cell boundary splits its returns between two rows, whose surfels sit off the wall on
  // either side, and matching against them let the heading random-walk along corridors.
  bool wall_fit_over_neighbours = true;
  // Ambiguity check (for loop closure, off when ambiguity_radius <= 0): after the search, every
  // pose farther than ambiguity_radius [m] or ambiguity_angle [rad] from the best one that could
  // score at least ambiguity_ratio * best is evaluated exactly; ScanMatch::second_score is the best
  // of them. A long corridor or a row of identical rooms matches at several offsets: such a match
  // is marked ambiguous and not accepted.
  double ambiguity_radius = 0.0;
  double ambiguity_angle = 0.1;
  double ambiguity_ratio = 0.9;
};

struct ScanMatch {
  Pose2D pose;              // matched robot pose (the prediction when rejected)
  double score = 0.0;       // mean likelihood of the endpoints at `pose`, in [0, 1]
  bool accepted = false;
  bool ambiguous = false;   // another distant pose scored >= ambiguity_ratio * best (see ScanMatcherParams)
  double best_grid_score = 0.0;  // best score of the grid search (before refinement, with the prior penalty)
  double second_score = 0.0;     // best grid score away from the best pose, exact when >= ratio * best
  int points = 0;           // endpoints used
  // Geometry of the refinement (when it ran): the smallest eigenvalue of the translational part
  // of the point-to-line normal matrix per associated endpoint, i.e. the mean squared wall-normal
  // component in the direction the walls constrain least: ~0 along a corridor, up to 0.5 when the
  // walls face every way. Loop closure refuses matches that are weak in one direction.
  double translation_constraint = 0.0;
  int refine_points = 0;    // endpoints associated with a surfel in the last refinement iteration
  long long evaluated = 0;  // exact pose evaluations (the cost of the search)
  long long candidates = 0; // poses the full fine search would have evaluated
};

class CorrelativeScanMatcher {
 public:
  explicit CorrelativeScanMatcher(const ScanMatcherParams& params = ScanMatcherParams());

  // points: endpoints in the robot frame (only hits are used); prediction: robot pose in the map.
  // surfels: the map's wall surfels for the sub-cell refinement (skipped when null).
  ScanMatch match(const LogOddsGrid& grid, const WallSurfels* surfels, const std::vector<ScanPoint>& points,
                  const Pose2D& prediction);

  const ScanMatcherParams& params() const { return params_; }

 private:
  double penalty(double dx, double dy, double dtheta) const;
  Pose2D refine(const WallSurfels& surfels, const std::vector<ScanPoint>& pts, const Pose2D& start,
                double resolution, long long* evaluated, double* translation_constraint, int* used_points) const;
  double meanLikelihood(const std::vector<ScanPoint>& pts, const Pose2D& pose) const;

  ScanMatcherParams params_;
  LikelihoodField field_;
};

// Keeps the hits, one per spacing x spacing square (their centroid): laser endpoints are
// dense near the robot, this evens out their weight and the matching cost.
std::vector<ScanPoint> decimateHits(const std::vector<ScanPoint>& points, double spacing);

}  // namespace slam
}  // namespace stage_like_sim

#include "stage_like_sim/slam/correlative_scan_matcher.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <Eigen/Dense>

namespace stage_like_sim {
namespace slam {

namespace {
struct Candidate {
  int angle;  // index into the rotation list
  int dx;     // first cell offset of the block
  int dy;
  double bound;
};
}  // namespace

std::vector<ScanPoint> decimateHits(const std::vector<ScanPoint>& points, double spacing) {
  std::vector<ScanPoint> kept;
  kept.reserve(points.size());
  if (!(spacing > 0.0)) {
    for (const ScanPoint& p : points)
      if (p.hit) kept.push_back(p);
    return kept;
  }
  // Voxel filter: the centroid of the hits in each spacing x spacing square. Order-independent on
  // purpose: keeping "the first point of each cluster" in scan order shifts the kept points the way
  // the laser sweeps, which turned the whole map by ~0.002 rad over a run.
  std::unordered_map<std::uint64_t, std::size_t> index;
  std::vector<int> counts;
  for (const ScanPoint& p : points) {
    if (!p.hit) continue;
    const auto ix = static_cast<std::int32_t>(std::floor(p.x / spacing));
    const auto iy = static_cast<std::int32_t>(std::floor(p.y / spacing));
    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
                              static_cast<std::uint32_t>(iy);
    const auto it = index.emplace(key, kept.size());
    if (it.second) {
      kept.push_back(p);
      counts.push_back(1);
    } else {
      ScanPoint& q = kept[it.first->second];
      int& n = counts[it.first->second];
      q.x += (p.x - q.x) / (n + 1);
      q.y += (p.y - q.y) / (n + 1);
      ++n;
    }
  }
  return kept;
}

CorrelativeScanMatcher::CorrelativeScanMatcher(const ScanMatcherParams& params) : params_(params) {
  params_.coarse_block = std::max(1, params_.coarse_block);
  params_.linear_window = std::max(0.0, params_.linear_window);
  params_.angular_window = std::max(0.0, params_.angular_window);
}

double CorrelativeScanMatcher::penalty(double dx, double dy, double dtheta) const {
  const double lw = std::max(params_.linear_window, 1e-3), aw = std::max(params_.angular_window, 1e-3);
  return params_.prior_weight * ((dx * dx + dy * dy) / (lw * lw) + dtheta * dtheta / (aw * aw));
}

double CorrelativeScanMatcher::meanLikelihood(const std::vector<ScanPoint>& pts, const Pose2D& pose) const {
  double sum = 0.0;
  for (const ScanPoint& p : pts) {
    const Point2D q = transformPoint(pose, {p.x, p.y});
    sum += field_.interpolate(q.x, q.y);
  }
  return pts.empty() ? 0.0 : sum / pts.size();
}

Pose2D CorrelativeScanMatcher::refine(const WallSurfels& surfels, const std::vector<ScanPoint>& pts,
                                      const Pose2D& start, double res, long long* evaluated,
                                      double* translation_constraint, int* used_points) const {
  // Association gate and Huber threshold: the grid search leaves the pose within about a cell.
  const double gate2 = (1.5 * res) * (1.5 * res), huber = 0.5 * res;
  Pose2D pose = start;
  for (int iter = 0; iter < params_.refine_iterations; ++iter) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    int used = 0;
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    for (const ScanPoint& p : pts) {
      const double rx = c * p.x - s * p.y, ry = s * p.x + c * p.y;  // rotated endpoint
      const double qx = pose.x + rx, qy = pose.y + ry;
      const CellIndex cell{static_cast<int>(std::floor(qx / res)), static_cast<int>(std::floor(qy / res))};
      Surfel best, sf;
      double best_d2 = gate2;
      bool found = false;
      // The wall line over the neighbouring cells, when they hold one within the gate across it;
      // else (corners, wall ends, sparse cells) the nearest cell's own surfel.
      if (params_.wall_fit_over_neighbours && surfels.blockSurfel(cell, pose.x, pose.y, &sf) && sf.linear) {
        const double e = sf.normal_x * (qx - sf.mean_x) + sf.normal_y * (qy - sf.mean_y);
        if (e * e < best_d2) {
          best = sf;
          found = true;
        }
      }
      if (!found) {
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (!surfels.surfel(CellIndex{cell.x + dx, cell.y + dy}, &sf)) continue;
            // Only surfaces seen from this side: the robot (its laser is within centimetres) is on
            // the side of the wall the endpoint's ray came from.
            if (sf.view_x * (pose.x - sf.mean_x) + sf.view_y * (pose.y - sf.mean_y) <= 0.0) continue;
            const double d2 = (qx - sf.mean_x) * (qx - sf.mean_x) + (qy - sf.mean_y) * (qy - sf.mean_y);
            if (d2 < best_d2) {
              best_d2 = d2;
              best = sf;
              found = true;
            }
          }
      }
      if (!found) continue;
      ++used;
      const double ex = qx - best.mean_x, ey = qy - best.mean_y;
      if (best.linear) {  // point-to-line: only the distance across the wall counts
        const double e = best.normal_x * ex + best.normal_y * ey;
        const Eigen::Vector3d J(best.normal_x, best.normal_y, -best.normal_x * ry + best.normal_y * rx);
        const double w = std::abs(e) <= huber ? 1.0 : huber / std::abs(e);
        H += w * J * J.transpose();
        g += w * e * J;
      } else {  // corner or blob: point-to-point
        const double norm = std::hypot(ex, ey);
        const double w = norm <= huber ? 1.0 : huber / norm;
        const Eigen::Vector3d Jx(1.0, 0.0, -ry), Jy(0.0, 1.0, rx);
        H += w * (Jx * Jx.transpose() + Jy * Jy.transpose());
        g += w * (ex * Jx + ey * Jy);
      }
    }
    *evaluated += 1;
    *used_points = used;
    if (used > 0) {
      // How well the walls pin the translation (per point, so independent of the scan size).
      const Eigen::Matrix2d Ht = H.topLeftCorner<2, 2>() / used;
      *translation_constraint = std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(Ht).eigenvalues()(0));
    }
    if (used < params_.min_points / 2) break;
    // A weak prior on the grid-search pose: where the walls give no constraint (along
    // a corridor) the pose stays there instead of sliding on noise.
    const double lambda = 0.02 * used;
    H += lambda * Eigen::Matrix3d::Identity();
    g += lambda * Eigen::Vector3d(pose.x - start.x, pose.y - start.y, normalizeAngle(pose.yaw - start.yaw));
    const Eigen::Vector3d delta = -H.ldlt().solve(g);
    if (!delta.allFinite()) break;
    pose.x += delta(0);
    pose.y += delta(1);
    pose.yaw = normalizeAngle(pose.yaw + delta(2));
    if (std::hypot(delta(0), delta(1)) < 1e-4 && std::abs(delta(2)) < 1e-5) break;
  }
  return pose;
}

ScanMatch CorrelativeScanMatcher::match(const LogOddsGrid& grid, const WallSurfels* surfels,
                                        const std::vector<ScanPoint>& points, const Pose2D& prediction) {
  ScanMatch result;
  result.pose = prediction;
  const std::vector<ScanPoint> pts = decimateHits(points, params_.point_spacing);
  result.points = static_cast<int>(pts.size());
  if (result.points < params_.min_points || !grid.hasKnownCells()) return result;

  const double res = grid.resolution();
  double max_r = res;
  for (const ScanPoint& p : pts) max_r = std::max(max_r, std::hypot(p.x, p.y));

  // 1. Rotations: a step that moves the farthest endpoint by about one cell.
  double dtheta = params_.angular_step;
  if (!(dtheta > 0.0)) dtheta = std::acos(1.0 - res * res / (2.0 * max_r * max_r));
  dtheta = std::min(std::max(dtheta, 1e-3), 0.1);
  const int n_angles = static_cast<int>(std::ceil(params_.angular_window / dtheta));
  const int w = static_cast<int>(std::ceil(params_.linear_window / res));
  const int k = params_.coarse_block;

  // Likelihood field over everything the endpoints can reach from the search window.
  const double reach = max_r + params_.linear_window + 2.0 * res;
  const CellIndex lo = grid.cellOf(prediction.x - reach, prediction.y - reach);
  const CellIndex hi = grid.cellOf(prediction.x + reach, prediction.y + reach);
  field_.build(grid, lo, hi, params_.sigma, params_.occupied_log_odds);
  if (field_.occupiedCells() == 0) return result;
  field_.buildMaxPooled(k);

  // Endpoint cells at each rotation, translated by the prediction.
  const int n_rot = 2 * n_angles + 1;
  const std::size_t n = pts.size();
  std::vector<CellIndex> cells(static_cast<std::size_t>(n_rot) * n);
  for (int a = 0; a < n_rot; ++a) {
    const Pose2D pose{prediction.x, prediction.y, prediction.yaw + (a - n_angles) * dtheta};
    for (std::size_t j = 0; j < n; ++j) {
      const Point2D q = transformPoint(pose, {pts[j].x, pts[j].y});
      cells[a * n + j] = grid.cellOf(q.x, q.y);
    }
  }

  // 2. Branch and bound over translations, per rotation.
  auto min_abs_sq = [](int first, int last) {  // min of d^2 for d in [first, last]
    if (first <= 0 && last >= 0) return 0;
    const int m = std::min(std::abs(first), std::abs(last));
    return m * m;
  };
  std::vector<Candidate> candidates;
  for (int a = 0; a < n_rot; ++a) {
    const CellIndex* c = &cells[a * n];
    const double da = (a - n_angles) * dtheta;
    for (int bx = -w; bx <= w; bx += k) {
      for (int by = -w; by <= w; by += k) {
        double sum = 0.0;
        for (std::size_t j = 0; j < n; ++j) sum += field_.pooledAt(c[j].x + bx, c[j].y + by);
        const int bx1 = std::min(bx + k - 1, w), by1 = std::min(by + k - 1, w);
        const double d2 = (min_abs_sq(bx, bx1) + min_abs_sq(by, by1)) * res * res;
        candidates.push_back(Candidate{a, bx, by, sum / n - penalty(std::sqrt(d2), 0.0, da)});
      }
    }
  }
  result.evaluated = static_cast<long long>(candidates.size());
  result.candidates = static_cast<long long>(n_rot) * (2 * w + 1) * (2 * w + 1);
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& l, const Candidate& r) { return l.bound > r.bound; });

  double best = -1e9;
  int best_a = n_angles, best_dx = 0, best_dy = 0;
  for (const Candidate& cand : candidates) {
    if (cand.bound <= best) break;  // no block left can beat the best exact score
    const CellIndex* c = &cells[cand.angle * n];
    const double da = (cand.angle - n_angles) * dtheta;
    for (int dx = cand.dx; dx <= std::min(cand.dx + k - 1, w); ++dx) {
      for (int dy = cand.dy; dy <= std::min(cand.dy + k - 1, w); ++dy) {
        double sum = 0.0;
        for (std::size_t j = 0; j < n; ++j) sum += field_.at(c[j].x + dx, c[j].y + dy);
        ++result.evaluated;
        const double s = sum / n - penalty(dx * res, dy * res, da);
        // Ties go to the offset nearest the prediction (the loop order is not).
        if (s > best || (s == best && std::abs(dx) + std::abs(dy) < std::abs(best_dx) + std::abs(best_dy))) {
          best = s;
          best_a = cand.angle;
          best_dx = dx;
          best_dy = dy;
        }
      }
    }
  }

  result.best_grid_score = best;

  // Ambiguity: the blocks that could hold a distant pose scoring >= ratio * best are searched
  // exactly (the same bound as above, with a lower threshold), stopping at the first one found.
  if (params_.ambiguity_radius > 0.0) {
    const double threshold = params_.ambiguity_ratio * best;
    const double r_cells2 = (params_.ambiguity_radius / res) * (params_.ambiguity_radius / res);
    double second = -1e9;
    for (const Candidate& cand : candidates) {
      if (cand.bound < threshold || second >= threshold) break;
      const CellIndex* c = &cells[cand.angle * n];
      const double da = (cand.angle - n_angles) * dtheta;
      const bool near_angle = std::abs(cand.angle - best_a) * dtheta <= params_.ambiguity_angle;
      for (int dx = cand.dx; dx <= std::min(cand.dx + k - 1, w); ++dx) {
        for (int dy = cand.dy; dy <= std::min(cand.dy + k - 1, w); ++dy) {
          const double d2 = (dx - best_dx) * (dx - best_dx) + (dy - best_dy) * (dy - best_dy);
          if (near_angle && d2 <= r_cells2) continue;  // the best pose's own peak
          double sum = 0.0;
          for (std::size_t j = 0; j < n; ++j) sum += field_.at(c[j].x + dx, c[j].y + dy);
          ++result.evaluated;
          second = std::max(second, sum / n - penalty(dx * res, dy * res, da));
        }
      }
    }
    result.second_score = std::max(0.0, second);
    result.ambiguous = second >= threshold;
  }

  Pose2D pose{prediction.x + best_dx * res, prediction.y + best_dy * res,
              normalizeAngle(prediction.yaw + (best_a - n_angles) * dtheta)};

  // 3. Sub-cell refinement; a refinement that wanders off the grid optimum is not trusted.
  if (params_.refine && surfels) {
    const Pose2D refined = refine(*surfels, pts, pose, res, &result.evaluated, &result.translation_constraint,
                                  &result.refine_points);
    if (std::hypot(refined.x - pose.x, refined.y - pose.y) <= 1.5 * res &&
        std::abs(normalizeAngle(refined.yaw - pose.yaw)) <= 2.0 * dtheta)
      pose = refined;
  }

  result.score = meanLikelihood(pts, pose);
  result.accepted = result.score >= params_.min_score && !result.ambiguous;
  if (result.accepted) result.pose = pose;
  return result;
}

}  // namespace slam
}  // namespace stage_like_sim

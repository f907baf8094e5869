// Exact collision geometry of the disc footprint against occupied grid cells (axis-aligned squares).
// The swept area of a disc moving along a straight segment is a capsule, and a capsule meets a square
// exactly when the segment's distance to the square is below the radius, which has a closed form.
// Arcs are checked as chords with the radius grown by the chord's sagitta, so the check of a
// trajectory is exact on the polyline and conservative on the true arc. (libfcl computes the same
// distances iteratively with GJK; the unit test uses it as an independent oracle.)
#pragma once

#include <vector>

#include "stage_like_sim/planning/costmap.h"

namespace stage_like_sim {
namespace planning {

// Distance between segment [a, b] and the square of cell (cx, cy); 0 if they intersect.
double segmentToCellDistance(const GridGeometry& g, const Point2D& a, const Point2D& b, int cx, int cy);

// Smallest distance from segment [a, b] to any occupied cell, looking no further than `cap` metres
// (returns cap when nothing occupied is that close).
double segmentClearance(const Costmap& costmap, const Point2D& a, const Point2D& b, double cap);

// Clearance of the centre of a disc following the poses in order (each consecutive pair a constant
// (v, w) arc), after subtracting each arc's sagitta: the footprint of radius r stays clear of every
// known obstacle along the true arcs if the result is > r.
double trajectoryClearance(const Costmap& costmap, const std::vector<Pose2D>& poses, double cap);

// Same test as trajectoryClearance(...) <= radius, but stops at the first overlap and only looks at
// cells within the radius: what the controller calls for every candidate command.
bool trajectoryCollides(const Costmap& costmap, const std::vector<Pose2D>& poses, double radius);

// True if a disc of this radius centred at p overlaps an occupied cell.
bool discCollides(const Costmap& costmap, const Point2D& p, double radius);

}  // namespace planning
}  // namespace stage_like_sim

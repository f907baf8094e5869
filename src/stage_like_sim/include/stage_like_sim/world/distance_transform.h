// Exact Euclidean distance transform (Felzenszwalb & Huttenlocher, "Distance
// transforms of sampled functions", 2012): for every cell, the distance in
// cells between its centre and the centre of the nearest seed cell.
#pragma once

#include <cstdint>
#include <vector>

namespace stage_like_sim {

// seeds[i] != 0 marks a seed. Returns squared distances (in cells^2); +inf-like
// (a large value) when there is no seed.
std::vector<float> squaredDistanceTransform(const std::vector<uint8_t>& seeds, int width, int height);

}  // namespace stage_like_sim

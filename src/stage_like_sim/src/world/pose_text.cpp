#include "stage_like_sim/world/pose_text.h"

#include <sstream>
#include <stdexcept>

namespace stage_like_sim {

std::optional<Pose2D> parsePoseText(const std::string& text) {
  std::string s = text;
  for (char& c : s)
    if (c == ',') c = ' ';
  std::istringstream in(s);
  std::vector<double> values;
  double d;
  while (in >> d) values.push_back(d);
  if (!in.eof()) throw std::invalid_argument("'" + text + "' is not x,y,yaw");
  if (values.empty()) return std::nullopt;
  return poseFromValues(values);
}

Pose2D poseFromValues(const std::vector<double>& values) {
  if (values.size() != 3 && values.size() != 2) throw std::invalid_argument("needs x, y and yaw");
  return Pose2D{values[0], values[1], values.size() == 3 ? values[2] : 0.0};
}

}  // namespace stage_like_sim

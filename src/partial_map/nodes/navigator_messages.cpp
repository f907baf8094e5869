#include "navigator_messages.h"

#include "ros_conversions.h"

namespace partial_map {

namespace {
AnswerFrontier toAnswerFrontier(const explore_msgs::Frontier& f) {
  AnswerFrontier a;
  a.id = static_cast<int>(f.id);
  a.cells.reserve(f.cells.size());
  for (const auto& c : f.cells) a.cells.push_back(toPoint2(c));
  a.candidate = toPoint2(f.candidate);
  return a;
}

AnswerProperties toAnswerProperties(const explore_msgs::FrontierProperties& p) {
  return {fromPropertiesMsg(p), p.dropped_reason};
}
}  // namespace

GoalAnswer toGoalAnswer(const explore_msgs::GetNextGoal& srv, bool ok, unsigned long map_count) {
  const auto& req = srv.request;
  const auto& res = srv.response;
  GoalAnswer a;
  a.ok = ok;
  a.frontiers_only = req.frontiers_only;
  a.map_count = map_count;
  a.robot = toPoint2(req.robot_pose.pose.position);
  a.map_resolution = req.map.info.resolution;
  using Res = explore_msgs::GetNextGoal::Response;
  a.status = res.status == Res::NO_FRONTIERS ? AnswerStatus::kNoFrontiers
                                             : (res.status == Res::EARLY_STOP ? AnswerStatus::kEarlyStop : AnswerStatus::kGoal);
  a.goal = toGoalPose(res.goal.pose, res.goal.header.frame_id);
  a.chosen_frontier_id = res.chosen_frontier_id;
  for (const auto& f : res.frontiers) a.frontiers.push_back(toAnswerFrontier(f));
  for (const auto& g : res.gains) a.gains.push_back({g.gain, g.utility, static_cast<bool>(g.evaluated)});
  for (const auto& p : res.properties) a.properties.push_back(toAnswerProperties(p));
  for (const auto& f : res.dropped_frontiers) a.dropped_frontiers.push_back(toAnswerFrontier(f));
  for (const auto& p : res.dropped_properties) a.dropped_properties.push_back(toAnswerProperties(p));
  a.fallback = res.fallback;
  a.fallback_reason = res.fallback_reason;
  a.layout_latency_s = res.layout_latency_s;
  a.layout_early_stop = res.layout_early_stop;
  GridMap grid;
  std::string error;
  if (ok && !req.frontiers_only && res.status == Res::GOAL && toGridMap(req.map, &grid, &error)) a.map = std::move(grid);
  return a;
}

explore_msgs::ExplorationStatus toStatusMsg(const StatusReport& s, const ros::Time& stamp) {
  explore_msgs::ExplorationStatus m;
  m.header.stamp = stamp;
  m.state = s.state;
  m.strategy = s.strategy;
  m.explored_pct = s.explored_pct;
  m.distance_m = s.distance_m;
  m.goals_selected = s.goals_selected;
  m.goals_failed = s.goals_failed;
  m.layout_calls = s.layout_calls;
  m.fallbacks = s.fallbacks;
  m.termination = s.termination;
  return m;
}

visualization_msgs::MarkerArray frontierMarkers(const explore_msgs::GetNextGoal::Response& res,
                                                const std::string& default_frame, const ros::Time& stamp) {
  visualization_msgs::MarkerArray arr;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  arr.markers.push_back(clear);
  auto add = [&](const std::string& ns, int id, const explore_msgs::Frontier& f, float r, float g, float b) {
    visualization_msgs::Marker m;
    m.header.frame_id = res.goal.header.frame_id.empty() ? default_frame : res.goal.header.frame_id;
    m.header.stamp = stamp;
    m.ns = ns;
    m.id = id;
    m.type = visualization_msgs::Marker::POINTS;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = 0.1;
    m.color.r = r;
    m.color.g = g;
    m.color.b = b;
    m.color.a = 1.0;
    m.points = f.cells;
    arr.markers.push_back(m);
  };
  for (std::size_t k = 0; k < res.frontiers.size(); ++k) {
    const bool chosen = static_cast<int>(res.frontiers[k].id) == res.chosen_frontier_id;
    add("frontiers", static_cast<int>(k), res.frontiers[k], 0.0f, chosen ? 1.0f : 0.4f, chosen ? 0.0f : 1.0f);
  }
  for (std::size_t k = 0; k < res.dropped_frontiers.size(); ++k)
    add("dropped", static_cast<int>(k), res.dropped_frontiers[k], 1.0f, 0.1f, 0.1f);
  return arr;
}

}  // namespace partial_map

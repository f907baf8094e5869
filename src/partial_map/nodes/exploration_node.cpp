// exploration node (thesis §5.3 "Exploration"): the exploration/next_goal service around the
// ROS-free library (Algorithm 1 of §4.2), and markers of the frontiers, candidates and chosen goal.
#include <chrono>
#include <memory>
#include <mutex>

#include <explore_msgs/GetNextGoal.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include "layout_service_client.h"
#include "partial_map/next_goal_selection.h"
#include "partial_map/strategies/strategy_factory.h"
#include "ros_conversions.h"

namespace partial_map {

class ExplorationNode {
 public:
  explicit ExplorationNode(ros::NodeHandle& pnh) {
    pnh.param<std::string>("strategy", default_strategy_, "layout");
    pnh.param("alpha", strategy_params_.alpha, 0.5);
    pnh.param("nbv_exp_lambda", strategy_params_.nbv_exp_lambda, 0.2);
    pnh.param("laser_range", strategy_params_.view.range, 10.0);
    pnh.param("nbv_samples", strategy_params_.view.num_samples, 5);
    pnh.param("nbv_sample_radius", strategy_params_.view.sample_radius, 0.5);
    pnh.param("nbv_rays", strategy_params_.view.num_rays, 0);
    pnh.param("nbv_threads", strategy_params_.view.num_threads, 2);
    pnh.param("frontier_min_size", goal_params_.frontier.min_size, 3);
    // Frontier rules (frontier_rules.h, doc/measurements/2026-12-18-exploration-tail.md); each is off at 0 / false, which
    // is the thesis's behaviour (config/profiles/thesis).
    pnh.param("min_frontier_size", goal_params_.rules.min_size_m, 0.3);
    pnh.param("drop_unreachable_frontiers", goal_params_.rules.drop_unreachable, true);
    pnh.param("min_visible_unknown", goal_params_.rules.min_visible_unknown_m2, 0.5);
    // The floor of Eq. 4.3's gain normalisation (utility.h; doc/exploration_node.md); 0 is the thesis's.
    pnh.param("gain_normalization_floor", goal_params_.gain_normalization_floor, 10.0);
    if (goal_params_.gain_normalization_floor < 0.0) {
      ROS_WARN("exploration: ~gain_normalization_floor %.2f is negative, using 0", goal_params_.gain_normalization_floor);
      goal_params_.gain_normalization_floor = 0.0;
    }
    // On-the-way pickup (on_the_way_pickup.h, doc/exploration_node.md): off (negative detour) by default,
    // since in the measurements it cost nbv its lead to 95 % (doc/measurements/2026-12-18-exploration-tail.md).
    pnh.param("pickup_detour", goal_params_.on_the_way.detour_m, -1.0);
    pnh.param("pickup_detour_fraction", goal_params_.on_the_way.detour_fraction, 0.2);
    pnh.param("pickup_max_visible_unknown", goal_params_.on_the_way.max_visible_unknown_m2, 10.0);
    if (goal_params_.on_the_way.detour_fraction < 0.0) {
      ROS_WARN("exploration: ~pickup_detour_fraction %.2f is negative, using 0", goal_params_.on_the_way.detour_fraction);
      goal_params_.on_the_way.detour_fraction = 0.0;
    }
    pnh.param("es_open_frontier_length", strategy_params_.es_open_frontier_length, 0.0);
    pnh.param("robot_radius", goal_params_.costmap.robot_radius, 0.2);
    pnh.param("inflation_radius", goal_params_.costmap.inflation_radius, 0.4);
    pnh.param("blacklist_radius", blacklist_radius_, 0.5);
    pnh.param("goal_clearance", goal_params_.goal_clearance.clearance, 0.3);
    pnh.param("goal_search_radius", goal_params_.goal_clearance.search_radius, 1.0);
    pnh.param("goal_unknown_clearance", goal_params_.goal_clearance.unknown_clearance, 0.3);
    goal_params_.rules.robot_radius = goal_params_.costmap.robot_radius;
    goal_params_.rules.laser_range = strategy_params_.view.range;
    goal_params_.describe_range = strategy_params_.view.range;
    if (goal_params_.goal_clearance.clearance > goal_params_.costmap.inflation_radius) {
      // clearanceAt is capped just above the inflation radius.
      ROS_WARN("exploration: ~goal_clearance %.2f m exceeds ~inflation_radius %.2f m, using the latter",
               goal_params_.goal_clearance.clearance, goal_params_.costmap.inflation_radius);
      goal_params_.goal_clearance.clearance = goal_params_.costmap.inflation_radius;
    }
    std::string layout_scoring;
    pnh.param<std::string>("layout_scoring", layout_scoring, "weighted");
    if (layout_scoring == "exp") {
      strategy_params_.layout_scoring = GainScoring::kExponential;
    } else if (layout_scoring != "weighted") {
      ROS_ERROR("exploration: unknown ~layout_scoring '%s' (weighted | exp), using 'weighted'", layout_scoring.c_str());
    }
    std::string distance_metric;
    pnh.param<std::string>("distance_metric", distance_metric, "path");
    if (distance_metric == "euclidean") {
      goal_params_.distance_metric = DistanceMetric::kEuclidean;
    } else if (distance_metric != "path") {
      ROS_ERROR("exploration: unknown ~distance_metric '%s' (path | euclidean), using 'path'",
                distance_metric.c_str());
    }
    std::string layout_service;
    double layout_timeout;
    pnh.param<std::string>("layout_service", layout_service, "/map_analyzer/predict_layout");
    pnh.param("layout_timeout", layout_timeout, 10.0);
    if (!makeStrategy(default_strategy_, strategy_params_, nullptr)) {
      ROS_ERROR("exploration: unknown ~strategy '%s', using 'nbv'", default_strategy_.c_str());
      default_strategy_ = "nbv";
    }
    layout_ = std::make_shared<LayoutServiceClient>(layout_service, layout_timeout);
    markers_pub_ = pnh.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
    service_ = pnh.advertiseService("next_goal", &ExplorationNode::onNextGoal, this);
    ROS_INFO("exploration: strategy %s, alpha %.2f, layout service %s (timeout %.1f s)", default_strategy_.c_str(),
             strategy_params_.alpha, layout_service.c_str(), layout_timeout);
  }

 private:
  bool onNextGoal(explore_msgs::GetNextGoal::Request& req, explore_msgs::GetNextGoal::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);  // one request at a time; the strategies keep scratch state
    const auto t0 = std::chrono::steady_clock::now();
    GridMap grid;
    std::string error;
    if (!toGridMap(req.map, &grid, &error)) {
      ROS_ERROR("exploration: refusing next_goal request: %s", error.c_str());
      return false;
    }
    if (!req.robot_pose.header.frame_id.empty() && !req.map.header.frame_id.empty() &&
        req.robot_pose.header.frame_id != req.map.header.frame_id) {
      ROS_ERROR("exploration: robot pose frame '%s' differs from the map frame '%s'",
                req.robot_pose.header.frame_id.c_str(), req.map.header.frame_id.c_str());
      return false;
    }
    if (req.frontiers_only) return onFrontiersOnly(req, grid, t0, res);
    const std::string name = req.strategy.empty() ? default_strategy_ : req.strategy;
    std::unique_ptr<ExplorationStrategy> strategy = makeStrategy(name, strategy_params_, layout_);
    if (!strategy) {
      ROS_ERROR("exploration: unknown strategy '%s' in request", name.c_str());
      return false;
    }
    Cell robot;
    if (!robotCell(req, grid, &robot)) return false;
    const GoalBlacklist blacklist = blacklistOf(req);

    const NextGoalResult result = selectNextGoal(grid, robot, *strategy, blacklist, goal_params_);

    res.status = static_cast<uint8_t>(result.status);
    res.chosen_frontier_id = result.chosen_frontier_id;
    for (const Frontier& f : result.frontiers) res.frontiers.push_back(toFrontierMsg(grid, f));
    for (const FrontierProperties& p : result.properties) res.properties.push_back(toPropertiesMsg(p));
    addDropped(grid, result.dropped, &res);
    for (const FrontierEvaluation& e : result.strategy.evaluations) {
      explore_msgs::FrontierGain g;
      g.frontier_id = e.frontier_id;
      g.gain = e.gain;
      g.distance = e.distance;
      g.utility = e.utility;
      g.evaluated = e.evaluated;
      res.gains.push_back(g);
    }
    res.fallback = result.strategy.fallback;
    res.fallback_reason = result.strategy.fallback_reason;
    res.layout_latency_s = result.strategy.layout_latency_s;
    res.layout_early_stop = result.strategy.layout_early_stop;
    res.goal.header.frame_id = req.map.header.frame_id.empty() ? "map" : req.map.header.frame_id;
    res.goal.header.stamp = req.map.header.stamp;
    res.goal.pose.orientation.w = 1.0;
    if (result.status == GoalStatus::kGoal) {
      res.goal.pose.position = toPoint(grid, result.goal);
      // Face away from the robot, towards the unknown beyond the frontier.
      const double yaw = std::atan2(res.goal.pose.position.y - req.robot_pose.pose.position.y,
                                    res.goal.pose.position.x - req.robot_pose.pose.position.x);
      res.goal.pose.orientation = quaternionFromYaw(yaw);
    }
    res.compute_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (res.fallback) {
      ++fallbacks_;
      ROS_WARN("exploration: fallback to the nbv gain (%u so far): %s", fallbacks_, res.fallback_reason.c_str());
    }
    // scripts/benchmark_stack.py sums these lines ("N ms", "layout M ms") to split the paused wall time.
    char layout_ms[32] = "";
    if (res.layout_latency_s >= 0.0) std::snprintf(layout_ms, sizeof layout_ms, " (layout %.0f ms)", 1000.0 * res.layout_latency_s);
    ROS_INFO("exploration [%s]: %zu frontiers (%zu dropped, %d candidates moved off walls), status %s%s, %.0f ms%s",
             name.c_str(), result.frontiers.size(), result.dropped.size(), result.candidates_moved,
             result.status == GoalStatus::kGoal ? "GOAL" : (result.status == GoalStatus::kEarlyStop ? "EARLY_STOP" : "NO_FRONTIERS"),
             result.message.empty() ? "" : (" (" + result.message + ")").c_str(), 1000.0 * res.compute_time_s, layout_ms);
    publishMarkers(grid, req, res);
    return true;
  }

  bool robotCell(const explore_msgs::GetNextGoal::Request& req, const GridMap& grid, Cell* robot) const {
    if (grid.worldToCell(req.robot_pose.pose.position.x, req.robot_pose.pose.position.y, robot)) return true;
    ROS_ERROR("exploration: the robot (%.2f, %.2f) is outside the map", req.robot_pose.pose.position.x,
              req.robot_pose.pose.position.y);
    return false;
  }

  GoalBlacklist blacklistOf(const explore_msgs::GetNextGoal::Request& req) const {
    GoalBlacklist blacklist(blacklist_radius_);
    for (const auto& p : req.blacklist) blacklist.add({p.x, p.y});
    return blacklist;
  }

  // The navigator's cheap check while driving: frontiers only, no strategy and no layout call, so
  // the markers of the last goal decision stay as they are.
  bool onFrontiersOnly(const explore_msgs::GetNextGoal::Request& req, const GridMap& grid,
                       std::chrono::steady_clock::time_point t0, explore_msgs::GetNextGoal::Response& res) {
    Cell robot, start;
    if (!robotCell(req, grid, &robot)) return false;
    std::string message;
    std::vector<Frontier> frontiers;
    if (goal_params_.rules.any()) {
      // The same frontiers a goal request would choose from (candidates placed, rules applied), so a
      // goal is preempted when its frontier no longer deserves one.
      ExplorableFrontiers set = explorableFrontiers(grid, robot, blacklistOf(req), goal_params_, false);
      frontiers = std::move(set.frontiers);
      message = set.message;
      addDropped(grid, set.dropped, &res);
    } else {
      frontiers = detectReachableFrontiers(grid, robot, blacklistOf(req), goal_params_, &start, &message);
    }
    res.status = frontiers.empty() ? explore_msgs::GetNextGoal::Response::NO_FRONTIERS
                                   : explore_msgs::GetNextGoal::Response::GOAL;
    res.chosen_frontier_id = -1;
    for (const Frontier& f : frontiers) res.frontiers.push_back(toFrontierMsg(grid, f));
    res.goal.header.frame_id = req.map.header.frame_id.empty() ? "map" : req.map.header.frame_id;
    res.goal.header.stamp = req.map.header.stamp;
    res.goal.pose.orientation.w = 1.0;
    res.layout_latency_s = -1.0;
    res.compute_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Same form as the goal requests' line: scripts/benchmark_stack.py sums them.
    ROS_INFO("exploration [frontiers_only]: %zu frontiers%s, %.0f ms", frontiers.size(),
             message.empty() ? "" : (" (" + message + ")").c_str(), 1000.0 * res.compute_time_s);
    return true;
  }

  static void addDropped(const GridMap& grid, const std::vector<DroppedFrontier>& dropped,
                         explore_msgs::GetNextGoal::Response* res) {
    for (const DroppedFrontier& d : dropped) {
      res->dropped_frontiers.push_back(toFrontierMsg(grid, d.frontier));
      res->dropped_properties.push_back(toPropertiesMsg(d.properties, d.reason));
    }
  }

  void publishMarkers(const GridMap& grid, const explore_msgs::GetNextGoal::Request& req,
                      const explore_msgs::GetNextGoal::Response& res) {
    visualization_msgs::MarkerArray arr;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    arr.markers.push_back(clear);
    const std::string frame = res.goal.header.frame_id;
    auto base = [&](const std::string& ns, int id, int type) {
      visualization_msgs::Marker m;
      m.header.frame_id = frame;
      m.header.stamp = req.map.header.stamp;
      m.ns = ns;
      m.id = id;
      m.type = type;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.orientation.w = 1.0;
      return m;
    };
    for (std::size_t k = 0; k < res.frontiers.size(); ++k) {
      const bool evaluated = k < res.gains.size() && res.gains[k].evaluated;
      const bool chosen = static_cast<int>(res.frontiers[k].id) == res.chosen_frontier_id;
      visualization_msgs::Marker cells = base("frontiers", static_cast<int>(k), visualization_msgs::Marker::POINTS);
      cells.scale.x = cells.scale.y = grid.resolution();
      cells.color.a = 1.0;
      cells.color.r = chosen ? 1.0 : 0.1;
      cells.color.g = evaluated ? 0.6 : 0.3;
      cells.color.b = chosen ? 0.0 : (evaluated ? 1.0 : 0.3);
      cells.points = res.frontiers[k].cells;
      arr.markers.push_back(cells);
      visualization_msgs::Marker cand = base("candidates", static_cast<int>(k), visualization_msgs::Marker::SPHERE);
      cand.pose.position = res.frontiers[k].candidate;
      cand.scale.x = cand.scale.y = cand.scale.z = 0.25;
      cand.color = cells.color;
      arr.markers.push_back(cand);
      if (k < res.gains.size()) {
        visualization_msgs::Marker text = base("utilities", static_cast<int>(k), visualization_msgs::Marker::TEXT_VIEW_FACING);
        text.pose.position = res.frontiers[k].candidate;
        text.pose.position.z = 0.4;
        text.scale.z = 0.3;
        text.color.r = text.color.g = text.color.b = text.color.a = 1.0;
        char buf[64];
        std::snprintf(buf, sizeof buf, "i=%.1f u=%.2f", res.gains[k].gain, res.gains[k].utility);
        text.text = res.gains[k].evaluated ? buf : "-";
        arr.markers.push_back(text);
      }
    }
    if (res.status == explore_msgs::GetNextGoal::Response::GOAL) {
      visualization_msgs::Marker goal = base("goal", 0, visualization_msgs::Marker::ARROW);
      goal.pose = res.goal.pose;
      goal.scale.x = 0.6;
      goal.scale.y = goal.scale.z = 0.12;
      goal.color.r = 1.0;
      goal.color.a = 1.0;
      arr.markers.push_back(goal);
    }
    markers_pub_.publish(arr);
  }

  std::mutex mutex_;
  std::string default_strategy_;
  StrategyParams strategy_params_;
  NextGoalParams goal_params_;
  double blacklist_radius_ = 0.5;
  unsigned fallbacks_ = 0;
  std::shared_ptr<LayoutServiceClient> layout_;
  ros::Publisher markers_pub_;
  ros::ServiceServer service_;
};

}  // namespace partial_map

int main(int argc, char** argv) {
  ros::init(argc, argv, "exploration");
  ros::NodeHandle pnh("~");
  partial_map::ExplorationNode node(pnh);
  ros::AsyncSpinner spinner(2);  // markers and the service do not wait for each other
  spinner.start();
  ros::waitForShutdown();
  return 0;
}

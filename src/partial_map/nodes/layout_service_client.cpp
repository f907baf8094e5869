#include "layout_service_client.h"

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include <explore_msgs/PredictLayout.h>
#include <ros/ros.h>

#include "ros_conversions.h"

namespace partial_map {

namespace {
struct PendingCall {
  std::mutex mutex;
  std::condition_variable done_cv;
  bool done = false;
  bool ok = false;
  explore_msgs::PredictLayout srv;
};
}  // namespace

LayoutPrediction LayoutServiceClient::predict(const GridMap& grid, const std::vector<Frontier>& frontiers) {
  LayoutPrediction out;
  // No ros::service::exists() probe first: it costs a master look-up and a connection of its own,
  // and a down service makes the call itself fail at once (reported below).
  auto call = std::make_shared<PendingCall>();
  call->srv.request.map = toOccupancyGrid(grid, map_frame_, ros::Time::now());
  for (const Frontier& f : frontiers) call->srv.request.frontiers.push_back(toFrontierMsg(grid, f));
  const auto t0 = std::chrono::steady_clock::now();
  std::thread([call, service = service_]() {
    const bool ok = ros::service::call(service, call->srv);
    std::lock_guard<std::mutex> lock(call->mutex);
    call->ok = ok;
    call->done = true;
    call->done_cv.notify_all();
  }).detach();
  std::unique_lock<std::mutex> lock(call->mutex);
  const bool finished =
      call->done_cv.wait_for(lock, std::chrono::duration<double>(timeout_s_), [&] { return call->done; });
  out.latency_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!finished) {
    out.error = "no answer from " + service_ + " within " + std::to_string(timeout_s_) + " s";
    return out;
  }
  if (!call->ok) {
    out.error = "the call to " + service_ + " failed (node down or crashed)";
    return out;
  }
  const auto& res = call->srv.response;
  if (!res.error.empty()) {
    out.error = "map_analyzer refused the request: " + res.error;
    return out;
  }
  out.ok = true;
  out.early_stop = res.early_stop;
  for (const auto& g : res.gains) out.gains[static_cast<int>(g.frontier_id)] = g.gain;
  for (const auto& m : res.rooms) {
    LayoutRoom room;
    room.id = static_cast<int>(m.id);
    for (const auto& p : m.polygon.points) room.polygon.push_back({p.x, p.y});
    room.partial = m.partial;
    room.frontier_id = m.frontier_id;
    room.real_area = m.real_area;
    room.external_area = m.external_area;
    out.rooms.push_back(std::move(room));
  }
  return out;
}

}  // namespace partial_map

// Stage model semantics on top of the parsed worldfile (see stage_world_loader.h).
#include "stage_like_sim/world/stage_world_loader.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stage_like_sim/world/bitmap_image.h"

namespace stage_like_sim {
namespace {

std::string dirOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

class StageDescriber {
 public:
  StageDescriber(const Worldfile& wf, const StageLoadOptions& opt) : wf_(wf), opt_(opt) {
    const std::string ua = wf.world.string("unit_angle", "degrees");
    if (ua == "degrees") angle_scale_ = M_PI / 180.0;
    else if (ua == "radians") angle_scale_ = 1.0;
    else throw WorldError(wf.world.locationOf("unit_angle"), "unit_angle must be \"degrees\" or \"radians\"");
    const std::string ul = wf.world.string("unit_length", "m");
    if (ul == "m") length_scale_ = 1.0;
    else if (ul == "cm") length_scale_ = 0.01;
    else if (ul == "mm") length_scale_ = 0.001;
    else throw WorldError(wf.world.locationOf("unit_length"), "unit_length must be \"m\", \"cm\" or \"mm\"");
  }

  WorldDescription run() {
    out_.source = wf_.path;
    out_.resolution = len(wf_.world.number("resolution", 0.02));
    if (!(out_.resolution > 0))
      throw WorldError(wf_.world.locationOf("resolution"), "resolution must be positive");
    out_.interval_sim = wf_.world.number("interval_sim", 100.0) / 1000.0;
    if (!(out_.interval_sim > 0))
      throw WorldError(wf_.world.locationOf("interval_sim"), "interval_sim must be positive");
    for (const Entity& e : wf_.world.children) topLevel(e);
    if (!out_.has_robot) {
      if (!opt_.robot_name.empty())
        throw WorldError(wf_.path, "no position model named '" + opt_.robot_name + "'");
      throw WorldError(wf_.path, "no robot: the world has no position model");
    }
    if (out_.bitmaps.empty() && out_.polygons.empty())
      throw WorldError(wf_.path, "the world has no obstacles (no floorplan bitmap or model with a body)");
    return out_;
  }

 private:
  const Worldfile& wf_;
  StageLoadOptions opt_;
  WorldDescription out_;
  double angle_scale_ = M_PI / 180.0, length_scale_ = 1.0;

  double len(double v) const { return v * length_scale_; }
  void warn(const SourceLocation& at, const std::string& what) { out_.warnings.push_back(at.str() + ": " + what); }
  static std::string nameOf(const Entity& e) { return e.string("name", e.macro); }

  Pose2D readPose(const Entity& e, const std::string& key) const {
    const auto v = e.tuple(key);
    if (v.empty()) return {};
    if (v.size() == 4) return {len(v[0]), len(v[1]), v[3] * angle_scale_};  // Stage 4: x y z a
    if (v.size() == 3) return {len(v[0]), len(v[1]), v[2] * angle_scale_};  // Stage 3: x y a
    if (v.size() == 2) return {len(v[0]), len(v[1]), 0.0};
    throw WorldError(e.locationOf(key), key + " must be [x y z a] (Stage 4) or [x y a] (Stage 3)");
  }

  // Model size [x y (z)]; `fallback` when absent. Zero or negative sizes are refused.
  Point2D readSize(const Entity& e, Point2D fallback) const {
    const auto v = e.tuple("size");
    if (v.empty()) return fallback;
    if (v.size() < 2 || v.size() > 3) throw WorldError(e.locationOf("size"), "size must be [x y z] or [x y]");
    if (!(v[0] > 0) || !(v[1] > 0)) throw WorldError(e.locationOf("size"), "zero or negative size");
    return {len(v[0]), len(v[1])};
  }

  void topLevel(const Entity& e) {
    if (e.type == "position") {
      const bool wanted = opt_.robot_name.empty() ? !out_.has_robot : nameOf(e) == opt_.robot_name;
      if (wanted && !out_.has_robot) {
        robot(e);
      } else {
        warn(e.where, "position model '" + nameOf(e) + "' is not the simulated robot; it is a static obstacle");
        model(e, Pose2D{});
      }
    } else if (e.type == "model") {
      model(e, Pose2D{});
    } else if (e.type == "window" || e.type == "gui") {
      warn(e.where, "'" + e.macro + "' (GUI) is ignored");
    } else if (e.type == "ranger" || e.type == "laser" || e.type == "sensor" || e.type == "block") {
      warn(e.where, "'" + e.macro + "' outside a model is ignored");
    } else if (e.has("size") || e.has("bitmap")) {
      warn(e.where, "'" + e.macro + "' (" + e.type + ") is not simulated; its body is an obstacle");
      model(e, Pose2D{});
    } else {
      warn(e.where, "'" + e.macro + "' (" + e.type + ") is not simulated and has no shape; ignored");
    }
  }

  // Stage keeps apart what rangers see (ranger_return, < 0 = transparent) and what position models
  // collide with (obstacle_return). The simulator has one ground-truth grid for the laser and for
  // collisions (doc/interfaces.md, Worlds), so a model is an obstacle when either sees it: a wall the laser sees is
  // solid (Stage's stock map.inc sets the floorplan's obstacle_return 0, and a robot would otherwise
  // drive through every stock floorplan), and only a model neither sees (a `zone`) is left out.
  bool isObstacle(const Entity& e) {
    const bool solid = e.number("obstacle_return", 1.0) != 0.0;
    bool seen = true;  // Stage's default ranger_return is 1
    if (e.has("ranger_return")) seen = e.number("ranger_return", 1.0) >= 0.0;
    else if (e.has("laser_return")) seen = e.number("laser_return", 1.0) != 0.0;  // Stage 3: 0 = transparent
    if (!solid && !seen) {
      warn(e.where, "'" + nameOf(e) + "' is neither an obstacle nor seen by rangers (obstacle_return 0, " +
                        (e.has("ranger_return") ? "ranger_return < 0" : "laser_return 0") + "); ignored");
      return false;
    }
    if (solid && !seen)
      warn(e.where, "'" + nameOf(e) + "' is transparent to rangers but an obstacle; one grid serves the laser "
                    "and collisions, so the laser sees it too");
    return true;
  }

  // A static model: its body (bitmap, blocks or the default unit square), then its children.
  void model(const Entity& e, const Pose2D& parent) {
    const Pose2D pose = compose(parent, readPose(e, "pose"));
    if (isObstacle(e)) body(e, pose);
    for (const Entity& c : e.children) {
      if (c.type == "model" || c.type == "position") model(c, pose);
      else if (c.type == "block" || c.type == "sensor") continue;  // part of the body / of a ranger
      else if (c.type == "ranger" || c.type == "laser") warn(c.where, "sensor on a static model is ignored");
      else if (c.has("size")) {
        warn(c.where, "'" + c.macro + "' (" + c.type + ") is not simulated; its body is an obstacle");
        model(c, pose);
      } else warn(c.where, "'" + c.macro + "' (" + c.type + ") is not simulated; ignored");
    }
  }

  void body(const Entity& e, const Pose2D& pose) {
    const std::string label = e.where.str() + " (" + nameOf(e) + ")";
    const Pose2D frame = compose(pose, readPose(e, "origin"));
    std::vector<const Entity*> blocks;
    for (const Entity& c : e.children)
      if (c.type == "block") blocks.push_back(&c);
    const std::vector<std::vector<Point2D>> indexed = indexedPolygons(e);
    Point2D size;  // the body's extent, which boundary 1 frames
    if (e.has("bitmap")) {
      size = readSize(e, {0, 0});
      if (size.x <= 0) throw WorldError(e.locationOf("bitmap"), "a bitmap model needs a size [x y z]");
      std::string file = e.string("bitmap", "");
      if (file.empty()) throw WorldError(e.locationOf("bitmap"), "empty bitmap file name");
      // Stage resolves bitmaps against the main world file's directory.
      const std::string full = file[0] == '/' ? file : dirOf(wf_.path) + "/" + file;
      BitmapImage img;
      try {
        img = loadBitmap(full);
      } catch (const WorldError& err) {
        throw WorldError(e.locationOf("bitmap"), "bitmap '" + full + "': " + err.problem());
      }
      PlacedBitmap pb;
      pb.width = img.width;
      pb.height = img.height;
      pb.obstacle = stageObstacleMask(img);
      const PixelBox box = obstacleBoundingBox(pb.obstacle, pb.width, pb.height);
      if (box.empty) {
        warn(e.locationOf("bitmap"), "bitmap '" + full + "' has no dark pixels; it adds no obstacle");
      } else {
        // Stage fits the bounding box of the dark pixels to the model size.
        pb.center = {0.5 * (box.min_x + box.max_x), 0.5 * (box.min_y + box.max_y)};
        pb.scale_x = size.x / box.width();
        pb.scale_y = size.y / box.height();
        pb.frame = frame;
        pb.source = full;
        out_.bitmaps.push_back(std::move(pb));
      }
    } else if (!blocks.empty() || !indexed.empty()) {
      std::vector<std::vector<Point2D>> polys = indexed;
      double minx = std::numeric_limits<double>::max(), miny = minx, maxx = -minx, maxy = -minx;
      for (const auto& poly : polys)
        for (const auto& p : poly) {
          minx = std::min(minx, p.x);
          maxx = std::max(maxx, p.x);
          miny = std::min(miny, p.y);
          maxy = std::max(maxy, p.y);
        }
      for (const Entity* b : blocks) {
        const int n = b->integer("points", 0);
        if (n < 3) throw WorldError(b->locationOf("points"), "a block needs 'points' >= 3");
        std::vector<Point2D> poly;
        for (int i = 0; i < n; ++i) {
          const std::string key = "point[" + std::to_string(i) + "]";
          const auto v = b->tuple(key);
          if (v.size() != 2) throw WorldError(b->locationOf(key), "block is missing " + key + " [x y]");
          poly.push_back({len(v[0]), len(v[1])});
          minx = std::min(minx, poly.back().x);
          maxx = std::max(maxx, poly.back().x);
          miny = std::min(miny, poly.back().y);
          maxy = std::max(maxy, poly.back().y);
        }
        polys.push_back(poly);
      }
      size = readSize(e, {maxx - minx, maxy - miny});
      if (!(maxx > minx) || !(maxy > miny))
        throw WorldError(blocks.empty() ? e.where : blocks.front()->where, "degenerate block polygon");
      // As for bitmaps, Stage scales the blocks' bounding box to the model size.
      const double sx = size.x / (maxx - minx), sy = size.y / (maxy - miny);
      const double cx = 0.5 * (minx + maxx), cy = 0.5 * (miny + maxy);
      for (auto& poly : polys) {
        ObstaclePolygon op;
        op.source = label;
        for (const auto& p : poly) op.points.push_back(transformPoint(frame, {(p.x - cx) * sx, (p.y - cy) * sy}));
        out_.polygons.push_back(op);
      }
    } else {
      // Stage's default body: a unit square scaled to the model size.
      size = readSize(e, {0.1, 0.1});
      rect(frame, -size.x / 2, -size.y / 2, size.x / 2, size.y / 2, label);
    }
    if (e.integer("boundary", 0) != 0) {
      // Stage frames the body's bounding box, which blocks and bitmaps fill out to `size`.
      const double t = out_.resolution, hx = size.x / 2, hy = size.y / 2;
      rect(frame, -hx, -hy, hx, -hy + t, label + " boundary");
      rect(frame, -hx, hy - t, hx, hy, label + " boundary");
      rect(frame, -hx, -hy, -hx + t, hy, label + " boundary");
      rect(frame, hx - t, -hy, hx, hy, label + " boundary");
    }
  }

  // Stage 3 `blocks N` + `block[i].points` / `block[i].point[j]` and Stage 2
  // `polygons N` + `polygon[i].points` / `polygon[i].point[j]`, in model units.
  std::vector<std::vector<Point2D>> indexedPolygons(const Entity& e) const {
    std::vector<std::vector<Point2D>> out;
    for (const std::string kind : {"block", "polygon"}) {
      const int n = e.integer(kind + "s", 0);
      if (n < 0) throw WorldError(e.locationOf(kind + "s"), kind + "s must be >= 0");
      for (int i = 0; i < n; ++i) {
        const std::string prefix = kind + "[" + std::to_string(i) + "].";
        const int m = e.integer(prefix + "points", 0);
        if (m < 3) throw WorldError(e.locationOf(prefix + "points"), prefix + "points must be >= 3");
        std::vector<Point2D> poly;
        for (int j = 0; j < m; ++j) {
          const std::string key = prefix + "point[" + std::to_string(j) + "]";
          const auto v = e.tuple(key);
          if (v.size() != 2) throw WorldError(e.locationOf(key), "missing " + key + " [x y]");
          poly.push_back({len(v[0]), len(v[1])});
        }
        out.push_back(poly);
      }
    }
    return out;
  }

  void rect(const Pose2D& frame, double x0, double y0, double x1, double y1, const std::string& label) {
    ObstaclePolygon op;
    op.source = label;
    for (const Point2D& p : {Point2D{x0, y0}, Point2D{x1, y0}, Point2D{x1, y1}, Point2D{x0, y1}})
      op.points.push_back(transformPoint(frame, p));
    out_.polygons.push_back(op);
  }

  void robot(const Entity& e) {
    out_.has_robot = true;
    RobotSpec& r = out_.robot;
    r.name = nameOf(e);
    r.where = e.where;
    r.pose_where = e.locationOf("pose");
    r.pose = readPose(e, "pose");
    if (e.has("ctrl"))  // e.g. simple.world's "wander": /cmd_vel drives our robot (doc/interfaces.md)
      warn(e.locationOf("ctrl"), "controller '" + e.string("ctrl", "") + "' (ctrl) is not run; the robot follows /cmd_vel");
    const auto vb = e.tuple("velocity_bounds");  // [xmin xmax ymin ymax zmin zmax amin amax]
    if (vb.size() == 8) {
      r.max_linear_speed = len(std::max(std::fabs(vb[0]), std::fabs(vb[1])));
      r.max_angular_speed = std::max(std::fabs(vb[6]), std::fabs(vb[7])) * angle_scale_;
    }
    const auto ab = e.tuple("acceleration_bounds");
    if (ab.size() == 8) {
      r.max_linear_accel = len(std::max(std::fabs(ab[0]), std::fabs(ab[1])));
      r.max_angular_accel = std::max(std::fabs(ab[6]), std::fabs(ab[7])) * angle_scale_;
    }
    if (e.string("localization", "gps") == "odom") {
      const auto oe = e.tuple("odom_error");
      if (oe.size() == 4) r.odom_error = {oe[0], oe[1], oe[3]};
      else if (oe.size() == 3) r.odom_error = oe;
      else if (!oe.empty()) throw WorldError(e.locationOf("odom_error"), "odom_error must be [x y z a] or [x y a]");
    }
    sensors(e, Pose2D{});
  }

  // Range sensors anywhere below the robot, posed in the robot frame.
  void sensors(const Entity& parent, const Pose2D& rel) {
    for (const Entity& c : parent.children) {
      const Pose2D pose = compose(rel, readPose(c, "pose"));
      if (c.type == "ranger") {
        if (c.has("scount")) stage3Sonars(c, pose);
        for (const Entity& s : c.children)
          if (s.type == "sensor") stage4Sensor(c, s, pose);
      } else if (c.type == "laser") {
        RangerSpec rs;
        rs.name = nameOf(c);
        rs.pose = pose;
        rs.where = c.where;
        rs.range_min = len(c.number("range_min", 0.0));
        rs.range_max = len(c.number("range_max", 8.0));
        rs.fov = c.number("fov", 180.0) * angle_scale_;
        rs.samples = c.integer("samples", 180);
        rs.noise_sigma = c.number("noise", -1.0);
        add(rs, c);
      }
      if (c.type != "sensor") sensors(c, pose);
    }
  }

  void stage4Sensor(const Entity& ranger, const Entity& s, const Pose2D& ranger_pose) {
    RangerSpec rs;
    rs.name = ranger.has("name") ? nameOf(ranger) : ranger.macro;
    rs.pose = compose(ranger_pose, readPose(s, "pose"));
    rs.where = s.where;
    const auto range = s.tuple("range");
    if (!range.empty()) {
      if (range.size() != 2) throw WorldError(s.locationOf("range"), "range must be [min max]");
      rs.range_min = len(range[0]);
      rs.range_max = len(range[1]);
    } else {
      rs.range_min = 0.0;
      rs.range_max = 5.0;  // Stage's sensor default
    }
    rs.fov = s.has("fov") ? s.number("fov", 0.0) * angle_scale_ : 0.1;  // Stage's sensor default: 0.1 rad
    rs.samples = s.integer("samples", 1);
    rs.noise_sigma = s.number("noise", -1.0);
    add(rs, s);
  }

  void stage3Sonars(const Entity& c, const Pose2D& ranger_pose) {
    const int n = c.integer("scount", 0);
    if (n <= 0) throw WorldError(c.locationOf("scount"), "scount must be positive");
    const auto view = c.tuple("sview");  // [range_min range_max fov]
    for (int i = 0; i < n; ++i) {
      RangerSpec rs;
      rs.name = nameOf(c) + "[" + std::to_string(i) + "]";
      rs.pose = compose(ranger_pose, readPose(c, "spose[" + std::to_string(i) + "]"));
      rs.where = c.locationOf("spose[" + std::to_string(i) + "]");
      rs.range_min = view.size() == 3 ? len(view[0]) : 0.0;
      rs.range_max = view.size() == 3 ? len(view[1]) : 5.0;
      rs.fov = view.size() == 3 ? view[2] * angle_scale_ : M_PI / n;
      rs.samples = 1;
      add(rs, c);
    }
  }

  void add(const RangerSpec& rs, const Entity& e) {
    if (rs.samples < 1) throw WorldError(e.locationOf("samples"), "samples must be >= 1");
    if (!(rs.range_max > rs.range_min) || rs.range_min < 0)
      throw WorldError(e.has("range") ? e.locationOf("range") : e.where, "range must satisfy 0 <= min < max");
    if (!(rs.fov > 0)) throw WorldError(e.locationOf("fov"), "fov must be positive");
    out_.robot.rangers.push_back(rs);
  }
};

}  // namespace

WorldDescription describeStageWorld(const Worldfile& wf, const StageLoadOptions& options) {
  return StageDescriber(wf, options).run();
}

WorldDescription loadStageWorld(const std::string& path, const StageLoadOptions& options) {
  return describeStageWorld(parseWorldfile(path), options);
}

}  // namespace stage_like_sim

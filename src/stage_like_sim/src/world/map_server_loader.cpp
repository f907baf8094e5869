// map_server YAML worlds (see map_server_loader.h); the classification follows
// map_server's image_loader.cpp in its default "trinary" mode.
#include "stage_like_sim/world/map_server_loader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "stage_like_sim/world/bitmap_image.h"

namespace stage_like_sim {
namespace {

SourceLocation at(const std::string& file, const YAML::Node& n) { return {file, n.Mark().line + 1}; }

double number(const std::string& file, const YAML::Node& root, const std::string& key, bool required,
              double fallback) {
  const YAML::Node n = root[key];
  if (!n) {
    if (required) throw WorldError(SourceLocation{file, 1}, "missing key '" + key + "'");
    return fallback;
  }
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw WorldError(at(file, n), "'" + key + "' must be a number");
  }
}

}  // namespace

WorldDescription loadMapServerWorld(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    throw WorldError(yaml_path, "cannot open map YAML file");
  } catch (const YAML::ParserException& e) {
    throw WorldError(SourceLocation{yaml_path, e.mark.line + 1}, "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw WorldError(SourceLocation{yaml_path, 1}, "a map_server YAML must be a mapping");
  const YAML::Node image = root["image"];
  if (!image) throw WorldError(SourceLocation{yaml_path, 1}, "missing key 'image'");
  const std::string image_name = image.as<std::string>();
  const double res = number(yaml_path, root, "resolution", true, 0);
  if (!(res > 0)) throw WorldError(at(yaml_path, root["resolution"]), "resolution must be positive");
  const YAML::Node origin = root["origin"];
  if (!origin || !origin.IsSequence() || origin.size() != 3)
    throw WorldError(origin ? at(yaml_path, origin) : SourceLocation{yaml_path, 1},
                     "'origin' must be [x, y, yaw]");
  const double negate_value = number(yaml_path, root, "negate", false, 0);
  if (negate_value != 0 && negate_value != 1)
    throw WorldError(at(yaml_path, root["negate"]), "negate must be 0 or 1");
  const int negate = static_cast<int>(negate_value);
  const double occ_th = number(yaml_path, root, "occupied_thresh", false, 0.65);
  const double free_th = number(yaml_path, root, "free_thresh", false, 0.196);
  for (const char* key : {"occupied_thresh", "free_thresh"}) {
    const double v = std::string(key) == "free_thresh" ? free_th : occ_th;
    if (!(v >= 0.0 && v <= 1.0)) throw WorldError(at(yaml_path, root[key]), std::string(key) + " must be in [0, 1]");
  }
  if (!(free_th < occ_th))
    throw WorldError(at(yaml_path, root["free_thresh"]), "free_thresh must be below occupied_thresh");
  // As a free / occupied / unknown grid, map_server's scale mode reads like trinary (the graded
  // pixels between the thresholds are unknown); raw stores values, not occupancy.
  if (root["mode"] && root["mode"].as<std::string>() != "trinary" && root["mode"].as<std::string>() != "scale")
    throw WorldError(at(yaml_path, root["mode"]), "mode must be 'trinary' or 'scale'");

  const auto slash = yaml_path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : yaml_path.substr(0, slash);
  const std::string full = image_name.size() && image_name[0] == '/' ? image_name : dir + "/" + image_name;
  BitmapImage img;
  try {
    img = loadBitmap(full);
  } catch (const WorldError& e) {
    throw WorldError(at(yaml_path, image), "image '" + full + "': " + e.problem());
  }

  WorldDescription w;
  w.source = yaml_path;
  w.resolution = res;
  PlacedBitmap pb;
  pb.width = img.width;
  pb.height = img.height;
  pb.obstacle.assign(static_cast<size_t>(img.width) * img.height, 0);
  // map_server averages the colour channels (alpha excluded) and ignores alpha.
  const int colour = img.channels == 2 || img.channels == 4 ? img.channels - 1 : img.channels;
  size_t free_cells = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      double sum = 0;
      for (int c = 0; c < colour; ++c) sum += img.channel(x, y, c);
      const double v = sum / colour;
      const double p = negate ? v / 255.0 : (255.0 - v) / 255.0;
      const bool is_free = p < free_th;
      free_cells += is_free;
      pb.obstacle[static_cast<size_t>(img.height - 1 - y) * img.width + x] = is_free ? 0 : 1;
    }
  if (free_cells == 0) throw WorldError(at(yaml_path, image), "the map has no free cell");
  pb.center = {0, 0};
  pb.scale_x = pb.scale_y = res;
  pb.frame = {origin[0].as<double>(), origin[1].as<double>(), origin[2].as<double>()};
  pb.source = full;
  w.bitmaps.push_back(std::move(pb));
  return w;
}

}  // namespace stage_like_sim

// Turns a parsed Stage worldfile into a WorldDescription, following Stage's
// model semantics: pose [x y z a] (Stage 4) or [x y a] (Stage 3), angles in
// degrees, size, origin, bitmap (scaled so the bounding box of its dark
// pixels fills `size`, as Stage's BlockGroup does), block polygons, boundary,
// children posed relative to their parent; the first position model is the
// robot; rangers (Stage 4 sensor()s, Stage 3 scount/spose/sview sonars, Stage
// 3 laser models) become RangerSpecs.
#pragma once

#include <string>

#include "stage_like_sim/world/world_description.h"
#include "stage_like_sim/world/worldfile_parser.h"

namespace stage_like_sim {

struct StageLoadOptions {
  std::string robot_name;  // empty: the first position model
};

WorldDescription loadStageWorld(const std::string& path, const StageLoadOptions& options = {});
WorldDescription describeStageWorld(const Worldfile& wf, const StageLoadOptions& options = {});

}  // namespace stage_like_sim

// The catalogue of bad worlds and maps the simulator refuses, each with the message a user gets
// (file:line: problem), and the good inputs next to them that must still load. The Python readers
// (map_formats) refuse the same inputs with the same wording where the two overlap.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "stage_like_sim/world/world_loader.h"
#include "test_helpers.h"

using namespace stage_like_sim;

namespace {

const std::string kFixtures = FIXTURE_DIR;
const std::string kRobot = "position( name \"r\" pose [ -5 0 0 0 ] )\n";
const std::string kFloor = "model( bitmap \"rooms.png\" size [20 12 1] )\n";

struct Loaded {
  bool ok = false;
  std::string error;  // from the file name on, without the temporary directory
};

Loaded load(const std::string& dir, const std::string& file, const WorldLoadOptions& o = WorldLoadOptions{}) {
  Loaded r;
  try {
    loadWorld(dir + "/" + file, o);
    r.ok = true;
  } catch (const WorldError& e) {
    const std::string m = e.what();
    r.error = m.find(dir + "/") == 0 ? m.substr(dir.size() + 1) : m;
  }
  return r;
}

std::string worldDir() {
  const std::string dir = test_helpers::tempDir();
  std::system(("cp " + kFixtures + "/rooms.png " + dir + "/").c_str());
  return dir;
}

std::string worldError(const std::string& text) {
  const std::string dir = worldDir();
  test_helpers::writeFile(dir, "bad.world", text);
  return load(dir, "bad.world").error;
}

WorldLoadOptions withStart() {
  WorldLoadOptions o;
  o.start_pose = Pose2D{1.5, 1.5, 0.0};
  o.robot_radius = 0.2;
  return o;
}

// A 6 x 6 map, free inside a one-pixel wall, and its YAML with `extra` lines.
std::string mapError(const std::string& extra, const std::string& image = "m.pgm") {
  const std::string dir = test_helpers::tempDir();
  std::vector<unsigned char> px(36, 255);
  for (int i = 0; i < 6; ++i) px[i] = px[30 + i] = px[6 * i] = px[6 * i + 5] = 0;
  test_helpers::writePgm(dir, "m.pgm", 6, 6, px);
  test_helpers::writeFile(dir, "m.yaml", "image: " + image + "\nresolution: 1.0\norigin: [0, 0, 0]\n" + extra);
  return load(dir, "m.yaml", withStart()).error;
}

}  // namespace

TEST(BadInputCatalogue, TheGoodWorldAndMapLoad) {
  EXPECT_EQ(worldError(kFloor + kRobot), "");
  EXPECT_EQ(mapError(""), "");
  EXPECT_EQ(mapError("mode: scale\n"), "");
}

TEST(BadInputCatalogue, StageWorldSyntax) {
  EXPECT_EQ(worldError("resolution 0.05\n\nmodel( bitmap \"rooms.png\" size [20 12 1]\n" + kRobot),
            "bad.world:3: missing ')' for the '(' opened here");
  EXPECT_EQ(worldError("model( bitmap \"rooms.png size [20 12 1] )\n" + kRobot),
            "bad.world:1: unterminated string constant");
  EXPECT_EQ(worldError(kFloor + "\n)\n" + kRobot), "bad.world:3: misplaced ')'");
  EXPECT_EQ(worldError("resolution 0.05\nmodel( name \"\xff\xfe\" )\n"),
            "bad.world:2: bytes that are not UTF-8 text (is this a worldfile?)");
  // Valid UTF-8 beyond ASCII inside a string is text, not an error.
  EXPECT_EQ(worldError("model( name \"B\xc3\xbcro\" bitmap \"rooms.png\" size [20 12 1] )\n" + kRobot), "");
}

TEST(BadInputCatalogue, StageWorldIncludes) {
  const std::string include = worldError("include \"missing.inc\"\n" + kFloor + kRobot);
  EXPECT_EQ(include.substr(0, 39), "bad.world:1: cannot open include file '") << include;
  EXPECT_NE(include.find("/missing.inc'"), std::string::npos) << include;
  const std::string dir = worldDir();
  test_helpers::writeFile(dir, "a.inc", "include \"b.inc\"\n");
  test_helpers::writeFile(dir, "b.inc", "include \"a.inc\"\n");
  test_helpers::writeFile(dir, "loop.world", "include \"a.inc\"\n" + kFloor + kRobot);
  const Loaded loop = load(dir, "loop.world");
  EXPECT_FALSE(loop.ok);
  EXPECT_NE(loop.error.find("b.inc:1:"), std::string::npos) << loop.error;
}

TEST(BadInputCatalogue, StageWorldBitmaps) {
  const std::string missing = worldError("model( bitmap \"missing.png\" size [20 12 1] )\n" + kRobot);
  EXPECT_EQ(missing.substr(0, 21), "bad.world:1: bitmap '") << missing;
  EXPECT_NE(missing.find("missing.png': cannot load bitmap"), std::string::npos) << missing;

  const std::string dir = worldDir();
  test_helpers::writeFile(dir, "junk.png", "this is not an image at all");
  test_helpers::writeFile(dir, "junk.world", "model( bitmap \"junk.png\" size [20 12 1] )\n" + kRobot);
  const Loaded junk = load(dir, "junk.world");
  EXPECT_NE(junk.error.find("junk.png': cannot load bitmap"), std::string::npos) << junk.error;

  // A 20000 x 20000 bitmap (its header only): refused before it is decoded.
  test_helpers::writeFile(dir, "huge.pgm", "P5\n20000 20000\n255\n");
  test_helpers::writeFile(dir, "huge.world", "model( bitmap \"huge.pgm\" size [20 12 1] )\n" + kRobot);
  const Loaded huge = load(dir, "huge.world");
  EXPECT_NE(huge.error.find("20000 x 20000 pixels is more than the 100 million this simulator reads"),
            std::string::npos)
      << huge.error;
}

TEST(BadInputCatalogue, StageWorldSizesAndRobot) {
  EXPECT_EQ(worldError("model( bitmap \"rooms.png\" size [20 0 1] )\n" + kRobot), "bad.world:1: zero or negative size");
  EXPECT_EQ(worldError("model( bitmap \"rooms.png\" size [-20 12 1] )\n" + kRobot),
            "bad.world:1: zero or negative size");
  EXPECT_NE(worldError(kFloor + "position( pose [ 0 2 0 0 ] )\n").find("is inside an obstacle"), std::string::npos);
  EXPECT_NE(worldError(kFloor + "position( pose [ 50 0 0 0 ] )\n").find("is outside the map"), std::string::npos);
  EXPECT_EQ(worldError(kFloor), "bad.world: no robot: the world has no position model");
  EXPECT_EQ(worldError("resolution -0.1\n" + kFloor + kRobot), "bad.world:1: resolution must be positive");
}

TEST(BadInputCatalogue, MapServerYamlFields) {
  EXPECT_EQ(mapError("negate: 2\n"), "m.yaml:4: negate must be 0 or 1");
  EXPECT_EQ(mapError("occupied_thresh: 1.5\n"), "m.yaml:4: occupied_thresh must be in [0, 1]");
  EXPECT_EQ(mapError("free_thresh: -0.2\n"), "m.yaml:4: free_thresh must be in [0, 1]");
  EXPECT_EQ(mapError("free_thresh: 0.7\n"), "m.yaml:4: free_thresh must be below occupied_thresh");
  EXPECT_EQ(mapError("occupied_thresh: high\n"), "m.yaml:4: 'occupied_thresh' must be a number");
  EXPECT_EQ(mapError("mode: raw\n"), "m.yaml:4: mode must be 'trinary' or 'scale'");
}

// A map of a pixel or two is odd but not malformed: the simulator loads it (the layout tools, which
// need rooms, refuse maps under 3 pixels a side in map_formats).
TEST(BadInputCatalogue, MapServerImages) {
  const std::string dir = test_helpers::tempDir();
  // 16-bit grey (PGM with maxval 65535): read by its high byte, so white is free and black a wall.
  std::string pgm16 = "P5\n6 6\n65535\n";
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 6; ++x) {
      const bool wall = x == 0 || y == 0 || x == 5 || y == 5;
      pgm16 += wall ? std::string("\x00\x00", 2) : std::string("\xff\xff", 2);
    }
  test_helpers::writeFile(dir, "deep.pgm", pgm16);
  test_helpers::writeFile(dir, "deep.yaml", "image: deep.pgm\nresolution: 1.0\norigin: [0, 0, 0]\n");
  const Loaded deep = load(dir, "deep.yaml", withStart());
  EXPECT_TRUE(deep.ok) << deep.error;
}

TEST(BadInputCatalogue, UnknownWorldNames) {
  // explore.launch world:=NAME looks for worlds/NAME/NAME.world: a wrong name lists the bundled ones.
  const std::string root = test_helpers::tempDir();
  std::system(("mkdir -p " + root + "/worlds/alpha " + root + "/worlds/beta " + root + "/worlds/notes").c_str());
  test_helpers::writeFile(root + "/worlds/alpha", "alpha.world", "");
  test_helpers::writeFile(root + "/worlds/beta", "beta.world", "");
  const Loaded unknown = load(root + "/worlds/gamma", "gamma.world");
  EXPECT_EQ(unknown.error, "gamma.world: no bundled world 'gamma'; bundled: alpha beta") << unknown.error;
  const Loaded elsewhere = load(root, "missing.world");
  EXPECT_EQ(elsewhere.error, "missing.world: no such world file");
}

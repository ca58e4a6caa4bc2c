#include "engine/world/world_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

namespace classmate::world {
namespace {

const char* kMinimal = R"(version: 1
name: box room
floor: [[0, 0], [4, 0], [4, 3], [0, 3]]
walls:
  - points: [[0, 0], [4, 0], [4, 3], [0, 3], [0, 0]]
objects:
  - {type: table, pose: [2, 1.5, 0], size: [1.0, 0.6], height: 0.5}
robot:
  start: [1, 1, 90]
)";

TEST(WorldLoader, EveryShippedWorldLoads) {
  int n = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const World w = LoadWorldFile(entry.path().string());
    EXPECT_FALSE(w.name.empty());
    EXPECT_GE(w.floor.size(), 3u);
    EXPECT_GT(w.solids.size(), 4u);
    EXPECT_TRUE(InsideFloor(w, w.robot_start.translation()));
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(WorldLoader, TableIsLegsPlusTop) {
  const World w = ParseWorld(kMinimal, "minimal.yaml");
  int legs = 0, tops = 0;
  for (const Solid& s : w.solids) {
    if (w.objects[s.object_id].cls != ObjectClass::kTable) continue;
    if (s.shape == Solid::Shape::kCylinder) {
      ++legs;
      EXPECT_DOUBLE_EQ(s.cylinder.z_min, 0.0);
    } else {
      ++tops;
      EXPECT_DOUBLE_EQ(s.box.z_max, 0.5);
      EXPECT_GT(s.box.z_min, 0.4);
    }
  }
  EXPECT_EQ(legs, 4);
  EXPECT_EQ(tops, 1);
  EXPECT_NEAR(w.robot_start.theta, M_PI / 2, 1e-12);
}

TEST(WorldLoader, BadMaterialNamesFileFieldAndLine) {
  std::string text = kMinimal;
  text.replace(text.find("  - points"), 0, "  - {points: [[0,0],[1,0]], material: chrome}\n");
  try {
    ParseWorld(text, "bad.yaml");
    FAIL() << "expected WorldFormatError";
  } catch (const WorldFormatError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.field(), "walls[0].material");
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(std::string(e.what()).find("chrome"), std::string::npos);
  }
}

TEST(WorldLoader, MissingFieldIsReported) {
  std::string text = kMinimal;
  text.erase(text.find("robot:"));
  try {
    ParseWorld(text, "nostart.yaml");
    FAIL();
  } catch (const WorldFormatError& e) {
    EXPECT_EQ(e.field(), "robot");
  }
}

TEST(WorldLoader, NonNumberIsReportedWithItsLine) {
  std::string text = kMinimal;
  text.replace(text.find("height: 0.5"), 11, "height: tall");
  try {
    ParseWorld(text, "w.yaml");
    FAIL();
  } catch (const WorldFormatError& e) {
    EXPECT_EQ(e.field(), "objects[0].height");
    EXPECT_EQ(e.line(), 7);
  }
}

TEST(WorldLoader, YamlSyntaxErrorGivesLine) {
  try {
    ParseWorld("name: x\nfloor: [[0,0], [1,0]\nrobot: {}\n", "syntax.yaml");
    FAIL();
  } catch (const WorldFormatError& e) {
    EXPECT_EQ(e.file(), "syntax.yaml");
    EXPECT_GE(e.line(), 2);
  }
}

// Every prefix of a valid file: an error naming the file and a line within
// what was read, or (only once the robot's start pose is complete) the world.
// Anything else, a crash or another exception type, fails the test.
TEST(WorldLoader, TruncatedFileIsAnErrorNotACrash) {
  const std::string text = kMinimal;
  const std::size_t complete = text.rfind(']') + 1;  // the end of `start: [1, 1, 90]`
  int errors = 0;
  for (std::size_t cut = 0; cut < text.size(); ++cut) {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    const std::string part = text.substr(0, cut);
    try {
      const World w = ParseWorld(part, "cut.yaml");
      EXPECT_GE(cut, complete) << "a truncated file loaded";
      EXPECT_EQ(w.solids.size(), ParseWorld(text, "whole.yaml").solids.size());
    } catch (const WorldFormatError& e) {
      ++errors;
      EXPECT_LT(cut, complete);
      EXPECT_EQ(e.file(), "cut.yaml");
      const int lines = static_cast<int>(std::count(part.begin(), part.end(), '\n')) + 1;
      EXPECT_GE(e.line(), 1) << e.what();
      EXPECT_LE(e.line(), lines) << e.what();
    }
  }
  EXPECT_EQ(errors, static_cast<int>(complete));
}

TEST(WorldLoader, UnreadableFileIsAnError) {
  EXPECT_THROW(LoadWorldFile("/nonexistent/world.yaml"), WorldFormatError);
}

const std::string kFloor = "[[0, 0], [4, 0], [4, 3], [0, 3]]";  // kMinimal's, on line 3

// Replaces the first `from` in kMinimal by `to` and expects an error naming
// `field` (and `line`, when given) whose message contains `says`.
void ExpectError(const std::string& from, const std::string& to, const std::string& field, int line,
                 const std::string& says) {
  std::string text = kMinimal;
  ASSERT_NE(text.find(from), std::string::npos) << from;
  text.replace(text.find(from), from.size(), to);
  SCOPED_TRACE(text);
  try {
    ParseWorld(text, "w.yaml");
    ADD_FAILURE() << "expected WorldFormatError on " << field;
  } catch (const WorldFormatError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(WorldLoader, MisspeltKeyIsReportedWithLine) {
  ExpectError("height: 0.5", "heigth: 0.5", "objects[0].heigth", 7,
              "unknown key (did you mean 'height'?)");
}

TEST(WorldLoader, UnknownKeyAnywhereIsAnErrorWithASuggestion) {
  ExpectError("name: box room", "nmae: box room", "nmae", 2, "did you mean 'name'?");
  ExpectError("walls:\n  - points", "walls:\n  - pionts", "walls[0].pionts", 5,
              "did you mean 'points'?");
  ExpectError("{type: table", "{tpye: table", "objects[0].tpye", 7, "did you mean 'type'?");
  ExpectError("  start: [1, 1, 90]", "  strat: [1, 1, 90]", "robot.strat", 9,
              "did you mean 'start'?");
  ExpectError("robot:", "posters:\n  - {pose: [2, 0.05, 90], size: [1, 1], patern: 3}\nrobot:",
              "posters[0].patern", 9, "did you mean 'pattern'?");
  ExpectError("robot:", "children:\n  - {waypoints: [[1, 2]], sped: [0.3, 1]}\nrobot:",
              "children[0].sped", 9, "did you mean 'speed'?");
  ExpectError("robot:", "places:\n  - {name: door, pose: [1, 1], colour: [1, 2, 3]}\nrobot:",
              "places[0].colour", 9, "unknown key (expected one of name, pose)");
}

TEST(WorldLoader, KeyOfAnotherObjectTypeIsRejected) {
  ExpectError("height: 0.5}", "height: 0.5, radius: 0.2}", "objects[0].radius", 7,
              "unknown key for a table");
}

TEST(WorldLoader, HugeFloorIsRejected) {
  // 10^6 m: beyond the coordinates any world may use.
  ExpectError(kFloor, "[[0, 0], [1000000, 0], [1000000, 3], [0, 3]]", "floor[1]", 3,
              "farther than 1000 m from the origin");
  // 100 m: within them, but more than the simulator and the console rasterise.
  ExpectError(kFloor, "[[0, 0], [100, 0], [100, 3], [0, 3]]", "floor", 3,
              "the floor spans 100 m x 3 m; at most 50 m x 50 m is allowed");
}

TEST(WorldLoader, FloorOfFiftyMetresLoads) {
  std::string text = kMinimal;
  text.replace(text.find(kFloor), kFloor.size(), "[[0, 0], [50, 0], [50, 50], [0, 50]]");
  EXPECT_NO_THROW(ParseWorld(text, "w.yaml"));
}

TEST(WorldLoader, ObjectFarFromTheFloorIsRejected) {
  ExpectError("pose: [2, 1.5, 0]", "pose: [80, 1.5, 0]", "objects[0]", 7,
              "the world would span 80.55 m x 3.1 m with this; at most 52 m x 52 m");
}

TEST(WorldLoader, SizesAndHeightsAreBounded) {
  ExpectError("height: 0.5}", "height: 1000}", "objects[0].height", 7,
              "1000 m is more than the 10 m allowed");
  ExpectError("size: [1.0, 0.6]", "size: [1e6, 0.6]", "objects[0].size[0]", 7,
              "is more than the 50 m allowed");
  ExpectError("size: [1.0, 0.6]", "size: [-1, 0.6]", "objects[0].size[0]", 7, "must be positive");
  ExpectError("[0, 3], [0, 0]]", "[0, 3], [0, 0]]\n    thickness: 5", "walls[0].thickness", 6,
              "more than the 2 m");
  ExpectError("[0, 3], [0, 0]]", "[0, 3], [0, 0]]\n    height: 1e9", "walls[0].height", 6,
              "more than the 10 m");
  ExpectError("{type: table, pose: [2, 1.5, 0], size: [1.0, 0.6], height: 0.5}",
              "{type: box, pose: [2, 1.5, 0], size: [1, 1, 1], z: -2}", "objects[0].z", 7,
              "-2 is outside [0, 10]");
  ExpectError("{type: table, pose: [2, 1.5, 0], size: [1.0, 0.6], height: 0.5}",
              "{type: cylinder, pose: [2, 1.5, 0], radius: 100, height: 1}", "objects[0].radius", 7,
              "more than the 25 m allowed");
  ExpectError("robot:", "posters:\n  - {pose: [2, 0.05, 90], size: [1, 500]}\nrobot:",
              "posters[0].size[1]", 9, "more than the 10 m allowed");
  ExpectError("robot:", "children:\n  - {waypoints: [[1, 2]], speed: [0.3, 300]}\nrobot:",
              "children[0].speed", 9, "max <= 5 m/s");
  ExpectError("robot:", "children:\n  - {waypoints: [[1, 2]], cross_robot_path: 2}\nrobot:",
              "children[0].cross_robot_path", 9, "2 is outside [0, 1]");
}

TEST(WorldLoader, PatternSeedMustBeAWholeNumberOfThirtyTwoBits) {
  const std::string poster =
      "posters:\n  - {pose: [2, 0.05, 90], size: [1, 1], pattern: P}\nrobot:";
  for (const char* p : {"-1", "1e20", "2.5"}) {
    SCOPED_TRACE(p);
    std::string with = poster;
    with.replace(with.find('P'), 1, p);
    ExpectError("robot:", with, "posters[0].pattern", 9, "");
  }
}

TEST(WorldLoader, ListLengthsAreBounded) {
  // A floor outline of 101 points: a 101-gon around the room's centre.
  std::ostringstream polygon;
  polygon << "[";
  for (int i = 0; i < 101; ++i) {
    const double a = 2 * M_PI * i / 101;
    polygon << (i ? ", [" : "[") << 2 + 1.4 * std::cos(a) << ", " << 1.5 + 1.4 * std::sin(a) << "]";
  }
  polygon << "]";
  ExpectError(kFloor, polygon.str(), "floor", 3, "at most 100 entries are allowed, got 101");

  std::string children = "children:\n";
  for (int i = 0; i < 51; ++i) children += "  - {waypoints: [[1, 2]]}\n";
  ExpectError("robot:", children + "robot:", "children", 9,
              "at most 50 entries are allowed, got 51");

  // 2000 wall segments in all: 20 walls of 100 segments pass, a 21st does not.
  std::string walls = "walls:\n";
  for (int w = 0; w < 21; ++w) {
    walls += "  - {points: [";
    for (int i = 0; i <= 100; ++i) {
      walls += (i ? ", [" : "[") + std::to_string(0.03 * i) + ", " +
               std::to_string(0.5 + 0.1 * (i % 2)) + "]";
    }
    walls += "]}\n";
  }
  ExpectError("walls:\n  - points: [[0, 0], [4, 0], [4, 3], [0, 3], [0, 0]]\n", walls,
              "walls[20].points", 25,
              "the walls would have 2100 segments; at most 2000 are allowed in all");
}

// Every key docs/worlds.md lists, at once: the lists of known keys and the
// documentation agree.
TEST(WorldLoader, EveryDocumentedKeyIsAccepted) {
  const char* text = R"(version: 1
name: every key
floor: [[0, 0], [6, 0], [6, 5], [0, 5]]
walls:
  - {points: [[0, 0], [6, 0]], name: w, height: 2.4, thickness: 0.12, material: dark, color: [1, 2, 3]}
objects:
  - {type: table, pose: [2, 2, 10], name: t, material: opaque, color: [1, 2, 3], class: table, size: [1, 0.5],
     height: 0.6, top_thickness: 0.04, leg_radius: 0.03, leg_color: [4, 5, 6]}
  - {type: chair, pose: [3, 2], name: c, class: chair, size: [0.3, 0.3], seat_height: 0.3, back_height: 0.7,
     leg_radius: 0.01}
  - {type: box, pose: [4, 2], class: shelf, size: [0.4, 1, 1.2], z: 0.5}
  - {type: cylinder, pose: [5, 2], class: toy, radius: 0.1, height: 0.2, z: 0}
posters:
  - {pose: [3, 0.05, 90], size: [1, 0.7], z: 0.9, pattern: 11, name: p}
places:
  - {name: dock, pose: [1, 1, 0]}
children:
  - {name: Mia, radius: 0.18, height: 1.0, speed: [0.3, 1.0], pause: [0.5, 2], behaviour: waypoints,
     waypoints: [[1, 4], [5, 4]], cross_robot_path: 0.1, color: [1, 2, 3]}
robot:
  start: [1, 1, 0]
)";
  const World w = ParseWorld(text, "every.yaml");
  EXPECT_EQ(w.children.size(), 1u);
  EXPECT_EQ(w.places.size(), 1u);
}

}  // namespace
}  // namespace classmate::world

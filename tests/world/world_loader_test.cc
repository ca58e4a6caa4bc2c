#include "engine/world/world_loader.h"

#include <gtest/gtest.h>

#include <filesystem>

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

TEST(WorldLoader, TruncatedFileIsAnErrorNotACrash) {
  const std::string text = kMinimal;
  for (std::size_t cut = 0; cut < text.size(); cut += 7) {
    try {
      ParseWorld(text.substr(0, cut), "cut.yaml");
    } catch (const WorldFormatError&) {
      // expected for most cuts
    }
  }
}

TEST(WorldLoader, UnreadableFileIsAnError) {
  EXPECT_THROW(LoadWorldFile("/nonexistent/world.yaml"), WorldFormatError);
}

}  // namespace
}  // namespace classmate::world

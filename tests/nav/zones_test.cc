#include "engine/nav/zones.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/io/map_reader.h"
#include "engine/nav/filter_masks.h"
#include "engine/nav/layered_costmap.h"
#include "engine/nav/map_sidecar.h"

namespace classmate::nav {
namespace {

std::string Temp(const std::string& name) { return std::string(CLASSMATE_BINARY_DIR) + "/" + name; }

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ZoneSet Sample() {
  ZoneSet zones;
  zones.no_go.push_back({"kitchen", {{4.0, 1.0}, {5.0, 1.0}, {5.0, 2.0}, {4.0, 2.0}}});
  zones.walls.push_back({"door", {{2.0, 0.0}, {2.0, 1.5}, {2.5, 3.0}}});
  zones.speed.push_back({"reading corner", {{0.5, 2.5}, {1.5, 2.5}, {1.0, 3.5}}, 0.25});
  return zones;
}

std::string ReadError(const std::string& name, const std::string& text) {
  const std::string path = Temp(name);
  std::ofstream(path) << text;
  try {
    ReadZones(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Zones, RoundTripThroughTheFile) {
  const std::string path = Temp("room.zones.yaml");
  WriteZones(path, Sample());
  const ZoneSet back = ReadZones(path);
  ASSERT_EQ(back.no_go.size(), 1u);
  EXPECT_EQ(back.no_go[0].name, "kitchen");
  ASSERT_EQ(back.no_go[0].polygon.size(), 4u);
  EXPECT_DOUBLE_EQ(back.no_go[0].polygon[2].x(), 5.0);
  ASSERT_EQ(back.walls.size(), 1u);
  EXPECT_EQ(back.walls[0].points.size(), 3u);
  ASSERT_EQ(back.speed.size(), 1u);
  EXPECT_DOUBLE_EQ(back.speed[0].max_speed, 0.25);
  EXPECT_EQ(SidecarPathFor("/maps/room.yaml"), "/maps/room.site.yaml");
  EXPECT_EQ(SidecarPathFor("/maps.d/room"), "/maps.d/room.site.yaml");
}

TEST(Zones, BadFilesAreClearErrorsNamingTheZone) {
  EXPECT_NE(ReadError("z1.yaml", "version: 1\nno_go:\n  - {name: a, polygon: [[0, 0], [1, 0]]}\n").find("no-go zone 'a': a polygon needs at least 3 vertices"),
            std::string::npos);
  EXPECT_NE(ReadError("z2.yaml", "version: 1\nno_go:\n  - {name: bow, polygon: [[0, 0], [1, 1], [1, 0], [0, 1]]}\n")
                .find("edges cross"),
            std::string::npos);
  EXPECT_NE(ReadError("z3.yaml", "version: 1\nspeed_limits:\n  - {name: s, polygon: [[0, 0], [1, 0], [1, 1]], max_speed: 0}\n")
                .find("speed zone 's': max_speed must be a positive"),
            std::string::npos);
  EXPECT_NE(ReadError("z4.yaml", "version: 1\nno_go:\n  - {name: a, polygn: [[0, 0], [1, 0], [1, 1]]}\n").find("unknown key 'polygn'"),
            std::string::npos);
  EXPECT_NE(ReadError("z5.yaml", "version: 2\n").find("'version: 1' expected"), std::string::npos);
  EXPECT_NE(ReadError("z6.yaml", "version: 1\nframe: odom\n").find("'map' frame"), std::string::npos);
  EXPECT_NE(ReadError("z7.yaml", "version: 1\nno_go: [[[0, 0], [1, 0], [1, 1]]]\n").find("expected a mapping"),
            std::string::npos);
  EXPECT_NE(ReadError("z8.yaml", "version: 1\nno_go:\n  - {name: a, polygon: [[0, 0], [1, 0], [1, .nan]]}\n").find("not a finite number"),
            std::string::npos);
  EXPECT_NE(ReadError("z9.yaml", "version: 1\nno_go:\n  - {name: a, polygon: [[0, 0], [1, 0], [1,").find("z9.yaml"),
            std::string::npos);
  EXPECT_NE(ReadError("z10.yaml", "version: 1\nvirtual_walls:\n  - {name: w, points: [[0, 0]]}\n").find("virtual wall 'w': needs at least 2 points"),
            std::string::npos);
}

TEST(Zones, AnInvalidSetIsNotWrittenAndTheOldFileStays) {
  const std::string path = Temp("keep.zones.yaml");
  WriteZones(path, Sample());
  const std::string before = ReadAll(path);
  ZoneSet bad = Sample();
  bad.no_go[0].polygon.resize(2);
  EXPECT_THROW(WriteZones(path, bad), std::runtime_error);
  EXPECT_EQ(ReadAll(path), before);
}

TEST(Nav2FilterMasks, EncodeZonesAsNav2DecodesThem) {
  // Every speed value survives map_server's scale-mode decoding.
  for (int v = 0; v <= 100; ++v) {
    const int pixel = ScaleModePixel(v);
    EXPECT_EQ(static_cast<int>(std::rint((255.0 - pixel) / 255.0 * 100.0)), v) << v;
  }
  OccupancyGrid map;
  map.limits = MapLimits(0.05, Eigen::Vector2d(-1.0, -0.5), 140, 90);
  map.cells.assign(map.limits.num_cells(), 0);
  LayeredCostmap costmap;
  costmap.SetStaticMap(map);
  costmap.SetZones(Sample());
  const std::string stem = Temp("room_masks");
  WriteNav2FilterMasks(stem, costmap);
  // The keepout mask reads back (our map_server reader) with the zone occupied.
  const OccupancyGrid keepout = io::ReadRosMap(stem + "_keepout.yaml");
  EXPECT_EQ(keepout.at(keepout.limits.CellOf({4.5, 1.5})), 100);
  EXPECT_EQ(keepout.at(keepout.limits.CellOf({3.0, 1.5})), 0);
  EXPECT_EQ(keepout.at(keepout.limits.CellOf({2.0, 0.7})), 100);  // the wall
  EXPECT_NEAR(keepout.limits.origin.x(), -1.0, 1e-9);
  const std::string speed_yaml = ReadAll(stem + "_speed.yaml");
  EXPECT_NE(speed_yaml.find("mode: scale"), std::string::npos);
  const std::string info = ReadAll(stem + "_filter_info.yaml");
  EXPECT_NE(info.find("type: 2"), std::string::npos);
  EXPECT_NE(info.find("multiplier: 0.01"), std::string::npos);
}

}  // namespace
}  // namespace classmate::nav

namespace classmate::nav {
namespace {

TEST(MapSidecar, PlacesZonesAndEditsRoundTripAndEditsPaintTheMap) {
  MapSidecar s;
  s.places.push_back({"craft table", Rigid2(3.0, 2.0, M_PI / 2)});
  s.places.push_back({"door", Rigid2(3.75, 6.3, -M_PI / 2)});
  s.zones.no_go.push_back({"reading corner", {{6.0, 4.0}, {8.0, 4.0}, {8.0, 5.5}, {6.0, 5.5}}});
  MapEdit erase;
  erase.paint = MapEdit::Paint::kFree;
  erase.points = {{1.0, 1.0}, {1.5, 1.0}};
  erase.radius = 0.1;
  MapEdit wall;
  wall.paint = MapEdit::Paint::kWall;
  wall.line = true;
  wall.points = {{0.5, 3.0}, {2.5, 3.0}};
  wall.radius = 0.025;
  s.edits = {erase, wall};
  const std::string path = std::string(CLASSMATE_BINARY_DIR) + "/room.site.yaml";
  WriteSidecar(path, s);
  const MapSidecar back = ReadSidecar(path);
  ASSERT_EQ(back.places.size(), 2u);
  ASSERT_NE(back.FindPlace("door"), nullptr);
  EXPECT_NEAR(back.FindPlace("door")->pose.theta, -M_PI / 2, 1e-6);
  EXPECT_EQ(back.FindPlace("sandpit"), nullptr);
  ASSERT_EQ(back.edits.size(), 2u);
  EXPECT_TRUE(back.edits[1].line);
  EXPECT_NEAR(back.edits[1].radius, 0.025, 1e-9);
  EXPECT_EQ(ReadZones(path).no_go.size(), 1u);

  OccupancyGrid map;
  map.limits = MapLimits(0.05, Eigen::Vector2d(0, 0), 80, 80);
  map.cells.assign(map.limits.num_cells(), 100);  // all wall: the eraser shows
  ApplyEdits(back.edits, &map);
  EXPECT_EQ(map.at(map.limits.CellOf({1.25, 1.0})), 0);   // erased along the stroke
  EXPECT_EQ(map.at(map.limits.CellOf({1.25, 1.3})), 100); // beyond the brush
  std::fill(map.cells.begin(), map.cells.end(), 0);
  ApplyEdits(back.edits, &map);
  EXPECT_EQ(map.at(map.limits.CellOf({1.5, 3.01})), 100);  // the straight wall
  EXPECT_EQ(map.at(map.limits.CellOf({1.5, 3.2})), 0);
}

TEST(MapSidecar, DuplicateNamesAndBadEditsAreRefused) {
  MapSidecar s;
  s.places = {{"door", Rigid2()}, {"door", Rigid2(1, 1, 0)}};
  EXPECT_NE(ValidateSidecar(s).find("two places are called 'door'"), std::string::npos);
  s.places = {{"", Rigid2()}};
  EXPECT_NE(ValidateSidecar(s).find("no name"), std::string::npos);
  s.places.clear();
  MapEdit e;
  e.radius = 0.0;
  e.points = {{0, 0}};
  s.edits = {e};
  EXPECT_NE(ValidateSidecar(s).find("radius"), std::string::npos);
  const std::string path = std::string(CLASSMATE_BINARY_DIR) + "/bad.site.yaml";
  std::ofstream(path) << "version: 1\nedits:\n  - {paint: lava, points: [[0, 0]]}\n";
  EXPECT_THROW(ReadSidecar(path), std::runtime_error);
  std::ofstream(path) << "version: 1\nplaces:\n  - {name: door, pose: [1, 2]}\n";
  try {
    ReadSidecar(path);
    FAIL();
  } catch (const std::exception& ex) {
    EXPECT_NE(std::string(ex.what()).find("pose must be [x, y, yaw_deg]"), std::string::npos);
  }
}

}  // namespace
}  // namespace classmate::nav

#include "engine/world/floor_plan.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/world/world_loader.h"

namespace classmate::world {
namespace {

const char* kRoom = R"(name: room
floor: [[0, 0], [4, 0], [4, 3], [0, 3]]
walls:
  - points: [[0, 0], [4, 0], [4, 3], [0, 3], [0, 0]]
    thickness: 0.1
objects:
  - {type: box, class: shelf, pose: [2, 1.5, 45], size: [1.0, 0.4, 1.0]}
  - {type: box, class: toy, pose: [1, 2, 0], size: [0.3, 0.3, 0.1]}
robot: {start: [1, 1]}
)";

TEST(FloorPlan, MarksWallsFurnitureAndFreeFloor) {
  const World w = ParseWorld(kRoom, "room.yaml");
  const FloorPlan plan = RasterizeFloorPlan(w, 0.05);
  auto cls_at = [&](double x, double y) {
    int c, r;
    EXPECT_TRUE(plan.CellOf({x, y}, &c, &r));
    const int id = plan.at(c, r);
    return id < 0 ? ObjectClass::kNone : w.objects[id].cls;
  };
  EXPECT_EQ(cls_at(2.0, 0.01), ObjectClass::kWall);
  EXPECT_EQ(cls_at(3.99, 1.5), ObjectClass::kWall);
  EXPECT_EQ(cls_at(2.0, 1.5), ObjectClass::kShelf);
  EXPECT_EQ(cls_at(1.0, 2.0), ObjectClass::kToy);
  EXPECT_EQ(cls_at(3.0, 2.5), ObjectClass::kNone);
  int c, r;
  ASSERT_TRUE(plan.CellOf({3.0, 2.5}, &c, &r));
  EXPECT_EQ(plan.at(c, r), FloorPlan::kFree);
}

TEST(FloorPlan, LegThinnerThanACellStillShows) {
  std::string text = kRoom;
  text.replace(text.find("robot:"), 0,
               "  - {type: cylinder, class: other, pose: [3.01, 0.99], radius: 0.01, height: 0.4}\n");
  const World w = ParseWorld(text, "room.yaml");
  const FloorPlan plan = RasterizeFloorPlan(w, 0.05);
  int c, r;
  ASSERT_TRUE(plan.CellOf({3.01, 0.99}, &c, &r));
  EXPECT_EQ(w.objects[plan.at(c, r)].cls, ObjectClass::kOther);
}

TEST(FloorPlan, HeightBandExcludesLowObstacles) {
  const World w = ParseWorld(kRoom, "room.yaml");
  const FloorPlan laser_band = RasterizeFloorPlan(w, 0.05, 0.19, 0.21);
  int c, r;
  ASSERT_TRUE(laser_band.CellOf({1.0, 2.0}, &c, &r));
  EXPECT_EQ(laser_band.at(c, r), FloorPlan::kFree);
}

TEST(FloorPlan, RasterOnAnotherFrameSeesTheWorldThroughItsPose) {
  const World w = ParseWorld(kRoom, "room.yaml");
  // A grid whose frame sits at (1, 1) in the room, turned a quarter left:
  // grid point (a, b) is room point (1 - b, 1 + a).
  const Rigid2 world_from_grid(1.0, 1.0, M_PI / 2);
  const FloorPlan plan = RasterizeFloorPlan(w, MapLimits(0.05, Eigen::Vector2d(-2.0, -4.0), 80, 100), world_from_grid,
                                            0.0, 10.0);
  auto cls_at = [&](const Eigen::Vector2d& room_point) {
    int c, r;
    EXPECT_TRUE(plan.CellOf(world_from_grid.inverse() * room_point, &c, &r)) << room_point.transpose();
    const int id = plan.at(c, r);
    return id < 0 ? ObjectClass::kNone : w.objects[id].cls;
  };
  EXPECT_EQ(cls_at({2.0, 0.01}), ObjectClass::kWall);
  EXPECT_EQ(cls_at({2.0, 1.5}), ObjectClass::kShelf);
  EXPECT_EQ(cls_at({1.0, 2.0}), ObjectClass::kToy);
  EXPECT_EQ(cls_at({3.0, 2.5}), ObjectClass::kNone);
  int c, r;
  ASSERT_TRUE(plan.CellOf(world_from_grid.inverse() * Eigen::Vector2d(3.0, 2.5), &c, &r));
  EXPECT_EQ(plan.at(c, r), FloorPlan::kFree);
  ASSERT_TRUE(plan.CellOf({-1.9, -3.9}, &c, &r));  // room point (4.9, -0.9): beyond the floor
  EXPECT_EQ(plan.at(c, r), FloorPlan::kOutside);
}

}  // namespace
}  // namespace classmate::world

#include "engine/world/floor_plan.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace classmate::world

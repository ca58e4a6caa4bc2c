// Generated rooms: valid worlds, the same for the same seed, different
// otherwise, and furnished with what the detector learns.

#include "engine/world/room_generator.h"

#include <gtest/gtest.h>

#include <map>

#include "engine/world/world_loader.h"

namespace classmate::world {
namespace {

TEST(RoomGenerator, TheSameSeedGivesTheSameRoom) {
  EXPECT_EQ(GenerateRoomYaml(42), GenerateRoomYaml(42));
  EXPECT_NE(GenerateRoomYaml(42), GenerateRoomYaml(43));
}

TEST(RoomGenerator, EveryRoomIsAFurnishedWorld) {
  std::map<ObjectClass, int> rooms_with;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    const World w = GenerateRoom(seed);
    EXPECT_TRUE(InsideFloor(w, w.robot_start.translation())) << seed;
    EXPECT_GE(w.children.size(), 2u) << seed;
    EXPECT_GT(w.lighting.ambient, 0.0);
    std::map<ObjectClass, int> count;
    for (const Object& o : w.objects) ++count[o.cls];
    for (const auto& [cls, n] : count) ++rooms_with[cls];
    EXPECT_GE(count[ObjectClass::kTable], 1) << seed;
    EXPECT_GE(count[ObjectClass::kToy], 1) << seed;
    // Nothing overlaps the robot's start.
    for (const Solid& s : w.solids) {
      if (w.objects[static_cast<std::size_t>(s.object_id)].cls == ObjectClass::kMat) continue;
      EXPECT_FALSE(FootprintBounds(s).exteriorDistance(w.robot_start.translation()) < 0.2 &&
                   w.objects[static_cast<std::size_t>(s.object_id)].cls != ObjectClass::kBook)
          << "seed " << seed << ": " << w.objects[static_cast<std::size_t>(s.object_id)].name;
    }
  }
  EXPECT_EQ(rooms_with[ObjectClass::kChair], 60);
  EXPECT_GE(rooms_with[ObjectClass::kShelf] + rooms_with[ObjectClass::kCubby], 60);
  EXPECT_GE(rooms_with[ObjectClass::kGlass], 5) << "some rooms have a window";
}

TEST(RoomGenerator, LightingIsPartOfTheWorldFile) {
  const World w = ParseWorld(R"(
name: lit
floor: [[0, 0], [4, 0], [4, 4], [0, 4]]
lighting: {direction: [0, 0, 2], ambient: 0.4, diffuse: 0.6}
robot: {start: [1, 1]}
)",
                             "lit");
  EXPECT_NEAR(w.lighting.direction.z(), 1.0, 1e-12) << "normalised";
  EXPECT_DOUBLE_EQ(w.lighting.ambient, 0.4);
  EXPECT_THROW(ParseWorld("name: x\nfloor: [[0,0],[1,0],[1,1]]\nlighting: {ambient: 5}\nrobot: "
                          "{start: [0.5, 0.2]}\n",
                          "x"),
               WorldFormatError);
  EXPECT_THROW(ParseWorld("name: x\nfloor: [[0,0],[1,0],[1,1]]\nlighting: {direction: [0, 0, "
                          "0]}\nrobot: {start: [0.5, 0.2]}\n",
                          "x"),
               WorldFormatError);
}

}  // namespace
}  // namespace classmate::world

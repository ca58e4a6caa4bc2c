#include "engine/eval/map_score.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/eval/reference_map.h"
#include "engine/world/world_loader.h"

namespace classmate::eval {
namespace {

// A 40 x 40 grid: a one-cell wall ring on rows and columns 5 and 34, free
// floor inside it, nothing (off the floor) outside.
constexpr int kSize = 40, kLow = 5, kHigh = 34;

OccupancyGrid Ring(int shift_x = 0) {
  OccupancyGrid g;
  g.limits = MapLimits(0.05, Eigen::Vector2d(-1.0, -1.0), kSize, kSize);
  g.cells.assign(g.limits.num_cells(), OccupancyGrid::kUnknown);
  for (int r = kLow; r <= kHigh; ++r) {
    for (int c = kLow + shift_x; c <= kHigh + shift_x; ++c) {
      const bool wall = r == kLow || r == kHigh || c == kLow + shift_x || c == kHigh + shift_x;
      g.cells[g.limits.Index({c, r})] = wall ? 100 : 0;
    }
  }
  return g;
}

TEST(MapScore, PerfectMapScoresOne) {
  const MapScore s = ScoreMap(Ring(), Ring());
  EXPECT_EQ(s.map_occupied, 116);  // 4 walls of 30 cells, corners shared
  EXPECT_EQ(s.reference_occupied, 116);
  EXPECT_EQ(s.reference_observable, 116);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.f1, 1.0);
  // Inside the ring, farther than a cell from it: rows and columns 7..32.
  EXPECT_EQ(s.reference_free, 26 * 26);
  EXPECT_EQ(s.false_occupied_fraction, 0.0);
}

TEST(MapScore, OneCellOffIsWithinTheTolerance) {
  const MapScore s = ScoreMap(Ring(1), Ring());
  EXPECT_DOUBLE_EQ(s.f1, 1.0);
  EXPECT_EQ(s.false_occupied, 0);
}

TEST(MapScore, TwoCellsOffLoses) {
  const MapScore s = ScoreMap(Ring(2), Ring());
  // Map walls, two cells right of the reference's: of 116, the horizontal
  // walls (2 x 28 cells) match, and 4 cells of the left wall next to the
  // reference's corners; the right wall (30) and the rest of the left (26) do not.
  EXPECT_EQ(s.map_occupied_near_reference, 60);
  EXPECT_DOUBLE_EQ(s.precision, 60.0 / 116.0);
  // The reference's left wall borders no free cell of the map: not
  // observable. The right wall (30) is, and 4 of it are found (at the
  // corners); the horizontal walls' 2 x 27 observable cells are all found.
  EXPECT_EQ(s.reference_observable, 84);
  EXPECT_EQ(s.reference_observable_found, 58);
  EXPECT_DOUBLE_EQ(s.recall, 58.0 / 84.0);
  EXPECT_LT(s.f1, 0.6);
}

TEST(MapScore, BurnedInBlobRaisesTheFalseOccupiedFractionByItsShare) {
  OccupancyGrid map = Ring();
  for (int r = 18; r < 22; ++r)
    for (int c = 18; c < 22; ++c) map.cells[map.limits.Index({c, r})] = 100;  // a child that stood still
  const MapScore s = ScoreMap(map, Ring());
  EXPECT_EQ(s.false_occupied, 16);
  EXPECT_DOUBLE_EQ(s.false_occupied_fraction, 16.0 / (26 * 26));
  EXPECT_DOUBLE_EQ(s.precision, 116.0 / 132.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
}

TEST(MapScore, WallsTheMapNeverSawDoNotCountAgainstRecall) {
  // The robot saw the left half only: everything from column 20 on is unknown.
  OccupancyGrid map = Ring();
  for (int r = 0; r < kSize; ++r)
    for (int c = 20; c < kSize; ++c) map.cells[map.limits.Index({c, r})] = OccupancyGrid::kUnknown;
  const MapScore s = ScoreMap(map, Ring());
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_LT(s.reference_observable, s.reference_occupied);
  // The unobserved half is not in the false-occupied denominator either.
  EXPECT_EQ(s.reference_free, 26 * (20 - 7));
}

TEST(MapScore, ThresholdsAreMapServers) {
  EXPECT_TRUE(IsOccupied(65));
  EXPECT_FALSE(IsOccupied(64));
  EXPECT_TRUE(IsFree(19));
  EXPECT_FALSE(IsFree(20));
  EXPECT_FALSE(IsFree(OccupancyGrid::kUnknown));
}

TEST(MapScore, MapAndReferenceMustShareTheirCells) {
  OccupancyGrid other = Ring();
  other.limits.origin.x() += 0.05;
  EXPECT_THROW(ScoreMap(Ring(), other), std::invalid_argument);
}

const char* kRoom = R"(name: room
floor: [[0, 0], [4, 0], [4, 3], [0, 3]]
walls:
  - points: [[0, 0], [4, 0], [4, 3], [0, 3], [0, 0]]
    thickness: 0.1
objects:
  - {type: box, class: shelf, pose: [2, 1.5, 45], size: [1.0, 0.4, 1.0]}
  - {type: box, class: toy, pose: [1, 2, 0], size: [0.3, 0.3, 0.1]}
children:
  - {name: Mia, radius: 0.2, height: 1.0, waypoints: [[3.0, 2.5]]}
robot: {start: [1, 1, 90]}
)";

TEST(ReferenceMap, HoldsTheStaticSolidsThatCutTheLaserPlane) {
  const world::World w = world::ParseWorld(kRoom, "room.yaml");
  const MapLimits limits(0.05, Eigen::Vector2d(-0.5, -0.5), 100, 80);
  const OccupancyGrid ref = ReferenceMap(w, limits, Rigid2(), 0.2);
  auto at = [&](double x, double y) { return ref.at(limits.CellOf({x, y})); };
  EXPECT_EQ(at(2.0, 0.0), 100);   // wall
  EXPECT_EQ(at(2.0, 1.5), 100);   // shelf
  EXPECT_EQ(at(1.0, 2.0), 0);     // the toy is below the laser
  EXPECT_EQ(at(3.0, 2.5), 0);     // the child is not part of the room
  EXPECT_EQ(at(4.3, 1.0), -1);    // off the floor
  EXPECT_EQ(ReferenceMap(w, limits, Rigid2(), 0.05).at(limits.CellOf({1.0, 2.0})), 100);  // a laser at 5 cm sees the toy
}

TEST(ReferenceMap, FollowsAMapFrameAnchoredAtTheRobotsStart) {
  const world::World w = world::ParseWorld(kRoom, "room.yaml");
  // The start (1, 1) facing +y: the shelf at (2, 1.5) is 0.5 m ahead and 1 m to the right.
  const MapLimits limits(0.05, Eigen::Vector2d(-4.0, -4.0), 160, 160);
  const OccupancyGrid ref = ReferenceMap(w, limits, w.robot_start, 0.2);
  EXPECT_EQ(ref.at(limits.CellOf({0.5, -1.0})), 100);
  EXPECT_EQ(ref.at(limits.CellOf({0.0, 0.0})), 0);  // where the robot stands
}

}  // namespace
}  // namespace classmate::eval

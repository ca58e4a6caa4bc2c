#include "engine/nav/segment_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/nav/astar_planner.h"
#include "tests/nav/nav_test_util.h"

namespace classmate::nav {
namespace {

using testing::DijkstraLength;
using testing::ExpectConnected;
using testing::FreeMap;

// Reference, by separating axes in doubled integer coordinates (exact): the
// segment between two cell centres touches the closed square of `cell`.
bool Touches(const Eigen::Array2i& a, const Eigen::Array2i& b, const Eigen::Array2i& cell) {
  const long ax = 2 * a.x() + 1, ay = 2 * a.y() + 1, bx = 2 * b.x() + 1, by = 2 * b.y() + 1;
  const long x0 = 2 * cell.x(), x1 = x0 + 2, y0 = 2 * cell.y(), y1 = y0 + 2;
  if (std::max(ax, bx) < x0 || std::min(ax, bx) > x1 || std::max(ay, by) < y0 || std::min(ay, by) > y1) return false;
  int positive = 0, negative = 0;
  for (const auto& [cx, cy] : {std::pair<long, long>{x0, y0}, {x1, y0}, {x0, y1}, {x1, y1}}) {
    const long side = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    positive += side > 0;
    negative += side < 0;
  }
  return positive < 4 && negative < 4;
}

TEST(SegmentCheck, AFreeStraightSegmentCostsItsLength) {
  const Costmap map = FreeMap(20, 20);
  const SegmentCheck s = CheckSegment(map, {1, 2}, {13, 7}, {});
  EXPECT_EQ(s.blocked, 0);
  EXPECT_DOUBLE_EQ(s.length, 13.0);
  EXPECT_DOUBLE_EQ(s.cost, 13.0);
  EXPECT_EQ(CheckSegment(map, {4, 4}, {4, 4}, {}).length, 0.0);
}

TEST(SegmentCheck, APassThroughACornerNeedsAllFourCellsFree) {
  Costmap map = FreeMap(3, 3);
  map.set({1, 0}, kLethalObstacle);
  // The diagonal step the A* refuses (it would cut the corner of (1, 0)).
  EXPECT_EQ(CheckSegment(map, {0, 0}, {1, 1}, {}).blocked, 1);
  EXPECT_EQ(CheckSegment(map, {0, 0}, {2, 2}, {}).blocked, 1);
  EXPECT_EQ(CheckSegment(map, {0, 1}, {2, 2}, {}).blocked, 0);  // passes above (1, 0)
  EXPECT_EQ(CheckSegment(map, {0, 0}, {2, 0}, {}).blocked, 1);  // straight through it
}

// Exactly the reference on random grids: the segment is blocked by the
// impassable cells it touches (start cell excepted), no more, no fewer.
TEST(SegmentCheck, CountsExactlyTheBlockedCellsTheSegmentTouches) {
  std::mt19937 rng(11);
  std::bernoulli_distribution blocked(0.2);
  std::uniform_int_distribution<int> coordinate(0, 23);
  int free_segments = 0, with_corners = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Costmap map = FreeMap(24, 24);
    for (auto& c : map.cost) c = blocked(rng) ? kLethalObstacle : kFreeSpace;
    const Eigen::Array2i a(coordinate(rng), coordinate(rng)), b(coordinate(rng), coordinate(rng));
    int expected = 0;
    for (int y = 0; y < 24; ++y) {
      for (int x = 0; x < 24; ++x) {
        const Eigen::Array2i c(x, y);
        if (!(c == a).all() && Touches(a, b, c) && map.at(c) != kFreeSpace) ++expected;
      }
    }
    const SegmentCheck s = CheckSegment(map, a, b, {});
    EXPECT_EQ(s.blocked, expected) << a.transpose() << " -> " << b.transpose();
    free_segments += expected == 0;
    const Eigen::Array2i d = (b - a).abs();
    with_corners += d.x() > 0 && d.y() > 0 && (d.x() % d.y() == 0 || d.y() % d.x() == 0);
  }
  EXPECT_GT(free_segments, 20);  // both outcomes, and corner passes, are exercised
  EXPECT_GT(with_corners, 20);
}

// A single step is allowed exactly when the A* may take it.
TEST(SegmentCheck, OneStepFollowsTheAStarMoveRule) {
  std::mt19937 rng(5);
  std::bernoulli_distribution blocked(0.35);
  for (int trial = 0; trial < 200; ++trial) {
    Costmap map = FreeMap(3, 3);
    for (auto& c : map.cost) c = blocked(rng) ? kLethalObstacle : kFreeSpace;
    map.set({1, 1}, kFreeSpace);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        if (dx == 0 && dy == 0) continue;
        const Eigen::Array2i to(1 + dx, 1 + dy);
        const bool astar = AStarPlanner().Plan(map, {1, 1}, to).found() &&
                           std::abs(AStarPlanner().Plan(map, {1, 1}, to).length - std::hypot(dx, dy)) < 1e-9;
        EXPECT_EQ(CheckSegment(map, {1, 1}, to, {}).blocked == 0, astar) << dx << "," << dy;
      }
    }
  }
}

TEST(SegmentCheck, CostIsWeightedByThePartOfTheSegmentInEachCell) {
  Costmap map = FreeMap(12, 3);
  map.set({4, 1}, 126);
  map.set({5, 1}, 126);
  PlannerOptions options;
  options.cost_weight = 1.0;  // weight 1 + 126 / 252 = 1.5 on the band
  const SegmentCheck s = CheckSegment(map, {0, 1}, {10, 1}, options);
  EXPECT_EQ(s.blocked, 0);
  EXPECT_DOUBLE_EQ(s.length, 10.0);
  EXPECT_NEAR(s.cost, 10.0 + 0.5 * 2.0, 1e-12);
  EXPECT_NEAR(CheckSegment(map, {0, 1}, {10, 1}, {}).cost, 10.0, 1e-12);  // cost_weight 0
}

TEST(SegmentCheck, GridMovesOfAFreeSegmentAreItsOctileStaircase) {
  const Costmap map = FreeMap(40, 40);
  for (const auto& [a, b] : {std::pair<Eigen::Array2i, Eigen::Array2i>{{1, 1}, {30, 7}}, {{3, 30}, {9, 2}},
                             {{35, 35}, {2, 20}}, {{5, 5}, {25, 25}}, {{0, 9}, {39, 9}}}) {
    const std::vector<Eigen::Array2i> moves = GridMovesAlong(map, {a, b}, {});
    ExpectConnected(moves, map);
    EXPECT_EQ(moves.front().matrix(), a.matrix());
    EXPECT_EQ(moves.back().matrix(), b.matrix());
    EXPECT_NEAR(PathLength(moves), OctileDistance(a, b), 1e-9) << a.transpose() << " -> " << b.transpose();
  }
}

TEST(SegmentCheck, GridMovesKeepTheCornerWhereADiagonalWouldCutOne) {
  Costmap map = FreeMap(4, 3);
  // (0,0) -> (2,1) crosses (0,0) (1,0) (1,1) (2,1); either turn merged into
  // a diagonal would cut the corner of (0,1) or of (2,0).
  map.set({0, 1}, kLethalObstacle);
  map.set({2, 0}, kLethalObstacle);
  ASSERT_EQ(CheckSegment(map, {0, 0}, {2, 1}, {}).blocked, 0);
  const std::vector<Eigen::Array2i> moves = GridMovesAlong(map, {{0, 0}, {2, 1}}, {});
  ExpectConnected(moves, map);
  EXPECT_EQ(moves.size(), 4u);
  EXPECT_DOUBLE_EQ(PathLength(moves), 3.0);
  EXPECT_DOUBLE_EQ(DijkstraLength(map, {0, 0}, {2, 1}), 3.0);
}

// On random maps, free polylines become valid grid paths no shorter than
// the 8-connected optimum.
TEST(SegmentCheck, GridMovesOfAFreePolylineAreAValidGridPath) {
  std::mt19937 rng(3);
  std::bernoulli_distribution blocked(0.06);
  std::uniform_int_distribution<int> coordinate(0, 29);
  int checked = 0;
  for (int trial = 0; trial < 4000 && checked < 60; ++trial) {
    Costmap map = FreeMap(30, 30);
    for (auto& c : map.cost) c = blocked(rng) ? kLethalObstacle : kFreeSpace;
    std::vector<Eigen::Array2i> polyline;
    for (int k = 0; k < 3; ++k) polyline.emplace_back(coordinate(rng), coordinate(rng));
    if (!PolylineIsFree(map, polyline, {})) continue;
    const std::vector<Eigen::Array2i> moves = GridMovesAlong(map, polyline, {});
    ExpectConnected(moves, map);
    EXPECT_GE(PathLength(moves), DijkstraLength(map, polyline.front(), polyline.back()) - 1e-9);
    ++checked;
  }
  EXPECT_EQ(checked, 60);
}

}  // namespace
}  // namespace classmate::nav

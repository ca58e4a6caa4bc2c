#include "engine/slam/submap_trimmer.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace classmate::slam {
namespace {

// A 4 m x 4 m room at 5 cm, free inside, walls around: what every submap
// of a robot driving round one room holds.
ProbabilityGrid Room(float free = 0.2f) {
  ProbabilityGrid g(0.05);
  g.GrowToInclude({0.0, 0.0}, {4.0, 4.0});
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const Eigen::Vector2d c = g.CenterOf({x, y});
      if (c.x() < 0 || c.y() < 0 || c.x() > 4 || c.y() > 4) continue;
      const bool wall = c.x() < 0.1 || c.y() < 0.1 || c.x() > 3.9 || c.y() > 3.9;
      g.SetProbability({x, y}, wall ? 0.9f : free);
    }
  }
  return g;
}

TEST(SubmapTrimmer, KeepsTheNewestFewOfManyAlikeSubmaps) {
  const ProbabilityGrid room = Room();
  std::vector<TrimCandidate> submaps;
  for (int id = 0; id < 6; ++id) submaps.push_back({id, Rigid2(), &room});
  std::vector<int> redundant = RedundantSubmaps(submaps, 3, 1.0, 0.2);
  std::sort(redundant.begin(), redundant.end());
  EXPECT_EQ(redundant, (std::vector<int>{0, 1, 2})) << "the three newest cover the room";
}

TEST(SubmapTrimmer, KeepsASubmapThatAloneShowsAPlace) {
  const ProbabilityGrid room = Room();
  std::vector<TrimCandidate> submaps;
  submaps.push_back({0, Rigid2(10.0, 0.0, 0.0), &room});  // the next room, seen once
  for (int id = 1; id < 5; ++id) submaps.push_back({id, Rigid2(), &room});
  const std::vector<int> redundant = RedundantSubmaps(submaps, 3, 1.0, 0.2);
  EXPECT_EQ(std::count(redundant.begin(), redundant.end(), 0), 0);
  EXPECT_EQ(redundant, (std::vector<int>{1}));
}

TEST(SubmapTrimmer, StrayReturnsSeenOnceDoNotKeepASubmap) {
  // The oldest submap also holds a long ray outside the room, seen once
  // (cells at 0.49): no information worth keeping it for.
  ProbabilityGrid stray = Room();
  for (double x = 4.2; x < 12.0; x += 0.05) stray.SetProbability(stray.CellOf({x, 2.0}), 0.49f);
  const ProbabilityGrid room = Room();
  std::vector<TrimCandidate> submaps = {{0, Rigid2(), &stray}};
  for (int id = 1; id < 4; ++id) submaps.push_back({id, Rigid2(), &room});
  EXPECT_EQ(RedundantSubmaps(submaps, 3, 0.5, 0.2), (std::vector<int>{0}));
}

TEST(SubmapTrimmer, ARemovedSubmapDoesNotShadowOlderOnes) {
  // Only kept submaps cover: with one kept newer submap, an older one is
  // still fresh enough when fresh_count is two.
  const ProbabilityGrid room = Room();
  std::vector<TrimCandidate> submaps;
  for (int id = 0; id < 3; ++id) submaps.push_back({id, Rigid2(), &room});
  EXPECT_EQ(RedundantSubmaps(submaps, 2, 1.0, 0.2), (std::vector<int>{0}));
  EXPECT_TRUE(RedundantSubmaps(submaps, 3, 1.0, 0.2).empty());
  EXPECT_TRUE(RedundantSubmaps(submaps, 0, 1.0, 0.2).empty()) << "0: never trim";
}

}  // namespace
}  // namespace classmate::slam

// Recognition joined with the laser's tracks: a small standing cluster the
// camera calls a chair is no longer treated as a child, one it calls a child
// is, and a child only the camera sees is still given room.
#include "engine/nav/recognised_obstacles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/nav/dwa_controller.h"
#include "engine/nav/navigator.h"

namespace classmate::nav {
namespace {

TrackedObstacle Track(int id, const Eigen::Vector2d& at, double radius, bool dynamic = false) {
  TrackedObstacle o;
  o.id = id;
  o.position = at;
  o.radius = radius;
  o.dynamic = dynamic;
  return o;
}

RecognisedObstacle Recognised(const Eigen::Vector2d& at, bool person, double stamp,
                              const Eigen::Vector2d& velocity = Eigen::Vector2d::Zero()) {
  RecognisedObstacle r;
  r.position = at;
  r.velocity = velocity;
  r.radius = 0.2;
  r.person = person;
  r.stamp = stamp;
  return r;
}

TEST(PersonLike, RecognitionDecidesUnlessTheObstacleMoves) {
  TrackedObstacle leg = Track(1, {1, 0}, 0.1);
  EXPECT_TRUE(PersonLike(leg)) << "unrecognised and small: it may be a child";
  leg.recognition = Recognition::kObject;
  EXPECT_FALSE(PersonLike(leg));
  leg.dynamic = true;
  EXPECT_TRUE(PersonLike(leg)) << "a chair that moves is being pushed";
  TrackedObstacle big = Track(2, {2, 0}, 0.6);
  EXPECT_FALSE(PersonLike(big));
  big.recognition = Recognition::kPerson;
  EXPECT_TRUE(PersonLike(big)) << "a child beside a table makes one wide cluster";
}

TEST(MergeRecognition, LabelsTracksAndAddsThePeopleOnlyTheCameraSees) {
  const std::vector<TrackedObstacle> laser = {Track(1, {1.0, 0.0}, 0.1), Track(2, {3.0, 0.0}, 0.15),
                                              Track(3, {6.0, 0.0}, 0.1)};
  const std::vector<RecognisedObstacle> seen = {
      Recognised({1.1, 0.05}, false, 10.0),           // a chair on track 1
      Recognised({3.2, 0.1}, true, 10.0),             // a child on track 2
      Recognised({0.0, 2.0}, true, 9.9, {0.5, 0.0}),  // a child the laser misses
      Recognised({0.0, -2.0}, false, 10.0)};          // a table nobody tracks
  const std::vector<TrackedObstacle> out = MergeRecognition(laser, seen, 10.1);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].recognition, Recognition::kObject);
  EXPECT_EQ(out[1].recognition, Recognition::kPerson);
  EXPECT_EQ(out[2].recognition, Recognition::kUnknown) << "nothing recognised near track 3";
  const TrackedObstacle& added = out[3];
  EXPECT_EQ(added.recognition, Recognition::kPerson);
  EXPECT_LE(added.id, kRecognisedIdBase);
  EXPECT_NEAR(added.position.x(), 0.1, 1e-9) << "carried to now at its velocity";
  EXPECT_TRUE(added.dynamic);
  EXPECT_TRUE(PersonLike(added));
}

TEST(MergeRecognition, StaleRecognitionIsNotUsed) {
  const std::vector<TrackedObstacle> laser = {Track(1, {1.0, 0.0}, 0.1)};
  const std::vector<TrackedObstacle> out = MergeRecognition(
      laser, {Recognised({1.0, 0.0}, false, 9.0), Recognised({0, 3}, true, 9.0)}, 10.0);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].recognition, Recognition::kUnknown);
}

// The navigator's obstacle list follows the laser and takes recognition's word.
TEST(Navigator, TakesRecognitionsWordOnWhatItsLaserTracks) {
  OccupancyGrid map;
  map.limits = MapLimits(0.05, Eigen::Vector2d(-1, -3), 100, 120);
  map.cells.assign(map.limits.num_cells(), 0);
  Navigator navigator;
  navigator.SetMap(map);
  // A chair leg (10 cm) 1.5 m ahead, seen for a second.
  const Eigen::Vector2d leg(1.5, 0.0);
  auto scan = [&](double stamp) {
    LaserScan s;
    s.stamp = stamp;
    s.angle_min = -M_PI / 2;
    s.angle_increment = M_PI / 360;
    s.angle_max = M_PI / 2;
    s.range_min = 0.05;
    s.range_max = 10;
    for (int i = 0; i <= 360; ++i) {
      const double a = s.angle_min + i * s.angle_increment;
      const Eigen::Vector2d d(std::cos(a), std::sin(a));
      const double b = d.dot(leg), c = leg.squaredNorm() - 0.1 * 0.1, disc = b * b - c;
      s.ranges.push_back(disc >= 0 ? static_cast<float>(b - std::sqrt(disc))
                                   : std::numeric_limits<float>::infinity());
    }
    return s;
  };
  for (int k = 0; k < 10; ++k) navigator.AddScan(0.1 * k, Rigid2(), scan(0.1 * k));
  ASSERT_EQ(navigator.obstacles().size(), 1u);
  EXPECT_TRUE(PersonLike(navigator.obstacles()[0]));
  navigator.SetRecognised({Recognised(leg, false, 0.9)});
  ASSERT_EQ(navigator.obstacles().size(), 1u);
  EXPECT_FALSE(PersonLike(navigator.obstacles()[0])) << "the camera says chair";
  navigator.AddScan(1.0, Rigid2(), scan(1.0));
  EXPECT_FALSE(PersonLike(navigator.obstacles()[0])) << "kept while the recognition is fresh";
  for (int k = 11; k < 20; ++k) navigator.AddScan(0.1 * k, Rigid2(), scan(0.1 * k));
  EXPECT_TRUE(PersonLike(navigator.obstacles()[0])) << "stale: judged by its size again";
}

}  // namespace
}  // namespace classmate::nav

// The tracker: identities kept, velocities estimated, the class voted over
// the track's life, tracks dropped when unseen.

#include "engine/perception/tracker.h"

#include <gtest/gtest.h>

namespace classmate::perception {
namespace {

Obstacle At(const Eigen::Vector2d& c, int cls = -1, float score = 0.0f) {
  Obstacle o;
  o.min << c - Eigen::Vector2d(0.15, 0.15), 0.0;
  o.max << c + Eigen::Vector2d(0.15, 0.15), 1.0;
  o.cls = cls;
  o.confidence = score;
  return o;
}

TEST(Tracker, KeepsIdentitiesOfTwoWalkersAndTheirVelocities) {
  Tracker tracker;
  const Eigen::Vector2d v1(0.8, 0.0), v2(-0.5, 0.5);
  std::vector<Obstacle> out;
  for (int k = 0; k <= 50; ++k) {  // 10 s at 5 Hz
    const double t = 0.2 * k;
    out =
        tracker.Update(t, {At(Eigen::Vector2d(0, 0) + t * v1), At(Eigen::Vector2d(6, 0) + t * v2)});
    if (k == 2) {
      ASSERT_EQ(out.size(), 2u) << "confirmed after two hits";
    }
  }
  ASSERT_EQ(out.size(), 2u);
  std::sort(out.begin(), out.end(),
            [](const Obstacle& a, const Obstacle& b) { return a.track_id < b.track_id; });
  EXPECT_EQ(out[0].track_id, 0);
  EXPECT_EQ(out[1].track_id, 1);
  EXPECT_LT((out[0].velocity - v1).norm(), 0.05);
  EXPECT_LT((out[1].velocity - v2).norm(), 0.05);
}

TEST(Tracker, ToleratesAMissedFrameAndDropsTracksUnseenTooLong) {
  Tracker tracker;
  std::vector<Obstacle> out;
  for (int k = 0; k < 10; ++k) out = tracker.Update(0.2 * k, {At({0.1 * k, 0.0})});
  out = tracker.Update(2.0, {});  // missed once
  out = tracker.Update(2.2, {At({1.1, 0.0})});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].track_id, 0) << "the same walker after a miss";
  for (int k = 0; k < 6; ++k) out = tracker.Update(2.4 + 0.2 * k, {});
  EXPECT_TRUE(tracker.tracks().empty()) << "gone after max_unseen";
}

TEST(Tracker, TheClassIsVotedOverTheTracksLife) {
  Tracker tracker;
  std::vector<Obstacle> out;
  for (int k = 0; k < 8; ++k) out = tracker.Update(0.2 * k, {At({2.0, 1.0}, 0, 0.8f)});
  out = tracker.Update(1.6, {At({2.0, 1.0}, 1, 0.5f)});  // one frame says "chair"
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].cls, 0);
  out = tracker.Update(1.8, {At({2.0, 1.0})});  // unrecognised this frame
  EXPECT_EQ(out[0].cls, 0) << "the track remembers what it is";
  EXPECT_LT(out[0].velocity.norm(), 0.05) << "furniture stands still";
}

TEST(Tracker, ANewObjectFarAwayIsANewTrack) {
  Tracker tracker;
  std::vector<Obstacle> out;
  for (int k = 0; k < 3; ++k) out = tracker.Update(0.2 * k, {At({0.0, 0.0})});
  for (int k = 3; k < 6; ++k) out = tracker.Update(0.2 * k, {At({0.0, 0.0}), At({1.5, 0.0})});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NE(out[0].track_id, out[1].track_id);
}

}  // namespace
}  // namespace classmate::perception

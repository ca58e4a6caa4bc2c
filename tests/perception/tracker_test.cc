// The tracker: identities kept, velocities estimated, the class voted over
// the track's life, tracks dropped when unseen, a body seen in pieces kept
// as one track.

#include "engine/perception/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace classmate::perception {
namespace {

Obstacle At(const Eigen::Vector2d& c, int cls = -1, float score = 0.0f, double half = 0.15) {
  Obstacle o;
  o.min << c - Eigen::Vector2d(half, half), 0.0;
  o.max << c + Eigen::Vector2d(half, half), 1.0;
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

// A child hidden behind another for two seconds comes back where it could
// have walked to: the same identity. Something that appears far from
// where any track was lost is new.
TEST(Tracker, AChildHiddenForAWhileIsTakenBackWhereItCouldHaveWalked) {
  Tracker tracker;
  std::vector<Obstacle> out;
  for (int k = 0; k < 10; ++k) out = tracker.Update(0.2 * k, {At({1.0 + 0.1 * k, 2.0})});
  ASSERT_EQ(out.size(), 1u);
  const int id = out[0].track_id;
  for (int k = 10; k < 20; ++k) out = tracker.Update(0.2 * k, {});  // hidden 2 s
  EXPECT_TRUE(out.empty()) << "not reported while lost";
  out = tracker.Update(4.0, {At({2.6, 2.1}), At({5.0, 4.0})});
  out = tracker.Update(4.2, {At({2.65, 2.1}), At({5.0, 4.0})});
  ASSERT_EQ(out.size(), 2u);
  std::sort(out.begin(), out.end(),
            [](const Obstacle& a, const Obstacle& b) { return a.centre2d().x() < b.centre2d().x(); });
  EXPECT_EQ(out[0].track_id, id) << "0.7 m from where it was last seen, 2.2 s later";
  EXPECT_NE(out[1].track_id, id);
  Tracker later;
  for (int k = 0; k < 10; ++k) out = later.Update(0.2 * k, {At({1.0, 2.0})});
  ASSERT_EQ(out.size(), 1u);
  const int still = out[0].track_id;
  for (int k = 10; k < 30; ++k) out = later.Update(0.2 * k, {});  // 4 s: longer than kept
  for (int k = 30; k < 33; ++k) out = later.Update(0.2 * k, {At({1.0, 2.0})});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NE(out[0].track_id, still) << "forgotten after reacquire_seconds";
}

// A child half hidden by a post is two laser pieces, 0.2 m apart, that come
// and go: one track all along, which keeps its identity when the piece it
// started on is gone.
TEST(Tracker, APieceOfTheSameBodyIsPartOfItsTrackNotANewOne) {
  const auto pieces = [](double t, bool left, bool right) {
    const Eigen::Vector2d c = Eigen::Vector2d(1.0, 2.0) + t * Eigen::Vector2d(0.6, 0.0);
    std::vector<Obstacle> d;
    if (left) d.push_back(At(c - Eigen::Vector2d(0.1, 0.0), -1, 0.0f, 0.04));
    if (right) d.push_back(At(c + Eigen::Vector2d(0.1, 0.0), -1, 0.0f, 0.04));
    return d;
  };
  for (const bool absorb : {true, false}) {
    TrackerConfig config;
    if (!absorb) config.absorb_radius = 0.0;
    Tracker tracker(config);
    std::set<int> ids;
    std::vector<Obstacle> out;
    for (int k = 0; k < 30; ++k) {
      const double t = 0.2 * k;
      // The left piece alone, then both, then the right piece alone.
      out = tracker.Update(t, pieces(t, k < 20, k >= 5));
      for (const Obstacle& o : out) ids.insert(o.track_id);
    }
    if (absorb) {
      EXPECT_EQ(ids.size(), 1u) << "one body, one identity";
      ASSERT_EQ(out.size(), 1u);
      EXPECT_LT((out[0].velocity - Eigen::Vector2d(0.6, 0.0)).norm(), 0.1);
      EXPECT_GT(out[0].size().x(), 0.05) << "the track's box is its last piece";
    } else {
      EXPECT_GT(ids.size(), 1u) << "without absorbing, the second piece is a track of its own";
    }
  }
}

// A second child who joins the first side by side is a second body:
// together they are wider than one, so the first child's track does not
// absorb the newcomer.
TEST(Tracker, ASecondBodyBesideATrackIsANewTrack) {
  Tracker tracker;
  std::vector<Obstacle> out;
  for (int k = 0; k < 10; ++k) {
    const double t = 0.2 * k;
    std::vector<Obstacle> d = {At({1.0 + 0.5 * t, 2.0})};
    if (k >= 5) d.push_back(At({1.0 + 0.5 * t, 2.45}));
    out = tracker.Update(t, d);
  }
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NE(out[0].track_id, out[1].track_id);
}

}  // namespace
}  // namespace classmate::perception

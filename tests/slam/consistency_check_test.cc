#include "engine/slam/consistency_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace classmate::slam {
namespace {

constexpr double kDegree = M_PI / 180.0;

// A square of 4 x 50 steps of 0.5 m: the truth, and a chain of stiff
// "local SLAM" constraints between consecutive poses whose heading drifts by
// `drift_deg` per step, with the vertices placed by that drifting chain.
struct Square {
  std::vector<Rigid2> truth;
  PoseGraph graph;
};

void BuildSquare(Square* sq, double drift_deg) {
  Rigid2 p;
  for (int i = 0; i < 200; ++i) {
    sq->truth.push_back(p);
    p = p * Rigid2(0.5, 0.0, (i % 50 == 49) ? M_PI / 2 : 0.0);
  }
  std::vector<Rigid2> steps;
  Rigid2 estimate;
  for (int i = 0; i < 200; ++i) {
    sq->graph.AddVertex(estimate);
    if (i + 1 == 200) break;
    Rigid2 step = Between(sq->truth[static_cast<std::size_t>(i)], sq->truth[static_cast<std::size_t>(i + 1)]);
    step.theta += drift_deg * kDegree;
    estimate = estimate * step;
    steps.push_back(step);
  }
  for (int i = 0; i + 1 < 200; ++i) {
    sq->graph.AddConstraint({i, i + 1, steps[static_cast<std::size_t>(i)], 0.02, 0.005, 0.0, "local"});
  }
}

PoseConstraint TrueClosure(const Square& sq, int from, int to) {
  return {from, to, Between(sq.truth[static_cast<std::size_t>(from)], sq.truth[static_cast<std::size_t>(to)]), 0.02,
          0.005, 2.0, "global"};
}

// "Poses to[k] are where from_anchor is, turned round": two matches that
// agree with each other, as an aliased corridor gives. Each constraint is
// from poses from[k] (of the first place) to to[k].
std::vector<PoseConstraint> TurnedRound(const std::vector<Rigid2>& truth, int from_anchor, int to_anchor,
                                        const std::vector<std::pair<int, int>>& pairs) {
  const Rigid2 flip(0.0, 0.0, M_PI);
  std::vector<PoseConstraint> out;
  for (const auto& [from, to] : pairs) {
    const Rigid2 aliased = truth[static_cast<std::size_t>(from_anchor)] * flip *
                           Between(truth[static_cast<std::size_t>(to_anchor)], truth[static_cast<std::size_t>(to)]);
    out.push_back({from, to, Between(truth[static_cast<std::size_t>(from)], aliased), 0.02, 0.005, 2.0, "global"});
  }
  return out;
}

double MaxError(const Square& sq) {
  double e = 0.0;
  for (int i = 0; i < 200; ++i) {
    e = std::max(e, (sq.graph.pose(i).translation() - sq.truth[static_cast<std::size_t>(i)].translation()).norm());
  }
  return e;
}

TEST(ConsistencyCheck, AcceptsATrueClosureThatCorrectsLongDrift) {
  Square sq;
  BuildSquare(&sq, 0.1);  // 20 degrees and metres off after the lap
  const double before = MaxError(sq);
  const int constraints = sq.graph.num_constraints();
  const ConsistencyResult r =
      AddIfConsistent(&sq.graph, {TrueClosure(sq, 0, 199), TrueClosure(sq, 2, 196)}, ConsistencyCheck());
  EXPECT_TRUE(r.accepted) << "broken " << r.broken << ", worst new " << r.worst_new;
  EXPECT_EQ(r.ids.size(), 2u);
  EXPECT_EQ(sq.graph.num_constraints(), constraints + 2);
  EXPECT_GT(before, 3.0);
  EXPECT_LT(MaxError(sq), 0.1);
}

TEST(ConsistencyCheck, RejectsAnAliasedPairAndLeavesTheGraphAsItWas) {
  Square sq;
  BuildSquare(&sq, 0.01);
  // "Poses 120 and 122 are near pose 20, turned round": a corridor seen
  // from its other end.
  const std::vector<PoseConstraint> aliased = TurnedRound(sq.truth, 20, 120, {{20, 120}, {18, 122}});
  ConsistencyCheck check;
  // What the graph looks like settled, without the pair.
  sq.graph.Optimize(check.settle_iterations);
  const std::vector<std::pair<int, Rigid2>> settled = sq.graph.SavePoses();
  const int constraints = sq.graph.num_constraints();
  const ConsistencyResult r = AddIfConsistent(&sq.graph, aliased, check);
  EXPECT_FALSE(r.accepted);
  EXPECT_TRUE(r.ids.empty());
  EXPECT_GT(r.broken + (r.worst_new > check.outlier_sigmas ? 1 : 0), 0);
  EXPECT_EQ(sq.graph.num_constraints(), constraints);
  const std::vector<std::pair<int, Rigid2>> after = sq.graph.SavePoses();
  ASSERT_EQ(after.size(), settled.size());
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_NEAR(after[i].second.x, settled[i].second.x, 1e-6);
    EXPECT_NEAR(after[i].second.y, settled[i].second.y, 1e-6);
    EXPECT_NEAR(after[i].second.theta, settled[i].second.theta, 1e-6);
  }
  // Added unchecked, the same pair folds the square (Huber loss or not).
  Square unchecked;
  BuildSquare(&unchecked, 0.01);
  const double settled_error = MaxError(sq);
  for (const PoseConstraint& c : aliased) unchecked.graph.AddConstraint(c);
  unchecked.graph.Optimize(check.iterations);
  EXPECT_GT(MaxError(unchecked), settled_error + 1.0);
}

// Two stiff segments joined by one weak odometry link (a stretch without
// scans: sigma 3 m and 17 degrees, Huber at 3 sigma); the second segment is
// 10 degrees and a metre off.
struct Segments {
  PoseGraph graph;
  std::vector<Rigid2> truth;
};

void BuildSegments(Segments* s) {
  for (int i = 0; i < 100; ++i) s->truth.emplace_back(0.5 * i, 0.0, 0.0);
  const Rigid2 drift(1.0, 0.5, 10.0 * kDegree);
  for (int i = 0; i < 100; ++i) {
    s->graph.AddVertex(i < 50 ? s->truth[static_cast<std::size_t>(i)] : drift * s->truth[static_cast<std::size_t>(i)]);
  }
  for (int i = 0; i + 1 < 100; ++i) {
    const Rigid2 step = Between(s->truth[static_cast<std::size_t>(i)], s->truth[static_cast<std::size_t>(i + 1)]);
    if (i == 49) {
      s->graph.AddConstraint({i, i + 1, Between(s->graph.pose(i), s->graph.pose(i + 1)), 3.0, 0.3, 3.0, "odometry"});
    } else {
      s->graph.AddConstraint({i, i + 1, step, 0.02, 0.005, 0.0, "local"});
    }
  }
}

TEST(ConsistencyCheck, ALooseSegmentMovesAsFarAsItsLinkAllows) {
  Segments s;
  BuildSegments(&s);
  // True: the second segment's poses 60 and 70 are where the truth has them.
  auto truth_closure = [&s](int from, int to) {
    return PoseConstraint{from, to, Between(s.truth[static_cast<std::size_t>(from)], s.truth[static_cast<std::size_t>(to)]),
                          0.02, 0.005, 2.0, "loop"};
  };
  const ConsistencyResult good = AddIfConsistent(&s.graph, {truth_closure(10, 60), truth_closure(12, 70)},
                                                 ConsistencyCheck());
  EXPECT_TRUE(good.accepted) << "broken " << good.broken << ", worst new " << good.worst_new;
  EXPECT_NEAR(s.graph.pose(80).x, s.truth[80].x, 0.05);
  EXPECT_NEAR(s.graph.pose(80).theta, 0.0, 0.01);
}

TEST(ConsistencyCheck, ALooseSegmentIsNotTurnedRoundBeyondItsLinksUncertainty) {
  Segments s;
  BuildSegments(&s);
  // False: two agreeing matches that would turn the second segment round.
  const ConsistencyResult bad =
      AddIfConsistent(&s.graph, TurnedRound(s.truth, 20, 60, {{20, 60}, {22, 62}}), ConsistencyCheck());
  EXPECT_FALSE(bad.accepted);
  EXPECT_GE(bad.broken, 1) << "the weak link would have to break";
  EXPECT_NEAR(s.graph.pose(80).theta, 10.0 * kDegree, 0.01) << "the segment stays where it was";
}

TEST(ConsistencyCheck, AConstraintNamingAMissingVertexIsAnErrorAndAddsNothing) {
  Segments s;
  BuildSegments(&s);
  const int constraints = s.graph.num_constraints();
  EXPECT_THROW(AddIfConsistent(&s.graph, {{10, 60, Rigid2(), 0.02, 0.005, 2.0, "loop"},
                                          {10, 1000, Rigid2(), 0.02, 0.005, 2.0, "loop"}},
                               ConsistencyCheck()),
               std::invalid_argument);
  EXPECT_EQ(s.graph.num_constraints(), constraints);
}

}  // namespace
}  // namespace classmate::slam

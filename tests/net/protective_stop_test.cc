// The protective stop counts only returns that persist across neighbouring
// beams or consecutive scans (net/corridor_returns.h): thin and sparse real
// obstacles are still caught, isolated false returns are not.
#include <gtest/gtest.h>

#include <cmath>

#include "scan_world.h"

namespace classmate::net::testing {
namespace {

// 360 beams: the simulator's RPLIDAR A1 (1 degree).
constexpr int kBeams = 360;

std::function<std::vector<Disc>(double)> Static(std::vector<Disc> discs) {
  return [discs](double) { return discs; };
}

TEST(ProtectiveStop, CatchesAThinChairLegAhead) {
  // A 2.5 cm leg, straight ahead and at the corridor's edges.
  for (const double y : {0.0, 0.12, -0.22}) {
    SafetyLayer safety(SimulatedBaseSafety());
    const DriveResult r = DriveStraight(&safety, 0.5, 8.0, kBeams, Static({{{2.5, y}, 0.0125}}));
    EXPECT_TRUE(r.protective) << "leg at y = " << y;
    EXPECT_EQ(r.final_speed, 0.0) << "leg at y = " << y;
    EXPECT_GT(r.min_clearance, 0.05) << "leg at y = " << y;
  }
}

TEST(ProtectiveStop, ALegBesideTheCorridorDoesNotStopTheRobot) {
  SafetyLayer safety(SimulatedBaseSafety());
  // Corridor half width: 0.2 m footprint + 0.05 m margin.
  const DriveResult r = DriveStraight(&safety, 0.5, 8.0, kBeams, Static({{{2.5, 0.30}, 0.0125}}));
  EXPECT_FALSE(r.protective);
  EXPECT_GT(r.distance, 3.0);
}

TEST(ProtectiveStop, CatchesALegThatOneBeamPerScanSees) {
  // A coarse LiDAR (4 degrees): the 2.5 cm leg gives one return per scan
  // even where the robot stops, never a neighbour; it counts because it is
  // there again in the next scans.
  const Disc leg{{2.5, 0.0}, 0.0125};
  SafetyLayer safety(SimulatedBaseSafety());
  const DriveResult r = DriveStraight(&safety, 0.5, 8.0, 90, Static({leg}));
  EXPECT_TRUE(r.protective);
  EXPECT_GT(r.min_clearance, 0.03);
  std::mt19937 rng(1);
  const LaserScan at_stop = CastScan(Rigid2(r.distance, 0.0, 0.0), {leg}, 90, &rng);
  int beams_on_leg = 0;
  for (std::size_t i = 0; i < at_stop.ranges.size(); ++i) beams_on_leg += at_stop.IsValid(i) ? 1 : 0;
  EXPECT_EQ(beams_on_leg, 1);
}

TEST(ProtectiveStop, CatchesAChildsArmReachingIntoTheCorridor) {
  // A 6 cm arm swings in from the side at 1 m/s, 1.2 m ahead of the start,
  // when the robot has driven 0.5 s at 0.3 m/s.
  SafetyLayer safety(SimulatedBaseSafety());
  const auto arm = [](double t) {
    const double y = std::max(0.0, 0.6 - std::max(0.0, t - 0.5) * 1.0);
    return std::vector<Disc>{{{1.2, y}, 0.03}};
  };
  const DriveResult r = DriveStraight(&safety, 0.3, 8.0, kBeams, arm);
  EXPECT_TRUE(r.protective);
  EXPECT_EQ(r.final_speed, 0.0);
  EXPECT_GT(r.min_clearance, 0.05);
}

TEST(ProtectiveStop, SeesADarkPotThatReturnsOneBeamInTen) {
  // Seed 000's U3 on a dark surface: 90 % of the beams come back empty, so
  // the returns are sparse; they persist from scan to scan on its surface.
  SafetyLayer safety(SimulatedBaseSafety());
  Disc pot{{2.5, 0.05}, 0.2, 0.1};
  const DriveResult r = DriveStraight(&safety, 0.5, 8.0, kBeams, Static({pot}));
  EXPECT_TRUE(r.protective);
  EXPECT_GT(r.min_clearance, 0.03);
}

// The wall 2 m to the left of the issue's drive: the neighbours of the
// 45-degree beam have returns (and the beam's own true range is 2.8 m).
std::vector<Disc> WallOnTheLeft(double) { return {{{0.0, 1e3 + 2.0}, 1e3}}; }

// The issue's false return: 0.29 m at 45 degrees, its neighbours at +inf
// and 2.8 m, inside the corridor and the stopping distance, in one scan.
std::vector<FalseReturn> IssuesFalseReturnInScan20(int scan) {
  if (scan != 20) return {};
  return {{kBeams / 2 + 45, 0.29f}, {kBeams / 2 + 44, LaserScan::kNoReturn}};
}

TEST(ProtectiveStop, IgnoresTheIssuesIsolatedFalseReturn) {
  SafetyLayer safety(SimulatedBaseSafety());
  const DriveResult r = DriveStraight(&safety, 0.5, 5.0, kBeams, WallOnTheLeft, IssuesFalseReturnInScan20);
  EXPECT_FALSE(r.protective);
  EXPECT_EQ(r.final_speed, 0.5);
  EXPECT_EQ(safety.ignored_returns(), 1u);
}

TEST(ProtectiveStop, TheIssuesFalseReturnStoppedTheRobotWhenEveryReturnCounted) {
  SafetyConfig single;
  single.confirm_scans = 1;  // every return counts, as before
  SafetyLayer safety(SimulatedBaseSafety(single));
  const DriveResult r = DriveStraight(&safety, 0.5, 5.0, kBeams, WallOnTheLeft, IssuesFalseReturnInScan20);
  EXPECT_TRUE(r.protective);
}

// Seed 000's U2 (short, ~Exp(1 /m) below the true range) and U4 (uniform on
// [0.15, 12] m) as engine/sim/lidar.cc draws them, at ten times the
// simulated RPLIDAR's rates: 2 % and 1 % of the beams, every scan.
std::vector<FalseReturn> SpuriousReturns(int scan) {
  std::mt19937 rng(1000u + static_cast<unsigned>(scan));
  auto uniform = [&rng] { return static_cast<double>(rng()) / 4294967296.0; };
  std::vector<FalseReturn> out;
  for (int beam = 0; beam < kBeams; ++beam) {
    const double u = uniform();
    if (u < 0.02) {
      const double limit = 3.0;  // about the true range in the corridor ahead
      const double range = -std::log1p(-uniform() * (1.0 - std::exp(-limit)));
      // Nearer than range_min: rejected, NaN (REP 117), as the simulator does.
      out.push_back({beam, range < 0.15 ? std::nanf("") : static_cast<float>(range)});
    } else if (u < 0.03) {
      out.push_back({beam, static_cast<float>(0.15 + uniform() * 11.85)});
    }
  }
  return out;
}

TEST(ProtectiveStop, DrivesOnThroughTenTimesTheSimulatedSpuriousReturns) {
  SafetyLayer safety(SimulatedBaseSafety());
  const DriveResult r = DriveStraight(&safety, 0.5, 60.0, kBeams, WallOnTheLeft, SpuriousReturns);
  EXPECT_FALSE(r.protective);
  EXPECT_GT(r.distance, 28.5);
  EXPECT_GT(safety.ignored_returns(), 100u);
}

TEST(ProtectiveStop, TheSpuriousReturnsStoppedTheRobotWhenEveryReturnCounted) {
  SafetyConfig single;
  single.confirm_scans = 1;
  SafetyLayer safety(SimulatedBaseSafety(single));
  const DriveResult r = DriveStraight(&safety, 0.5, 60.0, kBeams, WallOnTheLeft, SpuriousReturns);
  EXPECT_TRUE(r.protective);
  EXPECT_LT(r.distance, 10.0);
}

// One beam at 0.35 m straight ahead from scan 10 on, for `scans` scans,
// while the robot stands still: a thin real object, or a false return.
std::function<std::vector<FalseReturn>(int)> SameReturnFor(int scans) {
  return [scans](int scan) {
    return scan >= 10 && scan < 10 + scans ? std::vector<FalseReturn>{{kBeams / 2, 0.35f}}
                                           : std::vector<FalseReturn>{};
  };
}

TEST(ProtectiveStop, AReturnSeenInThreeConsecutiveScansCounts) {
  SafetyLayer safety(SimulatedBaseSafety());
  DriveStraight(&safety, 0.0, 1.21, kBeams, [](double) { return std::vector<Disc>{}; }, SameReturnFor(3));
  EXPECT_EQ(safety.OnCommand(1.21, 1000, 0.3, 0.0, 0.15), CommandVerdict::kRejectedObstacle);
}

TEST(ProtectiveStop, AReturnSeenInTwoScansOnlyDoesNotCount) {
  SafetyLayer safety(SimulatedBaseSafety());
  DriveStraight(&safety, 0.0, 1.11, kBeams, [](double) { return std::vector<Disc>{}; }, SameReturnFor(2));
  EXPECT_EQ(safety.OnCommand(1.11, 1000, 0.3, 0.0, 0.15), CommandVerdict::kAccepted);
  EXPECT_EQ(safety.ignored_returns(), 2u);
}

}  // namespace
}  // namespace classmate::net::testing

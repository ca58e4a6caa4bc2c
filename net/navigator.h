#pragma once
// What a robot that runs its own navigator plugs into the daemon
// (docs/protocol.md §8, "Navigation"). Plain C++: no protobuf, no sockets.
// The daemon (net/navigation_router.h) checks the protocol's rules first —
// only the lease holder's goals, cancels and zones arrive here, and only
// valid ones — and turns what the navigator reports into messages for every
// console. A daemon without a navigator answers NOT_SUPPORTED; the console's
// embedded navigator is the default and needs none of this.
//
// Threads: the daemon calls a Navigator on its io thread and never from two
// threads at once; a navigator may report from any thread.

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/rigid2.h"

namespace classmate::net {

struct NavGoal {
  std::uint64_t id = 0;             ///< > 0, chosen by the console
  Rigid2 map_from_goal;             ///< where base_link should end up, map frame
  double position_tolerance = 0.0;  ///< m; 0: the navigator's default
  double heading_tolerance = 0.0;   ///< rad; 0: the navigator's default
  bool ignore_heading = false;      ///< any final heading will do
  std::string place;                ///< named place, may be empty
};

enum class MissionState { kAccepted, kPlanning, kDriving, kWaiting, kRecovering };

struct MissionProgress {
  std::uint64_t goal_id = 0;
  MissionState state = MissionState::kAccepted;
  std::optional<double> distance_remaining;  ///< m along the plan; nullopt: unknown
  std::optional<double> eta;                 ///< s until arrival; nullopt: unknown
};

enum class MissionResult { kReached, kCancelled, kBlocked, kUnreachable, kStopped };

struct MissionOutcome {
  std::uint64_t goal_id = 0;
  MissionResult result = MissionResult::kReached;
  Rigid2 where;        ///< map_from_base where the mission ended (blocked: where it is blocked)
  std::string reason;  ///< why, for people (blocked, unreachable, stopped, cancelled)
};

enum class ZoneKind { kNoGo, kVirtualWall, kSpeedLimit };

struct Zone {
  ZoneKind kind = ZoneKind::kNoGo;
  std::vector<Eigen::Vector2d> points;  ///< map frame; polygon (>= 3) or polyline (>= 2, walls)
  double max_speed = 0.0;               ///< m/s, speed-limit zones
  std::string name;
};

/// Where a navigator reports; callable from any thread, as long as the daemon runs.
class NavigatorReports {
 public:
  virtual ~NavigatorReports() = default;
  /// @brief How an open goal is getting on; as often as the navigator likes (a few Hz).
  virtual void Progress(const MissionProgress& progress) = 0;
  /// @brief How a goal ended; exactly once per goal given to Goal(). Ends it.
  virtual void Outcome(const MissionOutcome& outcome) = 0;
};

class Navigator {
 public:
  virtual ~Navigator() = default;

  /// @brief Called once, before anything else, with where to report.
  virtual void Attach(NavigatorReports* reports) = 0;

  /// @brief A new goal. It replaces an open one: the navigator reports the
  ///        old one's outcome (kCancelled) and then works on this one.
  ///        A goal it cannot take is reported as kUnreachable with the reason.
  virtual void Goal(const NavGoal& goal) = 0;

  /// @brief The console cancels `goal_id` (0: every open goal). The navigator
  ///        stops and reports kCancelled; an id it no longer has is ignored.
  virtual void Cancel(std::uint64_t goal_id) = 0;

  /// @brief The robot must not go on: the e-stop engaged, or the console that
  ///        gave the goals lost the lease. Every open goal ends as kStopped
  ///        with `reason`.
  virtual void Stop(const std::string& reason) = 0;

  /// @brief The zones in force from now on; they replace all earlier ones.
  /// @return empty if taken, else why not (e.g. a zone outside the map); the
  ///         navigator then keeps its earlier zones.
  virtual std::string SetZones(const std::vector<Zone>& zones) = 0;
};

}  // namespace classmate::net

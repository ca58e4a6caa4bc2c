#pragma once
// The daemon's side of navigation over the wire (docs/protocol.md §8): checks
// NavGoal, CancelGoal and MapZones against the rules (a navigator is there,
// the sender holds the lease, the robot can move, the e-stop is released,
// the fields are valid), hands what passes to the robot's Navigator, and
// turns the navigator's reports into MissionProgress / MissionOutcome for
// every console. Everything but the two report calls runs on the io thread.

#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>

#include "net/navigator.h"
#include "net/proto/classmate.pb.h"

namespace classmate::net {

class NavigationRouter : public NavigatorReports {
 public:
  struct Hooks {
    std::function<double()> now;                      ///< robot clock, s
    std::function<void(std::function<void()>)> post;  ///< runs a function on the io thread
    std::function<void(v1::RobotMessage&)> broadcast; ///< to every authenticated console
  };
  /// What the router needs to know about the sender and the robot.
  struct Context {
    bool lease_holder = false;
    bool can_move = true;
    bool estop_latched = false;
  };
  struct Refusal {
    v1::ErrorCode code = v1::ERROR_UNSPECIFIED;
    std::string why;
    std::uint64_t goal_id = 0;
  };

  static constexpr std::size_t kMaxZones = 256;
  static constexpr std::size_t kMaxZonePoints = 1000;
  static constexpr double kMaxCoordinate = 1e4;   ///< m: no classroom is 10 km across
  static constexpr std::size_t kMaxNameBytes = 64;
  static constexpr std::size_t kMaxOpenGoals = 64;

  /// `navigator` may be null (the default robot): every message is NOT_SUPPORTED.
  /// Attaches itself to the navigator.
  NavigationRouter(Navigator* navigator, Hooks hooks);

  bool has_navigator() const { return navigator_ != nullptr; }

  /// A NavGoal, CancelGoal or MapZones from a console. nullopt: handed on.
  std::optional<Refusal> OnMessage(const v1::ConsoleMessage& message, const Context& context);

  /// The e-stop engaged or the lease holder is gone: open goals end as stopped.
  void Stop(const std::string& reason);

  /// The zones in force (for a console that just authenticated); nullopt: none taken yet.
  std::optional<v1::RobotMessage> ZonesMessage() const;

  /// Goals handed on that have no outcome yet.
  const std::set<std::uint64_t>& open_goals() const { return open_; }

  // NavigatorReports, from any thread.
  void Progress(const MissionProgress& progress) override;
  void Outcome(const MissionOutcome& outcome) override;

 private:
  std::optional<Refusal> OnGoal(const v1::NavGoal& goal, const Context& context);
  std::optional<Refusal> OnZones(const v1::MapZones& zones);
  void Deliver(v1::RobotMessage message);

  Navigator* navigator_;
  Hooks hooks_;
  std::set<std::uint64_t> open_;  // io thread
  std::optional<v1::MapZones> zones_;
};

/// Why `zones` cannot be taken (empty: they can), and the zones as the navigator gets them.
std::string CheckZones(const v1::MapZones& zones, std::vector<Zone>* out);

}  // namespace classmate::net

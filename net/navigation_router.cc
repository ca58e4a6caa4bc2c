#include "net/navigation_router.h"

#include <cmath>
#include <utility>

#include "net/convert.h"

namespace classmate::net {
namespace {

bool Finite(double v) { return std::isfinite(v); }
bool InMap(double x, double y) {
  return Finite(x) && Finite(y) && std::abs(x) <= NavigationRouter::kMaxCoordinate &&
         std::abs(y) <= NavigationRouter::kMaxCoordinate;
}

NavigationRouter::Refusal Refuse(v1::ErrorCode code, std::string why, std::uint64_t goal_id = 0) {
  return {code, std::move(why), goal_id};
}

v1::MissionProgress::State ToProto(MissionState s) {
  switch (s) {
    case MissionState::kAccepted: return v1::MissionProgress::ACCEPTED;
    case MissionState::kPlanning: return v1::MissionProgress::PLANNING;
    case MissionState::kDriving: return v1::MissionProgress::DRIVING;
    case MissionState::kWaiting: return v1::MissionProgress::WAITING;
    case MissionState::kRecovering: return v1::MissionProgress::RECOVERING;
  }
  return v1::MissionProgress::STATE_UNSPECIFIED;
}

v1::MissionOutcome::Result ToProto(MissionResult r) {
  switch (r) {
    case MissionResult::kReached: return v1::MissionOutcome::REACHED;
    case MissionResult::kCancelled: return v1::MissionOutcome::CANCELLED;
    case MissionResult::kBlocked: return v1::MissionOutcome::BLOCKED;
    case MissionResult::kUnreachable: return v1::MissionOutcome::UNREACHABLE;
    case MissionResult::kStopped: return v1::MissionOutcome::STOPPED;
  }
  return v1::MissionOutcome::RESULT_UNSPECIFIED;
}

std::string ZoneError(int i, const std::string& what) { return "MapZones.zones[" + std::to_string(i) + "]: " + what; }

}  // namespace

std::string CheckZones(const v1::MapZones& zones, std::vector<Zone>* out) {
  if (static_cast<std::size_t>(zones.zones_size()) > NavigationRouter::kMaxZones) {
    return "MapZones has " + std::to_string(zones.zones_size()) + " zones; at most " +
           std::to_string(NavigationRouter::kMaxZones);
  }
  out->clear();
  for (int i = 0; i < zones.zones_size(); ++i) {
    const v1::Zone& z = zones.zones(i);
    Zone zone;
    std::size_t min_points = 3;
    switch (z.kind()) {
      case v1::Zone::NO_GO: zone.kind = ZoneKind::kNoGo; break;
      case v1::Zone::VIRTUAL_WALL: zone.kind = ZoneKind::kVirtualWall; min_points = 2; break;
      case v1::Zone::SPEED_LIMIT: zone.kind = ZoneKind::kSpeedLimit; break;
      default: return ZoneError(i, "unknown kind " + std::to_string(z.kind()));
    }
    const auto n = static_cast<std::size_t>(z.points_size());
    if (n < min_points || n > NavigationRouter::kMaxZonePoints) {
      return ZoneError(i, "has " + std::to_string(n) + " points; needs " + std::to_string(min_points) + " to " +
                              std::to_string(NavigationRouter::kMaxZonePoints));
    }
    for (const auto& p : z.points()) {
      if (!InMap(p.x(), p.y())) return ZoneError(i, "a point is not finite or beyond 10 km");
      zone.points.emplace_back(p.x(), p.y());
    }
    if (zone.kind == ZoneKind::kSpeedLimit) {
      if (!(Finite(z.max_speed()) && z.max_speed() > 0.0f)) return ZoneError(i, "max_speed must be finite and > 0");
      zone.max_speed = z.max_speed();
    }
    if (z.name().size() > NavigationRouter::kMaxNameBytes) return ZoneError(i, "name over 64 bytes");
    zone.name = z.name();
    out->push_back(std::move(zone));
  }
  return {};
}

NavigationRouter::NavigationRouter(Navigator* navigator, Hooks hooks)
    : navigator_(navigator), hooks_(std::move(hooks)) {
  if (navigator_) navigator_->Attach(this);
}

std::optional<NavigationRouter::Refusal> NavigationRouter::OnMessage(const v1::ConsoleMessage& message,
                                                                     const Context& context) {
  const std::uint64_t id = message.has_goal() ? message.goal().goal_id()
                           : message.has_cancel_goal() ? message.cancel_goal().goal_id()
                                                       : 0;
  if (!navigator_) {
    return Refuse(v1::NOT_SUPPORTED, "this robot has no navigator of its own; the console navigates", id);
  }
  if (!context.lease_holder) {
    return Refuse(v1::NOT_LEASE_HOLDER, "only the lease holder may send goals, cancels and zones", id);
  }
  switch (message.msg_case()) {
    case v1::ConsoleMessage::kGoal:
      return OnGoal(message.goal(), context);
    case v1::ConsoleMessage::kCancelGoal:
      // A goal that already ended (its outcome is on its way) is no error.
      if (id == 0 ? !open_.empty() : open_.count(id) > 0) navigator_->Cancel(id);
      return std::nullopt;
    case v1::ConsoleMessage::kZones:
      return OnZones(message.zones());
    default:
      return Refuse(v1::PROTOCOL_VIOLATION, "not a navigation message");
  }
}

std::optional<NavigationRouter::Refusal> NavigationRouter::OnGoal(const v1::NavGoal& g, const Context& context) {
  const std::uint64_t id = g.goal_id();
  if (!context.can_move) return Refuse(v1::NOT_SUPPORTED, "this robot serves a recording and cannot move", id);
  if (context.estop_latched) return Refuse(v1::ESTOP_LATCHED, "the e-stop is latched; release it first", id);
  if (id == 0) return Refuse(v1::COMMAND_INVALID, "NavGoal.goal_id must be > 0", id);
  if (open_.count(id)) return Refuse(v1::COMMAND_INVALID, "goal " + std::to_string(id) + " is still open", id);
  const auto& p = g.map_from_goal();
  if (!InMap(p.x(), p.y()) || !Finite(p.theta())) {
    return Refuse(v1::COMMAND_INVALID, "NavGoal.map_from_goal is not finite or beyond 10 km", id);
  }
  if (!(Finite(g.position_tolerance()) && g.position_tolerance() >= 0.0f) ||
      !(Finite(g.heading_tolerance()) && g.heading_tolerance() >= 0.0f)) {
    return Refuse(v1::COMMAND_INVALID, "NavGoal tolerances must be finite and >= 0", id);
  }
  if (g.place().size() > kMaxNameBytes) return Refuse(v1::COMMAND_INVALID, "NavGoal.place over 64 bytes", id);
  NavGoal goal;
  goal.id = id;
  goal.map_from_goal = FromProto(p);
  goal.position_tolerance = g.position_tolerance();
  goal.heading_tolerance = g.heading_tolerance();
  goal.ignore_heading = g.ignore_heading();
  goal.place = g.place();
  if (open_.size() >= kMaxOpenGoals) open_.erase(open_.begin());  // a navigator that never reported them
  open_.insert(id);
  navigator_->Goal(goal);
  return std::nullopt;
}

std::optional<NavigationRouter::Refusal> NavigationRouter::OnZones(const v1::MapZones& zones) {
  std::vector<Zone> checked;
  if (std::string why = CheckZones(zones, &checked); !why.empty()) {
    return Refuse(v1::COMMAND_INVALID, why + "; the zones in force stay");
  }
  if (std::string why = navigator_->SetZones(checked); !why.empty()) {
    return Refuse(v1::COMMAND_INVALID, "the navigator refused the zones: " + why + "; the zones in force stay");
  }
  zones_ = zones;
  v1::RobotMessage m;
  *m.mutable_zones() = zones;
  hooks_.broadcast(m);
  return std::nullopt;
}

void NavigationRouter::Stop(const std::string& reason) {
  if (navigator_ && !open_.empty()) navigator_->Stop(reason);
}

std::optional<v1::RobotMessage> NavigationRouter::ZonesMessage() const {
  if (!zones_) return std::nullopt;
  v1::RobotMessage m;
  *m.mutable_zones() = *zones_;
  return m;
}

void NavigationRouter::Progress(const MissionProgress& progress) {
  v1::RobotMessage m;
  auto* p = m.mutable_mission_progress();
  p->set_goal_id(progress.goal_id);
  p->set_state(ToProto(progress.state));
  p->set_stamp(hooks_.now());
  if (progress.distance_remaining) p->set_distance_remaining(static_cast<float>(*progress.distance_remaining));
  if (progress.eta) p->set_eta_s(static_cast<float>(*progress.eta));
  Deliver(std::move(m));
}

void NavigationRouter::Outcome(const MissionOutcome& outcome) {
  v1::RobotMessage m;
  auto* o = m.mutable_mission_outcome();
  o->set_goal_id(outcome.goal_id);
  o->set_result(ToProto(outcome.result));
  o->set_stamp(hooks_.now());
  *o->mutable_where() = ToProto(outcome.where);
  o->set_reason(outcome.reason);
  Deliver(std::move(m));
}

void NavigationRouter::Deliver(v1::RobotMessage message) {
  hooks_.post([this, message = std::move(message)]() mutable {
    // Only goals handed on and not yet ended are reported: one outcome each.
    const std::uint64_t id = message.has_mission_outcome() ? message.mission_outcome().goal_id()
                                                           : message.mission_progress().goal_id();
    if (!open_.count(id)) return;
    if (message.has_mission_outcome()) open_.erase(id);
    hooks_.broadcast(message);
  });
}

}  // namespace classmate::net

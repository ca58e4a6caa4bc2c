#include "test_navigator.h"

namespace classmate::net::testing {

void RecordingNavigator::Attach(NavigatorReports* reports) {
  std::lock_guard<std::mutex> lock(mutex_);
  reports_ = reports;
}

void RecordingNavigator::Goal(const NavGoal& goal) {
  std::set<std::uint64_t> replaced;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    goals_.push_back(goal);
    replaced.swap(open_);
    open_.insert(goal.id);
  }
  for (const auto id : replaced) {
    reports_->Outcome({id, MissionResult::kCancelled, {}, "replaced by goal " + std::to_string(goal.id)});
  }
  reports_->Progress({goal.id, MissionState::kAccepted, std::nullopt, std::nullopt});
}

void RecordingNavigator::Cancel(std::uint64_t goal_id) {
  std::set<std::uint64_t> ended;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cancels_.push_back(goal_id);
    for (auto it = open_.begin(); it != open_.end();) {
      if (goal_id == 0 || *it == goal_id) {
        ended.insert(*it);
        it = open_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (const auto id : ended) reports_->Outcome({id, MissionResult::kCancelled, {}, "cancelled by the console"});
}

void RecordingNavigator::Stop(const std::string& reason) {
  std::set<std::uint64_t> ended;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stops_.push_back(reason);
    ended.swap(open_);
  }
  for (const auto id : ended) reports_->Outcome({id, MissionResult::kStopped, {}, reason});
}

std::string RecordingNavigator::SetZones(const std::vector<Zone>& zones) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!refuse_zones_.empty()) return refuse_zones_;
  zone_sets_.push_back(zones);
  return {};
}

void RecordingNavigator::RefuseZones(const std::string& reason) {
  std::lock_guard<std::mutex> lock(mutex_);
  refuse_zones_ = reason;
}

void RecordingNavigator::ReportProgress(std::uint64_t goal_id, MissionState state, std::optional<double> distance,
                                        std::optional<double> eta) {
  reports_->Progress({goal_id, state, distance, eta});
}

void RecordingNavigator::ReportOutcome(std::uint64_t goal_id, MissionResult result, const Rigid2& where,
                                       const std::string& reason) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    open_.erase(goal_id);
  }
  reports_->Outcome({goal_id, result, where, reason});
}

std::vector<NavGoal> RecordingNavigator::goals() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return goals_;
}
std::vector<std::uint64_t> RecordingNavigator::cancels() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cancels_;
}
std::vector<std::string> RecordingNavigator::stops() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stops_;
}
std::vector<std::vector<Zone>> RecordingNavigator::zone_sets() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return zone_sets_;
}
std::set<std::uint64_t> RecordingNavigator::open() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return open_;
}

}  // namespace classmate::net::testing

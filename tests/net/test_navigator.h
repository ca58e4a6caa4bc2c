#pragma once
// A small robot-side navigator for the tests: it records what the daemon hands
// it and reports the way navigator.h asks (accepted at once; the goal it
// replaces cancelled; cancel and stop end goals), and lets a test report
// progress and outcomes of its own. Thread-safe.

#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "net/navigator.h"

namespace classmate::net::testing {

class RecordingNavigator : public Navigator {
 public:
  void Attach(NavigatorReports* reports) override;
  void Goal(const NavGoal& goal) override;
  void Cancel(std::uint64_t goal_id) override;
  void Stop(const std::string& reason) override;
  std::string SetZones(const std::vector<Zone>& zones) override;

  /// SetZones() refuses with this reason while it is not empty.
  void RefuseZones(const std::string& reason);
  /// Reports as the navigator would (from the test's thread).
  void ReportProgress(std::uint64_t goal_id, MissionState state, std::optional<double> distance,
                      std::optional<double> eta);
  void ReportOutcome(std::uint64_t goal_id, MissionResult result, const Rigid2& where, const std::string& reason);

  std::vector<NavGoal> goals() const;
  std::vector<std::uint64_t> cancels() const;
  std::vector<std::string> stops() const;
  std::vector<std::vector<Zone>> zone_sets() const;
  std::set<std::uint64_t> open() const;

 private:
  mutable std::mutex mutex_;
  NavigatorReports* reports_ = nullptr;
  std::vector<NavGoal> goals_;
  std::vector<std::uint64_t> cancels_;
  std::vector<std::string> stops_;
  std::vector<std::vector<Zone>> zone_sets_;
  std::set<std::uint64_t> open_;
  std::string refuse_zones_;
};

}  // namespace classmate::net::testing

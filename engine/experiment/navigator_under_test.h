#pragma once
// What the experiments drive: the methods of nav::Navigator, behind an
// interface so that the harness can be built and tested before (and
// independently of) the navigator itself. `NavigatorAdapter<nav::Navigator>`
// wraps the real one (cli/); a test may wrap any class with the same methods.

#include <functional>
#include <memory>
#include <string>

#include "engine/nav/navigator.h"

namespace classmate::experiment {

class NavigatorUnderTest {
 public:
  virtual ~NavigatorUnderTest() = default;
  virtual void SetMap(const OccupancyGrid& map) = 0;
  virtual void SetZones(const nav::ZoneSet& zones) = 0;
  virtual void AddScan(double stamp, const Rigid2& map_from_laser, const LaserScan& scan) = 0;
  /// An RGB-D frame; `map_from_camera` is its optical frame in the map (z up from the floor).
  virtual void AddDepth(double stamp, const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame) = 0;
  /// What the camera saw while the room was mapped (after SetMap); a
  /// navigator without a depth layer ignores it.
  virtual void AddDepthMarks(const std::vector<nav::DepthMark>& marks) { (void)marks; }
  virtual nav::MissionStatus Start(const nav::Mission& mission, const Rigid2& map_from_base) = 0;
  virtual void Cancel() = 0;
  virtual void OnRobotStopped(const std::string& why) = 0;
  virtual nav::Velocity2 Step(double stamp, const Rigid2& map_from_base, const nav::Velocity2& measured) = 0;
  virtual const nav::MissionStatus& status() const = 0;
};

/// A navigator for one trial, made with the experiment's configuration (the
/// robot's footprint, its speed limit, unknown space on BARN).
using NavigatorFactory = std::function<std::unique_ptr<NavigatorUnderTest>(const nav::NavigatorConfig& config)>;

template <typename Navigator>
class NavigatorAdapter : public NavigatorUnderTest {
 public:
  explicit NavigatorAdapter(const nav::NavigatorConfig& config) : navigator_(config) {}
  void SetMap(const OccupancyGrid& map) override { navigator_.SetMap(map); }
  void SetZones(const nav::ZoneSet& zones) override { navigator_.SetZones(zones); }
  void AddScan(double stamp, const Rigid2& map_from_laser, const LaserScan& scan) override {
    navigator_.AddScan(stamp, map_from_laser, scan);
  }
  void AddDepthMarks(const std::vector<nav::DepthMark>& marks) override { navigator_.AddDepthMarks(marks); }
  void AddDepth(double stamp, const Eigen::Isometry3d& map_from_camera, const RgbdFrame& frame) override {
    navigator_.AddDepth(stamp, map_from_camera, frame);
  }
  nav::MissionStatus Start(const nav::Mission& mission, const Rigid2& map_from_base) override {
    return navigator_.Start(mission, map_from_base);
  }
  void Cancel() override { navigator_.Cancel(); }
  void OnRobotStopped(const std::string& why) override { navigator_.OnRobotStopped(why); }
  nav::Velocity2 Step(double stamp, const Rigid2& map_from_base, const nav::Velocity2& measured) override {
    return navigator_.Step(stamp, map_from_base, measured);
  }
  const nav::MissionStatus& status() const override { return navigator_.status(); }

 private:
  Navigator navigator_;
};

/// The factory of NavigatorAdapter<Navigator>.
template <typename Navigator>
NavigatorFactory MakeNavigatorFactory() {
  return [](const nav::NavigatorConfig& config) -> std::unique_ptr<NavigatorUnderTest> {
    return std::make_unique<NavigatorAdapter<Navigator>>(config);
  };
}

}  // namespace classmate::experiment

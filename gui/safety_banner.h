#pragma once
// The strip that cannot be missed: above the map in every layout, it says
// in plain words when the robot is stopped by the e-stop, has braked for
// something close (protective stop), runs low on battery, or the link to it
// is lost — red for the first and the last, amber otherwise. The most
// serious wins; nothing shows while all is well.

#include <QLabel>

namespace classmate::gui {

struct LiveStatus;

class SafetyBanner : public QLabel {
  Q_OBJECT
 public:
  explicit SafetyBanner(QWidget* parent = nullptr);

  /// Battery fraction below which the banner warns.
  static constexpr double kLowBattery = 0.2;

  void ShowStatus(const LiveStatus& status);
  /// The link's state ("connected", "backing off", …) and why.
  void ShowLinkState(const QString& state, const QString& reason);
  /// No session: nothing to warn about.
  void Clear();

  enum class Alert { kNone, kLowBattery, kProtectiveStop, kLinkLost, kEstop };
  Alert alert() const { return alert_; }

 private:
  void Update();

  bool estop_ = false, protective_ = false, low_battery_ = false, link_lost_ = false, was_connected_ = false;
  QString estop_reason_, stop_reason_, link_reason_;
  int battery_percent_ = 100;
  Alert alert_ = Alert::kNone;
};

}  // namespace classmate::gui

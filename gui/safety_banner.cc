#include "gui/safety_banner.h"

#include "gui/robot_link.h"

namespace classmate::gui {

SafetyBanner::SafetyBanner(QWidget* parent) : QLabel(parent) {
  setObjectName("safety_banner");
  setWordWrap(true);
  setMargin(10);
  hide();
}

void SafetyBanner::ShowStatus(const LiveStatus& s) {
  estop_ = s.estop_latched;
  estop_reason_ = s.estop_reason;
  protective_ = s.mode == "protective stop";
  stop_reason_ = s.stop_reason;
  battery_percent_ = qRound(100 * s.battery_fraction);
  low_battery_ = s.battery_fraction < kLowBattery;
  Update();
}

void SafetyBanner::ShowLinkState(const QString& state, const QString& reason) {
  if (state == "connected") was_connected_ = true;
  // Lost: it was up and is not any more (the first connect is not a loss).
  link_lost_ = was_connected_ && state != "connected";
  link_reason_ = reason;
  Update();
}

void SafetyBanner::Clear() {
  estop_ = protective_ = low_battery_ = link_lost_ = was_connected_ = false;
  Update();
}

void SafetyBanner::Update() {
  QString text;
  bool red = true;
  if (estop_) {
    alert_ = Alert::kEstop;
    text = tr("The robot is stopped (emergency stop: %1). Press \"Release stop\" when it is safe to drive again.")
               .arg(estop_reason_);
  } else if (link_lost_) {
    alert_ = Alert::kLinkLost;
    text = link_reason_.isEmpty() ? tr("The connection to the robot is lost. It stops by itself; reconnecting…")
                                  : tr("The connection to the robot is lost (%1). It stops by itself; reconnecting…")
                                        .arg(link_reason_);
  } else if (protective_) {
    alert_ = Alert::kProtectiveStop;
    red = false;
    text = stop_reason_.isEmpty() ? tr("The robot braked for something close in its way.")
                                  : tr("The robot braked for something close in its way: %1.").arg(stop_reason_);
  } else if (low_battery_) {
    alert_ = Alert::kLowBattery;
    red = false;
    text = tr("The robot's battery is low (%1 %). Send it to its dock soon.").arg(battery_percent_);
  } else {
    alert_ = Alert::kNone;
  }
  if (alert_ == Alert::kNone) {
    hide();
    return;
  }
  setStyleSheet(red ? "QLabel { background: #c62828; color: white; font-size: 18px; font-weight: bold; }"
                    : "QLabel { background: #f9a825; color: #212121; font-size: 18px; font-weight: bold; }");
  setText(text);
  show();
}

}  // namespace classmate::gui

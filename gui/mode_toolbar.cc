#include "gui/mode_toolbar.h"

#include <QAction>
#include <QActionGroup>

#include "engine/slam/slam_snapshot.h"
#include "gui/console_controller.h"
#include "gui/map_menu.h"

namespace classmate::gui {

namespace {
// The runtime's mode of each button (navigation runs on localization's).
constexpr slam::SlamMode kModes[] = {slam::SlamMode::kMapping, slam::SlamMode::kLocalization,
                                     slam::SlamMode::kLocalization, slam::SlamMode::kContinueMapping};
constexpr int kNavigation = 2;
}  // namespace

ModeToolbar::ModeToolbar(ConsoleController* controller, MapMenu* menu, QWidget* parent)
    : QToolBar(tr("Mode"), parent), controller_(controller) {
  setObjectName("mode_toolbar");
  auto* group = new QActionGroup(this);
  group->setExclusive(true);
  const QString names[] = {tr("Mapping"), tr("Localization"), tr("Navigation"), tr("Continue mapping")};
  const QString tips[] = {tr("Start a new map"),
                          tr("Localize on the map opened, or on the map being built (exported now); the map "
                             "stays as it is and the robot is not sent anywhere"),
                          tr("Send the robot to places on the map opened, or on the map being built (exported "
                             "now), once it has found where it is"),
                          tr("Extend the map localized on (a Classmate map, .cmap)")};
  for (int i = 0; i < 4; ++i) {
    QAction* a = addAction(names[i]);
    a->setToolTip(tips[i]);
    a->setCheckable(true);
    group->addAction(a);
    actions_[i] = a;
    connect(a, &QAction::triggered, this, [this, menu, i, mode = kModes[i]] {
      if (Current() == i) {  // the mode in use: nothing to do (and no question)
        Update();
        return;
      }
      auto go = [this, mode, i] {
        if (i == kNavigation) {
          controller_->SwitchToNavigation();
        } else {
          controller_->SwitchMode(mode);
        }
      };
      // A new map drops the one being built.
      if (mode == slam::SlamMode::kMapping) {
        menu->IfChangesMayGo(tr("Start a new map"), go);
      } else {
        go();
      }
      Update();  // the switch may not have happened (cancelled, or it follows an export)
    });
  }
  connect(controller_, &ConsoleController::mapStateChanged, this, &ModeToolbar::Update);
  connect(controller_, &ConsoleController::sessionStarted, this, &ModeToolbar::Update);
  connect(controller_, &ConsoleController::sessionStopped, this, &ModeToolbar::Update);
  Update();
}

QAction* ModeToolbar::action(slam::SlamMode mode) const {
  for (int i = 0; i < 4; ++i) {
    if (kModes[i] == mode) return actions_[i];  // localization: its own button, not navigation's
  }
  return nullptr;
}

int ModeToolbar::Current() const {
  if (controller_->navigating()) return kNavigation;
  for (int i = 0; i < 4; ++i) {
    if (kModes[i] == controller_->mode()) return i;
  }
  return 0;
}

void ModeToolbar::Update() {
  const int current = Current();
  for (int i = 0; i < 4; ++i) {
    actions_[i]->setChecked(i == current);
    const bool possible = i == kNavigation ? controller_->CanSwitchToNavigation() : controller_->CanSwitchTo(kModes[i]);
    actions_[i]->setEnabled(i == current || possible);
  }
}

}  // namespace classmate::gui

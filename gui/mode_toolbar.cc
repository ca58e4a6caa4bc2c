#include "gui/mode_toolbar.h"

#include <QAction>
#include <QActionGroup>

#include "engine/slam/slam_snapshot.h"
#include "gui/console_controller.h"
#include "gui/map_menu.h"

namespace classmate::gui {

namespace {
constexpr slam::SlamMode kModes[] = {slam::SlamMode::kMapping, slam::SlamMode::kLocalization,
                                     slam::SlamMode::kContinueMapping};
}  // namespace

ModeToolbar::ModeToolbar(ConsoleController* controller, MapMenu* menu, QWidget* parent)
    : QToolBar(tr("Mode"), parent), controller_(controller) {
  setObjectName("mode_toolbar");
  auto* group = new QActionGroup(this);
  group->setExclusive(true);
  const QString names[] = {tr("Mapping"), tr("Localization"), tr("Continue mapping")};
  const QString tips[] = {tr("Start a new map"),
                          tr("Localize on the map opened, or on the map being built (exported now); the map "
                             "stays as it is"),
                          tr("Extend the map localized on (a Classmate map, .cmap)")};
  for (int i = 0; i < 3; ++i) {
    QAction* a = addAction(names[i]);
    a->setToolTip(tips[i]);
    a->setCheckable(true);
    group->addAction(a);
    actions_[i] = a;
    connect(a, &QAction::triggered, this, [this, menu, mode = kModes[i]] {
      if (mode == controller_->mode()) {  // the mode in use: nothing to do (and no question)
        Update();
        return;
      }
      auto go = [this, mode] { controller_->SwitchMode(mode); };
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
  for (int i = 0; i < 3; ++i) {
    if (kModes[i] == mode) return actions_[i];
  }
  return nullptr;
}

void ModeToolbar::Update() {
  for (int i = 0; i < 3; ++i) {
    const bool current = kModes[i] == controller_->mode();
    actions_[i]->setChecked(current);
    actions_[i]->setEnabled(current || controller_->CanSwitchTo(kModes[i]));
  }
}

}  // namespace classmate::gui

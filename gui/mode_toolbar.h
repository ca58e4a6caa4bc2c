#pragma once
// The mode switch: Mapping / Localization / Navigation / Continue mapping,
// the one in use checked, those that make no sense now disabled
// (localization and navigation need a map: the one opened, or the map being
// built, exported on the spot; continuing needs a Classmate map localized
// on). Navigation is localization with trips allowed (ConsoleController). Switching calls the controller;
// leaving a map with unsaved changes for a new one asks first (MapMenu).

#include <QToolBar>

class QAction;

namespace classmate::slam {
enum class SlamMode;
}

namespace classmate::gui {

class ConsoleController;
class MapMenu;

class ModeToolbar : public QToolBar {
  Q_OBJECT
 public:
  ModeToolbar(ConsoleController* controller, MapMenu* menu, QWidget* parent);

  QAction* action(slam::SlamMode mode) const;
  QAction* navigationAction() const { return actions_[2]; }

 private:
  void Update();
  /// The button of the mode in use.
  int Current() const;

  ConsoleController* controller_;
  QAction* actions_[4] = {};  // mapping, localization, navigation, continue
};

}  // namespace classmate::gui

#pragma once
// The mode switch: Mapping / Localization / Continue mapping, the one in use
// checked, those that make no sense now disabled (localization needs a map:
// the one opened, or the map being built, exported on the spot; continuing
// needs a Classmate map localized on). Switching calls the controller;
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

 private:
  void Update();

  ConsoleController* controller_;
  QAction* actions_[3] = {};
};

}  // namespace classmate::gui

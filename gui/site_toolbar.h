#pragma once
// The "Places and zones" toolbar: the map tools (add a place P, a no-go zone
// N, a rectangular no-go zone Shift+N, a slow zone L, a virtual wall W, edit
// corners E; tidy the map: eraser X, wall brush B, straight wall Shift+W), Finish shape (Return), Remove last corner (Backspace), and
// Undo/Redo (Ctrl+Z, Ctrl+Shift+Z) of every edit. One tool at a time, and
// none while the goal tool is on. What a tool refuses is problem().

#include <QToolBar>
#include <map>

#include "gui/site_tool.h"

class QAction;
class QActionGroup;

namespace classmate::gui {

class ConsoleController;
class MapView2D;

class SiteToolbar : public QToolBar {
  Q_OBJECT
 public:
  SiteToolbar(ConsoleController* controller, MapView2D* view, QWidget* parent);

  SiteTool* tool() const { return tool_; }
  QAction* action(SiteToolKind kind) const { return actions_.at(kind); }
  QAction* finishAction() const { return finish_; }
  QAction* undoAction() const { return undo_; }
  QAction* redoAction() const { return redo_; }

 signals:
  void problem(QString message);

 private:
  void Choose(SiteToolKind kind, bool on);

  ConsoleController* controller_;
  MapView2D* view_;
  SiteTool* tool_;
  QActionGroup* group_;
  std::map<SiteToolKind, QAction*> actions_;
  QAction* finish_ = nullptr;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  bool choosing_ = false;  // inside Choose: the view's siteToolChanged is ours
};

}  // namespace classmate::gui

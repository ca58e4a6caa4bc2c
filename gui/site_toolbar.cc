#include "gui/site_toolbar.h"

#include <QAction>
#include <QActionGroup>
#include <QInputDialog>

#include "gui/console_controller.h"
#include "gui/map_view_2d.h"
#include "gui/site_document.h"

namespace classmate::gui {

SiteToolbar::SiteToolbar(ConsoleController* controller, MapView2D* view, QWidget* parent)
    : QToolBar(tr("Places and zones"), parent),
      controller_(controller),
      view_(view),
      tool_(new SiteTool(controller->site(), this)),
      group_(new QActionGroup(this)) {
  setObjectName("site_toolbar");
  group_->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
  struct ToolSpec {
    SiteToolKind kind;
    QString text;
    QKeySequence key;
    QString tip;
  };
  const ToolSpec specs[] = {
      {SiteToolKind::kPlace, tr("Place"), QKeySequence(Qt::Key_P),
       tr("Name a place (P): click on the map where it is, then type its name")},
      {SiteToolKind::kNoGo, tr("No-go zone"), QKeySequence(Qt::Key_N),
       tr("Close off an area (N): click its corners; click the first corner again, or press Return, to finish")},
      {SiteToolKind::kNoGoRectangle, tr("No-go box"), QKeySequence(Qt::SHIFT | Qt::Key_N),
       tr("Close off a rectangle (Shift+N): drag from one corner to the opposite one")},
      {SiteToolKind::kSlowZone, tr("Slow zone"), QKeySequence(Qt::Key_L),
       tr("An area where the robot drives slowly (L): click its corners, Return to finish")},
      {SiteToolKind::kWall, tr("Virtual wall"), QKeySequence(Qt::Key_W),
       tr("A line the robot never crosses (W): click its points; click the last one again, or Return, to finish")},
      {SiteToolKind::kEdit, tr("Move corners"), QKeySequence(Qt::Key_E),
       tr("Drag a corner of a zone or wall, or a place, to move it (E)")},
      {SiteToolKind::kEraser, tr("Eraser"), QKeySequence(Qt::Key_X),
       tr("Tidy the map (X): drag over specks and ghosts to make them free floor")},
      {SiteToolKind::kWallBrush, tr("Wall brush"), QKeySequence(Qt::Key_B),
       tr("Paint walls into the map (B): drag where a wall is missing")},
      {SiteToolKind::kStraightWall, tr("Straight wall"), QKeySequence(Qt::SHIFT | Qt::Key_W),
       tr("Draw a straight wall into the map (Shift+W): drag from one end to the other")},
  };
  for (const ToolSpec& spec : specs) {
    QAction* a = addAction(spec.text);
    a->setCheckable(true);
    a->setShortcut(spec.key);
    a->setToolTip(spec.tip);
    group_->addAction(a);
    actions_[spec.kind] = a;
    connect(a, &QAction::toggled, this, [this, kind = spec.kind](bool on) { Choose(kind, on); });
  }
  addSeparator();
  finish_ = addAction(tr("Finish shape"));
  finish_->setShortcut(QKeySequence(Qt::Key_Return));
  finish_->setToolTip(tr("Finish the zone or wall being drawn (Return)"));
  connect(finish_, &QAction::triggered, tool_, &SiteTool::Finish);
  QAction* back = new QAction(tr("Remove last corner"), this);
  back->setShortcut(QKeySequence(Qt::Key_Backspace));
  connect(back, &QAction::triggered, tool_, &SiteTool::RemoveLastPoint);
  addAction(back);
  addSeparator();
  undo_ = controller->site()->undoStack()->createUndoAction(this, tr("Undo"));
  undo_->setShortcut(QKeySequence::Undo);
  undo_->setToolTip(tr("Undo the last change to places, zones or walls (Ctrl+Z)"));
  redo_ = controller->site()->undoStack()->createRedoAction(this, tr("Redo"));
  redo_->setShortcut(QKeySequence::Redo);
  redo_->setToolTip(tr("Redo what was undone (Ctrl+Shift+Z)"));
  addAction(undo_);
  addAction(redo_);

  tool_->ask_place_name = [this](const Eigen::Vector2d&) {
    return QInputDialog::getText(this, tr("New place"), tr("Name of the place (e.g. reading corner):"));
  };
  connect(tool_, &SiteTool::problem, this, &SiteToolbar::problem);
  // The goal tool took the map: no site tool is checked any more.
  connect(view_, &MapView2D::siteToolChanged, this, [this](SiteTool* t) {
    if (!choosing_ && t == nullptr && group_->checkedAction()) group_->checkedAction()->setChecked(false);
  });
}

void SiteToolbar::Choose(SiteToolKind kind, bool on) {
  choosing_ = true;
  if (on) {
    tool_->SetKind(kind);
    view_->SetSiteTool(tool_);
  } else if (tool_->kind() == kind) {
    tool_->SetKind(SiteToolKind::kNone);
    view_->SetSiteTool(nullptr);
  }
  choosing_ = false;
}

}  // namespace classmate::gui

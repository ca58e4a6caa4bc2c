#pragma once
// The "Places and zones" side list: every place, no-go zone, slow zone and
// virtual wall of the map, with Go to (a place; also a double click),
// Rename, Delete (Del) and, for a slow zone, its speed. It edits the
// SiteDocument (undoable) and asks the window to send the robot.

#include <QWidget>

#include "gui/site_document.h"

class QListWidget;
class QPushButton;

namespace classmate::gui {

class SitePanel : public QWidget {
  Q_OBJECT
 public:
  SitePanel(SiteDocument* document, QWidget* parent);

  QListWidget* list() const { return list_; }
  /// The item selected (invalid: none).
  SiteItem selected() const;
  void Select(const SiteItem& item);
  /// Go to the place selected.
  void GoToSelected();
  void RemoveSelected();

 signals:
  /// Send the robot to the place `name` at (x, y, heading).
  void goToRequested(double x, double y, double heading, QString name);
  void problem(QString message);

 private:
  void Refill();
  void UpdateButtons();
  QString Describe(const SiteItem& item) const;

  SiteDocument* document_;
  QListWidget* list_;
  QPushButton *go_, *rename_, *remove_, *speed_;
};

}  // namespace classmate::gui

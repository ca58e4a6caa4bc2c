#pragma once
// The "Places and zones" side list: every place, no-go zone, slow zone and
// virtual wall of the map, with Go to (a place; also a double click),
// Rename, Delete (Del) and, for a slow zone, its speed; with several places
// selected (Ctrl+click, in order), Route (through them once) and Patrol
// (round them until cancelled). It edits the
// SiteDocument (undoable) and asks the window to send the robot.

#include <QWidget>

#include "engine/nav/navigator.h"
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
  /// The places selected, in the order they were selected.
  std::vector<int> selectedPlaces() const;
  /// A route (or a patrol) through the selected places; false with fewer than two.
  bool StartTour(bool patrol);
  void RemoveSelected();

 signals:
  /// Send the robot to the place `name` at (x, y, heading).
  void goToRequested(double x, double y, double heading, QString name);
  /// Send the robot on a route or patrol through places.
  void missionRequested(classmate::nav::Mission mission);
  void problem(QString message);

 private:
  void Refill();
  void UpdateButtons();
  QString Describe(const SiteItem& item) const;

  SiteDocument* document_;
  QListWidget* list_;
  QPushButton *go_, *rename_, *remove_, *speed_, *route_, *patrol_;
  std::vector<int> selection_order_;  // places, in the order they were selected
};

}  // namespace classmate::gui

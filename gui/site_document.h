#pragma once
// What the teacher adds to the map — named places, no-go zones, speed zones
// and virtual walls (engine/nav map_sidecar.h) — as an undoable document: every
// change is a QUndoCommand holding the document before and after, so undo
// and redo are exact whatever the change was. A change that would make the
// document invalid (ValidateSidecar: a self-crossing zone, two places of one
// name) is refused with the reason and changes nothing. It is saved beside
// the map (STEM.site.yaml, written atomically) with Nav2's keepout and speed
// masks (STEM_keepout.*, STEM_speed.*, STEM_filter_info.yaml).
// No widget: ConsoleController owns one; the tools and panels edit it and
// the map view draws it. GUI thread only.

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "engine/common/grid.h"
#include "engine/nav/map_sidecar.h"

namespace classmate::gui {

/// One item of the document.
struct SiteItem {
  enum class Kind { kPlace, kNoGo, kSpeed, kWall };
  Kind kind = Kind::kPlace;
  int index = -1;  ///< into its list in the sidecar
  bool operator==(const SiteItem& o) const { return kind == o.kind && index == o.index; }
  bool valid() const { return index >= 0; }
};

class SiteDocument : public QObject {
  Q_OBJECT
 public:
  explicit SiteDocument(QObject* parent = nullptr);
  /// Quietly: the undo stack's last signals (it clears itself) reach no one,
  /// so an autosave never mistakes the end for a save.
  ~SiteDocument() override;

  const nav::MapSidecar& site() const { return site_; }
  QUndoStack* undoStack() { return &undo_; }
  /// Changes no file holds (since the last Load, Save or Clear).
  bool unsaved() const { return !undo_.isClean(); }

  // Each edit returns an empty string when done, else why it was refused.
  /// A no-go zone; an empty name becomes "No-go zone N".
  QString AddNoGo(const nav::Polygon2& polygon, const QString& name = {});
  /// A speed zone limiting the robot to `max_speed` m/s.
  QString AddSpeedZone(const nav::Polygon2& polygon, double max_speed, const QString& name = {});
  /// A virtual wall along the polyline.
  QString AddWall(const std::vector<Eigen::Vector2d>& points, const QString& name = {});
  /// A named place (the name must be new).
  QString AddPlace(const QString& name, const Rigid2& pose);
  /// A map edit (a brush stroke or a straight wall), painted over every map SLAM publishes.
  QString AddEdit(const nav::MapEdit& edit);
  QString Rename(const SiteItem& item, const QString& name);
  QString Remove(const SiteItem& item);
  /// Moves vertex `vertex` of a zone or wall (for a place: its position).
  /// Consecutive moves of one vertex with `continuing` merge into one undo step (a drag).
  QString MoveVertex(const SiteItem& item, int vertex, const Eigen::Vector2d& to, bool continuing = false);
  QString SetSpeedLimit(const SiteItem& item, double max_speed);

  /// The item's name and its vertices (a place: its position).
  QString NameOf(const SiteItem& item) const;
  std::vector<Eigen::Vector2d> VerticesOf(const SiteItem& item) const;
  /// Items, in the order the panel lists them.
  std::vector<SiteItem> Items() const;
  /// The vertex of any item within `tolerance` m of p, nearest first (vertex -1: none).
  std::pair<SiteItem, int> VertexNear(const Eigen::Vector2d& p, double tolerance) const;
  /// The zone whose polygon holds p (a wall: within `tolerance` of it), else an invalid item.
  SiteItem ZoneAt(const Eigen::Vector2d& p, double tolerance) const;

  /// Reads `STEM.site.yaml` beside the map file `map_path` (none there: an
  /// empty document). A bad file leaves the document as it was; the error names it.
  QString Load(const QString& map_path);
  /// Reads the sidecar beside `map_path` into `out` (none there: empty); the error names the file.
  static QString ReadFor(const QString& map_path, nav::MapSidecar* out);
  /// Takes `site` as the document (read before with ReadFor), not undoable.
  void Adopt(const nav::MapSidecar& site);
  /// Writes the sidecar beside `map_path` and, when `map` is given, the
  /// Nav2 masks on its limits — nothing for an empty document unless a
  /// sidecar is there already (it is then emptied, not left stale). Empty on success, else what went wrong (what
  /// was written before stays).
  QString Save(const QString& map_path, const OccupancyGrid* map);
  /// Writes Nav2's keepout and speed filter masks of the zones on `map`'s
  /// limits: STEM_keepout.{yaml,pgm}, STEM_speed.{yaml,pgm},
  /// STEM_filter_info.yaml, each atomically. Empty on success, else what went wrong.
  QString ExportMasks(const QString& stem, const OccupancyGrid& map) const;
  /// An empty document (a new map), not undoable.
  void Clear();
  /// The whole document replaced (recovery), as one undoable step.
  QString Replace(const nav::MapSidecar& site, const QString& what);

  /// Applies `site` as the document's state (the undo commands call it).
  void SetState(const nav::MapSidecar& site);

 signals:
  /// After every change, undo and redo included.
  void changed();

 private:
  /// Pushes the change from site_ to `after` as one undo step, if valid.
  QString Commit(nav::MapSidecar after, const QString& text, int merge_id = -1);
  std::string UniqueName(const QString& wanted, const QString& stem) const;

  nav::MapSidecar site_;
  QUndoStack undo_;
};

}  // namespace classmate::gui

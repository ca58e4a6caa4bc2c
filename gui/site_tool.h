#pragma once
// The mouse tools that draw on the 2D map, as a state machine in map-frame
// metres (no VTK, no widget; MapView2D forwards the left button to it):
//   place      a click asks for a name (ask_place_name) and adds the place there;
//   no-go / slow zone  each click adds a corner (a drag moves it); a click on
//              the first corner, or Finish(), closes the polygon;
//   rectangle  press at one corner, drag to the opposite one, release;
//   wall       each click adds a point; a click on the last point, or
//              Finish(), ends the virtual wall;
//   edit       drag a corner of a zone or wall, or a place, to move it (one
//              undo step per drag);
//   eraser / wall brush  drag to paint free floor (specks and ghosts go) or
//              wall into the map, brush_radius wide;
//   straight wall  press at one end, release at the other: a wall in the map.
// What it makes goes to the SiteDocument; what it refuses is problem().

#include <QObject>
#include <QString>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace classmate::gui {

class SiteDocument;

enum class SiteToolKind { kNone, kPlace, kNoGo, kNoGoRectangle, kSlowZone, kWall, kEdit, kEraser, kWallBrush, kStraightWall };

class SiteTool : public QObject {
  Q_OBJECT
 public:
  explicit SiteTool(SiteDocument* document, QObject* parent = nullptr);

  /// Switches tools; a shape being drawn is dropped.
  void SetKind(SiteToolKind kind);
  SiteToolKind kind() const { return kind_; }
  /// The speed a new slow zone gets, m/s.
  double slow_zone_speed = 0.2;
  /// Half the width the brushes paint, m; the straight wall's half width.
  double brush_radius = 0.1;
  double wall_half_width = 0.03;
  /// Asked for a new place's name at `p`; an empty answer adds nothing.
  std::function<QString(const Eigen::Vector2d& p)> ask_place_name;

  /// The left button at map point p; `tolerance` is how near (m) counts as
  /// on a corner (a few pixels at the view's zoom).
  void Press(const Eigen::Vector2d& p, double tolerance);
  void Drag(const Eigen::Vector2d& p);
  void Release(const Eigen::Vector2d& p);
  /// Closes the polygon or ends the wall being drawn.
  void Finish();
  /// Drops the last corner of the shape being drawn.
  void RemoveLastPoint();
  /// Drops the shape being drawn.
  void Discard();

  /// The shape being drawn, and whether it is a polygon (else a polyline).
  const std::vector<Eigen::Vector2d>& draft() const { return draft_; }
  bool draftIsPolygon() const {
    return kind_ == SiteToolKind::kNoGo || kind_ == SiteToolKind::kNoGoRectangle || kind_ == SiteToolKind::kSlowZone;
  }

 signals:
  void draftChanged();
  /// What the document refused, in plain words.
  void problem(QString message);

 private:
  void Report(const QString& error);

  SiteDocument* document_;
  SiteToolKind kind_ = SiteToolKind::kNone;
  std::vector<Eigen::Vector2d> draft_;
  Eigen::Vector2d press_ = Eigen::Vector2d::Zero();
  bool pressed_ = false;
  // The edit tool's grip: which item and corner, and whether it moved yet.
  int grip_kind_ = -1, grip_index_ = -1, grip_vertex_ = -1;
  bool grip_moved_ = false;
};

}  // namespace classmate::gui

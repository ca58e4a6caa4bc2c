#include "gui/site_tool.h"

#include "engine/common/rigid2.h"
#include "engine/nav/map_sidecar.h"
#include "gui/site_document.h"

namespace classmate::gui {

namespace {
constexpr double kMinRectangleSide = 0.1;  // m: a smaller drag is a slip, not a zone
}

SiteTool::SiteTool(SiteDocument* document, QObject* parent) : QObject(parent), document_(document) {}

void SiteTool::SetKind(SiteToolKind kind) {
  kind_ = kind;
  pressed_ = false;
  grip_kind_ = -1;
  Discard();
}

void SiteTool::Discard() {
  if (draft_.empty()) return;
  draft_.clear();
  emit draftChanged();
}

void SiteTool::Report(const QString& error) {
  if (!error.isEmpty()) emit problem(error);
}

void SiteTool::Press(const Eigen::Vector2d& p, double tolerance) {
  pressed_ = true;
  press_ = p;
  switch (kind_) {
    case SiteToolKind::kNone:
      return;
    case SiteToolKind::kPlace: {
      pressed_ = false;
      const QString name = ask_place_name ? ask_place_name(p) : QString();
      if (!name.trimmed().isEmpty()) Report(document_->AddPlace(name, Rigid2(p.x(), p.y(), 0.0)));
      return;
    }
    case SiteToolKind::kNoGo:
    case SiteToolKind::kSlowZone:
      if (draft_.size() >= 3 && (p - draft_.front()).norm() <= tolerance) {
        pressed_ = false;
        Finish();
        return;
      }
      draft_.push_back(p);
      break;
    case SiteToolKind::kWall:
      if (draft_.size() >= 2 && (p - draft_.back()).norm() <= tolerance) {
        pressed_ = false;
        Finish();
        return;
      }
      draft_.push_back(p);
      break;
    case SiteToolKind::kNoGoRectangle:
      draft_ = {p, p, p, p};
      break;
    case SiteToolKind::kEraser:
    case SiteToolKind::kWallBrush:
      draft_ = {p};
      break;
    case SiteToolKind::kStraightWall:
      draft_ = {p, p};
      break;
    case SiteToolKind::kEdit: {
      const auto [item, vertex] = document_->VertexNear(p, tolerance);
      grip_kind_ = item.valid() ? static_cast<int>(item.kind) : -1;
      grip_index_ = item.index;
      grip_vertex_ = vertex;
      grip_moved_ = false;
      return;
    }
  }
  emit draftChanged();
}

void SiteTool::Drag(const Eigen::Vector2d& p) {
  if (!pressed_) return;
  switch (kind_) {
    case SiteToolKind::kNoGo:
    case SiteToolKind::kSlowZone:
    case SiteToolKind::kWall:
      if (!draft_.empty()) draft_.back() = p;
      break;
    case SiteToolKind::kNoGoRectangle:
      draft_ = {press_, {p.x(), press_.y()}, p, {press_.x(), p.y()}};
      break;
    case SiteToolKind::kEraser:
    case SiteToolKind::kWallBrush:
      // A point every half radius keeps the stroke's discs overlapping.
      if (draft_.empty() || (p - draft_.back()).norm() >= 0.5 * brush_radius) draft_.push_back(p);
      break;
    case SiteToolKind::kStraightWall:
      draft_.back() = p;
      break;
    case SiteToolKind::kEdit:
      if (grip_kind_ >= 0) {
        const SiteItem item{static_cast<SiteItem::Kind>(grip_kind_), grip_index_};
        // A move the document refuses (it would cross the zone's edges) is
        // skipped; the corner follows again once the mouse is back.
        if (document_->MoveVertex(item, grip_vertex_, p, grip_moved_).isEmpty()) grip_moved_ = true;
      }
      return;
    default:
      return;
  }
  emit draftChanged();
}

void SiteTool::Release(const Eigen::Vector2d& p) {
  if (!pressed_) return;
  Drag(p);
  pressed_ = false;
  if (kind_ == SiteToolKind::kEdit) {
    grip_kind_ = -1;
    return;
  }
  if (kind_ == SiteToolKind::kEraser || kind_ == SiteToolKind::kWallBrush || kind_ == SiteToolKind::kStraightWall) {
    nav::MapEdit edit;
    edit.paint = kind_ == SiteToolKind::kEraser ? nav::MapEdit::Paint::kFree : nav::MapEdit::Paint::kWall;
    edit.line = kind_ == SiteToolKind::kStraightWall;
    edit.radius = edit.line ? wall_half_width : brush_radius;
    edit.points = draft_;
    if (edit.line && (draft_.back() - draft_.front()).norm() < kMinRectangleSide) {
      emit problem(tr("Drag from one end of the wall to the other."));
    } else {
      Report(document_->AddEdit(edit));
    }
    Discard();
    return;
  }
  if (kind_ != SiteToolKind::kNoGoRectangle) return;
  const Eigen::Vector2d size = (p - press_).cwiseAbs();
  if (size.x() >= kMinRectangleSide && size.y() >= kMinRectangleSide) {
    Report(document_->AddNoGo(draft_));
  } else {
    emit problem(tr("Drag from one corner of the zone to the opposite one."));
  }
  Discard();
}

void SiteTool::Finish() {
  QString error;
  switch (kind_) {
    case SiteToolKind::kNoGo:
    case SiteToolKind::kSlowZone:
      if (draft_.size() < 3) {
        emit problem(tr("A zone needs at least three corners."));
        return;
      }
      error = kind_ == SiteToolKind::kNoGo ? document_->AddNoGo(draft_)
                                           : document_->AddSpeedZone(draft_, slow_zone_speed);
      break;
    case SiteToolKind::kWall:
      if (draft_.size() < 2) {
        emit problem(tr("A virtual wall needs at least two points."));
        return;
      }
      error = document_->AddWall(draft_);
      break;
    default:
      return;
  }
  if (!error.isEmpty()) {  // the shape stays, to be mended (a corner removed) or discarded
    emit problem(error);
    return;
  }
  Discard();
}

void SiteTool::RemoveLastPoint() {
  if (draft_.empty() || kind_ == SiteToolKind::kNoGoRectangle) return;
  draft_.pop_back();
  emit draftChanged();
}

}  // namespace classmate::gui

#include "gui/site_document.h"

#include <QFileInfo>
#include <QUndoCommand>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/nav/filter_masks.h"
#include "engine/nav/layered_costmap.h"
#include "engine/nav/polygon.h"

namespace classmate::gui {

namespace {

constexpr int kMoveCommand = 1;

// One undo step: the document before and after. Vertex drags merge.
class SiteCommand : public QUndoCommand {
 public:
  SiteCommand(SiteDocument* doc, nav::MapSidecar before, nav::MapSidecar after, const QString& text, int merge_id,
              bool continuing, SiteItem item, int vertex)
      : QUndoCommand(text),
        doc_(doc),
        before_(std::move(before)),
        after_(std::move(after)),
        merge_id_(merge_id),
        continuing_(continuing),
        item_(item),
        vertex_(vertex) {}
  void undo() override { doc_->SetState(before_); }
  void redo() override { doc_->SetState(after_); }
  int id() const override { return merge_id_; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const SiteCommand*>(other);
    if (!o->continuing_ || !(o->item_ == item_) || o->vertex_ != vertex_) return false;
    after_ = o->after_;
    return true;
  }

 private:
  SiteDocument* doc_;
  nav::MapSidecar before_, after_;
  int merge_id_;
  bool continuing_;
  SiteItem item_;
  int vertex_;
};

std::string Std(const QString& s) { return s.trimmed().toStdString(); }

// The name of item `i`, and a pointer to its vertices (null for a place).
std::string* NameField(nav::MapSidecar* s, const SiteItem& item) {
  const auto in = [&](auto& list) { return item.index >= 0 && item.index < static_cast<int>(list.size()); };
  switch (item.kind) {
    case SiteItem::Kind::kPlace: return in(s->places) ? &s->places[item.index].name : nullptr;
    case SiteItem::Kind::kNoGo: return in(s->zones.no_go) ? &s->zones.no_go[item.index].name : nullptr;
    case SiteItem::Kind::kSpeed: return in(s->zones.speed) ? &s->zones.speed[item.index].name : nullptr;
    case SiteItem::Kind::kWall: return in(s->zones.walls) ? &s->zones.walls[item.index].name : nullptr;
  }
  return nullptr;
}

std::vector<Eigen::Vector2d>* VertexField(nav::MapSidecar* s, const SiteItem& item) {
  if (NameField(s, item) == nullptr) return nullptr;
  switch (item.kind) {
    case SiteItem::Kind::kPlace: return nullptr;
    case SiteItem::Kind::kNoGo: return &s->zones.no_go[item.index].polygon;
    case SiteItem::Kind::kSpeed: return &s->zones.speed[item.index].polygon;
    case SiteItem::Kind::kWall: return &s->zones.walls[item.index].points;
  }
  return nullptr;
}

double DistanceToPolyline(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d a = points[i], ab = points[i + 1] - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

}  // namespace

SiteDocument::SiteDocument(QObject* parent) : QObject(parent) {}

SiteDocument::~SiteDocument() { undo_.blockSignals(true); }

void SiteDocument::SetState(const nav::MapSidecar& site) {
  site_ = site;
  emit changed();
}

QString SiteDocument::Commit(nav::MapSidecar after, const QString& text, int merge_id) {
  const std::string error = nav::ValidateSidecar(after);
  if (!error.empty()) return QString::fromStdString(error);
  undo_.push(new SiteCommand(this, site_, std::move(after), text, merge_id, false, {}, -1));
  return {};
}

std::string SiteDocument::UniqueName(const QString& wanted, const QString& stem) const {
  if (!wanted.trimmed().isEmpty()) return Std(wanted);
  std::vector<std::string> taken;
  for (const SiteItem& item : Items()) taken.push_back(Std(NameOf(item)));
  for (int n = 1;; ++n) {
    const std::string name = Std(stem.arg(n));
    if (std::find(taken.begin(), taken.end(), name) == taken.end()) return name;
  }
}

QString SiteDocument::AddNoGo(const nav::Polygon2& polygon, const QString& name) {
  nav::MapSidecar after = site_;
  after.zones.no_go.push_back({UniqueName(name, tr("No-go zone %1")), polygon});
  return Commit(std::move(after), tr("Add no-go zone"));
}

QString SiteDocument::AddSpeedZone(const nav::Polygon2& polygon, double max_speed, const QString& name) {
  nav::MapSidecar after = site_;
  after.zones.speed.push_back({UniqueName(name, tr("Slow zone %1")), polygon, max_speed});
  return Commit(std::move(after), tr("Add slow zone"));
}

QString SiteDocument::AddWall(const std::vector<Eigen::Vector2d>& points, const QString& name) {
  nav::MapSidecar after = site_;
  after.zones.walls.push_back({UniqueName(name, tr("Virtual wall %1")), points});
  return Commit(std::move(after), tr("Add virtual wall"));
}

QString SiteDocument::AddPlace(const QString& name, const Rigid2& pose) {
  if (name.trimmed().isEmpty()) return tr("a place needs a name");
  nav::MapSidecar after = site_;
  after.places.push_back({Std(name), pose});
  return Commit(std::move(after), tr("Add place %1").arg(name.trimmed()));
}

QString SiteDocument::AddEdit(const nav::MapEdit& edit) {
  nav::MapSidecar after = site_;
  after.edits.push_back(edit);
  QString what;
  switch (edit.paint) {
    case nav::MapEdit::Paint::kFree: what = tr("Erase on the map"); break;
    case nav::MapEdit::Paint::kWall: what = edit.line ? tr("Draw a wall") : tr("Paint a wall"); break;
    case nav::MapEdit::Paint::kUnknown: what = tr("Mark as unexplored"); break;
  }
  return Commit(std::move(after), what);
}

QString SiteDocument::Rename(const SiteItem& item, const QString& name) {
  nav::MapSidecar after = site_;
  std::string* field = NameField(&after, item);
  if (field == nullptr) return tr("there is no such item");
  if (name.trimmed().isEmpty()) return tr("the name is empty");
  if (*field == Std(name)) return {};
  *field = Std(name);
  return Commit(std::move(after), tr("Rename to %1").arg(name.trimmed()));
}

QString SiteDocument::Remove(const SiteItem& item) {
  nav::MapSidecar after = site_;
  if (NameField(&after, item) == nullptr) return tr("there is no such item");
  const QString name = NameOf(item);
  switch (item.kind) {
    case SiteItem::Kind::kPlace: after.places.erase(after.places.begin() + item.index); break;
    case SiteItem::Kind::kNoGo: after.zones.no_go.erase(after.zones.no_go.begin() + item.index); break;
    case SiteItem::Kind::kSpeed: after.zones.speed.erase(after.zones.speed.begin() + item.index); break;
    case SiteItem::Kind::kWall: after.zones.walls.erase(after.zones.walls.begin() + item.index); break;
  }
  return Commit(std::move(after), tr("Delete %1").arg(name));
}

QString SiteDocument::MoveVertex(const SiteItem& item, int vertex, const Eigen::Vector2d& to, bool continuing) {
  nav::MapSidecar after = site_;
  if (NameField(&after, item) == nullptr) return tr("there is no such item");
  if (item.kind == SiteItem::Kind::kPlace) {
    after.places[item.index].pose.x = to.x();
    after.places[item.index].pose.y = to.y();
  } else {
    std::vector<Eigen::Vector2d>* v = VertexField(&after, item);
    if (vertex < 0 || vertex >= static_cast<int>(v->size())) return tr("there is no such corner");
    (*v)[vertex] = to;
  }
  const std::string error = nav::ValidateSidecar(after);
  if (!error.empty()) return QString::fromStdString(error);
  undo_.push(new SiteCommand(this, site_, std::move(after), tr("Move %1").arg(NameOf(item)), kMoveCommand,
                             continuing, item, vertex));
  return {};
}

QString SiteDocument::SetSpeedLimit(const SiteItem& item, double max_speed) {
  nav::MapSidecar after = site_;
  if (item.kind != SiteItem::Kind::kSpeed || NameField(&after, item) == nullptr) return tr("not a slow zone");
  after.zones.speed[item.index].max_speed = max_speed;
  return Commit(std::move(after), tr("Set the speed of %1").arg(NameOf(item)));
}

QString SiteDocument::NameOf(const SiteItem& item) const {
  const std::string* name = NameField(const_cast<nav::MapSidecar*>(&site_), item);
  return name ? QString::fromStdString(*name) : QString();
}

std::vector<Eigen::Vector2d> SiteDocument::VerticesOf(const SiteItem& item) const {
  auto* s = const_cast<nav::MapSidecar*>(&site_);
  if (NameField(s, item) == nullptr) return {};
  if (item.kind == SiteItem::Kind::kPlace) return {site_.places[item.index].pose.translation()};
  return *VertexField(s, item);
}

std::vector<SiteItem> SiteDocument::Items() const {
  std::vector<SiteItem> items;
  const auto add = [&](SiteItem::Kind kind, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) items.push_back({kind, static_cast<int>(i)});
  };
  add(SiteItem::Kind::kPlace, site_.places.size());
  add(SiteItem::Kind::kNoGo, site_.zones.no_go.size());
  add(SiteItem::Kind::kSpeed, site_.zones.speed.size());
  add(SiteItem::Kind::kWall, site_.zones.walls.size());
  return items;
}

std::pair<SiteItem, int> SiteDocument::VertexNear(const Eigen::Vector2d& p, double tolerance) const {
  std::pair<SiteItem, int> best{{}, -1};
  double best_d = tolerance;
  for (const SiteItem& item : Items()) {
    const std::vector<Eigen::Vector2d> v = VerticesOf(item);
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double d = (v[i] - p).norm();
      if (d <= best_d) {
        best_d = d;
        best = {item, static_cast<int>(i)};
      }
    }
  }
  return best;
}

SiteItem SiteDocument::ZoneAt(const Eigen::Vector2d& p, double tolerance) const {
  for (const SiteItem& item : Items()) {
    const std::vector<Eigen::Vector2d> v = VerticesOf(item);
    switch (item.kind) {
      case SiteItem::Kind::kPlace: break;
      case SiteItem::Kind::kNoGo:
      case SiteItem::Kind::kSpeed:
        if (nav::Contains(v, p)) return item;
        break;
      case SiteItem::Kind::kWall:
        if (DistanceToPolyline(v, p) <= tolerance) return item;
        break;
    }
  }
  return {};
}

QString SiteDocument::ReadFor(const QString& map_path, nav::MapSidecar* out) {
  const std::string path = nav::SidecarPathFor(map_path.toStdString());
  *out = {};
  if (!QFileInfo::exists(QString::fromStdString(path))) return {};
  try {
    *out = nav::ReadSidecar(path);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

QString SiteDocument::Load(const QString& map_path) {
  nav::MapSidecar loaded;
  if (QString error = ReadFor(map_path, &loaded); !error.isEmpty()) return error;
  Adopt(loaded);
  return {};
}

void SiteDocument::Adopt(const nav::MapSidecar& site) {
  undo_.clear();
  SetState(site);
}

QString SiteDocument::Save(const QString& map_path, const OccupancyGrid* map) {
  const std::string path = nav::SidecarPathFor(map_path.toStdString());
  const bool empty = site_.places.empty() && site_.zones.empty() && site_.edits.empty();
  if (empty && !QFileInfo::exists(QString::fromStdString(path))) {  // nothing to keep, nothing stale
    undo_.setClean();
    return {};
  }
  try {
    nav::WriteSidecar(path, site_);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  if (map != nullptr && map->limits.width > 0 && map->limits.height > 0) {
    // STEM.site.yaml -> STEM
    const std::string stem = path.substr(0, path.size() - std::string(".site.yaml").size());
    if (const QString error = ExportMasks(QString::fromStdString(stem), *map); !error.isEmpty()) return error;
  }
  undo_.setClean();
  return {};
}

QString SiteDocument::ExportMasks(const QString& stem, const OccupancyGrid& map) const {
  if (map.limits.width <= 0 || map.limits.height <= 0) return tr("there is no map to put the masks on");
  try {
    nav::LayeredCostmap costmap;
    costmap.SetStaticMap(map);
    costmap.SetZones(site_.zones);
    costmap.Update();
    nav::WriteNav2FilterMasks(stem.toStdString(), costmap);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

void SiteDocument::Clear() { Adopt({}); }

QString SiteDocument::Replace(const nav::MapSidecar& site, const QString& what) { return Commit(site, what); }

}  // namespace classmate::gui

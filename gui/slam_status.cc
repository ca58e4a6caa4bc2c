#include "gui/slam_status.h"

#include <QCoreApplication>

#include "engine/slam/slam_snapshot.h"
#include "gui/map_session.h"

namespace classmate::gui {

namespace {

// The status line's strings, in the context "SlamStatus" (lupdate reads
// SlamStatus::tr and QT_TRANSLATE_NOOP, a literal passed on to Count).
struct SlamStatus {
  Q_DECLARE_TR_FUNCTIONS(SlamStatus)
};
QString Tr(const char* text) { return SlamStatus::tr(text); }

QString Count(int n, const char* one, const char* many) {
  return n == 1 ? Tr(one) : Tr(many).arg(n);
}

// How well the robot is placed on a frozen map.
QString Localized(slam::TrackingState tracking) {
  switch (tracking) {
    case slam::TrackingState::kInitializing:
      return SlamStatus::tr("initializing: looking for the robot on the map");
    case slam::TrackingState::kTracking:
      return SlamStatus::tr("tracking");
    case slam::TrackingState::kLost:
      return SlamStatus::tr("lost: searching the whole map for the robot");
  }
  return {};
}

}  // namespace

// Loop closures are the windowed ones and the global (place-signature) ones together.
QString DescribeSlam(const slam::SlamSnapshot& s, const QString& map_name) {
  const slam::SnapshotStats& st = s.stats;
  if (s.sequence == 0) {  // the opening snapshot: a saved map, shown before the engine's first
    return s.mode == slam::SlamMode::kLocalization
               ? SlamStatus::tr("Localizing on %1 — waiting for the first scan").arg(map_name)
               : SlamStatus::tr("Continuing %1 — waiting for the first scan").arg(map_name);
  }
  QString text;
  if (s.mode == slam::SlamMode::kLocalization) {
    text = SlamStatus::tr("Localizing on %1 — %2").arg(map_name, Localized(s.tracking));
    if (st.relocalizations > 0)
      text += Count(st.relocalizations, QT_TRANSLATE_NOOP("SlamStatus", " · 1 relocalization"),
                    QT_TRANSLATE_NOOP("SlamStatus", " · %1 relocalizations"));
    // Seed 000's fused model: the laser and the camera's landmarks.
    if (st.landmarks >= 0)
      text += SlamStatus::tr(" · laser + camera: %1 of %2 landmarks matched")
                  .arg(st.visual_matches)
                  .arg(st.landmarks);
  } else {
    text = s.mode == slam::SlamMode::kMapping ? SlamStatus::tr("Mapping — ")
                                              : SlamStatus::tr("Continuing %1 — ").arg(map_name);
    // Mapping reports lost while the scans match nothing and ride on odometry.
    if (s.tracking == slam::TrackingState::kLost)
      text += SlamStatus::tr("lost: the scans match nothing, on odometry · ");
    text += Count(st.loop_closures + st.global_closures,
                  QT_TRANSLATE_NOOP("SlamStatus", "1 loop closure"),
                  QT_TRANSLATE_NOOP("SlamStatus", "%1 loop closures"));
    // Continuing, the engine counts the nodes it added to the saved map.
    text += s.mode == slam::SlamMode::kMapping
                ? Count(st.nodes, QT_TRANSLATE_NOOP("SlamStatus", " · 1 node"),
                        QT_TRANSLATE_NOOP("SlamStatus", " · %1 nodes"))
                : Count(st.nodes, QT_TRANSLATE_NOOP("SlamStatus", " · 1 new node"),
                        QT_TRANSLATE_NOOP("SlamStatus", " · %1 new nodes"));
    // The camera's keyframe links in the pose graph (none without a camera).
    if (st.visual_constraints > 0)
      text += Count(st.visual_constraints, QT_TRANSLATE_NOOP("SlamStatus", " · 1 camera link"),
                    QT_TRANSLATE_NOOP("SlamStatus", " · %1 camera links"));
  }
  text += SlamStatus::tr(" · %1 scans/s").arg(st.scans_per_second, 0, 'f', 1);
  auto ms = [](double v) { return QString::number(v, 'f', v < 10.0 ? 1 : 0); };
  text +=
      SlamStatus::tr(" · latency %1 ms (p99 %2 ms)").arg(ms(st.latency_ms), ms(st.latency_p99_ms));
  return text;
}

QString DescribeMapFile(const MapSession& maps, MapActivity activity) {
  if (activity == MapActivity::kOpening) return SlamStatus::tr("Map: opening…");
  if (activity == MapActivity::kSaving) return SlamStatus::tr("Map: saving…");
  if (activity == MapActivity::kExporting)
    return SlamStatus::tr("Map: exporting the current map to localize on it…");
  if (maps.unsaved())
    return maps.file().isEmpty() ? SlamStatus::tr("Map: not saved")
                                 : SlamStatus::tr("Map: %1, unsaved changes").arg(maps.name());
  if (maps.file().isEmpty()) return {};
  return maps.savedHere() ? SlamStatus::tr("Map: saved to %1").arg(maps.name())
                          : SlamStatus::tr("Map: %1").arg(maps.name());
}

}  // namespace classmate::gui

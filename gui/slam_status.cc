#include "gui/slam_status.h"

#include <QCoreApplication>

#include "engine/slam/slam_snapshot.h"

namespace classmate::gui {

namespace {
QString Tr(const char* text) { return QCoreApplication::translate("SlamStatus", text); }
}  // namespace

// Loop closures are the windowed ones and the global (place-signature) ones together.
QString DescribeSlam(const slam::SlamSnapshot& s) {
  const slam::SnapshotStats& st = s.stats;
  const int closures = st.loop_closures + st.global_closures;
  QString text = Tr("SLAM: %1, %2").arg(QString::fromLatin1(slam::ModeName(s.mode)),
                                        QString::fromLatin1(slam::TrackingName(s.tracking)));
  text += Tr(" · %1 scans/s").arg(st.scans_per_second, 0, 'f', 1);
  text += (st.nodes == 1 ? Tr(" · 1 node") : Tr(" · %1 nodes").arg(st.nodes));
  text += (closures == 1 ? Tr(" · 1 loop closure") : Tr(" · %1 loop closures").arg(closures));
  auto ms = [](double v) { return QString::number(v, 'f', v < 10.0 ? 1 : 0); };
  text += Tr(" · latency %1 ms (p99 %2 ms)").arg(ms(st.latency_ms), ms(st.latency_p99_ms));
  return text;
}

}  // namespace classmate::gui

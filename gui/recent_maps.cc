#include "gui/recent_maps.h"

#include <QFileInfo>
#include <QSettings>

namespace classmate::gui {

namespace {
const char kKey[] = "maps/recent";
}  // namespace

QStringList RecentMaps() {
  QStringList maps = QSettings().value(kKey).toStringList();
  maps.removeAll(QString());
  while (maps.size() > kMaxRecentMaps) maps.removeLast();
  return maps;
}

void RememberMap(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList maps = RecentMaps();
  maps.removeAll(absolute);
  maps.prepend(absolute);
  while (maps.size() > kMaxRecentMaps) maps.removeLast();
  QSettings().setValue(kKey, maps);
}

}  // namespace classmate::gui

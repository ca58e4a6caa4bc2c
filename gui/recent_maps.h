#pragma once
// The map files opened or saved last, newest first, at most five, kept in
// the application's QSettings (key "maps/recent") for the Map menu.

#include <QString>
#include <QStringList>

namespace classmate::gui {

inline constexpr int kMaxRecentMaps = 5;

/// Newest first (files that no longer exist included: opening one says so).
QStringList RecentMaps();
/// Puts `path` (made absolute) first; the oldest beyond five are forgotten.
void RememberMap(const QString& path);

}  // namespace classmate::gui

#pragma once
// The status line's words: what the SLAM engine does, in plain words first —
// the mode, the map and how well the robot is localized — then its figures:
//   "Mapping — 3 loop closures · 120 nodes · 9.9 scans/s · latency 14 ms (p99 41 ms)"
//   "Localizing on classroom.cmap — tracking · 1 relocalization · 9.9 scans/s · ..."
//   "Continuing classroom.cmap — 5 loop closures · ..."
// and the map file's state ("Map: saving…", "Map: saved to classroom.cmap").

#include <QString>

namespace classmate::slam {
struct SlamSnapshot;
}

namespace classmate::gui {

class MapSession;
enum class MapActivity;

/// `map_name`: the map localized on or continued (MapSession::name()).
QString DescribeSlam(const slam::SlamSnapshot& snapshot, const QString& map_name = {});

/// The map file's state: saving, saved as what, unsaved changes (the file's
/// name; the window shows its path as the tooltip).
QString DescribeMapFile(const MapSession& maps, MapActivity activity);

}  // namespace classmate::gui

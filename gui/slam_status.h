#pragma once
// The status line's words for a SLAM snapshot: mode, tracking, rate, graph
// size, loop closures and the engine's latency, e.g.
//   "SLAM: mapping, tracking · 9.9 scans/s · 120 nodes · 3 loop closures ·
//    latency 14 ms (p99 41 ms)"

#include <QString>

namespace classmate::slam {
struct SlamSnapshot;
}

namespace classmate::gui {

QString DescribeSlam(const slam::SlamSnapshot& snapshot);

}  // namespace classmate::gui

#pragma once
// `classmate-console --bench-mapping SECONDS --bench-json OUT.json`: once the
// built-in robot streams and this console holds the lease, drives the
// classroom loop (ScriptedDrive, through the normal command path) for
// SECONDS and measures what a user would feel and what the engine costs:
// the map view's redraw rate, the CPU time of the engine's threads
// ("slam-local", "slam-global", "slam-map"), of the GUI thread, of Mesa's
// render threads and of the whole process, as % of one core. Writes the
// figures to OUT.json (and a screenshot beside it), prints them, and quits.
// With `cloud_points` > 0 the measuring starts only once the 3D view holds
// that many points of the live 3D map (the drive goes on meanwhile, for at
// most 10 minutes). The responsiveness probe (gui/responsiveness_probe.h)
// measures frame times and input latency over the same window.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "gui/thread_cpu.h"

namespace classmate::gui {

class ConsoleController;
class MainWindow;
class ResponsivenessProbe;
class ScriptedDrive;

class MappingBench : public QObject {
  Q_OBJECT
 public:
  MappingBench(ConsoleController* controller, MainWindow* window, double seconds, QString json_path,
               std::size_t cloud_points = 0, QObject* parent = nullptr);
  ~MappingBench() override;

  /// Waits (at most 60 s) for the robot, then drives and measures; the
  /// application exits with 0 when the figures are written, 1 otherwise.
  void Start();

 private:
  void Poll();
  void Begin();
  void BeginMeasuring();
  void Finish();

  ConsoleController* controller_;
  MainWindow* window_;
  double seconds_;
  QString json_path_;
  std::size_t cloud_points_;
  std::unique_ptr<ResponsivenessProbe> probe_;
  bool measuring_started_ = false;
  double driving_before_ = 0.0;  // s driven before the measuring began
  QTimer poll_;
  QElapsedTimer waiting_, driving_, measuring_;
  std::unique_ptr<ScriptedDrive> drive_;
  bool lease_ = false;
  bool started_ = false;
  std::vector<ThreadCpuTime> threads_at_start_;
  double process_at_start_ = 0.0;
  std::size_t cloud_points_at_start_ = 0;
  std::uint64_t redraws_at_start_ = 0, scene_redraws_at_start_ = 0, snapshots_at_start_ = 0;
};

}  // namespace classmate::gui

#include "gui/mapping_bench.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QVTKOpenGLNativeWidget.h>
#include <cstdio>
#include <map>

#include "engine/slam/slam_snapshot.h"
#include "gui/console_controller.h"
#include "engine/cloud/cloud_mapper.h"
#include "gui/main_window.h"
#include "gui/map_view_2d.h"
#include "gui/responsiveness_probe.h"
#include "gui/scene_view_3d.h"
#include "gui/screenshot.h"
#include "gui/scripted_drive.h"

namespace classmate::gui {

namespace {

bool IsEngineThread(const std::string& name) { return name.rfind("slam-", 0) == 0; }
bool IsRenderThread(const std::string& name) { return name.rfind("llvmpipe", 0) == 0; }

int OccupiedCells(const slam::SlamSnapshot* s) {
  if (!s || !s->map) return 0;
  int n = 0;
  for (const std::int8_t c : s->map->cells) n += c >= 65;
  return n;
}

}  // namespace

MappingBench::MappingBench(ConsoleController* controller, MainWindow* window, double seconds,
                           QString json_path, std::size_t cloud_points, QObject* parent)
    : QObject(parent), controller_(controller), window_(window), seconds_(seconds),
      json_path_(std::move(json_path)), cloud_points_(cloud_points) {
  connect(&poll_, &QTimer::timeout, this, &MappingBench::Poll);
  connect(controller_, &ConsoleController::robotStatusChanged, this,
          [this](const LiveStatus& s) { lease_ = s.lease_held_by_me; });
}

MappingBench::~MappingBench() = default;

void MappingBench::Start() {
  waiting_.start();
  poll_.start(100);
}

void MappingBench::Poll() {
  if (started_) {
    if (!measuring_started_) {
      if (window_->sceneView()->cloudPoints() >= cloud_points_) {
        BeginMeasuring();
      } else if (driving_.elapsed() > 600000) {
        std::fprintf(stderr,
                     "classmate-console: --bench-mapping: the 3D map had %zu points after 10 minutes, not %zu\n",
                     window_->sceneView()->cloudPoints(), cloud_points_);
        QApplication::exit(1);
      }
      return;
    }
    if (measuring_.elapsed() >= static_cast<qint64>(seconds_ * 1000.0)) Finish();
    return;
  }
  // Driving needs the lease; measuring needs the engine's first snapshot.
  if (lease_ && controller_->latestSnapshot()) {
    Begin();
  } else if (waiting_.elapsed() > 60000) {
    std::fprintf(stderr, "classmate-console: --bench-mapping: the robot did not stream within 60 s\n");
    QApplication::exit(1);
  }
}

void MappingBench::Begin() {
  started_ = true;
  drive_ = std::make_unique<ScriptedDrive>(controller_, ScriptedDrive::ClassroomLoop(), /*repeat=*/true);
  drive_->Start();
  driving_.start();
  probe_ = std::make_unique<ResponsivenessProbe>(
      std::vector<QVTKOpenGLNativeWidget*>{window_->mapView()->vtkWidget(), window_->sceneView()->vtkWidget()});
  if (cloud_points_ == 0) BeginMeasuring();
}

void MappingBench::BeginMeasuring() {
  measuring_started_ = true;
  driving_before_ = driving_.elapsed() / 1000.0;
  probe_->Start();
  threads_at_start_ = ReadThreadCpuTimes();
  process_at_start_ = ReadProcessCpuSeconds();
  redraws_at_start_ = window_->mapView()->redraws();
  scene_redraws_at_start_ = window_->sceneView()->redraws();
  cloud_points_at_start_ = window_->sceneView()->cloudPoints();
  snapshots_at_start_ = controller_->snapshotsArrived();
  measuring_.start();
}

void MappingBench::Finish() {
  poll_.stop();
  probe_->Stop();
  const double wall = measuring_.elapsed() / 1000.0;
  const std::vector<ThreadCpuTime> now = ReadThreadCpuTimes();
  const double process = ReadProcessCpuSeconds() - process_at_start_;
  drive_->Stop();
  std::map<int, double> before;
  for (const auto& t : threads_at_start_) before[t.tid] = t.seconds;
  double engine = 0.0, gui = 0.0, render = 0.0;
  QJsonObject engine_threads, by_name;
  for (const auto& t : now) {
    const auto it = before.find(t.tid);
    const double used = t.seconds - (it != before.end() ? it->second : 0.0);
    const double percent = 100.0 * used / wall;
    if (IsEngineThread(t.name)) {
      engine += percent;
      engine_threads[QString::fromStdString(t.name)] = percent;
    }
    if (t.main) gui += percent;
    if (IsRenderThread(t.name)) render += percent;
    const QString key = t.main ? QStringLiteral("(gui thread)") : QString::fromStdString(t.name);
    by_name[key] = by_name[key].toDouble() + percent;
  }
  const auto last = controller_->latestSnapshot();
  const double redraw_hz = static_cast<double>(window_->mapView()->redraws() - redraws_at_start_) / wall;
  QJsonObject slam;
  if (last) {
    slam["scans"] = last->stats.scans;
    slam["nodes"] = last->stats.nodes;
    slam["submaps"] = last->stats.submaps;
    slam["loop_closures"] = last->stats.loop_closures + last->stats.global_closures;
    slam["scans_per_second"] = last->stats.scans_per_second;
    slam["latency_ms"] = last->stats.latency_ms;
    slam["latency_p99_ms"] = last->stats.latency_p99_ms;
    slam["occupied_cells"] = OccupiedCells(last.get());
  }
  QJsonObject out;
  out["world"] = controller_->worldPath();
  out["seconds"] = wall;
  out["map_redraws"] = static_cast<double>(window_->mapView()->redraws() - redraws_at_start_);
  out["map_redraw_hz"] = redraw_hz;
  out["scene_redraw_hz"] =
      static_cast<double>(window_->sceneView()->redraws() - scene_redraws_at_start_) / wall;
  out["snapshots_per_second"] = static_cast<double>(controller_->snapshotsArrived() - snapshots_at_start_) / wall;
  out["engine_cpu_percent"] = engine;
  out["engine_threads_cpu_percent"] = engine_threads;
  out["gui_thread_cpu_percent"] = gui;
  out["render_threads_cpu_percent"] = render;
  out["process_cpu_percent"] = 100.0 * process / wall;
  out["threads_cpu_percent"] = by_name;
  out["slam"] = slam;
  out["drive"] = QJsonObject{{"commands", static_cast<double>(drive_->commandsSent())},
                             {"goals_missed", drive_->goalsMissed()}};
  out["targets_met"] = redraw_hz >= 5.0 && engine <= 25.0;
  // Issue 12: what a user feels, with the live 3D map in the 3D view.
  QJsonObject responsiveness = probe_->Report();
  const auto cloud = controller_->latestCloud();
  responsiveness["cloud_points_at_start"] = static_cast<double>(cloud_points_at_start_);
  responsiveness["cloud_points_at_end"] = static_cast<double>(window_->sceneView()->cloudPoints());
  responsiveness["cloud_keyframes"] = cloud ? cloud->stats.keyframes : 0;
  responsiveness["driven_before_measuring_s"] = driving_before_;
  const double frame_p95 = responsiveness["frame_ms"].toObject()["p95"].toDouble(1e9);
  const double input_p95 = responsiveness["input_latency_ms"].toObject()["p95"].toDouble(1e9);
  responsiveness["targets_met"] = frame_p95 <= 33.0 && input_p95 <= 50.0;
  out["responsiveness"] = responsiveness;
  const QByteArray json = QJsonDocument(out).toJson(QJsonDocument::Indented);
  std::fwrite(json.constData(), 1, static_cast<std::size_t>(json.size()), stdout);
  std::fflush(stdout);

  int code = 0;
  QDir().mkpath(QFileInfo(json_path_).path());
  QSaveFile file(json_path_);
  if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit()) {
    std::fprintf(stderr, "classmate-console: cannot write %s\n", qPrintable(json_path_));
    code = 1;
  }
  const QFileInfo info(json_path_);
  SavePngAtomically(GrabWindow(window_), info.path() + "/" + info.completeBaseName() + ".png");
  QApplication::exit(code);
}

}  // namespace classmate::gui

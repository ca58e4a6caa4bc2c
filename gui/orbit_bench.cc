#include "gui/orbit_bench.h"

#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <cstdio>

#include "gui/main_window.h"
#include "gui/responsiveness_probe.h"
#include "gui/scene_view_3d.h"
#include "gui/screenshot.h"

namespace classmate::gui {

OrbitBench::OrbitBench(MainWindow* window, double seconds, QString json_path, QObject* parent)
    : QObject(parent), window_(window), seconds_(seconds), json_path_(std::move(json_path)) {
  tick_.setInterval(0);  // as fast as the view renders
  connect(&tick_, &QTimer::timeout, this, &OrbitBench::Frame);
}

OrbitBench::~OrbitBench() = default;

void OrbitBench::Start() {
  // The 3D view's renders only (the probe's wheel events go to it too: input latency while
  // orbiting).
  probe_ = std::make_unique<ResponsivenessProbe>(
      std::vector<QVTKOpenGLNativeWidget*>{window_->sceneView()->vtkWidget()}, /*input_period_ms=*/0);
  probe_->Start();
  clock_.start();
  tick_.start();
}

void OrbitBench::Frame() {
  if (clock_.elapsed() >= static_cast<qint64>(seconds_ * 1000.0)) {
    Finish();
    return;
  }
  window_->sceneView()->Orbit(2.0);
  window_->sceneView()->vtkWidget()->repaint();  // render now, not at the next paint event
  ++frames_;
}

void OrbitBench::Finish() {
  tick_.stop();
  probe_->Stop();
  const double wall = clock_.elapsed() / 1000.0;
  QJsonObject out = probe_->Report();
  out["points"] = static_cast<double>(window_->sceneView()->cloudPoints());
  out["frames"] = frames_;
  out["seconds"] = wall;
  out["frames_per_second"] = frames_ / wall;
  const QSize size = window_->sceneView()->size();
  out["view_size"] = QString("%1x%2").arg(size.width()).arg(size.height());
  out["target_met"] = frames_ / wall >= 20.0 && window_->sceneView()->cloudPoints() >= 1000000;
  const QByteArray json = QJsonDocument(out).toJson(QJsonDocument::Indented);
  std::fwrite(json.constData(), 1, static_cast<std::size_t>(json.size()), stdout);
  std::fflush(stdout);
  int code = 0;
  const QFileInfo info(json_path_);
  QDir().mkpath(info.path());
  QSaveFile file(json_path_);
  if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit()) {
    std::fprintf(stderr, "classmate-console: cannot write %s\n", qPrintable(json_path_));
    code = 1;
  }
  SavePngAtomically(GrabWindow(window_), info.path() + "/" + info.completeBaseName() + ".png");
  QApplication::exit(code);
}

}  // namespace classmate::gui

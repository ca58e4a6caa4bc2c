#pragma once
// `classmate-console --cloud ROOM.ply --bench-orbit SECONDS --bench-json OUT.json`:
// turns the 3D view's camera round the cloud shown, 2 degrees a frame, as
// fast as the view renders, for SECONDS, and measures the frames (each one
// a new camera: the cloud is projected again). Writes frames per second and
// the render times (ResponsivenessProbe) to OUT.json (and a screenshot
// beside it), prints them, and quits. Issue 13's "10^6 points at >= 20
// frames/s under Xvfb".

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>

namespace classmate::gui {

class MainWindow;
class ResponsivenessProbe;

class OrbitBench : public QObject {
  Q_OBJECT
 public:
  OrbitBench(MainWindow* window, double seconds, QString json_path, QObject* parent = nullptr);
  ~OrbitBench() override;
  void Start();

 private:
  void Frame();
  void Finish();

  MainWindow* window_;
  double seconds_;
  QString json_path_;
  QTimer tick_;
  QElapsedTimer clock_;
  int frames_ = 0;
  std::unique_ptr<ResponsivenessProbe> probe_;
};

}  // namespace classmate::gui

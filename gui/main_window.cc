#include "gui/main_window.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QPushButton>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>
#include <exception>
#include <new>

#include "engine/world/world_loader.h"
#include "gui/builtin_robot.h"
#include "gui/camera_view.h"
#include "gui/live_session.h"
#include "gui/map_view_2d.h"
#include "gui/robot_link.h"
#include "gui/teleop.h"
#include "gui/scene_view_3d.h"
#include "gui/screenshot.h"

namespace classmate::gui {

MainWindow::MainWindow(QString worlds_dir, QWidget* parent)
    : QMainWindow(parent), worlds_dir_(std::move(worlds_dir)) {
  setWindowTitle(tr("Classmate console"));

  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  banner_ = new QLabel(central);
  banner_->setWordWrap(true);
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  banner_->setStyleSheet(
      "QLabel { background: #fde2e1; color: #8a1c14; padding: 8px; font-weight: bold; }");
  banner_->hide();
  layout->addWidget(banner_);

  auto* splitter = new QSplitter(Qt::Horizontal, central);
  map_view_ = new MapView2D(splitter);
  scene_view_ = new SceneView3D(splitter);
  splitter->addWidget(map_view_);
  splitter->addWidget(scene_view_);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  layout->addWidget(splitter, 1);
  setCentralWidget(central);

  status_ = new QLabel(this);
  statusBar()->addPermanentWidget(status_);
  BuildMenus();
}

MainWindow::~MainWindow() {
  // Stop the link's io thread before the widgets its signals reach go away.
  DetachRobot();
}

bool MainWindow::StartBuiltinRobot(std::uint64_t seed) {
  DetachRobot();
  if (!world_) return false;
  builtin_seed_ = seed;
  net::ClientConfig link;
  link.name = "classmate-console";
  try {
    builtin_ = std::make_unique<BuiltinRobot>(*world_, seed);
  } catch (const std::exception& e) {
    ShowError(tr("The built-in robot did not start: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  link.port = builtin_->port();
  link.pairing_key = builtin_->pairing_key();
  link.acquire_lease = true;  // our own robot: this console drives it
  auto owned = std::move(builtin_);  // AttachRobot detaches, which would drop it
  AttachRobot(std::make_unique<RobotLink>(link), world_->robot_start);
  builtin_ = std::move(owned);
  return true;
}

void MainWindow::DetachRobot() {
  if (!link_) {
    builtin_.reset();
    return;
  }
  link_->Stop();
  map_view_->SetStartingChildrenVisible(true);
  scene_view_->SetStartingChildrenVisible(true);
  delete live_;
  live_ = nullptr;
  delete teleop_;
  teleop_ = nullptr;
  link_.reset();
  builtin_.reset();
}

void MainWindow::AttachRobot(std::unique_ptr<RobotLink> link, const Rigid2& map_from_odom) {
  DetachRobot();
  if (!link) return;
  link_ = std::move(link);
  if (camera_view_ == nullptr) {
    auto* dock = new QDockWidget(tr("Camera"), this);
    dock->setObjectName("camera_dock");
    camera_view_ = new CameraView(dock);
    dock->setWidget(camera_view_);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    BuildRobotToolbar();
  }
  map_view_->SetStartingChildrenVisible(false);
  scene_view_->SetStartingChildrenVisible(false);
  live_ = new LiveSession(link_.get(), map_view_, scene_view_, camera_view_, map_from_odom, this);
  teleop_ = new Teleop(link_.get(), this);
  connect(link_.get(), &RobotLink::linkStateChanged, this,
          [this](const QString& state, const QString& reason) {
            link_label_->setText(tr("Link %1: %2").arg(link_->endpoint(), state));
            if (!reason.isEmpty()) statusBar()->showMessage(reason, 8000);
          });
  connect(link_.get(), &RobotLink::statusReceived, this, &MainWindow::ShowStatus);
  connect(link_.get(), &RobotLink::eventReceived, this,
          [this](const QString& severity, const QString& code, const QString& text) {
            statusBar()->showMessage(tr("Robot %1 (%2): %3").arg(severity, code, text), 8000);
          });
  link_label_->setText(tr("Link %1: connecting").arg(link_->endpoint()));
  link_->Start();
}

void MainWindow::BuildRobotToolbar() {
  QToolBar* bar = addToolBar(tr("Robot"));
  bar->setObjectName("robot_toolbar");
  auto* estop = new QPushButton(tr("STOP"), bar);
  estop->setToolTip(tr("Emergency stop (Space). Latched until released."));
  estop->setStyleSheet("QPushButton { background: #c62828; color: white; font-weight: bold;"
                       " padding: 4px 18px; border-radius: 4px; }");
  connect(estop, &QPushButton::clicked, this,
          [this] { link_->client().EngageEstop("STOP button on the console"); });
  bar->addWidget(estop);
  bar->addAction(tr("Release stop"), this, [this] { link_->client().ReleaseEstop(); });
  bar->addSeparator();
  bar->addAction(tr("Take control"), this, [this] { link_->client().AcquireLease(); });
  bar->addAction(tr("Give up control"), this, [this] { link_->client().ReleaseLease(); });
  bar->addSeparator();
  link_label_ = new QLabel(bar);
  bar->addWidget(link_label_);
  robot_label_ = new QLabel(bar);
  robot_label_->setContentsMargins(12, 0, 0, 0);
  bar->addWidget(robot_label_);
}

void MainWindow::ShowStatus(const LiveStatus& s) {
  QString text = tr("Robot: %1, %2 m/s, battery %3 %")
                     .arg(s.mode)
                     .arg(s.linear_velocity, 0, 'f', 2)
                     .arg(qRound(100 * s.battery_fraction));
  if (s.estop_latched) text += tr(" — STOPPED: %1").arg(s.estop_reason);
  text += s.lease_held_by_me ? tr(" — you drive (arrow keys)")
          : s.lease_held      ? tr(" — another console drives")
                              : tr(" — nobody drives");
  robot_label_->setText(text);
}

void MainWindow::BuildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open world..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open world"), worlds_dir_,
                                                      tr("Worlds (*.yaml)"));
    if (!path.isEmpty()) OpenWorld(path);
  });
  open->setShortcut(QKeySequence::Open);
  file->addAction(tr("Save &screenshot..."), this, &MainWindow::SaveScreenshotInteractive);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Reset views"), this, [this] {
    map_view_->ResetView();
    scene_view_->ResetView();
  });

  QToolBar* bar = addToolBar(tr("World"));
  bar->setObjectName("world_toolbar");
  bar->addWidget(new QLabel(tr("World: "), bar));
  world_picker_ = new QComboBox(bar);
  for (const QFileInfo& f : QDir(worlds_dir_).entryInfoList({"*.yaml"}, QDir::Files, QDir::Name)) {
    world_picker_->addItem(f.completeBaseName(), f.absoluteFilePath());
  }
  bar->addWidget(world_picker_);
  connect(world_picker_, qOverload<int>(&QComboBox::activated), this,
          [this](int index) { OpenWorld(world_picker_->itemData(index).toString()); });
}

bool MainWindow::OpenWorld(const QString& path) {
  try {
    auto loaded = std::make_unique<world::World>(world::LoadWorldFile(path.toStdString()));
    world_ = std::move(loaded);
  } catch (const world::WorldFormatError& e) {  // names file, line and field
    ShowError(tr("Could not open the world: %1").arg(QString::fromStdString(e.what())));
    return false;
  } catch (const std::bad_alloc&) {
    ShowError(tr("Could not open the world %1: out of memory").arg(path));
    return false;
  } catch (const std::exception& e) {
    ShowError(tr("Could not open the world %1: %2").arg(path, QString::fromStdString(e.what())));
    return false;
  }
  last_error_.clear();
  banner_->hide();
  const bool restart_builtin = builtin_ != nullptr;
  map_view_->SetWorld(*world_);
  scene_view_->SetWorld(*world_);
  if (restart_builtin) StartBuiltinRobot(builtin_seed_);
  const Eigen::Vector2d size = world_->Bounds().sizes();
  status_->setText(tr("%1 — %2 m × %3 m, %4 children")
                       .arg(QString::fromStdString(world_->name))
                       .arg(size.x(), 0, 'f', 1)
                       .arg(size.y(), 0, 'f', 1)
                       .arg(world_->children.size()));
  const int index = world_picker_->findData(QFileInfo(path).absoluteFilePath());
  if (index >= 0) world_picker_->setCurrentIndex(index);
  return true;
}

void MainWindow::ShowError(const QString& message) {
  last_error_ = message;
  banner_->setText(message);
  banner_->show();
  statusBar()->showMessage(message, 10000);
}

void MainWindow::SaveScreenshotInteractive() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"),
                                                    QDir::homePath() + "/classmate.png",
                                                    tr("PNG images (*.png)"));
  if (path.isEmpty()) return;
  const QString error = SavePngAtomically(GrabWindow(this), path);
  if (!error.isEmpty()) ShowError(tr("Could not save the screenshot: %1").arg(error));
}

}  // namespace classmate::gui

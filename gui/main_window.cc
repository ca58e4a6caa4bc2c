#include "gui/main_window.h"

#include <algorithm>
#include <iterator>

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QEvent>
#include <QTimer>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QSettings>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include <memory>

#include "engine/cloud/cloud_mapper.h"
#include "engine/perception/live_perception.h"
#include "engine/slam/slam_snapshot.h"
#include "engine/world/world.h"
#include "gui/camera_view.h"
#include "gui/detection_markers.h"
#include "gui/connect_dialog.h"
#include "gui/console_controller.h"
#include "gui/language.h"
#include "gui/map_menu.h"
#include "gui/map_view_2d.h"
#include "gui/navigation_session.h"
#include "gui/navigation_toolbar.h"
#include "gui/mode_toolbar.h"
#include "gui/robot_toolbar.h"
#include "gui/safety_banner.h"
#include "gui/scene_view_3d.h"
#include "gui/site_autosave.h"
#include "gui/site_document.h"
#include "gui/site_panel.h"
#include "gui/site_toolbar.h"
#include "gui/screenshot.h"
#include "gui/slam_status.h"
#include "gui/teleop.h"

namespace classmate::gui {

MainWindow::MainWindow(ConsoleController* controller, QString worlds_dir, QWidget* parent)
    : QMainWindow(parent), controller_(controller), worlds_dir_(std::move(worlds_dir)) {
  BuildUi();
  teleop_ = new Teleop(controller_, this);
  ConnectController();
  OnWorldChanged();
}

// Every widget, in the language installed now. Rebuild() runs it again after
// a language change; the connections to the controller (ConnectController)
// stay, and reach the new widgets through the members.
void MainWindow::BuildUi() {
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
  // STOP: large, at the top right of every layout, whatever the toolbars
  // show; Space does the same (Teleop).
  auto* top = new QHBoxLayout;
  top->setContentsMargins(0, 0, 0, 0);
  auto* banners = new QVBoxLayout;
  banners->setSpacing(0);
  safety_banner_ = new SafetyBanner(central);
  banners->addWidget(safety_banner_);
  banners->addWidget(banner_);
  top->addLayout(banners, 1);
  stop_button_ = new QPushButton(tr("STOP"), central);
  stop_button_->setObjectName("stop_button");
  stop_button_->setToolTip(tr("Stop the robot at once (Space). It stays stopped until you release it."));
  stop_button_->setMinimumSize(150, 48);
  stop_button_->setStyleSheet("QPushButton { background: #c62828; color: white; font-weight: bold; font-size: 20px;"
                              " border-radius: 6px; margin: 4px; }"
                              "QPushButton:pressed { background: #8e0000; }");
  connect(stop_button_, &QPushButton::clicked, this, [this] {
    if (RobotLink* link = controller_->link()) link->client().EngageEstop("STOP button on the console");
  });
  top->addWidget(stop_button_, 0, Qt::AlignRight | Qt::AlignTop);
  layout->addLayout(top);

  auto* splitter = new QSplitter(Qt::Horizontal, central);
  map_view_ = new MapView2D(splitter);
  scene_view_ = new SceneView3D(splitter);
  splitter->addWidget(map_view_);
  splitter->addWidget(scene_view_);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  layout->addWidget(splitter, 1);
  setCentralWidget(central);

  // The world's summary is static: a message (an error, a robot event, where
  // the map was saved) takes its place for a while, rather than squeezing
  // in beside the map file's state and the SLAM engine's, which stay.
  world_label_ = new QLabel(this);
  statusBar()->addWidget(world_label_, 1);
  map_label_ = new QLabel(this);
  statusBar()->addPermanentWidget(map_label_);
  slam_label_ = new QLabel(this);
  statusBar()->addPermanentWidget(slam_label_);
  BuildMenus();
  BuildWorldToolbar();
  mode_toolbar_ = new ModeToolbar(controller_, map_menu_, this);
  addToolBar(mode_toolbar_);
  navigation_toolbar_ = new NavigationToolbar(controller_, map_view_, this);
  addToolBar(navigation_toolbar_);
  connect(navigation_toolbar_, &NavigationToolbar::problem, this, [this](const QString& m) {
    statusBar()->showMessage(m, 10000);
  });
  BuildSiteTools();
  ApplyLayout();
}

namespace {
const char* LayoutName(ConsoleLayout l) { return l == ConsoleLayout::kTeacher ? "teacher" : "engineer"; }
}  // namespace

ConsoleLayout MainWindow::SavedLayout() {
  return QSettings().value("layout", "teacher").toString() == "engineer" ? ConsoleLayout::kEngineer
                                                                         : ConsoleLayout::kTeacher;
}

void MainWindow::SetLayout(ConsoleLayout layout, bool remember) {
  QSettings settings;
  if (remember) settings.setValue(QString("window/%1").arg(LayoutName(layout_)), saveState());
  layout_ = layout;
  remember_layout_ = remember;
  if (remember) settings.setValue("layout", LayoutName(layout));
  (layout == ConsoleLayout::kTeacher ? teacher_action_ : engineer_action_)->setChecked(true);
  ApplyLayout();
  const QByteArray state = settings.value(QString("window/%1").arg(LayoutName(layout))).toByteArray();
  if (!state.isEmpty()) restoreState(state);
  ApplyLayout();  // what the layout must show, whatever the arrangement kept
}

void MainWindow::ApplyLayout() {
  const bool engineer = layout_ == ConsoleLayout::kEngineer;
  scene_view_->setVisible(engineer);
  slam_label_->setVisible(engineer);
  if (QDockWidget* camera = findChild<QDockWidget*>("camera_dock")) camera->setVisible(engineer);
  if (QDockWidget* places = findChild<QDockWidget*>("site_dock")) places->setVisible(true);
  // Bigger buttons for the teacher.
  const QSize icon = engineer ? QSize(16, 16) : QSize(28, 28);
  for (QToolBar* bar : findChildren<QToolBar*>(QString(), Qt::FindDirectChildrenOnly)) {
    bar->setIconSize(icon);
    bar->setStyleSheet(engineer ? QString() : QString("QToolButton { font-size: 15px; padding: 6px; }"));
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (remember_layout_) QSettings().setValue(QString("window/%1").arg(LayoutName(layout_)), saveState());
  QMainWindow::closeEvent(event);
}

void MainWindow::changeEvent(QEvent* event) {
  QMainWindow::changeEvent(event);
  if (event->type() == QEvent::LanguageChange && map_view_ != nullptr) Rebuild();
}

void MainWindow::Rebuild() {
  const bool ground_truth = ground_truth_action_->isChecked();
  const QString banner = bannerText();
  const QByteArray state = saveState();
  // Menus, toolbars, docks, the status bar and the views go; new ones in the new language come.
  delete map_menu_;
  map_menu_ = nullptr;
  setMenuBar(new QMenuBar(this));
  setStatusBar(new QStatusBar(this));
  for (QToolBar* bar : findChildren<QToolBar*>(QString(), Qt::FindDirectChildrenOnly)) delete bar;
  for (QDockWidget* dock : findChildren<QDockWidget*>(QString(), Qt::FindDirectChildrenOnly)) delete dock;
  camera_view_ = nullptr;
  robot_toolbar_ = nullptr;
  BuildUi();  // setCentralWidget deletes the old views
  OnWorldChanged();
  SetGroundTruthVisible(ground_truth);
  if (controller_->hasSession() && controller_->link()) OnSessionStarted(controller_->link()->endpoint());
  if (const auto latest = controller_->latestSnapshot()) {
    map_view_->ShowSnapshot(*latest);
    scene_view_->ShowSnapshot(latest);
    slam_label_->setText(DescribeSlam(*latest, controller_->maps().name()));
  }
  if (const auto cloud = controller_->latestCloud()) scene_view_->ShowCloud(cloud->points);
  if (const auto seen = controller_->latestPerception()) ShowPerception(*seen);
  map_label_->setText(DescribeMapFile(controller_->maps(), controller_->mapActivity()));
  restoreState(state);
  if (!banner.isEmpty()) ShowError(banner);
}

MainWindow::~MainWindow() = default;

void MainWindow::ConnectController() {
  ConsoleController* c = controller_;
  connect(c, &ConsoleController::worldChanged, this, &MainWindow::OnWorldChanged);
  connect(c, &ConsoleController::sessionStarted, this, &MainWindow::OnSessionStarted);
  connect(c, &ConsoleController::runtimeStarted, this, &MainWindow::OnRuntimeStarted);
  connect(c, &ConsoleController::sessionStopped, this, [this] {
    safety_banner_->Clear();
    map_view_->ClearSnapshot();
    scene_view_->ClearSnapshot();
    slam_label_->clear();
  });
  connect(c, &ConsoleController::snapshotReady, this,
          [this](std::shared_ptr<const slam::SlamSnapshot> s) {
            map_view_->ShowSnapshot(*s);
            scene_view_->ShowSnapshot(s);
            slam_label_->setText(DescribeSlam(*s, controller_->maps().name()));
          });
  connect(c, &ConsoleController::mapStateChanged, this, [this] {
    map_label_->setText(DescribeMapFile(controller_->maps(), controller_->mapActivity()));
    map_label_->setToolTip(QDir::toNativeSeparators(controller_->maps().file()));
  });
  connect(c, &ConsoleController::mapSaved, this, [this](const QString& native, const QString& ros_yaml) {
    banner_->hide();  // what went wrong before is mended
    statusBar()->showMessage(tr("Map saved to %1 (and for ROS map_server %2)")
                                 .arg(QDir::toNativeSeparators(native), QFileInfo(ros_yaml).fileName()),
                             10000);
  });
  connect(c, &ConsoleController::mapOpened, this, [this] {
    banner_->hide();  // what went wrong before is mended
    statusBar()->clearMessage();
  });
  // The camera's obstacles (the navigator's depth layer) twice a second.
  auto* camera_obstacles = new QTimer(this);
  connect(camera_obstacles, &QTimer::timeout, this, [this] {
    const NavigationSession* nav = controller_->navigation();
    if (nav == nullptr) return;
    std::vector<Eigen::Vector2d> cells;
    for (const nav::DepthMark& m : nav->cameraObstacles()) cells.push_back(m.at);
    map_view_->ShowCameraObstacles(cells);
    // Perception has gone quiet (the camera stopped, the link is down): its markers are not news.
    if (perception_shown_.isValid() && perception_shown_.elapsed() > kStaleDetectionsMs) {
      perception_shown_.invalidate();
      map_view_->ShowDetections({});
      scene_view_->ShowDetections({});
    }
  });
  camera_obstacles->start(500);
  connect(c, &ConsoleController::cloudReady, this,
          [this](std::shared_ptr<const cloud::CloudSnapshot> cloud) { scene_view_->ShowCloud(cloud->points); });
  connect(c, &ConsoleController::sessionStopped, this, [this] { scene_view_->ShowCloud(nullptr); });
  connect(c, &ConsoleController::perceptionReady, this,
          [this](std::shared_ptr<const perception::PerceptionSnapshot> p) { ShowPerception(*p); });
  connect(c, &ConsoleController::cameraFrameReady, this, [this](std::shared_ptr<const RgbdFrame> f) {
    if (camera_view_) camera_view_->SetFrame(*f);
  });
  connect(c, &ConsoleController::errorOccurred, this, &MainWindow::ShowError);
  connect(c, &ConsoleController::linkStateChanged, this, [this](const QString& state, const QString& reason) {
    if (robot_toolbar_ && controller_->link()) robot_toolbar_->ShowLinkState(controller_->link()->endpoint(), state);
    if (!reason.isEmpty()) statusBar()->showMessage(reason, 8000);
    safety_banner_->ShowLinkState(state, reason);
  });
  connect(c, &ConsoleController::robotStatusChanged, this, [this](const LiveStatus& s) {
    if (robot_toolbar_) robot_toolbar_->ShowStatus(s);
    safety_banner_->ShowStatus(s);
  });
  connect(c, &ConsoleController::robotEvent, this,
          [this](const QString& severity, const QString& code, const QString& text) {
            statusBar()->showMessage(tr("Robot %1 (%2): %3").arg(severity, code, text), 8000);
          });
}

void MainWindow::BuildSiteTools() {
  // On the left, beside the map it draws on: the top row is full at 1280 px.
  site_toolbar_ = new SiteToolbar(controller_, map_view_, this);
  addToolBar(Qt::LeftToolBarArea, site_toolbar_);
  auto* dock = new QDockWidget(tr("Places and zones"), this);
  dock->setObjectName("site_dock");
  site_panel_ = new SitePanel(controller_->site(), dock);
  site_panel_->setMaximumWidth(360);  // a side list: the map and the 3D view keep the room
  dock->setWidget(site_panel_);
  // Right, under the camera once a robot streams: the map keeps the width.
  addDockWidget(Qt::RightDockWidgetArea, dock);
  resizeDocks({dock}, {260}, Qt::Horizontal);
  const auto show_problem = [this](const QString& m) { statusBar()->showMessage(m, 10000); };
  connect(site_toolbar_, &SiteToolbar::problem, this, show_problem);
  connect(site_panel_, &SitePanel::problem, this, show_problem);
  connect(site_panel_, &SitePanel::goToRequested, this, [this](double x, double y, double heading) {
    navigation_toolbar_->GoTo(x, y, heading);
  });
  connect(site_panel_, &SitePanel::missionRequested, this, [this](const nav::Mission& mission) {
    navigation_toolbar_->Start(mission);
  });
  SiteDocument* site = controller_->site();
  connect(site, &SiteDocument::changed, this, [this, site] { map_view_->ShowSite(site->site()); });
  map_view_->ShowSite(site->site());
}

void MainWindow::OnRuntimeStarted() {
  banner_->hide();  // a new mode runs: what a failed open or save said is past
  map_view_->ClearSnapshot();
  scene_view_->ClearSnapshot();
  slam_label_->setText(tr("SLAM: starting"));
}

void MainWindow::OnSessionStarted(const QString& endpoint) {
  if (camera_view_ == nullptr) {
    auto* dock = new QDockWidget(tr("Camera"), this);
    dock->setObjectName("camera_dock");
    camera_view_ = new CameraView(dock);
    dock->setWidget(camera_view_);
    addDockWidget(Qt::RightDockWidgetArea, dock);
    robot_toolbar_ = new RobotToolbar(controller_, this);
    addToolBar(robot_toolbar_);
    ApplyLayout();
  }
  robot_toolbar_->ShowLinkState(endpoint, tr("connecting"));
}

void MainWindow::OnWorldChanged() {
  const world::World* w = controller_->world();
  map_view_->SetGroundTruth(w);
  scene_view_->SetGroundTruth(w);
  ground_truth_action_->setEnabled(w != nullptr);
  if (!w) {
    world_label_->setText(tr("no world loaded"));
    return;
  }
  banner_->hide();
  SelectWorldInPicker();
  const Eigen::Vector2d size = w->Bounds().sizes();
  world_label_->setText(tr("%1 — %2 m × %3 m, %4 children")
                            .arg(QString::fromStdString(w->name))
                            .arg(size.x(), 0, 'f', 1)
                            .arg(size.y(), 0, 'f', 1)
                            .arg(w->children.size()));
}

void MainWindow::BuildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open world..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open world"), worlds_dir_,
                                                      tr("Worlds (*.yaml)"));
    if (!path.isEmpty()) OpenWorldAsking(path);
  });
  open->setShortcut(QKeySequence::Open);
  QAction* connect_robot = file->addAction(tr("&Connect to robot…"), this, &MainWindow::ConnectInteractive);
  connect_robot->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
  connect_robot->setToolTip(tr("A robot on the network, or the built-in simulated robot"));
  file->addAction(tr("Save &screenshot..."), this, &MainWindow::SaveScreenshotInteractive);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  map_menu_ = new MapMenu(controller_, this);
  menuBar()->addMenu(map_menu_);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Reset views"), this, [this] {
    map_view_->ResetView();
    scene_view_->ResetView();
  });
  view->addSeparator();
  ground_truth_action_ = view->addAction(tr("&Ground truth overlay"));
  ground_truth_action_->setToolTip(
      tr("The world file's floor plan, children and places over the SLAM map (simulated robots)"));
  ground_truth_action_->setCheckable(true);
  ground_truth_action_->setShortcut(QKeySequence(tr("Ctrl+G")));
  connect(ground_truth_action_, &QAction::toggled, this, [this](bool on) {
    map_view_->SetGroundTruthVisible(on);
    scene_view_->SetGroundTruthVisible(on);
  });
  QAction* cloud = view->addAction(tr("3D &map from the camera"));
  cloud->setToolTip(tr("The room's colour point cloud, built from the robot's camera, in the 3D view"));
  cloud->setCheckable(true);
  cloud->setChecked(true);
  connect(cloud, &QAction::toggled, this, [this](bool on) { scene_view_->SetCloudVisible(on); });
  QAction* detections = view->addAction(tr("&Detections in 3D and on the camera"));
  detections->setToolTip(tr("Perception's obstacles as labelled boxes in the 3D view, and the detector's boxes "
                            "on the camera image"));
  detections->setCheckable(true);
  detections->setChecked(true);
  connect(detections, &QAction::toggled, this, [this](bool on) {
    scene_view_->SetDetectionsVisible(on);
    if (camera_view_) camera_view_->SetBoxesVisible(on);
  });
  QMenu* layouts = view->addMenu(tr("Lay&out"));
  auto* layout_group = new QActionGroup(layouts);
  teacher_action_ = layouts->addAction(tr("&Teacher"), this, [this] { SetLayout(ConsoleLayout::kTeacher); });
  teacher_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
  teacher_action_->setToolTip(tr("The map, the places and the big buttons"));
  engineer_action_ = layouts->addAction(tr("&Engineer"), this, [this] { SetLayout(ConsoleLayout::kEngineer); });
  engineer_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_2));
  engineer_action_->setToolTip(tr("Every view: the 3D point cloud, the camera, the SLAM statistics"));
  for (QAction* a : {teacher_action_, engineer_action_}) {
    a->setCheckable(true);
    layout_group->addAction(a);
  }
  (layout_ == ConsoleLayout::kTeacher ? teacher_action_ : engineer_action_)->setChecked(true);
  QMenu* languages = view->addMenu(tr("&Language"));
  auto* language_group = new QActionGroup(languages);
  for (const Language& language : AvailableLanguages()) {
    QAction* a = languages->addAction(language.native_name);  // each in its own language
    a->setCheckable(true);
    a->setChecked(language.code == CurrentLanguage());
    language_group->addAction(a);
    connect(a, &QAction::triggered, this, [code = language.code] {
      // Queued: the menu that sent this is rebuilt by the change.
      QTimer::singleShot(0, [code] {
        if (InstallLanguage(code)) SaveLanguage(code);
      });
    });
  }
  QMenu* layers = view->addMenu(tr("Map la&yers"));
  const std::pair<MapLayer, QString> kLayers[] = {{MapLayer::kMap, tr("SLAM map")},
                                                  {MapLayer::kTrajectory, tr("Trajectory")},
                                                  {MapLayer::kScan, tr("Laser scan")},
                                                  {MapLayer::kRobot, tr("Robot")},
                                                  {MapLayer::kCamera, tr("Camera obstacles")},
                                                  {MapLayer::kDetections, tr("Detected obstacles and children")}};
  for (const auto& [layer, name] : kLayers) {
    QAction* a = layers->addAction(name);
    a->setCheckable(true);
    a->setChecked(true);
    connect(a, &QAction::toggled, this, [this, l = layer](bool on) { map_view_->SetLayerVisible(l, on); });
  }
}

// Perception's result: markers on the map and boxes in the 3D view (drawn
// with the next snapshot), the detector's boxes on the frame they were found in.
void MainWindow::ShowPerception(const perception::PerceptionSnapshot& p) {
  perception_shown_.start();
  const std::vector<DetectionMarker> markers = MarkersOf(p);
  map_view_->ShowDetections(markers);
  // The 3D view shows what was recognised: its cloud shows the rest, and
  // every box costs its frames (Mesa's software renderer).
  std::vector<DetectionMarker> recognised;
  std::copy_if(markers.begin(), markers.end(), std::back_inserter(recognised),
               [](const DetectionMarker& m) { return !m.label.isEmpty(); });
  scene_view_->ShowDetections(recognised);
  if (camera_view_ && p.frame) camera_view_->ShowDetections(*p.frame, CameraBoxesOf(p));
}

void MainWindow::BuildWorldToolbar() {
  QToolBar* bar = addToolBar(tr("World"));
  bar->setObjectName("world_toolbar");
  bar->addWidget(new QLabel(tr("World: "), bar));
  world_picker_ = new QComboBox(bar);
  for (const QFileInfo& f : QDir(worlds_dir_).entryInfoList({"*.yaml"}, QDir::Files, QDir::Name)) {
    world_picker_->addItem(f.completeBaseName(), f.absoluteFilePath());
  }
  world_picker_->setCurrentIndex(-1);
  bar->addWidget(world_picker_);
  connect(world_picker_, qOverload<int>(&QComboBox::activated), this,
          [this](int index) { OpenWorldAsking(world_picker_->itemData(index).toString()); });
}

// The picker names the world loaded, also one from outside the worlds
// folder (--world, File > Open world): it is added to the list.
void MainWindow::SelectWorldInPicker() {
  if (controller_->worldPath().isEmpty()) return;
  const QString path = QFileInfo(controller_->worldPath()).absoluteFilePath();
  int index = world_picker_->findData(path);
  if (index < 0) {
    world_picker_->addItem(QFileInfo(path).completeBaseName(), path);
    index = world_picker_->count() - 1;
  }
  world_picker_->setCurrentIndex(index);
}

void MainWindow::OpenWorldAsking(const QString& path) {
  auto open = [this, path] { controller_->OpenWorld(path); };
  if (controller_->builtinRobotRunning()) {
    map_menu_->IfChangesMayGo(tr("Open the world %1").arg(QFileInfo(path).completeBaseName()), open);
  } else {
    open();
  }
  SelectWorldInPicker();  // if cancelled
}

void MainWindow::ConnectInteractive() {
  auto* dialog = new ConnectDialog(this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog] { Connect(*dialog); });
  dialog->open();
}

void MainWindow::Connect(const ConnectDialog& dialog) {
  const bool builtin = dialog.builtinChosen();
  const net::ClientConfig config = dialog.config();
  map_menu_->IfChangesMayGo(tr("Connect to another robot"), [this, builtin, config] {
    controller_->Stop();
    if (builtin) {
      if (controller_->world() == nullptr) controller_->OpenWorld(worlds_dir_ + "/classroom.yaml");
      controller_->StartBuiltinRobot(1);
    } else {
      controller_->ConnectToRobot(config);
    }
  });
}

void MainWindow::OfferRecovery() {
  SiteAutosave* autosave = controller_->autosave();
  if (autosave == nullptr) return;
  PendingRecovery pending;
  QString error;
  if (!autosave->Pending(&pending, &error)) {
    if (!error.isEmpty()) {  // set aside, never lost
      const QString aside = autosave->path() + ".damaged";
      QFile::remove(aside);
      QFile::rename(autosave->path(), aside);
      ShowError(tr("Places and zones kept for recovery could not be read (%1); the file is kept as %2.")
                    .arg(error, QDir::toNativeSeparators(aside)));
    }
    autosave->Arm();
    return;
  }
  const nav::MapSidecar& site = pending.site;
  const int zones = static_cast<int>(site.zones.no_go.size() + site.zones.speed.size() + site.zones.walls.size());
  const QString map = pending.map_file.isEmpty() ? tr("a map that was not saved") : QFileInfo(pending.map_file).fileName();
  auto* box = new QMessageBox(QMessageBox::Question, tr("Recover your changes?"),
                              tr("The console closed before these changes were saved: %1 places and %2 zones or "
                                 "walls, drawn on %3 (%4). Recover them?")
                                  .arg(site.places.size())
                                  .arg(zones)
                                  .arg(map, QLocale().toString(pending.written, QLocale::ShortFormat)),
                              QMessageBox::NoButton, this);
  box->setObjectName("recovery_box");
  QPushButton* recover = box->addButton(tr("Recover"), QMessageBox::AcceptRole);
  box->addButton(tr("Discard"), QMessageBox::DestructiveRole);
  box->setAttribute(Qt::WA_DeleteOnClose);
  connect(box, &QMessageBox::buttonClicked, this, [this, autosave, pending, recover](QAbstractButton* button) {
    if (button == recover) {
      const auto apply = [this, autosave, pending] {
        const QString problem = autosave->Recover(pending);
        if (!problem.isEmpty()) ShowError(tr("Could not recover the places and zones: %1").arg(problem));
      };
      // Edits drawn on a saved map go back onto that map: open it first.
      const bool other_map = !pending.map_file.isEmpty() && QFileInfo::exists(pending.map_file) &&
                             QFileInfo(pending.map_file) != QFileInfo(controller_->maps().file());
      if (!other_map) {
        apply();
        return;
      }
      auto once = std::make_shared<QMetaObject::Connection>();
      *once = connect(controller_, &ConsoleController::mapOpened, this, [once, apply] {
        QObject::disconnect(*once);
        apply();
      });
      if (!controller_->OpenMap(pending.map_file, slam::SlamMode::kLocalization)) {
        QObject::disconnect(*once);
        apply();  // onto the current map, rather than lose them
      }
    } else {
      autosave->Discard();
    }
  });
  box->open();
}

void MainWindow::SetGroundTruthVisible(bool visible) { ground_truth_action_->setChecked(visible); }

QString MainWindow::slamStatusText() const { return slam_label_->text(); }

QString MainWindow::mapStatusText() const { return map_label_->text(); }

QString MainWindow::bannerText() const { return banner_->isHidden() ? QString() : banner_->text(); }

void MainWindow::ShowError(const QString& message) {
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

#include "gui/main_window.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include "engine/world/world_loader.h"
#include "gui/map_view_2d.h"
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

MainWindow::~MainWindow() = default;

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
  } catch (const world::WorldFormatError& e) {
    ShowError(tr("Could not open the world: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  last_error_.clear();
  banner_->hide();
  map_view_->SetWorld(*world_);
  scene_view_->SetWorld(*world_);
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

#include "gui/map_menu.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <memory>

#include "gui/console_controller.h"
#include "gui/recent_maps.h"

namespace classmate::gui {

MapMenu::MapMenu(ConsoleController* controller, QWidget* parent)
    : QMenu(tr("&Map"), parent), controller_(controller) {
  addAction(tr("&New map"), this, [this] {
    IfChangesMayGo(tr("Start a new map"), [this] { controller_->NewMap(); });
  });
  addAction(tr("&Open map…"), this, &MapMenu::OpenInteractive);
  recent_ = addMenu(tr("&Recent maps"));
  connect(recent_, &QMenu::aboutToShow, this, &MapMenu::FillRecent);
  addSeparator();
  save_ = addAction(tr("&Save map"), this, [this] { Save(); });
  save_->setShortcut(QKeySequence::Save);
  save_as_ = addAction(tr("Save map &as…"), this, [this] { SaveAs(); });
  addSeparator();
  export_masks_ = addAction(tr("Export &masks…"), this, &MapMenu::ExportMasksInteractive);
  export_masks_->setToolTip(
      tr("Write the no-go and slow zones as Nav2 keepout and speed masks (also done on every save)"));
  export_cloud_ = addAction(tr("Export &3D map…"), this, &MapMenu::ExportCloudInteractive);
  export_cloud_->setToolTip(tr("Write the camera's 3D map of the room as a PLY point cloud"));
  // Remembered here: the controller knows no settings.
  connect(controller_, &ConsoleController::mapOpened, this, [](const QString& path) { RememberMap(path); });
  connect(controller_, &ConsoleController::mapSaved, this, [](const QString& native) { RememberMap(native); });
  connect(controller_, &ConsoleController::mapStateChanged, this, &MapMenu::Update);
  connect(controller_, &ConsoleController::sessionStarted, this, &MapMenu::Update);
  connect(controller_, &ConsoleController::sessionStopped, this, &MapMenu::Update);
  connect(this, &QMenu::aboutToShow, this, &MapMenu::Update);  // a map came with a snapshot since
  Update();
}

void MapMenu::Update() {
  save_->setEnabled(controller_->CanSave());
  save_as_->setEnabled(controller_->CanSave());
  recent_->setEnabled(!RecentMaps().isEmpty());
  export_masks_->setEnabled(controller_->latestSnapshot() || controller_->maps().grid());
}

QString MapMenu::Suggestion(const QString& suffix) const {
  const QString file = controller_->maps().file();
  return file.isEmpty() ? QDir::homePath() + "/classroom" + suffix
                        : QFileInfo(file).path() + "/" + QFileInfo(file).completeBaseName() + suffix;
}

void MapMenu::ExportMasksInteractive() {
  QString path = QFileDialog::getSaveFileName(parentWidget(), tr("Export masks"), Suggestion("_keepout.yaml"),
                                              tr("Nav2 filter masks (*_keepout.yaml)"));
  if (path.isEmpty()) return;
  // STEM_keepout.yaml (or STEM.yaml, or STEM) -> STEM
  for (const QString& ending : {QStringLiteral("_keepout.yaml"), QStringLiteral(".yaml")}) {
    if (path.endsWith(ending, Qt::CaseInsensitive)) {
      path.chop(ending.size());
      break;
    }
  }
  controller_->ExportMasks(path);
}

void MapMenu::ExportCloudInteractive() {
  QString path = QFileDialog::getSaveFileName(parentWidget(), tr("Export 3D map"), Suggestion(".ply"),
                                              tr("Point clouds (*.ply)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QStringLiteral(".ply"), Qt::CaseInsensitive)) path += QStringLiteral(".ply");
  controller_->ExportCloud(path);
}

void MapMenu::FillRecent() {
  recent_->clear();
  for (const QString& path : RecentMaps()) {
    recent_->addAction(QDir::toNativeSeparators(path), this, [this, path] { OpenAsking(path); });
  }
}

void MapMenu::IfChangesMayGo(const QString& what, const std::function<void()>& go_on) {
  if (!controller_->unsavedChanges()) {
    go_on();
    return;
  }
  const auto answer = QMessageBox::question(
      parentWidget(), what, tr("%1? The map, its places or its zones have changes that are not saved.").arg(what),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Discard) go_on();
  if (answer == QMessageBox::Save) Save(go_on);
}

void MapMenu::OpenInteractive() {
  const QString start = controller_->maps().file().isEmpty() ? QDir::homePath()
                                                             : QFileInfo(controller_->maps().file()).path();
  const QString path = QFileDialog::getOpenFileName(
      parentWidget(), tr("Open map"), start,
      tr("Maps (*.cmap *.yaml);;Classmate maps (*.cmap);;ROS map_server maps (*.yaml)"));
  if (!path.isEmpty()) OpenAsking(path);
}

void MapMenu::OpenAsking(const QString& path) {
  // A map_server map has no pose graph: it can be navigated or localized on, not continued.
  const bool archive = path.endsWith(QStringLiteral(".cmap"), Qt::CaseInsensitive);
  QMessageBox box(QMessageBox::Question, tr("Open map"),
                  tr("What should the robot do on %1?").arg(QFileInfo(path).fileName()), QMessageBox::Cancel,
                  parentWidget());
  box.setObjectName("open_map_box");
  box.setInformativeText(archive ? tr("Going places and localizing keep the map as it is; continuing mapping "
                                      "extends it.")
                                 : tr("Going places and localizing keep the map as it is."));
  QPushButton* navigate = box.addButton(tr("Go places on this map"), QMessageBox::AcceptRole);
  QPushButton* localize = box.addButton(tr("Localize on this map"), QMessageBox::AcceptRole);
  QPushButton* extend = archive ? box.addButton(tr("Continue mapping"), QMessageBox::AcceptRole) : nullptr;
  box.setDefaultButton(navigate);
  box.exec();
  slam::SlamMode mode = slam::SlamMode::kLocalization;
  const bool navigation = box.clickedButton() == navigate;
  if (extend != nullptr && box.clickedButton() == extend) {
    mode = slam::SlamMode::kContinueMapping;
  } else if (box.clickedButton() != localize && !navigation) {
    return;
  }
  IfChangesMayGo(tr("Open %1").arg(QFileInfo(path).fileName()),
                 [this, path, mode, navigation] { controller_->OpenMap(path, mode, navigation); });
}

void MapMenu::Save(const std::function<void()>& then) {
  const QString file = controller_->maps().file();
  if (file.endsWith(QStringLiteral(".cmap"), Qt::CaseInsensitive)) {
    SaveTo(file, then);
  } else {
    SaveAs(then);  // never saved, or a map_server map
  }
}

void MapMenu::SaveAs(const std::function<void()>& then) {
  const QString file = controller_->maps().file();
  const QString suggestion =
      file.isEmpty() ? QDir::homePath() + "/classroom.cmap" : QFileInfo(file).path() + "/" +
                                                                  QFileInfo(file).completeBaseName() + ".cmap";
  QString path = QFileDialog::getSaveFileName(parentWidget(), tr("Save map as"), suggestion,
                                              tr("Classmate maps (*.cmap)"));
  if (path.isEmpty()) return;
  // The map_server STEM.yaml + STEM.pgm are written beside STEM.cmap.
  if (!path.endsWith(QStringLiteral(".cmap"), Qt::CaseInsensitive)) path += QStringLiteral(".cmap");
  SaveTo(path, then);
}

// `then` runs on this save's success; an error (shown in the banner) drops it.
void MapMenu::SaveTo(const QString& path, const std::function<void()>& then) {
  if (!controller_->SaveMap(path) || !then) return;
  auto connections = std::make_shared<std::pair<QMetaObject::Connection, QMetaObject::Connection>>();
  auto done = [connections] {
    disconnect(connections->first);
    disconnect(connections->second);
  };
  connections->first = connect(controller_, &ConsoleController::mapSaved, this, [done, then] {
    done();
    then();
  });
  connections->second = connect(controller_, &ConsoleController::errorOccurred, this, done);
}

}  // namespace classmate::gui

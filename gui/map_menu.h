#pragma once
// The Map menu: New map, Open map…, Save map (Ctrl+S), Save map as…, the
// recent maps, and exports: Nav2's keepout/speed masks, the 3D map (PLY).
// It asks the user (file dialogs, what to do on a map, what to do with
// unsaved changes) and calls the controller; the modes and the files are
// the controller's (ConsoleController's "Maps").

#include <QMenu>
#include <functional>

namespace classmate::gui {

class ConsoleController;

class MapMenu : public QMenu {
  Q_OBJECT
 public:
  MapMenu(ConsoleController* controller, QWidget* parent);

  /// Runs `go_on` at once, unless the map has unsaved changes: then asks
  /// (`what` is about to happen, e.g. "Start a new map") whether to save
  /// them first (go_on runs once saved), discard them, or cancel.
  void IfChangesMayGo(const QString& what, const std::function<void()>& go_on);
  /// Opens `path`; for a .cmap, asks whether to localize or continue mapping.
  void OpenAsking(const QString& path);

  QAction* saveAction() const { return save_; }
  QAction* saveAsAction() const { return save_as_; }
  QAction* exportMasksAction() const { return export_masks_; }
  QAction* exportCloudAction() const { return export_cloud_; }

 private:
  void Update();
  void FillRecent();
  void OpenInteractive();
  /// Save to the map's file, else ask where; `then` runs once it is saved.
  void Save(const std::function<void()>& then = {});
  void SaveAs(const std::function<void()>& then = {});
  void SaveTo(const QString& path, const std::function<void()>& then);
  void ExportMasksInteractive();
  void ExportCloudInteractive();
  /// Where to suggest an export: beside the map's file, named after it.
  QString Suggestion(const QString& suffix) const;

  ConsoleController* controller_;
  QAction* save_ = nullptr;
  QAction* save_as_ = nullptr;
  QAction* export_masks_ = nullptr;
  QAction* export_cloud_ = nullptr;
  QMenu* recent_ = nullptr;
};

}  // namespace classmate::gui

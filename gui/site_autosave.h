#pragma once
// Nothing lost: every change to the places and zones that no map file holds
// yet is written at once (atomically) to a recovery file; saving the map
// removes it. If the console is killed mid-edit, the file is there at the
// next start, and the window offers to recover it. The recovery file notes
// the map the edits were drawn on (STEM.site.yaml + STEM.site.yaml.map).
// Armed only once any pending recovery was dealt with, so that starting a
// session (a new, empty map) cannot overwrite what is to be recovered.

#include <QDateTime>
#include <QObject>
#include <QString>

#include "engine/nav/map_sidecar.h"

namespace classmate::gui {

class SiteDocument;

struct PendingRecovery {
  nav::MapSidecar site;
  QString map_file;  ///< the map they were drawn on (empty: a map never saved)
  QDateTime written;
};

class SiteAutosave : public QObject {
  Q_OBJECT
 public:
  /// `path`: the recovery file (e.g. in QStandardPaths::AppDataLocation).
  SiteAutosave(SiteDocument* document, QString path, QObject* parent = nullptr);

  /// What a previous run left, if anything. A damaged file is an error (and
  /// no recovery); `error` then says what is wrong with it.
  bool Pending(PendingRecovery* out, QString* error) const;
  /// Puts the pending edits into the document (one undoable step) and arms.
  QString Recover(const PendingRecovery& pending);
  /// Drops the recovery file and arms.
  void Discard();
  /// Starts writing on every change (Recover and Discard arm too).
  void Arm();
  bool armed() const { return armed_; }
  /// The map file the document belongs to, noted with the edits.
  void SetMapFile(const QString& map_file) { map_file_ = map_file; }
  const QString& path() const { return path_; }
  /// The last write that failed (empty when the last one worked).
  const QString& lastError() const { return last_error_; }

 private:
  void Write();

  SiteDocument* document_;
  QString path_;
  QString map_file_;
  bool armed_ = false;
  QString last_error_;
};

}  // namespace classmate::gui

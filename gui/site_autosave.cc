#include "gui/site_autosave.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include "gui/site_document.h"

namespace classmate::gui {

namespace {
QString MapNotePath(const QString& path) { return path + ".map"; }
}  // namespace

SiteAutosave::SiteAutosave(SiteDocument* document, QString path, QObject* parent)
    : QObject(parent), document_(document), path_(std::move(path)) {
  connect(document_, &SiteDocument::changed, this, &SiteAutosave::Write);
  connect(document_->undoStack(), &QUndoStack::cleanChanged, this, &SiteAutosave::Write);
}

bool SiteAutosave::Pending(PendingRecovery* out, QString* error) const {
  error->clear();
  if (!QFileInfo::exists(path_)) return false;
  try {
    out->site = nav::ReadSidecar(path_.toStdString());
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return false;
  }
  QFile note(MapNotePath(path_));
  out->map_file = note.open(QIODevice::ReadOnly) ? QString::fromUtf8(note.readAll()).trimmed() : QString();
  out->written = QFileInfo(path_).lastModified();
  return true;
}

QString SiteAutosave::Recover(const PendingRecovery& pending) {
  Arm();
  return document_->Replace(pending.site, tr("Recover unsaved places and zones"));
}

void SiteAutosave::Discard() {
  QFile::remove(path_);
  QFile::remove(MapNotePath(path_));
  Arm();
}

void SiteAutosave::Arm() { armed_ = true; }

void SiteAutosave::Write() {
  if (!armed_) return;
  if (!document_->unsaved()) {  // a map file holds it all
    QFile::remove(path_);
    QFile::remove(MapNotePath(path_));
    last_error_.clear();
    return;
  }
  try {
    QDir().mkpath(QFileInfo(path_).absolutePath());
    nav::WriteSidecar(path_.toStdString(), document_->site());  // atomic
    QSaveFile note(MapNotePath(path_));
    if (!note.open(QIODevice::WriteOnly) || note.write(map_file_.toUtf8()) < 0 || !note.commit()) {
      throw std::runtime_error(("cannot write " + MapNotePath(path_)).toStdString());
    }
    last_error_.clear();
  } catch (const std::exception& e) {
    last_error_ = QString::fromStdString(e.what());
  }
}

}  // namespace classmate::gui

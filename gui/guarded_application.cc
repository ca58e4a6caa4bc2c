#include "gui/guarded_application.h"

#include <QEvent>
#include <QMetaEnum>
#include <cstdio>
#include <exception>
#include <new>

namespace classmate::gui {

bool GuardedApplication::notify(QObject* receiver, QEvent* event) {
  try {
    return QApplication::notify(receiver, event);
  } catch (const std::bad_alloc&) {
    Report(receiver, event, "out of memory");
  } catch (const std::exception& e) {
    Report(receiver, event, QString::fromStdString(e.what()));
  }
  return false;
}

void GuardedApplication::Report(QObject* receiver, QEvent* event, const QString& what) {
  const char* type = QMetaEnum::fromType<QEvent::Type>().valueToKey(event->type());
  const QString message = QString("%1 failed on a %2 event: %3")
                              .arg(receiver->metaObject()->className(),
                                   type ? QString(type) : QString::number(event->type()), what);
  std::fprintf(stderr, "classmate-console: %s\n", qPrintable(message));
  if (on_error) on_error(message);
}

}  // namespace classmate::gui

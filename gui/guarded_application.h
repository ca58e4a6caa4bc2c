#pragma once
// An exception must not cross Qt's event loop: one thrown by a slot or an
// event handler would abort the console. Every event passes through notify(),
// so catching there turns it into a message naming what failed; the event is
// dropped and the console carries on.

#include <QApplication>
#include <functional>

class QEvent;

namespace classmate::gui {

class GuardedApplication : public QApplication {
 public:
  using QApplication::QApplication;

  /// Also shows each caught error to the user (the window's banner).
  std::function<void(const QString&)> on_error;

  bool notify(QObject* receiver, QEvent* event) override;

 private:
  void Report(QObject* receiver, QEvent* event, const QString& what);
};

}  // namespace classmate::gui

#include "gui/teleop.h"

#include <QApplication>
#include <QKeyEvent>
#include <QWidget>

#include "gui/console_controller.h"
#include "gui/robot_link.h"

namespace classmate::gui {

Teleop::Teleop(ConsoleController* controller, QWidget* window)
    : QObject(window), controller_(controller), window_(window) {
  qApp->installEventFilter(this);
  connect(&timer_, &QTimer::timeout, this, &Teleop::Send);
  timer_.start(50);
}

bool Teleop::eventFilter(QObject* watched, QEvent* event) {
  const bool press = event->type() == QEvent::KeyPress;
  // Keys typed into an input (the world picker, a dialog) are theirs; a
  // release always counts, so a key held while focus moves cannot stick.
  QWidget* focus = QApplication::focusWidget();
  const bool input_has_focus =
      focus != nullptr && (focus->inherits("QComboBox") || focus->inherits("QLineEdit") ||
                           focus->inherits("QAbstractSpinBox") || focus->inherits("QTextEdit"));
  if ((press || event->type() == QEvent::KeyRelease) && window_->isActiveWindow() &&
      !(press && input_has_focus)) {
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->isAutoRepeat()) return false;
    switch (key->key()) {
      case Qt::Key_Up: up_ = press; return true;
      case Qt::Key_Down: down_ = press; return true;
      case Qt::Key_Left: left_ = press; return true;
      case Qt::Key_Right: right_ = press; return true;
      case Qt::Key_Space:
        if (press && controller_->link()) controller_->link()->client().EngageEstop("space bar on the console");
        return true;
      default: break;
    }
  }
  return QObject::eventFilter(watched, event);
}

void Teleop::Send() {
  const double v = max_linear * ((up_ ? 1.0 : 0.0) - (down_ ? 1.0 : 0.0));
  const double w = max_angular * ((left_ ? 1.0 : 0.0) - (right_ ? 1.0 : 0.0));
  const bool moving = v != 0.0 || w != 0.0;
  // Commands expire after 150 ms on the robot; one zero command on release
  // stops it at once instead of at expiry.
  RobotLink* link = controller_->link();
  if (link && (moving || was_moving_)) link->client().SendVelocity(v, w, 150);
  was_moving_ = moving;
}

}  // namespace classmate::gui

#include "gui/robot_toolbar.h"

#include <QLabel>

#include "gui/console_controller.h"
#include "gui/robot_link.h"

namespace classmate::gui {

RobotToolbar::RobotToolbar(ConsoleController* controller, QWidget* parent)
    : QToolBar(tr("Robot"), parent), controller_(controller) {
  setObjectName("robot_toolbar");
  // Each command goes to the link of the session running when it is clicked.
  auto with_link = [this](auto command) {
    return [this, command] {
      if (RobotLink* link = controller_->link()) command(link->client());
    };
  };
  // The STOP button itself is the window's, always in sight (MainWindow).
  addAction(tr("Release stop"), this, with_link([](net::RobotClient& c) { c.ReleaseEstop(); }));
  addSeparator();
  addAction(tr("Take control"), this, with_link([](net::RobotClient& c) { c.AcquireLease(); }));
  addAction(tr("Give up control"), this, with_link([](net::RobotClient& c) { c.ReleaseLease(); }));
  addSeparator();
  link_label_ = new QLabel(this);
  addWidget(link_label_);
  robot_label_ = new QLabel(this);
  robot_label_->setContentsMargins(12, 0, 0, 0);
  addWidget(robot_label_);
}

void RobotToolbar::ShowLinkState(const QString& endpoint, const QString& state) {
  link_label_->setText(tr("Link %1: %2").arg(endpoint, state));
}

QString RobotToolbar::linkText() const { return link_label_->text(); }

void RobotToolbar::ShowStatus(const LiveStatus& s) {
  QString text = tr("Robot: %1, %2 m/s, battery %3 %")
                     .arg(s.mode)
                     .arg(s.linear_velocity, 0, 'f', 2)
                     .arg(qRound(100 * s.battery_fraction));
  if (s.estop_latched) text += tr(" — STOPPED: %1").arg(s.estop_reason);
  if (!s.stop_reason.isEmpty()) text += tr(" — %1").arg(s.stop_reason);
  text += s.lease_held_by_me ? tr(" — you drive (arrow keys)")
          : s.lease_held      ? tr(" — another console drives")
                              : tr(" — nobody drives");
  robot_label_->setText(text);
}

}  // namespace classmate::gui

#include "gui/connect_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace classmate::gui {

ConnectDialog::ConnectDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Connect to a robot"));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  address_ = new QComboBox(this);
  address_->setEditable(true);
  address_->addItems(RecentRobots());
  address_->setToolTip(tr("The robot's address and port, e.g. 192.168.1.20:7447"));
  form->addRow(tr("Robot (host:port):"), address_);
  key_ = new QLineEdit(this);
  key_->setEchoMode(QLineEdit::Password);
  key_->setText(qEnvironmentVariable("CLASSMATE_PAIRING_KEY"));
  key_->setToolTip(tr("The pairing key set on the robot; without it the robot does not move"));
  form->addRow(tr("Pairing key:"), key_);
  layout->addLayout(form);
  error_ = new QLabel(this);
  error_->setStyleSheet("QLabel { color: #b71c1c; }");
  error_->hide();
  layout->addWidget(error_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  QPushButton* connect_button = buttons->addButton(tr("Connect"), QDialogButtonBox::AcceptRole);
  connect_button->setDefault(true);
  QPushButton* builtin = buttons->addButton(tr("Built-in simulated robot"), QDialogButtonBox::ActionRole);
  builtin->setToolTip(tr("The simulated classroom robot that comes with the console"));
  connect(connect_button, &QPushButton::clicked, this, &ConnectDialog::TryConnect);
  connect(builtin, &QPushButton::clicked, this, &ConnectDialog::ChooseBuiltin);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

bool ConnectDialog::ParseAddress(const QString& text, std::string* host, std::uint16_t* port, QString* error) {
  const QString t = text.trimmed();
  const int colon = t.lastIndexOf(':');
  bool ok = false;
  const int p = colon > 0 ? t.mid(colon + 1).toInt(&ok) : 0;
  if (colon <= 0 || !ok || p <= 0 || p > 65535) {
    *error = tr("Write the robot's address as host:port, e.g. 192.168.1.20:7447.");
    return false;
  }
  *host = t.left(colon).toStdString();
  *port = static_cast<std::uint16_t>(p);
  return true;
}

void ConnectDialog::TryConnect() {
  QString error;
  if (!ParseAddress(address_->currentText(), &host_, &port_, &error)) {
    error_->setText(error);
    error_->show();
    return;
  }
  if (key_->text().isEmpty()) {
    error_->setText(tr("Enter the robot's pairing key."));
    error_->show();
    return;
  }
  builtin_ = false;
  RememberRobot(address_->currentText().trimmed());
  accept();
}

void ConnectDialog::ChooseBuiltin() {
  builtin_ = true;
  accept();
}

net::ClientConfig ConnectDialog::config() const {
  net::ClientConfig c;
  c.name = "classmate-console";
  c.host = host_;
  c.port = port_;
  c.pairing_key = key_->text().toStdString();
  return c;
}

QStringList ConnectDialog::RecentRobots() { return QSettings().value("recentRobots").toStringList(); }

void ConnectDialog::RememberRobot(const QString& address) {
  QStringList recent = RecentRobots();
  recent.removeAll(address);
  recent.prepend(address);
  while (recent.size() > kMaxRecent) recent.removeLast();
  QSettings().setValue("recentRobots", recent);
}

}  // namespace classmate::gui

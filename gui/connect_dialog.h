#pragma once
// File > Connect to robot…: the robot's address (host:port) and pairing key,
// the robots connected to before (kept in the settings, newest first; the
// key is not kept — it is the robot's secret), or the built-in simulated
// robot. The window acts on the choice; the dialog only asks.

#include <QDialog>

#include "net/client.h"

class QComboBox;
class QLabel;
class QLineEdit;

namespace classmate::gui {

class ConnectDialog : public QDialog {
  Q_OBJECT
 public:
  explicit ConnectDialog(QWidget* parent = nullptr);

  /// What was chosen once accepted: the built-in robot, or `config()`.
  bool builtinChosen() const { return builtin_; }
  net::ClientConfig config() const;

  /// "host:port" → host and port; false (and `error`) when it is not one.
  static bool ParseAddress(const QString& text, std::string* host, std::uint16_t* port, QString* error);
  /// The robots connected to before, newest first (at most kMaxRecent).
  static QStringList RecentRobots();
  /// Puts `address` first in the recent robots.
  static void RememberRobot(const QString& address);
  static constexpr int kMaxRecent = 8;

  QComboBox* addressBox() const { return address_; }
  QLineEdit* keyEdit() const { return key_; }
  /// Connect with what is filled in (the OK button).
  void TryConnect();
  /// The built-in simulated robot (its button).
  void ChooseBuiltin();

 private:
  QComboBox* address_;
  QLineEdit* key_;
  QLabel* error_;
  bool builtin_ = false;
  std::string host_;
  std::uint16_t port_ = 0;
};

}  // namespace classmate::gui

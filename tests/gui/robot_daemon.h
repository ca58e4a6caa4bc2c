#pragma once
// A `classmate-robot` daemon process for a test (as tests/net/daemon_test.cc
// runs it): started on loopback with a port of its own choosing and a known
// pairing key; stopped (SIGTERM, then killed) when the object goes.

#include <QProcess>
#include <QString>
#include <QStringList>
#include <cstdint>

namespace classmate::gui::testing {

inline const QString kDaemonKey = QStringLiteral("gui test pairing key, 32 bytes..");

class RobotDaemon {
 public:
  /// Starts `classmate-robot --bind 127.0.0.1 --port 0 --pairing-key kDaemonKey ARGS`
  /// and waits (at most 30 s) for its "listening on HOST:PORT" line.
  explicit RobotDaemon(const QStringList& args);
  ~RobotDaemon();
  RobotDaemon(const RobotDaemon&) = delete;
  RobotDaemon& operator=(const RobotDaemon&) = delete;

  /// 0 when it did not start; output() says why.
  std::uint16_t port() const { return port_; }
  QString output() const { return output_; }

 private:
  QProcess process_;
  std::uint16_t port_ = 0;
  QString output_;
};

}  // namespace classmate::gui::testing

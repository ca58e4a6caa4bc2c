#include "robot_daemon.h"

#include <QElapsedTimer>
#include <QRegularExpression>

namespace classmate::gui::testing {

RobotDaemon::RobotDaemon(const QStringList& args) {
  process_.setProcessChannelMode(QProcess::MergedChannels);
  process_.start(QStringLiteral(CLASSMATE_BINARY_DIR "/net/classmate-robot"),
                 QStringList{"--bind", "127.0.0.1", "--port", "0", "--pairing-key", kDaemonKey} + args);
  if (!process_.waitForStarted(10000)) {
    output_ = process_.errorString();
    return;
  }
  const QRegularExpression listening("listening on [^\\s:]+:(\\d+)");
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < 30000 && process_.state() == QProcess::Running) {
    process_.waitForReadyRead(200);
    output_ += QString::fromLocal8Bit(process_.readAll());
    const auto m = listening.match(output_);
    if (m.hasMatch()) {
      port_ = static_cast<std::uint16_t>(m.captured(1).toUInt());
      return;
    }
  }
}

RobotDaemon::~RobotDaemon() {
  if (process_.state() == QProcess::NotRunning) return;
  process_.terminate();
  if (!process_.waitForFinished(5000)) {
    process_.kill();
    process_.waitForFinished(5000);
  }
}

}  // namespace classmate::gui::testing

#include "net/server_session.h"

#include "net/console_messages.h"

#include <boost/asio/post.hpp>
#include <chrono>
#include <cmath>
#include <utility>

namespace classmate::net {

namespace asio = boost::asio;
using asio::ip::tcp;
using boost::system::error_code;

namespace {

std::uint64_t UnixMicros() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

}  // namespace

RobotServer::Session::Session(RobotServer& server, tcp::socket socket, std::uint32_t id)
    : server_(server),
      conn_(std::make_shared<Connection>(
          std::move(socket), Connection::Limits{server.config_.limits.max_handshake_frame,
                                                server.config_.limits.soft_pending_bytes,
                                                server.config_.limits.hard_pending_bytes})),
      handshake_(server.config_.pairing_key, server.config_.robot_name, id),
      handshake_timer_(server.io_),
      bucket_(server.config_.limits.max_messages_per_second, server.config_.limits.message_burst),
      id_(id),
      source_(AuthSource(conn_->peer_address())),
      sensors_(DefaultSensorConfig()) {
  handshake_.max_console_frame =
      static_cast<std::uint32_t>(server.config_.limits.max_console_frame);
  handshake_.max_messages_per_second =
      static_cast<std::uint32_t>(server.config_.limits.max_messages_per_second);
}

void RobotServer::Session::Start() {
  started_ = true;
  auto self = shared_from_this();
  conn_->Start({[self](std::string&& payload) { self->OnPayload(std::move(payload)); },
                [self](const std::string& reason) {
                  self->handshake_timer_.cancel();
                  self->NotifyClosed(reason);
                },
                [self](std::size_t length) {
                  self->server_.counters_.rejected_connections++;
                  const std::string why =
                      "frame of " + std::to_string(length) + " bytes above the limit";
                  if (self->authenticated_) {
                    self->SendError(v1::FRAME_TOO_LARGE, why, true);
                  } else {
                    self->FailHandshake(v1::FRAME_TOO_LARGE, why);
                  }
                }});
  handshake_timer_.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(server_.config_.limits.handshake_timeout)));
  handshake_timer_.async_wait([self](const error_code& ec) {
    if (ec || self->authenticated_ || !self->conn_->open()) return;
    self->server_.counters_.rejected_connections++;
    self->FailHandshake(v1::HANDSHAKE_TIMEOUT, "handshake not completed in time");
  });
}

void RobotServer::Session::Reject(v1::ErrorCode code, const std::string& message, std::uint32_t retry_after_ms) {
  started_ = true;
  auto self = shared_from_this();
  conn_->Start({[](std::string&&) {},
                [self](const std::string& reason) { self->NotifyClosed(reason); }, nullptr});
  FailHandshake(code, message, retry_after_ms);
}

void RobotServer::Session::NotifyClosed(const std::string& reason) {
  std::weak_ptr<int> alive = server_.alive_;
  asio::post(server_.io_, [self = shared_from_this(), alive, reason] {
    if (alive.lock()) self->server_.OnSessionClosed(self.get(), reason);
  });
}

void RobotServer::Session::FailHandshake(v1::ErrorCode code, const std::string& message,
                                         std::uint32_t retry_after_ms) {
  server_.LogUnauthenticated(v1::ErrorCode_Name(code), "closing " + conn_->peer() + " during handshake: " + message);
  conn_->SendPlain(HandshakeErrorPayload(code, message, retry_after_ms));
  conn_->CloseAfterFlush(message);
}

void RobotServer::Session::RejectThrottled(double wait) {
  const auto ms = static_cast<std::uint32_t>(std::ceil(wait * 1000.0));
  const std::string why = "too many failed authentications from " + source_ + "; try again in " +
                          std::to_string((ms + 999) / 1000) + " s";
  if (!started_) {
    Reject(v1::RATE_LIMITED, why, ms);
    return;
  }
  handshake_timer_.cancel();
  FailHandshake(v1::RATE_LIMITED, why, ms);
}

void RobotServer::Session::SendError(v1::ErrorCode code, const std::string& message, bool fatal,
                                     std::uint64_t ref_seq) {
  v1::RobotMessage m;
  auto* e = m.mutable_error();
  e->set_code(code);
  e->set_message(message);
  e->set_fatal(fatal);
  e->set_ref_seq(ref_seq);
  Send(m, false);
  if (fatal) {
    server_.Log("closing session " + std::to_string(id_) + " ('" + name_ + "'): " + message);
    conn_->CloseAfterFlush(message);
  }
}

bool RobotServer::Session::Send(v1::RobotMessage& m, bool droppable) {
  m.set_seq(++seq_);
  m.set_sent_unix_us(UnixMicros());
  std::string bytes;
  m.SerializeToString(&bytes);
  const bool sent = conn_->Send(bytes, droppable);
  if (!sent && droppable && conn_->open()) server_.counters_.dropped_messages++;
  return sent;
}

void RobotServer::Session::SendSensor(v1::RobotMessage& m, double now) {
  switch (m.msg_case()) {
    case v1::RobotMessage::kOdometry:
      if (sensors_.odometry()) Send(m, false);
      return;
    case v1::RobotMessage::kScan:
      if (!sensors_.scans() || !RateAllows(sensors_.max_scan_rate_hz(), now, &last_scan_)) return;
      Send(m, true);
      return;
    case v1::RobotMessage::kRgbd:
      if (!sensors_.rgbd() || !RateAllows(sensors_.max_rgbd_rate_hz(), now, &last_rgbd_)) return;
      Send(m, true);
      return;
    default:
      Send(m, false);
  }
}

bool RobotServer::Session::RateAllows(float max_hz, double now, double* last) {
  if (max_hz > 0.0f && now - *last < 0.95 / max_hz) return false;
  *last = now;
  return true;
}

void RobotServer::Session::OnPayload(std::string&& payload) {
  if (!authenticated_) {
    // Checked at every handshake frame too: proofs sent on connections opened
    // before the source had to wait count as tries.
    if (const double wait = server_.auth_throttle_.WaitFor(source_, server_.Now()); wait > 0.0) {
      server_.counters_.rejected_connections++;
      RejectThrottled(wait);
      return;
    }
    const HandshakeStep step = handshake_.OnFrame(payload);
    for (const auto& reply : step.replies) conn_->SendPlain(reply);
    if (step.state == HandshakeStep::State::kFailed) {
      if (step.error_code == v1::AUTH_FAILED) {
        server_.counters_.auth_failures++;
        server_.auth_throttle_.OnFailure(source_, server_.Now());
      } else {
        server_.counters_.rejected_connections++;
      }
      server_.LogUnauthenticated(v1::ErrorCode_Name(static_cast<v1::ErrorCode>(step.error_code)),
                                 "handshake with " + conn_->peer() + " failed: " + step.error);
      conn_->CloseAfterFlush(step.error);
    } else if (step.state == HandshakeStep::State::kDone) {
      server_.auth_throttle_.OnSuccess(source_);
      authenticated_ = true;
      name_ = handshake_.client_name();
      handshake_timer_.cancel();
      const SessionKeys& keys = handshake_.keys();
      conn_->EnableSealing(keys.server_to_client, RecordCipher::kServerToClient,
                           keys.client_to_server, RecordCipher::kClientToServer,
                           server_.config_.limits.max_console_frame);
      server_.OnAuthenticated(shared_from_this());
    }
    return;
  }
  if (!bucket_.Take(server_.Now())) {
    server_.counters_.rejected_connections++;
    SendError(v1::RATE_LIMITED,
              "more than " + std::to_string(server_.config_.limits.max_messages_per_second) +
                  " messages per second",
              true);
    return;
  }
  v1::ConsoleMessage message;
  const bool parsed = message.ParseFromString(payload);
  if (parsed && message.msg_case() == v1::ConsoleMessage::MSG_NOT_SET) {
    if (const int field = UnknownMember(message)) {
      RefuseUnknown(field);
      return;
    }
  }
  if (!parsed || message.msg_case() == v1::ConsoleMessage::MSG_NOT_SET) {
    server_.counters_.rejected_connections++;
    SendError(v1::PROTOCOL_VIOLATION, "unparsable or empty ConsoleMessage", true);
    return;
  }
  server_.OnConsoleMessage(*this, message);
}

void RobotServer::Session::RefuseUnknown(int field) {
  // A newer console's message type (docs/protocol.md §10): not supported here,
  // the connection stays. Logged once per type and connection: a console may
  // send it periodically.
  if (unknown_logged_.insert(field).second) {
    server_.Log("session " + std::to_string(id_) + " ('" + name_ + "') sent ConsoleMessage field " +
                std::to_string(field) + ", unknown to this robot: answered NOT_SUPPORTED (not logged again)");
  }
  v1::RobotMessage m;
  auto* e = m.mutable_error();
  e->set_code(v1::NOT_SUPPORTED);
  e->set_message("this robot does not know ConsoleMessage field " + std::to_string(field) +
                 " (a newer console's message); ignored");
  e->set_ref_message(static_cast<std::uint32_t>(field));
  Send(m, false);
}

}  // namespace classmate::net

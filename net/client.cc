#include "net/client.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>

#include <algorithm>
#include <chrono>
#include <future>
#include <random>
#include <vector>

#include "net/connection.h"
#include "net/console_messages.h"
#include "net/handshake.h"
#include "net/recording.h"

namespace classmate::net {

namespace asio = boost::asio;
using asio::ip::tcp;
using boost::system::error_code;
using Clock = std::chrono::steady_clock;

namespace {

std::uint64_t UnixMicros() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

Clock::duration Seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

const char* ToString(LinkState state) {
  switch (state) {
    case LinkState::kStopped: return "stopped";
    case LinkState::kConnecting: return "connecting";
    case LinkState::kConnected: return "connected";
    case LinkState::kBackingOff: return "backing off";
    case LinkState::kFailed: return "failed";
  }
  return "?";
}

class RobotClient::Impl : public std::enable_shared_from_this<Impl> {
 public:
  Impl(ClientConfig config, std::atomic<LinkState>* state)
      : config_(std::move(config)),
        state_(state),
        work_(asio::make_work_guard(io_)),
        resolver_(io_),
        backoff_timer_(io_),
        heartbeat_timer_(io_),
        handshake_timer_(io_),
        backoff_(config_.reconnect_initial),
        rng_(std::random_device{}()) {}

  void Run() {
    asio::post(io_, [self = shared_from_this()] {
      self->Connect();
      self->ScheduleHeartbeat();
    });
    thread_ = std::thread([this] { io_.run(); });
  }

  void Shutdown() {
    asio::post(io_, [self = shared_from_this()] {
      self->stopping_ = true;
      self->backoff_timer_.cancel();
      self->heartbeat_timer_.cancel();
      self->handshake_timer_.cancel();
      self->resolver_.cancel();
      if (self->conn_) self->conn_->Close("client stopped");
      if (self->socket_) {
        error_code ec;
        self->socket_->close(ec);
      }
      if (self->recorder_) self->recorder_->Close();
      self->recorder_.reset();
      self->SetState(LinkState::kStopped, "stopped");
      self->work_.reset();
    });
    if (thread_.joinable()) thread_.join();
  }

  /// Runs `fn` on the io thread if connected; returns whether the link was up.
  bool Post(v1::ConsoleMessage message) {
    if (state_->load() != LinkState::kConnected) return false;
    asio::post(io_, [self = shared_from_this(), message = std::move(message)]() mutable {
      if (message.has_velocity()) message.mutable_velocity()->set_seq(++self->velocity_seq_);
      self->SendNow(message);
    });
    return true;
  }

  /// Merges `update` into the sensor state (unset fields: unchanged) and sends
  /// the whole state, all five fields set, so that a 1.0 robot reads it alike.
  bool Configure(const v1::SensorConfig& update) {
    const bool up = state_->load() == LinkState::kConnected;
    asio::post(io_, [self = shared_from_this(), update] {
      if (!self->config_.sensors) self->config_.sensors = DefaultSensorConfig();
      self->config_.sensors->MergeFrom(update);
      self->SendSensors();
    });
    return up;
  }

  template <typename R, typename F>
  R Call(F fn) {
    std::promise<R> done;
    auto result = done.get_future();
    asio::post(io_, [&] { done.set_value(fn()); });
    return result.get();
  }

  bool StartRecording(const std::string& path) {
    return Call<bool>([&] {
      if (recorder_) recorder_->Close();
      recorder_ = std::make_unique<RecordingWriter>(path, kProtocolVersion, UnixMicros());
      record_start_ = Clock::now();
      if (!recorder_->ok()) recorder_.reset();
      return recorder_ != nullptr;
    });
  }

  bool StopRecording() {
    return Call<bool>([&] {
      if (!recorder_) return false;
      const bool ok = recorder_->Close();
      recorder_.reset();
      return ok;
    });
  }

  LinkStats Stats() {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    LinkStats s = stats_;
    s.state = state_->load();
    s.since_last_message = std::chrono::duration<double>(Clock::now() - last_message_).count();
    if (!latencies_.empty()) {
      std::vector<double> sorted = latencies_;
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      s.latency_ms_p50 = sorted[sorted.size() / 2];
    }
    return s;
  }

  ClientConfig config_;
  std::atomic<LinkState>* state_;
  MessageHandler on_message_;
  StateHandler on_state_;

 private:
  void SetState(LinkState state, const std::string& reason) {
    state_->store(state);
    {
      std::lock_guard<std::mutex> lock(stats_mutex_);
      if (state == LinkState::kBackingOff || state == LinkState::kFailed) stats_.last_error = reason;
    }
    if (on_state_) on_state_(state, reason);
  }

  void Connect() {
    if (stopping_) return;
    SetState(LinkState::kConnecting, "connecting to " + config_.host + ":" + std::to_string(config_.port));
    resolver_.async_resolve(config_.host, std::to_string(config_.port),
                            [self = shared_from_this()](const error_code& ec, tcp::resolver::results_type r) {
                              if (self->stopping_) return;
                              if (ec) return self->Lost("cannot resolve " + self->config_.host + ": " + ec.message());
                              self->socket_ = std::make_unique<tcp::socket>(self->io_);
                              asio::async_connect(*self->socket_, r, [self](const error_code& ec2, const tcp::endpoint&) {
                                if (self->stopping_) return;
                                if (ec2) return self->Lost("connect failed: " + ec2.message());
                                self->OnConnected();
                              });
                            });
  }

  void OnConnected() {
    handshake_.emplace(config_.pairing_key, config_.name);
    handshake_->min_version = config_.min_version;
    handshake_->max_version = config_.max_version;
    authenticated_ = false;
    const std::uint64_t generation = ++generation_;
    conn_ = std::make_shared<Connection>(std::move(*socket_),
                                         Connection::Limits{kMaxHandshakeFrame, 1u << 20, 4u << 20});
    socket_.reset();
    auto self = shared_from_this();
    conn_->Start({[self](std::string&& payload) { self->OnPayload(std::move(payload)); },
                  [self, generation](const std::string& reason) {
                    asio::post(self->io_, [self, generation, reason] {
                      if (generation == self->generation_) self->Lost(reason);
                    });
                  },
                  nullptr});
    conn_->SendPlain(handshake_->Start());
    handshake_timer_.expires_after(Seconds(config_.handshake_timeout));
    handshake_timer_.async_wait([self, generation](const error_code& ec) {
      if (!ec && generation == self->generation_ && !self->authenticated_ && self->conn_) {
        self->conn_->Close("handshake timed out");
      }
    });
  }

  void OnPayload(std::string&& payload) {
    if (!authenticated_) {
      const HandshakeStep step = handshake_->OnFrame(payload);
      for (const auto& reply : step.replies) conn_->SendPlain(reply);
      if (step.state == HandshakeStep::State::kFailed) {
        permanent_ = step.error_code == v1::AUTH_FAILED || step.error_code == v1::VERSION_UNSUPPORTED;
        retry_after_ = step.retry_after_ms / 1000.0;  // a throttled source (§5) waits at least this
        conn_->Close(step.error);
      } else if (step.state == HandshakeStep::State::kDone) {
        OnAuthenticated();
      }
      return;
    }
    v1::RobotMessage message;
    if (!message.ParseFromString(payload)) {
      conn_->Close("robot sent an unparsable RobotMessage");
      return;
    }
    const auto now = Clock::now();
    {
      std::lock_guard<std::mutex> lock(stats_mutex_);
      stats_.messages++;
      stats_.bytes += payload.size() + kFrameHeaderBytes + kTagBytes;
      window_bytes_ += payload.size() + kFrameHeaderBytes + kTagBytes;
      if (last_seq_ != 0 && message.seq() > last_seq_ + 1) stats_.dropped += message.seq() - last_seq_ - 1;
      last_seq_ = message.seq();
      last_message_ = now;
      const double latency_ms = (static_cast<double>(UnixMicros()) - static_cast<double>(message.sent_unix_us())) / 1000.0;
      if (latencies_.size() < 256) {
        latencies_.push_back(latency_ms);
      } else {
        latencies_[latency_index_++ % latencies_.size()] = latency_ms;
      }
      if (message.has_heartbeat_ack()) {
        const double rtt = (static_cast<double>(UnixMicros()) - static_cast<double>(message.heartbeat_ack().console_time_us())) / 1000.0;
        stats_.rtt_ms = rtt;
        stats_.rtt_ms_mean = stats_.rtt_ms_mean == 0.0 ? rtt : 0.9 * stats_.rtt_ms_mean + 0.1 * rtt;
      }
    }
    if (recorder_) {
      recorder_->Write(static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(now - record_start_).count()),
                       payload);
    }
    if (message.has_error() && message.error().fatal()) {
      std::lock_guard<std::mutex> lock(stats_mutex_);
      stats_.last_error = message.error().message();
    }
    if (on_message_) on_message_(message);
  }

  void OnAuthenticated() {
    authenticated_ = true;
    handshake_timer_.cancel();
    const SessionKeys& keys = handshake_->keys();
    conn_->EnableSealing(keys.client_to_server, RecordCipher::kClientToServer, keys.server_to_client,
                         RecordCipher::kServerToClient, config_.max_robot_frame);
    backoff_ = config_.reconnect_initial;
    last_seq_ = 0;
    {
      std::lock_guard<std::mutex> lock(stats_mutex_);
      stats_.connects++;
      stats_.robot_name = handshake_->robot_name();
      last_message_ = Clock::now();
    }
    SetState(LinkState::kConnected, "authenticated with '" + handshake_->robot_name() + "'");
    if (config_.sensors) SendSensors();
    if (config_.acquire_lease) {
      v1::ConsoleMessage m;
      m.mutable_lease()->set_acquire(true);
      SendNow(m);
    }
    SendHeartbeat();
  }

  void Lost(const std::string& reason) {
    if (stopping_) return;
    ++generation_;
    authenticated_ = false;
    handshake_timer_.cancel();
    if (conn_) conn_->Close(reason);
    conn_.reset();
    if (permanent_) {
      SetState(LinkState::kFailed, reason);
      return;
    }
    SetState(LinkState::kBackingOff, reason);
    std::uniform_real_distribution<double> jitter(0.8, 1.2);
    backoff_timer_.expires_after(Seconds(std::max(backoff_ * jitter(rng_), retry_after_)));
    retry_after_ = 0.0;
    backoff_ = std::min(config_.reconnect_max, backoff_ * 2.0);
    backoff_timer_.async_wait([self = shared_from_this()](const error_code& ec) {
      if (!ec) self->Connect();
    });
  }

  void SendNow(const v1::ConsoleMessage& message) {
    if (!conn_ || !authenticated_ || !conn_->open()) return;
    std::string bytes;
    message.SerializeToString(&bytes);
    conn_->Send(bytes);
  }

  void SendSensors() {
    v1::ConsoleMessage m;
    *m.mutable_sensor_config() = DefaultSensorConfig();
    m.mutable_sensor_config()->MergeFrom(*config_.sensors);
    SendNow(m);
  }

  void SendHeartbeat() {
    v1::ConsoleMessage m;
    m.mutable_heartbeat()->set_seq(++heartbeat_seq_);
    m.mutable_heartbeat()->set_console_time_us(UnixMicros());
    SendNow(m);
  }

  void ScheduleHeartbeat() {
    heartbeat_timer_.expires_after(Seconds(config_.heartbeat_period));
    heartbeat_timer_.async_wait([self = shared_from_this()](const error_code& ec) {
      if (ec || self->stopping_) return;
      self->OnHeartbeatTimer();
      self->ScheduleHeartbeat();
    });
  }

  void OnHeartbeatTimer() {
    const auto now = Clock::now();
    {
      std::lock_guard<std::mutex> lock(stats_mutex_);
      const double window = std::chrono::duration<double>(now - window_start_).count();
      if (window >= 1.0) {
        stats_.receive_bps = static_cast<double>(window_bytes_) / window;
        window_bytes_ = 0;
        window_start_ = now;
      }
    }
    if (!authenticated_ || !conn_) return;
    if (std::chrono::duration<double>(now - last_message_).count() > config_.link_timeout) {
      conn_->Close("robot silent for more than " + std::to_string(config_.link_timeout) + " s");
      return;
    }
    SendHeartbeat();
  }

  asio::io_context io_;
  asio::executor_work_guard<asio::io_context::executor_type> work_;
  std::thread thread_;
  tcp::resolver resolver_;
  asio::steady_timer backoff_timer_, heartbeat_timer_, handshake_timer_;
  std::unique_ptr<tcp::socket> socket_;
  std::shared_ptr<Connection> conn_;
  std::optional<ClientHandshake> handshake_;
  bool authenticated_ = false, stopping_ = false, permanent_ = false;
  std::uint64_t generation_ = 0, velocity_seq_ = 0, heartbeat_seq_ = 0, last_seq_ = 0;
  double backoff_, retry_after_ = 0.0;
  std::mt19937 rng_;
  std::unique_ptr<RecordingWriter> recorder_;
  Clock::time_point record_start_;

  std::mutex stats_mutex_;
  LinkStats stats_;                // guarded by stats_mutex_
  std::vector<double> latencies_;  // guarded by stats_mutex_
  std::size_t latency_index_ = 0;  // guarded by stats_mutex_
  std::uint64_t window_bytes_ = 0; // guarded by stats_mutex_
  Clock::time_point window_start_ = Clock::now(), last_message_ = Clock::now();
};

RobotClient::RobotClient(ClientConfig config) : impl_(std::make_shared<Impl>(std::move(config), &state_)) {}

RobotClient::~RobotClient() { Stop(); }

void RobotClient::SetMessageHandler(MessageHandler handler) { impl_->on_message_ = std::move(handler); }
void RobotClient::SetStateHandler(StateHandler handler) { impl_->on_state_ = std::move(handler); }

void RobotClient::Start() {
  if (started_) return;
  started_ = true;
  impl_->Run();
}

void RobotClient::Stop() {
  if (!started_ || stopped_) return;
  stopped_ = true;
  impl_->Shutdown();
}

bool RobotClient::SendVelocity(double linear, double angular, std::uint32_t ttl_ms) {
  v1::ConsoleMessage m;
  m.mutable_velocity()->set_linear(linear);
  m.mutable_velocity()->set_angular(angular);
  m.mutable_velocity()->set_ttl_ms(ttl_ms);
  return impl_->Post(std::move(m));
}

bool RobotClient::EngageEstop(const std::string& reason) {
  v1::ConsoleMessage m;
  m.mutable_estop()->set_reason(reason);
  return impl_->Post(std::move(m));
}

bool RobotClient::ReleaseEstop() {
  v1::ConsoleMessage m;
  m.mutable_release_estop();
  return impl_->Post(std::move(m));
}

bool RobotClient::AcquireLease() {
  v1::ConsoleMessage m;
  m.mutable_lease()->set_acquire(true);
  return impl_->Post(std::move(m));
}

bool RobotClient::ReleaseLease() {
  v1::ConsoleMessage m;
  m.mutable_lease()->set_acquire(false);
  return impl_->Post(std::move(m));
}

bool RobotClient::Configure(const v1::SensorConfig& sensors) {
  return impl_->Configure(sensors);  // also re-sent after reconnects
}

bool RobotClient::StartRecording(const std::string& path) { return started_ && !stopped_ && impl_->StartRecording(path); }
bool RobotClient::StopRecording() { return started_ && !stopped_ && impl_->StopRecording(); }

LinkStats RobotClient::Stats() const { return impl_->Stats(); }

}  // namespace classmate::net

#include "net/server.h"

#include <boost/asio/post.hpp>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <iostream>
#include <utility>
#include <vector>

#include "net/console_messages.h"
#include "net/server_session.h"

namespace classmate::net {

namespace asio = boost::asio;
using asio::ip::tcp;
using boost::system::error_code;

namespace {

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

void DefaultLog(const std::string& line) {
  const std::time_t t = std::time(nullptr);
  char stamp[32];
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(stamp, sizeof(stamp), "%Y-%m-%dT%H:%M:%SZ", &tm);
  std::cerr << stamp << " classmate-robot: " << line << std::endl;
}

// The one place where a robot's safety configuration is made: the policy
// adapted to the backend's base (docs/protocol.md §7).
SafetyConfig SafetyFor(const ServerConfig& config, const RobotBackend& backend) {
  SafetyConfig policy = config.safety;
  policy.control_period = config.control_period;
  if (const auto base = backend.Base()) return SafetyConfigFor(*base, policy);
  Validate(policy);
  return policy;
}

v1::StopCause ToProto(StopCause cause) {
  switch (cause) {
    case StopCause::kNone: return v1::STOP_CAUSE_NONE;
    case StopCause::kIdle: return v1::STOP_CAUSE_IDLE;
    case StopCause::kWatchdog: return v1::STOP_CAUSE_WATCHDOG;
    case StopCause::kEstop: return v1::STOP_CAUSE_ESTOP;
    case StopCause::kProtective: return v1::STOP_CAUSE_PROTECTIVE;
  }
  return v1::STOP_CAUSE_UNSPECIFIED;
}

void AddPoint(google::protobuf::RepeatedPtrField<v1::Point2>* polygon, double x, double y) {
  v1::Point2* p = polygon->Add();
  p->set_x(x);
  p->set_y(y);
}

}  // namespace

RobotServer::RobotServer(asio::io_context& io, ServerConfig config, RobotBackend& backend)
    : io_(io),
      config_(std::move(config)),
      backend_(backend),
      acceptor_(io),
      accept_retry_timer_(io),
      wake_(io),
      safety_(SafetyFor(config_, backend)),
      auth_throttle_(config_.limits.auth_throttle),
      unauthenticated_log_(config_.limits.unauthenticated_log),
      navigation_(config_.navigator, NavigationHooks()) {
  if (!config_.log) config_.log = DefaultLog;
  if (!config_.image_encoder) {
    config_.image_encoder = [](const CameraReading& reading) { return EncodeCamera(reading); };
  }
}

RobotServer::~RobotServer() {
  // Stop() should have run on the io thread; never leave a thread behind.
  control_running_ = false;
  if (control_thread_.joinable()) control_thread_.join();
  backend_.SetCameraSink(nullptr);
  images_.reset();
}

double RobotServer::Now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RobotServer::Log(const std::string& line) const { config_.log(line); }

void RobotServer::LogUnauthenticated(const std::string& category, const std::string& line) {
  std::uint64_t held_back = 0;
  if (!unauthenticated_log_.Allow(category, Now(), &held_back)) return;
  Log(held_back ? line + " (and " + std::to_string(held_back) + " more '" + category + "' lines held back)" : line);
}

void RobotServer::Start() {
  start_ = std::chrono::steady_clock::now();
  const tcp::endpoint endpoint(asio::ip::make_address(config_.bind_address), config_.port);
  acceptor_.open(endpoint.protocol());
  acceptor_.set_option(tcp::acceptor::reuse_address(true));
  acceptor_.bind(endpoint);
  acceptor_.listen();
  port_ = acceptor_.local_endpoint().port();
  running_ = true;
  Log("serving " + backend_.Describe() + " on " + config_.bind_address + ":" + std::to_string(port_));
  Accept();
  wake_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) throw boost::system::system_error(error_code(errno, boost::system::system_category()), "eventfd");
  wake_.assign(wake_fd_);
  WaitForBatches();
  std::weak_ptr<int> alive = alive_;
  images_ = std::make_unique<ImageCoder>(config_.image_encoder, [this, alive](EncodedCameraReading frame) {
    if (frames_in_flight_ > 2) {  // the io thread is behind: this frame goes
      ++control_dropped_;
      return;
    }
    ++frames_in_flight_;
    asio::post(io_, [this, alive, frame = std::move(frame)] {
      if (!alive.lock()) return;
      --frames_in_flight_;
      if (running_) OnCodedFrame(frame);
    });
  });
  backend_.SetCameraSink(images_.get());
  control_running_ = true;
  control_thread_ = std::thread([this] { ControlLoop(); });
  UpdateSnapshot();
}

void RobotServer::Stop() {
  if (!running_) return;
  running_ = false;
  error_code ec;
  acceptor_.close(ec);
  accept_retry_timer_.cancel();
  control_running_ = false;
  if (control_thread_.joinable()) control_thread_.join();
  backend_.SetCameraSink(nullptr);
  if (images_) images_->Stop();
  wake_.close(ec);  // also closes wake_fd_
  auto connections = connections_;
  for (auto& [ptr, session] : connections) session->conn_->Close("robot shutting down");
  connections_.clear();
  UpdateSnapshot();
}

void RobotServer::Accept() {
  acceptor_.async_accept([this](const error_code& ec, tcp::socket socket) {
    if (!running_) return;
    if (ec) {
      if (ec != asio::error::operation_aborted) {
        // E.g. out of file descriptors: retry later instead of spinning.
        LogUnauthenticated("accept", "accept failed: " + ec.message());
        accept_retry_timer_.expires_after(std::chrono::milliseconds(100));
        accept_retry_timer_.async_wait([this](const error_code& wait_ec) {
          if (!wait_ec && running_) Accept();
        });
      }
      return;
    }
    const std::uint32_t id = next_session_id_++;
    auto session = std::make_shared<Session>(*this, std::move(socket), id);
    // A source that failed to authenticate too often waits (§5), before it costs anyone a slot.
    if (const double wait = auth_throttle_.WaitFor(session->source_, Now()); wait > 0.0) {
      counters_.rejected_connections++;
      connections_[session.get()] = session;
      session->RejectThrottled(wait);
      Accept();
      return;
    }
    // Too many connections still in the handshake: the oldest goes, so that
    // half-open connections cannot lock a console out.
    int unauthenticated = 0;
    Session* oldest = nullptr;
    for (const auto& [ptr, s] : connections_) {
      if (s->authenticated_ || !s->conn_->open()) continue;
      ++unauthenticated;
      if (!oldest || s->id_ < oldest->id_) oldest = s.get();
    }
    if (oldest && unauthenticated >= config_.limits.max_unauthenticated) {
      counters_.rejected_connections++;
      oldest->FailHandshake(v1::OVERLOADED, "too many connections in the handshake");
    }
    int open = 0;
    for (const auto& [ptr, s] : connections_) open += s->conn_->open() ? 1 : 0;
    connections_[session.get()] = session;
    if (open >= config_.limits.max_connections) {
      counters_.rejected_connections++;
      session->Reject(v1::OVERLOADED, "too many connections");
    } else {
      session->Start();
    }
    Accept();
  });
}

void RobotServer::OnAuthenticated(const std::shared_ptr<Session>& session) {
  console_authenticated_ = true;
  Log("session " + std::to_string(session->id_) + " authenticated: '" + session->name_ + "' from " +
      session->conn_->peer());
  v1::RobotMessage lease;
  lease.mutable_lease()->set_held(lease_.held());
  lease.mutable_lease()->set_holder_name(lease_.holder_name());
  session->Send(lease, false);
  SendSafetyProfile(*session);
  if (auto zones = navigation_.ZonesMessage()) session->Send(*zones, false);
  UpdateCameraWanted();
  UpdateSnapshot();
}

void RobotServer::SendSafetyProfile(Session& session) {
  const SafetyConfig& c = safety_.config();
  v1::RobotMessage m;
  auto* p = m.mutable_safety_profile();
  for (const auto& point : c.footprint) AddPoint(p->mutable_footprint(), point.x(), point.y());
  p->set_corridor_half_width(safety_.corridor_half_width());
  p->set_corridor_front(safety_.footprint_box().front);
  p->set_corridor_back(safety_.footprint_box().back);
  p->set_stop_margin(c.stop_margin);
  p->set_reaction_time(c.reaction_time);
  p->set_deceleration(std::min(c.brake_deceleration, c.base_deceleration));
  p->set_max_linear(c.max_linear);
  p->set_max_angular(c.max_angular);
  p->set_max_linear_acceleration(c.max_linear_acceleration);
  p->set_max_angular_acceleration(c.max_angular_acceleration);
  p->set_brake_deceleration(c.brake_deceleration);
  p->set_brake_angular_deceleration(c.brake_angular_deceleration);
  p->set_watchdog_timeout(c.watchdog_timeout);
  p->set_max_command_ttl(c.max_command_ttl);
  p->set_control_period(c.control_period);
  p->set_watchdog_stop_bound(WatchdogStopBound(c));
  p->set_scan_max_age(c.scan_max_age);
  p->set_confirm_scans(static_cast<std::uint32_t>(c.confirm_scans));
  p->set_neighbour_gap(c.neighbour_gap);
  p->set_persistence_gap(c.persistence_gap);
  p->set_max_thin_obstacle_speed(c.max_thin_obstacle_speed);
  session.Send(m, false);
}

void RobotServer::UpdateCameraWanted() {
  bool wanted = false;
  for (const auto& [ptr, session] : connections_) {
    wanted = wanted || (session->authenticated_ && session->conn_->open() && session->sensors_.rgbd());
  }
  if (images_) images_->SetWanted(wanted);
}

void RobotServer::OnCodedFrame(const EncodedCameraReading& frame) {
  v1::RobotMessage m;
  *m.mutable_rgbd() = ToProto(frame);
  Broadcast(m);
}

void RobotServer::OnSessionClosed(Session* session, const std::string& reason) {
  std::lock_guard<PriorityInheritingMutex> control_lock(control_mutex_);
  auto it = connections_.find(session);
  if (it == connections_.end()) return;
  auto keep = it->second;
  connections_.erase(it);
  if (session->authenticated_) {
    Log("session " + std::to_string(session->id_) + " ('" + session->name_ + "') closed: " + reason);
  }
  if (lease_.Release(session->id_)) {
    // A lost link stops the robot: the controller is gone, so is its command.
    safety_.OnControllerLost();
    navigation_.Stop("the console holding the lease disconnected");
    Log("control lease released: its console disconnected; stopping");
    SendEvent(v1::Event::WARNING, "controller_lost", "the console holding the lease disconnected: " + reason);
    BroadcastLease();
  }
  UpdateCameraWanted();
  UpdateSnapshot();
}

void RobotServer::OnConsoleMessage(Session& session, const v1::ConsoleMessage& message) {
  std::lock_guard<PriorityInheritingMutex> control_lock(control_mutex_);
  const double now = Now();
  switch (message.msg_case()) {
    case v1::ConsoleMessage::kVelocity:
      OnVelocity(session, message.velocity());
      break;
    case v1::ConsoleMessage::kHeartbeat: {
      if (lease_.HeldBy(session.id_)) {
        safety_.OnHeartbeat(now);
        last_controller_input_ = now;
      }
      v1::RobotMessage ack;
      ack.mutable_heartbeat_ack()->set_seq(message.heartbeat().seq());
      ack.mutable_heartbeat_ack()->set_console_time_us(message.heartbeat().console_time_us());
      ack.mutable_heartbeat_ack()->set_robot_stamp(now);
      session.Send(ack, false);
      break;
    }
    case v1::ConsoleMessage::kEstop: {
      const std::string reason = "e-stop by '" + session.name_ + "'" +
                                 (message.estop().reason().empty() ? "" : ": " + message.estop().reason().substr(0, 200));
      const bool was = safety_.estop_latched();
      safety_.EngageEstop(reason);
      safety_.Update(now, 0.0);
      navigation_.Stop(reason);
      Log(reason);
      if (!was) SendEvent(v1::Event::CRITICAL, "estop", reason);
      SendStatus();
      break;
    }
    case v1::ConsoleMessage::kReleaseEstop:
      if (!lease_.HeldBy(session.id_)) {
        RefuseCommand(session, v1::NOT_LEASE_HOLDER, "only the lease holder may release the e-stop", 0);
      } else if (safety_.estop_latched()) {
        safety_.ReleaseEstop();
        Log("e-stop released by '" + session.name_ + "'");
        SendEvent(v1::Event::INFO, "estop_released", "e-stop released by '" + session.name_ + "'");
        SendStatus();
      }
      break;
    case v1::ConsoleMessage::kSensorConfig:
      // Fields left unset stay as they are (docs/protocol.md §8).
      if (const std::string error = ApplySensorConfig(message.sensor_config(), &session.sensors_); !error.empty()) {
        RefuseCommand(session, v1::COMMAND_INVALID, error, 0);
      }
      UpdateCameraWanted();
      break;
    case v1::ConsoleMessage::kLease:
      if (message.lease().acquire()) {
        const bool had = lease_.HeldBy(session.id_);
        if (lease_.Acquire(session.id_, session.name_)) {
          if (!had) {
            safety_.OnControllerLost();  // a new controller starts from standstill and seq 1
            Log("control lease granted to '" + session.name_ + "' (session " + std::to_string(session.id_) + ")");
            BroadcastLease();
          }
        } else {
          RefuseCommand(session, v1::LEASE_HELD, "the control lease is held by '" + lease_.holder_name() + "'", 0);
          v1::RobotMessage m;
          m.mutable_lease()->set_held(true);
          m.mutable_lease()->set_holder_name(lease_.holder_name());
          session.Send(m, false);
        }
      } else if (lease_.Release(session.id_)) {
        safety_.OnControllerLost();
        navigation_.Stop("the lease holder released the lease");
        Log("control lease released by '" + session.name_ + "'");
        BroadcastLease();
      }
      break;
    case v1::ConsoleMessage::kGoal:
    case v1::ConsoleMessage::kCancelGoal:
    case v1::ConsoleMessage::kZones:
      OnNavigation(session, message);
      break;
    case v1::ConsoleMessage::MSG_NOT_SET:
      break;
  }
  UpdateSnapshot();
}

void RobotServer::OnVelocity(Session& session, const v1::VelocityCommand& command) {
  std::lock_guard<PriorityInheritingMutex> control_lock(control_mutex_);
  const std::uint64_t seq = command.seq();
  if (!lease_.HeldBy(session.id_)) {
    RefuseCommand(session, v1::NOT_LEASE_HOLDER, "this console does not hold the control lease", seq);
    return;
  }
  if (!backend_.CanMove()) {
    RefuseCommand(session, v1::NOT_SUPPORTED, "this robot serves a recording and cannot move", seq);
    return;
  }
  const double now = Now();
  const double max_ttl = config_.safety.max_command_ttl;
  const double ttl = command.ttl_ms() == 0 ? max_ttl : std::min(max_ttl, command.ttl_ms() / 1000.0);
  const CommandVerdict verdict = safety_.OnCommand(now, seq, command.linear(), command.angular(), ttl);
  switch (verdict) {
    case CommandVerdict::kAccepted:
    case CommandVerdict::kClamped:
      counters_.accepted_commands++;
      last_controller_input_ = now;
      return;
    case CommandVerdict::kRejectedStale:
      RefuseCommand(session, v1::COMMAND_STALE, ToString(verdict), seq);
      return;
    case CommandVerdict::kRejectedInvalid:
      RefuseCommand(session, v1::COMMAND_INVALID, ToString(verdict), seq);
      return;
    case CommandVerdict::kRejectedEstop:
      RefuseCommand(session, v1::ESTOP_LATCHED, ToString(verdict), seq);
      return;
    case CommandVerdict::kRejectedObstacle:
      last_controller_input_ = now;
      RefuseCommand(session, v1::PROTECTIVE_STOP, ToString(verdict), seq);
      return;
  }
}

void RobotServer::RefuseCommand(Session& session, v1::ErrorCode code, const std::string& why,
                                std::uint64_t seq) {
  counters_.refused_commands++;
  Log("refused command" + (seq ? " seq=" + std::to_string(seq) : std::string()) + " from '" + session.name_ +
      "' (session " + std::to_string(session.id_) + ", " + session.conn_->peer() + "): " + why);
  session.SendError(code, why, false, seq);
}

void RobotServer::Broadcast(v1::RobotMessage& message) {
  const double now = Now();
  for (auto& [ptr, session] : connections_) {
    if (session->authenticated_ && session->conn_->open()) session->SendSensor(message, now);
  }
}

void RobotServer::SendEvent(v1::Event::Severity severity, const std::string& code, const std::string& text) {
  v1::RobotMessage m;
  auto* e = m.mutable_event();
  e->set_stamp(Now());
  e->set_severity(severity);
  e->set_code(code);
  e->set_text(text);
  for (auto& [ptr, session] : connections_) {
    if (session->authenticated_ && session->conn_->open()) session->Send(m, false);
  }
}

void RobotServer::BroadcastLease() {
  for (auto& [ptr, session] : connections_) {
    if (!session->authenticated_ || !session->conn_->open()) continue;
    v1::RobotMessage m;
    m.mutable_lease()->set_held_by_you(lease_.HeldBy(session->id_));
    m.mutable_lease()->set_held(lease_.held());
    m.mutable_lease()->set_holder_name(lease_.holder_name());
    session->Send(m, false);
  }
}

void RobotServer::SendStatus() {
  std::lock_guard<PriorityInheritingMutex> control_lock(control_mutex_);
  const BackendState state = backend_state_;
  v1::RobotMessage m;
  auto* s = m.mutable_status();
  s->set_stamp(Now());
  s->set_battery_fraction(state.battery_fraction);
  s->set_estop_latched(safety_.estop_latched());
  s->set_estop_reason(safety_.estop_reason());
  s->set_measured_linear_velocity(state.linear_velocity);
  s->set_measured_angular_velocity(state.angular_velocity);
  s->set_lease_held(lease_.held());
  s->set_last_command_seq(safety_.last_seq());
  const Twist& out = safety_.output();
  if (safety_.estop_latched()) {
    s->set_mode(v1::MODE_ESTOP);
  } else if (!backend_.CanMove()) {
    s->set_mode(v1::MODE_REPLAY);
  } else if (safety_.protective_stop()) {
    s->set_mode(v1::MODE_PROTECTIVE_STOP);
  } else if (out.linear != 0.0 || out.angular != 0.0) {
    s->set_mode(v1::MODE_DRIVING);
  } else {
    s->set_mode(v1::MODE_IDLE);
  }
  // Added within version 1 (§7, §8): what the safety layer commands and
  // why; the corridor is drawn for the faster of the commanded and the
  // requested speed, in its direction.
  const Twist& requested = safety_.requested();
  s->set_commanded_linear_velocity(out.linear);
  s->set_commanded_angular_velocity(out.angular);
  s->set_target_linear_velocity(requested.linear);
  s->set_target_angular_velocity(requested.angular);
  s->set_stop_cause(ToProto(safety_.stop_cause()));
  s->set_free_distance_ahead(safety_.FreeDistance(1.0));
  s->set_free_distance_behind(safety_.FreeDistance(-1.0));
  const double v = std::abs(out.linear) >= std::abs(requested.linear) ? out.linear : requested.linear;
  const double length = safety_.CorridorLength(v);
  s->set_stopping_distance(length);
  const double w = safety_.corridor_half_width();
  const double start = v >= 0.0 ? safety_.footprint_box().front : -safety_.footprint_box().back;
  const double end = v >= 0.0 ? start + length : start - length;
  const double x0 = std::min(start, end), x1 = std::max(start, end);
  AddPoint(s->mutable_corridor(), x0, -w);
  AddPoint(s->mutable_corridor(), x1, -w);
  AddPoint(s->mutable_corridor(), x1, w);
  AddPoint(s->mutable_corridor(), x0, w);
  s->set_last_input_stamp(std::max(0.0, safety_.last_input()));
  s->set_stopped_since(std::max(0.0, stopped_since_));
  for (auto& [ptr, session] : connections_) {
    if (!session->authenticated_ || !session->conn_->open()) continue;
    s->set_lease_held_by_you(lease_.HeldBy(session->id_));
    session->Send(m, false);
  }
}

void RobotServer::ControlLoop() {
  // The control loop runs on its own thread so that neither socket I/O nor a
  // slow console can delay the safety layer, and neither rendering nor image
  // encoding in the backend can delay the I/O. It asks for a real-time
  // scheduling class: its work is well under a millisecond a cycle, but on a
  // busy machine a normal thread waits for a core for tens of milliseconds.
  if (config_.realtime_control) {
    const std::string refused = MakeCurrentThreadRealtime(config_.realtime_priority);
    if (!refused.empty()) Log("control loop runs without a real-time priority: " + refused);
  }
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(config_.control_period));
  auto next = std::chrono::steady_clock::now();
  double last = Now();
  bool started = !config_.hold_backend_until_client;
  bool finished_reported = false;
  while (control_running_) {
    next += period;
    const auto wake = std::chrono::steady_clock::now();
    if (next < wake) next = wake;  // fell behind: run again at once, do not catch up
    std::this_thread::sleep_until(next);
    const double now = Now();
    const double cpu_start = ThreadCpuSeconds();
    const double dt = std::min(std::max(now - last, 0.0), 0.1);
    last = now;

    // Safety layer first: it decides what the wheels get this cycle.
    Twist wheels;
    StopCause cause;
    {
      std::lock_guard<PriorityInheritingMutex> lock(control_mutex_);
      wheels = safety_.Update(now, dt);
      if (wheels.linear == 0.0 && wheels.angular == 0.0) {
        if (stopped_since_ < 0.0) stopped_since_ = now;
      } else {
        stopped_since_ = -1.0;
      }
      cause = safety_.stop_cause();
    }

    // Then the robot: drive and collect its sensors (engine types; the io
    // thread serialises them, the image thread codes camera frames).
    BackendOutput out;
    started = started || console_authenticated_;
    bool finished = false;
    if (started) {
      backend_.Advance(dt, wheels, &out);
      const BackendState state = backend_.State();
      std::lock_guard<PriorityInheritingMutex> lock(control_mutex_);
      backend_state_ = state;
      for (const OdometryReading& odometry : out.odometry) safety_.OnOdometry(now, odometry);
      for (const ScanReading& reading : out.scans) safety_.OnScan(now, reading.scan, reading.base_from_laser);
      finished = backend_.Finished() && !finished_reported;
      finished_reported = finished_reported || finished;
    }

    // Hand the output to the I/O thread. If it is behind, sensor data goes
    // first: bounded memory, and odometry/events still get through.
    if (batches_in_flight_ > 8) {  // about 80 ms behind
      control_dropped_ += out.scans.size() + out.encoded_frames.size();
      out.scans.clear();
      out.encoded_frames.clear();
    }
    // Wall time (what the safety layer waits for, preemption included) and
    // the thread's own CPU time (the cycle's work).
    const double cycle = Now() - now;
    const double cycle_cpu = ThreadCpuSeconds() - cpu_start;
    ++control_cycles_;
    if (cycle > config_.control_period) ++control_overruns_;
    if (cycle > max_cycle_.load()) max_cycle_ = cycle;
    if (cycle_cpu > max_cycle_cpu_.load()) max_cycle_cpu_ = cycle_cpu;
    ++cycle_histogram_[std::min<std::size_t>(static_cast<std::size_t>(cycle * 1e3), kCycleHistogramBins - 1)];
    // No asio::post here: it takes the io_context's lock, which a preempted
    // io thread may hold for a scheduler slice. A queue under a lock with
    // priority inheritance, and a write to an eventfd, never wait for long.
    {
      std::lock_guard<PriorityInheritingMutex> lock(batches_mutex_);
      batches_.push_back({std::move(out), cause, finished, now});
      ++batches_in_flight_;
    }
    const std::uint64_t one = 1;
    if (::write(wake_fd_, &one, sizeof(one)) < 0) {
      // EAGAIN: the counter is full, the io thread has been woken already.
    }
  }
}

void RobotServer::WaitForBatches() {
  wake_.async_read_some(asio::buffer(&wake_count_, sizeof(wake_count_)), [this](const error_code& ec, std::size_t) {
    if (ec || !running_) return;
    std::deque<Batch> batches;
    {
      std::lock_guard<PriorityInheritingMutex> lock(batches_mutex_);
      batches.swap(batches_);
      batches_in_flight_ -= static_cast<int>(batches.size());
    }
    for (Batch& b : batches) OnControlCycle(b.out, b.cause, b.finished, b.now);
    WaitForBatches();
  });
}

void RobotServer::OnControlCycle(BackendOutput& out, StopCause cause, bool finished, double now) {
  if (cause != last_cause_) {
    if (cause == StopCause::kWatchdog) {
      Log("watchdog: no valid command or heartbeat in time; stopping");
      SendEvent(v1::Event::WARNING, "watchdog_stop", "no valid command or heartbeat in time; stopping");
    } else if (cause == StopCause::kProtective) {
      Log("protective stop: obstacle inside the stopping distance");
      SendEvent(v1::Event::WARNING, "protective_stop", "obstacle inside the stopping distance");
    }
    last_cause_ = cause;
  }
  // Serialised here, on the io thread: events, then odometry before the scans
  // that a console interpolates with it, then frames a recording brought.
  for (const RobotEvent& event : out.events) {
    v1::RobotMessage m;
    *m.mutable_event() = ToProto(event);
    Broadcast(m);
  }
  for (const OdometryReading& odometry : out.odometry) {
    v1::RobotMessage m;
    *m.mutable_odometry() = ToProto(odometry);
    Broadcast(m);
  }
  for (const ScanReading& reading : out.scans) {
    v1::RobotMessage m;
    *m.mutable_scan() = ToProto(reading.scan, reading.base_from_laser);
    Broadcast(m);
  }
  for (const EncodedCameraReading& frame : out.encoded_frames) OnCodedFrame(frame);
  if (finished) {
    counters_.backend_finished = true;
    Log("backend finished: " + backend_.Describe());
    SendEvent(v1::Event::INFO, "replay_finished", "the recording has been served completely");
  }
  for (const auto& line : unauthenticated_log_.Summaries(now)) Log(line);
  // On a fixed schedule: 10 Hz, not 10 Hz less up to a control cycle each time.
  if (TickDue(now, config_.status_period, &next_status_)) SendStatus();
  UpdateSnapshot();
}

void RobotServer::UpdateSnapshot() {
  std::lock_guard<PriorityInheritingMutex> control_lock(control_mutex_);
  ServerSnapshot s = counters_;
  s.dropped_messages += control_dropped_;
  s.control_cycles = control_cycles_;
  s.control_overruns = control_overruns_;
  s.max_control_cycle = max_cycle_;
  s.max_control_cycle_cpu = max_cycle_cpu_;
  for (std::size_t i = 0; i < kCycleHistogramBins; ++i) s.control_cycle_ms[i] = cycle_histogram_[i];
  s.ignored_returns = safety_.ignored_returns();
  s.rejected_scans = safety_.rejected_scans();
  if (images_) {
    const ImageCoder::Counts images = images_->counts();
    s.images_coded = images.coded;
    s.images_skipped = images.skipped;
    s.images_failed = images.failed;
  }
  s.now = Now();
  s.wheels = safety_.output();
  s.estop_latched = safety_.estop_latched();
  s.protective_stop = safety_.protective_stop();
  s.lease_held = lease_.held();
  s.lease_holder = lease_.holder_name();
  s.connections = static_cast<int>(connections_.size());
  s.sessions = 0;
  for (const auto& [ptr, session] : connections_) s.sessions += session->authenticated_ ? 1 : 0;
  s.last_controller_input = last_controller_input_;
  s.stopped_since = stopped_since_;
  std::lock_guard<std::mutex> lock(snapshot_mutex_);
  snapshot_ = s;
}

ServerSnapshot RobotServer::Snapshot() const {
  std::lock_guard<std::mutex> lock(snapshot_mutex_);
  return snapshot_;
}

}  // namespace classmate::net

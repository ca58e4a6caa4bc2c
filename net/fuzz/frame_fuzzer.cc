// libFuzzer target: the frame decoder, both handshake state machines and the
// sealed record layer, fed with arbitrary bytes (scripts/fuzz.sh runs it).
//
// Input layout: byte 0 selects the mode, byte 1 the chunk size in which the
// remaining bytes reach the decoder (as a socket would split them).
//   mode % 4 == 0: bytes from a console to a robot, before authentication;
//   mode % 4 == 1: bytes from a robot to a console, before authentication;
//   mode % 4 == 2: after a real handshake, each decoded frame is a sealed
//                  record for the robot (almost always rejected by AES-GCM);
//   mode % 4 == 3: after a real handshake, each decoded frame is plaintext the
//                  console seals correctly, so ConsoleMessage parsing is reached;
//                  velocity commands go through the robot's safety layer, sensor
//                  configs through ApplySensorConfig, goals, cancels and zones
//                  through the navigation router to a navigator that checks it
//                  gets only valid ones, and the same bytes read as a
//                  RobotMessage feed its scans to the safety layer.
#include <cstddef>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "net/console_messages.h"
#include "net/convert.h"
#include "net/crypto.h"
#include "net/frame.h"
#include "net/handshake.h"
#include "net/navigation_router.h"
#include "net/safety.h"
#include "net/proto/classmate.pb.h"

#include <google/protobuf/stubs/logging.h>

namespace {

using classmate::net::ClientHandshake;
using classmate::net::FrameDecoder;
using classmate::net::HandshakeStep;
using classmate::net::RecordCipher;
using classmate::net::ServerHandshake;

const std::string kKey = "fuzzing pairing key 0123456789";
const std::string kClientNonce(32, 'c');
const std::string kServerNonce(32, 's');

// A navigator that traps on anything the router should have refused, and
// reports on every goal so that the router's bookkeeping is exercised.
class CheckingNavigator : public classmate::net::Navigator {
 public:
  void Attach(classmate::net::NavigatorReports* reports) override { reports_ = reports; }
  void Goal(const classmate::net::NavGoal& g) override {
    const auto& p = g.map_from_goal;
    if (g.id == 0 || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta) ||
        !(g.position_tolerance >= 0.0) || !(g.heading_tolerance >= 0.0) || g.place.size() > 64) {
      __builtin_trap();
    }
    reports_->Progress({g.id, classmate::net::MissionState::kDriving, 1.0, std::nullopt});
    if (g.id % 3 == 0) reports_->Outcome({g.id, classmate::net::MissionResult::kReached, p, ""});
  }
  void Cancel(std::uint64_t id) override {
    reports_->Outcome({id, classmate::net::MissionResult::kCancelled, {}, "cancelled"});
  }
  void Stop(const std::string& reason) override {
    reports_->Outcome({0, classmate::net::MissionResult::kStopped, {}, reason});
  }
  std::string SetZones(const std::vector<classmate::net::Zone>& zones) override {
    for (const auto& z : zones) {
      const std::size_t min = z.kind == classmate::net::ZoneKind::kVirtualWall ? 2 : 3;
      if (z.points.size() < min) __builtin_trap();
      for (const auto& p : z.points) {
        if (!p.allFinite()) __builtin_trap();
      }
    }
    return {};
  }

 private:
  classmate::net::NavigatorReports* reports_ = nullptr;
};

// Runs a correct handshake in memory; returns the server side.
ServerHandshake Authenticated(ClientHandshake* client) {
  ServerHandshake server(kKey, "robot", 7, kServerNonce);
  HandshakeStep s = server.OnFrame(client->Start());
  HandshakeStep c = client->OnFrame(s.replies.at(0));
  s = server.OnFrame(c.replies.at(0));
  client->OnFrame(s.replies.at(0));
  if (!server.done() || !client->done()) __builtin_trap();
  return server;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  google::protobuf::SetLogHandler(nullptr);  // invalid UTF-8 complaints would dominate the run time
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const int mode = data[0] % 4;
  const std::size_t chunk = 1 + data[1];
  data += 2;
  size -= 2;

  ClientHandshake client(kKey, "console", kClientNonce);
  ServerHandshake server(kKey, "robot", 7, kServerNonce);
  if (mode == 1) client.Start();
  if (mode >= 2) server = Authenticated(&client);
  RecordCipher rx(mode >= 2 ? server.keys().client_to_server : std::string(32, 'k'),
                  RecordCipher::kClientToServer);
  RecordCipher tx(mode >= 2 ? client.keys().client_to_server : std::string(32, 'k'),
                  RecordCipher::kClientToServer);

  classmate::net::SafetyLayer safety;
  double now = 0.0;
  CheckingNavigator navigator;
  classmate::net::NavigationRouter::Hooks hooks;
  hooks.now = [&now] { return now; };
  hooks.post = [](std::function<void()> fn) { fn(); };
  hooks.broadcast = [](classmate::v1::RobotMessage& m) {
    classmate::v1::RobotMessage back;
    if (!back.ParseFromString(m.SerializeAsString())) __builtin_trap();  // what the robot sends parses
  };
  classmate::net::NavigationRouter router(&navigator, hooks);
  classmate::v1::SensorConfig sensors = classmate::net::DefaultSensorConfig();
  bool holder = true;
  classmate::net::Twist previous;
  FrameDecoder decoder(mode >= 2 ? 64 * 1024 : classmate::net::kMaxHandshakeFrame);
  std::string payload;
  for (std::size_t off = 0; off < size; off += chunk) {
    const std::size_t n = std::min(chunk, size - off);
    if (decoder.Feed(data + off, n) != FrameDecoder::Status::kOk) return 0;
    while (decoder.Next(&payload)) {
      if (mode == 0) {
        if (server.OnFrame(payload).state != HandshakeStep::State::kContinue) return 0;
      } else if (mode == 1) {
        if (client.OnFrame(payload).state != HandshakeStep::State::kContinue) return 0;
      } else {
        const std::string record = mode == 2 ? payload : tx.Seal(payload);
        const auto plain = rx.Open(record);
        if (mode == 3 && !plain) __builtin_trap();  // a correctly sealed record must open
        if (!plain) return 0;
        classmate::v1::RobotMessage robot;
        if (robot.ParseFromString(*plain) && robot.has_scan()) {
          if (auto scan = classmate::net::FromProto(robot.scan())) {
            safety.OnScan(now, *scan, classmate::net::FromProto(robot.scan().base_from_laser()));
          }
        }
        if (robot.has_odometry()) safety.OnOdometry(now, classmate::net::FromProto(robot.odometry()));
        classmate::v1::ConsoleMessage msg;
        if (!msg.ParseFromString(*plain)) return 0;
        std::string again;
        msg.SerializeToString(&again);
        now += 0.01;
        if (msg.has_velocity()) {
          const auto& v = msg.velocity();
          safety.OnCommand(now, v.seq(), v.linear(), v.angular(), v.ttl_ms() / 1000.0);
        } else if (msg.has_heartbeat()) {
          safety.OnHeartbeat(now);
        } else if (msg.has_estop()) {
          safety.EngageEstop(msg.estop().reason());
        } else if (msg.has_release_estop()) {
          safety.ReleaseEstop();
        } else if (msg.has_lease()) {
          holder = msg.lease().acquire();
          if (!holder) router.Stop("lease released");
        } else if (msg.has_sensor_config()) {
          const classmate::v1::SensorConfig before = sensors;
          if (!classmate::net::ApplySensorConfig(msg.sensor_config(), &sensors).empty() &&
              before.SerializeAsString() != sensors.SerializeAsString()) {
            __builtin_trap();  // a refused config changes nothing
          }
        } else if (msg.has_goal() || msg.has_cancel_goal() || msg.has_zones()) {
          router.OnMessage(msg, {holder, true, safety.estop_latched()});
        } else if (msg.msg_case() == classmate::v1::ConsoleMessage::MSG_NOT_SET) {
          classmate::net::UnknownMember(msg);
        }
        const classmate::net::Twist out = safety.Update(now, 0.01);
        const auto& c = safety.config();
        if (!(std::abs(out.linear) <= c.max_linear) || !(std::abs(out.angular) <= c.max_angular)) {
          __builtin_trap();  // the safety layer must never let through more than its limits
        }
        if (safety.estop_latched() && (std::abs(out.linear) > std::abs(previous.linear) ||
                                       std::abs(out.angular) > std::abs(previous.angular))) {
          __builtin_trap();  // a latched e-stop only ever slows the robot down
        }
        previous = out;
      }
    }
  }
  return 0;
}

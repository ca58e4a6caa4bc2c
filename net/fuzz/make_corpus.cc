// Writes the seed corpus of frame_fuzzer into the folder given as argv[1]:
// each seed is a mode byte, a chunk byte and a byte stream (see frame_fuzzer.cc).
#include <fstream>
#include <iostream>
#include <string>

#include "net/frame.h"
#include "net/handshake.h"
#include "net/proto/classmate.pb.h"


using namespace classmate::net;

namespace {

void Write(const std::string& dir, const std::string& name, char mode, char chunk,
           const std::string& bytes) {
  std::ofstream out(dir + "/" + name, std::ios::binary);
  out << mode << chunk << bytes;
}

std::string Console(const classmate::v1::ConsoleMessage& m) { return EncodeFrame(m.SerializeAsString()); }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_corpus DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  const std::string key = "fuzzing pairing key 0123456789";
  ClientHandshake client(key, "console", std::string(32, 'c'));
  ServerHandshake server(key, "robot", 7, std::string(32, 's'));
  const std::string hello = client.Start();
  const HandshakeStep challenge = server.OnFrame(hello);
  const HandshakeStep proof = client.OnFrame(challenge.replies[0]);
  const HandshakeStep ok = server.OnFrame(proof.replies[0]);

  Write(dir, "hello", 0, 63, EncodeFrame(hello));
  Write(dir, "hello_proof", 0, 0, EncodeFrame(hello) + EncodeFrame(proof.replies[0]));
  ClientHandshake old(key, "console", std::string(32, 'c'));
  old.min_version = old.max_version = 0;
  Write(dir, "old_version", 0, 127, EncodeFrame(old.Start()));
  Write(dir, "challenge_ok", 1, 17, EncodeFrame(challenge.replies[0]) + EncodeFrame(ok.replies[0]));
  Write(dir, "oversized", 0, 3, std::string("\xff\xff\xff\xf0", 4) + "xyz");
  Write(dir, "half_frame", 0, 1, EncodeFrame(hello).substr(0, 20));
  Write(dir, "garbage", 0, 5, "GET / HTTP/1.1\r\nHost: robot\r\n\r\n");

  classmate::v1::ConsoleMessage v;
  v.mutable_velocity()->set_seq(1);
  v.mutable_velocity()->set_linear(0.2);
  v.mutable_velocity()->set_angular(-0.1);
  v.mutable_velocity()->set_ttl_ms(150);
  classmate::v1::ConsoleMessage hb;
  hb.mutable_heartbeat()->set_seq(3);
  hb.mutable_heartbeat()->set_console_time_us(123456789);
  classmate::v1::ConsoleMessage cfg;
  cfg.mutable_sensor_config()->set_rgbd(true);
  cfg.mutable_sensor_config()->set_max_rgbd_rate_hz(5);
  classmate::v1::ConsoleMessage es;
  es.mutable_estop()->set_reason("button");
  Write(dir, "console_messages", 3, 127, Console(v) + Console(hb) + Console(cfg) + Console(es));
  classmate::v1::RobotMessage scan;
  auto* sc = scan.mutable_scan();
  sc->set_angle_min(-3.14159f);
  sc->set_angle_increment(0.0174533f);
  sc->set_range_min(0.1f);
  sc->set_range_max(12.0f);
  for (int i = 0; i < 16; ++i) sc->add_ranges(0.3f + 0.1f * i);
  sc->mutable_base_from_laser()->set_x(0.05);
  classmate::v1::ConsoleMessage release;
  release.mutable_release_estop();
  Write(dir, "scan_then_drive", 3, 127,
        EncodeFrame(scan.SerializeAsString()) + Console(v) + Console(es) + Console(v) + Console(release));
  // Odometry between three scans: the safety layer's scan-to-scan matching.
  classmate::v1::RobotMessage odometry;
  odometry.mutable_odometry()->mutable_odom_from_base()->set_x(0.01);
  odometry.mutable_odometry()->set_linear_velocity(0.2);
  const std::string scan_frame = EncodeFrame(scan.SerializeAsString());
  const std::string odometry_frame = EncodeFrame(odometry.SerializeAsString());
  Write(dir, "odometry_scans_drive", 3, 127,
        scan_frame + odometry_frame + Console(v) + scan_frame + odometry_frame + scan_frame + Console(v));
  // The messages added within version 1 (issue 10): SafetyProfile, RobotStatus's new fields.
  classmate::v1::RobotMessage profile;
  auto* sp = profile.mutable_safety_profile();
  for (int i = 0; i < 4; ++i) {
    auto* point = sp->add_footprint();
    point->set_x(i < 2 ? 0.2 : -0.2);
    point->set_y(i % 3 == 0 ? 0.2 : -0.2);
  }
  sp->set_corridor_half_width(0.25);
  sp->set_watchdog_stop_bound(0.27);
  sp->set_confirm_scans(3);
  classmate::v1::RobotMessage status;
  auto* st = status.mutable_status();
  st->set_stop_cause(classmate::v1::STOP_CAUSE_PROTECTIVE);
  st->set_free_distance_ahead(0.12);
  st->set_stopping_distance(0.2);
  st->add_corridor()->set_x(0.2);
  st->set_last_input_stamp(12.5);
  Write(dir, "safety_profile_status", 3, 127,
        EncodeFrame(profile.SerializeAsString()) + EncodeFrame(status.SerializeAsString()) + Console(v));
  Write(dir, "sealed_garbage", 2, 40, EncodeFrame(std::string(40, '\x5a')));

  // Navigation (docs/protocol.md §8) and the other version 1 additions.
  classmate::v1::ConsoleMessage goal;
  auto* g = goal.mutable_goal();
  g->set_goal_id(3);
  g->mutable_map_from_goal()->set_x(2.5);
  g->mutable_map_from_goal()->set_y(-1.0);
  g->mutable_map_from_goal()->set_theta(1.57);
  g->set_position_tolerance(0.1f);
  g->set_heading_tolerance(0.2f);
  g->set_place("reading corner");
  classmate::v1::ConsoleMessage cancel;
  cancel.mutable_cancel_goal()->set_goal_id(3);
  classmate::v1::ConsoleMessage zones;
  zones.mutable_zones()->set_revision(1);
  auto* no_go = zones.mutable_zones()->add_zones();
  no_go->set_kind(classmate::v1::Zone::NO_GO);
  no_go->set_name("stairs");
  for (int i = 0; i < 4; ++i) {
    auto* p = no_go->add_points();
    p->set_x(i & 1);
    p->set_y(i >> 1);
  }
  auto* wall = zones.mutable_zones()->add_zones();
  wall->set_kind(classmate::v1::Zone::VIRTUAL_WALL);
  wall->add_points()->set_x(3);
  wall->add_points()->set_y(3);
  auto* slow = zones.mutable_zones()->add_zones();
  slow->set_kind(classmate::v1::Zone::SPEED_LIMIT);
  slow->set_max_speed(0.2f);
  for (int i = 0; i < 3; ++i) slow->add_points()->set_x(5 + i);
  classmate::v1::ConsoleMessage unlease;
  unlease.mutable_lease()->set_acquire(false);
  Write(dir, "navigation", 3, 127, Console(goal) + Console(zones) + Console(cancel) + Console(es) + Console(goal));
  Write(dir, "navigation_lease_lost", 3, 60, Console(goal) + Console(unlease) + Console(goal) + Console(cancel));
  classmate::v1::ConsoleMessage rate_only;
  rate_only.mutable_sensor_config()->set_max_rgbd_rate_hz(5);
  classmate::v1::ConsoleMessage bad_rate;
  bad_rate.mutable_sensor_config()->set_odometry(false);
  bad_rate.mutable_sensor_config()->set_max_scan_rate_hz(-1);
  // A ConsoleMessage member unknown to this robot (field 99), and an empty one.
  Write(dir, "sensors_and_unknown", 3, 31,
        Console(rate_only) + Console(bad_rate) + EncodeFrame(std::string("\x9a\x06\x00", 3)) + EncodeFrame(""));
  classmate::v1::Handshake inverted;
  inverted.mutable_hello()->set_min_version(3);
  inverted.mutable_hello()->set_max_version(1);
  inverted.mutable_hello()->set_client_nonce(std::string(32, 'c'));
  inverted.mutable_hello()->set_client_name(std::string(70, 'n'));
  Write(dir, "hello_inverted_long_name", 0, 63, EncodeFrame(inverted.SerializeAsString()));
  return 0;
}

// classmate-robot: the robot daemon. Serves a simulated robot (--world) or a
// recording (--replay) over the Classmate link (docs/protocol.md). The
// simulated robot is built as the console's built-in one is
// (net/builtin_robot.h) and served by the same RobotHost.
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "engine/io/camera_mount_file.h"
#include "engine/world/world_loader.h"
#include "net/builtin_robot.h"
#include "net/handshake.h"
#include "net/replay_backend.h"
#include "net/robot_host.h"
#include "net/sim_backend.h"

#include <google/protobuf/stubs/logging.h>

int main(int argc, char** argv) {
  using namespace classmate::net;
  CLI::App app{"classmate-robot: a Classmate robot over the network (docs/protocol.md)"};
  std::string world, replay, key, bind = "0.0.0.0", name = "classmate-robot";
  int port = 7447;
  std::uint64_t seed = 1;
  double replay_speed = 1.0;
  auto* world_opt = app.add_option("--world", world, "world file to simulate (resources/worlds/*.yaml)");
  auto* replay_opt = app.add_option("--replay", replay, "serve this recording instead of a simulated robot");
  world_opt->excludes(replay_opt);
  app.add_option("--replay-speed", replay_speed, "replay pace: 1 = as recorded, 4 = 4x faster, 0 = as fast as possible")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--port", port, "TCP port (0: ephemeral, printed)")->check(CLI::Range(0, 65535));
  app.add_option("--bind", bind, "address to listen on");
  app.add_option("--pairing-key", key,
                 "pairing key (at least 16 characters); default: $CLASSMATE_PAIRING_KEY, else a new random key is printed");
  app.add_option("--seed", seed, "simulator random seed");
  app.add_option("--name", name, "robot name shown to consoles");
  std::string mount_file;
  app.add_option("--camera-mount-file", mount_file,
                 "the simulated robot's camera mount (`classmate calibrate --write`; default 0.05,0,0.45,0,5,0)");
  CLI11_PARSE(app, argc, argv);
  // Malformed input from the network is handled (and logged once per
  // connection) by the daemon; protobuf's own parse complaints would let any
  // peer write to our log at line rate.
  google::protobuf::SetLogHandler(nullptr);

  if (world.empty() && replay.empty()) {
    std::cerr << "classmate-robot: give --world WORLD or --replay FILE\n";
    return 2;
  }
  std::unique_ptr<RobotBackend> backend;
  bool hold = false;
  if (!replay.empty()) {
    auto r = std::make_unique<ReplayBackend>(replay, replay_speed);
    if (!r->error().empty()) {
      std::cerr << "classmate-robot: " << r->error() << "\n";
      return 1;
    }
    backend = std::move(r);
    hold = true;  // start the recording when the first console is there
  } else {
    try {
      classmate::sim::SimConfig sim_config;
      sim_config.seed = seed;
      if (!mount_file.empty()) {
        const classmate::MountPose m = classmate::io::ReadCameraMountFile(mount_file).mount;
        sim_config.camera_mount.epsilon = Eigen::Vector3d(m.x, m.y, m.z);
        sim_config.camera_mount.roll_deg = m.roll_deg;
        sim_config.camera_mount.pitch_deg = m.pitch_deg;
        sim_config.camera_mount.yaw_deg = m.yaw_deg;
      }
      backend = MakeSimulatedRobot(classmate::world::LoadWorldFile(world), sim_config);
    } catch (const std::exception& e) {  // WorldFormatError, CameraMountFileError, a bad simulator configuration
      std::cerr << "classmate-robot: " << e.what() << "\n";
      return 2;
    }
  }

  if (key.empty()) {
    if (const char* env = std::getenv("CLASSMATE_PAIRING_KEY")) key = env;
  }
  const bool generated = key.empty();
  if (!generated && key.size() < kMinPairingKeyBytes) {
    std::cerr << "classmate-robot: the pairing key must have at least " << kMinPairingKeyBytes
              << " characters\n";
    return 2;
  }

  // SIGINT and SIGTERM are taken by sigwait below: block them before any
  // thread starts, so that every thread inherits the mask.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  ServerConfig config;
  config.bind_address = bind;
  config.port = static_cast<std::uint16_t>(port);
  config.pairing_key = key;  // empty: RobotHost makes a random one
  config.robot_name = name;
  config.hold_backend_until_client = hold;
  const double control_period = config.control_period;
  std::unique_ptr<RobotHost> host;
  try {
    host = std::make_unique<RobotHost>(std::move(backend), std::move(config));
  } catch (const std::invalid_argument& e) {
    std::cerr << "classmate-robot: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "classmate-robot: cannot listen on " << bind << ":" << port << ": " << e.what() << "\n";
    return 1;
  }
  if (generated) std::cout << "pairing key: " << host->pairing_key() << std::endl;
  std::cout << "listening on " << bind << ":" << host->port() << std::endl;
  int signal = 0;
  sigwait(&signals, &signal);
  const ServerSnapshot s = host->Snapshot();
  host.reset();
  std::cerr << "classmate-robot: control loop ran " << s.control_cycles << " cycles, longest "
            << s.max_control_cycle * 1000.0 << " ms, " << s.control_overruns << " longer than "
            << control_period * 1000.0 << " ms; " << s.refused_commands << " commands refused, "
            << s.auth_failures << " failed authentications\n";
  return 0;
}

// classmate-robot: the robot daemon. Serves a simulated robot (--world) or a
// recording (--replay) over the Classmate link (docs/protocol.md).
#include <CLI/CLI.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "net/crypto.h"
#include "net/handshake.h"
#include "net/replay_backend.h"
#include "net/server.h"
#include "net/sim_backend.h"
#include "engine/world/world_loader.h"

#include <google/protobuf/stubs/logging.h>

namespace {

std::unique_ptr<classmate::net::RobotBackend> MakeWorldBackend(const std::string& path, std::uint64_t seed,
                                                               classmate::net::SafetyConfig* safety,
                                                               std::string* error) {
  try {
    const classmate::world::World world = classmate::world::LoadWorldFile(path);
    classmate::sim::SimConfig config;
    config.seed = seed;
    *safety = classmate::net::SafetyConfigFor(config.base, *safety);
    return std::make_unique<classmate::net::SimBackend>(world, config);
  } catch (const std::exception& e) {  // WorldFormatError, or a bad simulator configuration
    *error = e.what();
    return nullptr;
  }
}

}  // namespace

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
  SafetyConfig safety;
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
    std::string error;
    backend = MakeWorldBackend(world, seed, &safety, &error);
    if (!backend) {
      std::cerr << "classmate-robot: " << error << "\n";
      return 2;
    }
  }

  if (key.empty()) {
    if (const char* env = std::getenv("CLASSMATE_PAIRING_KEY")) key = env;
  }
  if (key.empty()) {
    key = ToHex(RandomBytes(16));
    std::cout << "pairing key: " << key << std::endl;
  }
  if (key.size() < kMinPairingKeyBytes) {
    std::cerr << "classmate-robot: the pairing key must have at least " << kMinPairingKeyBytes
              << " characters\n";
    return 2;
  }

  boost::asio::io_context io;
  ServerConfig config;
  config.bind_address = bind;
  config.port = static_cast<std::uint16_t>(port);
  config.pairing_key = key;
  config.robot_name = name;
  config.hold_backend_until_client = hold;
  config.safety = safety;
  RobotServer server(io, config, *backend);
  try {
    server.Start();
  } catch (const std::exception& e) {
    std::cerr << "classmate-robot: cannot listen on " << bind << ":" << port << ": " << e.what() << "\n";
    return 1;
  }
  std::cout << "listening on " << bind << ":" << server.port() << std::endl;
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code&, int) {
    server.Stop();
    io.stop();
  });
  io.run();
  const ServerSnapshot s = server.Snapshot();
  std::cerr << "classmate-robot: control loop ran " << s.control_cycles << " cycles, longest "
            << s.max_control_cycle * 1000.0 << " ms, " << s.control_overruns << " longer than "
            << config.control_period * 1000.0 << " ms; " << s.refused_commands << " commands refused, "
            << s.auth_failures << " failed authentications\n";
  return 0;
}

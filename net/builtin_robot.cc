#include "net/builtin_robot.h"

#include "engine/world/world.h"
#include "net/robot_host.h"
#include "net/sim_backend.h"

namespace classmate::net {

std::unique_ptr<SimBackend> MakeSimulatedRobot(const world::World& world, const sim::SimConfig& config) {
  return std::make_unique<SimBackend>(world, config);
}

std::unique_ptr<SimBackend> MakeSimulatedRobot(const world::World& world, std::uint64_t seed) {
  sim::SimConfig config;
  config.seed = seed;
  return MakeSimulatedRobot(world, config);
}

BuiltinRobot::BuiltinRobot(const world::World& world, std::uint64_t seed) {
  auto backend = MakeSimulatedRobot(world, seed);
  backend_ = backend.get();
  ServerConfig config;
  config.bind_address = "127.0.0.1";
  config.port = 0;
  config.robot_name = "built-in simulated robot (" + world.name + ")";
  config.log = [](const std::string&) {};  // the console shows events, not the daemon's log
  host_ = std::make_unique<RobotHost>(std::move(backend), std::move(config));
}

BuiltinRobot::~BuiltinRobot() = default;

std::uint16_t BuiltinRobot::port() const { return host_->port(); }
const std::string& BuiltinRobot::pairing_key() const { return host_->pairing_key(); }
std::optional<Rigid2> BuiltinRobot::TrueMapFromBaseAt(double stamp) const {
  return backend_->TrueMapFromBaseAt(stamp);
}
const SafetyConfig& BuiltinRobot::safety_config() const { return host_->safety_config(); }
ServerSnapshot BuiltinRobot::Snapshot() const { return host_->Snapshot(); }

}  // namespace classmate::net

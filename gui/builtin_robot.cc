#include "gui/builtin_robot.h"

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "engine/world/world.h"
#include "net/crypto.h"
#include "net/server.h"
#include "net/sim_backend.h"

namespace classmate::gui {

struct BuiltinRobot::Impl {
  boost::asio::io_context io;
  std::unique_ptr<net::SimBackend> backend;
  std::unique_ptr<net::RobotServer> server;
  std::string key;
  std::thread thread;
  std::mutex mutex;
  std::condition_variable ran_out;
  bool finished = false;  // guarded by mutex
};

BuiltinRobot::BuiltinRobot(const world::World& world, std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
  sim::SimConfig sim_config;
  sim_config.seed = seed;
  impl_->backend = std::make_unique<net::SimBackend>(world, sim_config);
  impl_->key = net::ToHex(net::RandomBytes(16));
  net::ServerConfig config;
  config.bind_address = "127.0.0.1";
  config.port = 0;
  config.pairing_key = impl_->key;
  config.robot_name = "built-in simulated robot (" + world.name + ")";
  config.log = [](const std::string&) {};  // the console shows events, not the daemon's log
  impl_->server = std::make_unique<net::RobotServer>(impl_->io, config, *impl_->backend);
  impl_->server->Start();
  impl_->thread = std::thread([this] {
    impl_->io.run();
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->finished = true;
    impl_->ran_out.notify_all();
  });
}

BuiltinRobot::~BuiltinRobot() {
  // Stop on the server's own thread and let the loop drain: the cancelled
  // operations complete while the server and its sessions still exist, so no
  // handler is left to run against a destroyed server. A loop that does not
  // run out within 3 s is stopped.
  boost::asio::post(impl_->io, [this] { impl_->server->Stop(); });
  {
    std::unique_lock<std::mutex> lock(impl_->mutex);
    if (!impl_->ran_out.wait_for(lock, std::chrono::seconds(3), [this] { return impl_->finished; })) {
      impl_->io.stop();
    }
  }
  if (impl_->thread.joinable()) impl_->thread.join();
}

std::uint16_t BuiltinRobot::port() const { return impl_->server->port(); }
const std::string& BuiltinRobot::pairing_key() const { return impl_->key; }
std::optional<Rigid2> BuiltinRobot::TrueMapFromBaseAt(double stamp) const {
  return impl_->backend->TrueMapFromBaseAt(stamp);
}

}  // namespace classmate::gui

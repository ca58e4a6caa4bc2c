#include "net/robot_host.h"

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "net/crypto.h"
#include "net/server.h"

namespace classmate::net {

struct RobotHost::Impl {
  boost::asio::io_context io;
  std::unique_ptr<RobotBackend> backend;
  std::unique_ptr<RobotServer> server;
  std::string key;
  std::thread thread;
  std::mutex mutex;
  std::condition_variable ran_out;
  bool finished = false;  // guarded by mutex
};

RobotHost::RobotHost(std::unique_ptr<RobotBackend> backend, ServerConfig config)
    : impl_(std::make_unique<Impl>()) {
  if (config.pairing_key.empty()) config.pairing_key = ToHex(RandomBytes(16));
  impl_->key = config.pairing_key;
  impl_->backend = std::move(backend);
  impl_->server = std::make_unique<RobotServer>(impl_->io, std::move(config), *impl_->backend);
  try {
    impl_->server->Start();
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error(std::string("cannot listen: ") + e.what());
  }
  impl_->thread = std::thread([this] {
    impl_->io.run();
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->finished = true;
    impl_->ran_out.notify_all();
  });
}

RobotHost::~RobotHost() {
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

std::uint16_t RobotHost::port() const { return impl_->server->port(); }
const std::string& RobotHost::pairing_key() const { return impl_->key; }
ServerSnapshot RobotHost::Snapshot() const { return impl_->server->Snapshot(); }
const SafetyConfig& RobotHost::safety_config() const { return impl_->server->safety_config(); }
RobotBackend& RobotHost::backend() { return *impl_->backend; }
const RobotBackend& RobotHost::backend() const { return *impl_->backend; }

}  // namespace classmate::net

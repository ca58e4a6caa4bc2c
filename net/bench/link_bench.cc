// Throughput and latency of the robot link on loopback (docs/benchmarks.md,
// "Robot link"). The robot side runs in a child process with a synthetic
// sensor backend that encodes every RGB-D frame live (JPEG + 16-bit PNG, as
// the daemon does); the console side is a RobotClient in this process that
// decodes every message and every image. Reports drops, latency from the
// robot sealing a message to the console having decoded it, and CPU per side.
//
//   classmate_link_bench [--seconds 20] [--width 640 --height 480]
//                        [--rgbd-rate 30] [--scan-rate 10] [--odom-rate 50]
//   classmate_link_bench --connect HOST:PORT --key KEY [--seconds N]   (any robot)
//   ... --record FILE   also records what it received (classmate-robot --replay FILE)
#include <CLI/CLI.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <random>
#include <thread>

#include "net/client.h"
#include "net/convert.h"
#include "net/server.h"

using namespace classmate;
using namespace classmate::net;

namespace {

double CpuSeconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

std::uint64_t UnixMicros() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
}

/// Synthetic sensors at fixed rates: a textured, moving colour image, a depth
/// ramp with noise, a 720-beam scan, odometry. Labelled synthetic: this is a
/// load generator for the benchmark, not a robot. As a real camera driver,
/// it renders frames on a thread of its own and hands them to the daemon's
/// image coder (the control loop carries only control).
class SyntheticBackend : public RobotBackend {
 public:
  SyntheticBackend(int width, int height, double rgbd_hz, double scan_hz, double odom_hz)
      : w_(width), h_(height), rgbd_hz_(rgbd_hz), scan_hz_(scan_hz), odom_hz_(odom_hz), rng_(7) {
    frame_.intrinsics = {w_, h_, 0.9 * w_, 0.9 * w_, w_ / 2.0, h_ / 2.0};
    frame_.rgb.resize(static_cast<std::size_t>(w_) * h_ * 3);
    frame_.depth.resize(static_cast<std::size_t>(w_) * h_);
    noise_.resize(frame_.depth.size());
    std::normal_distribution<double> n(0.0, 6.0);
    for (auto& v : noise_) v = static_cast<std::int16_t>(n(rng_));
    camera_ = std::thread([this] { CameraLoop(); });
  }
  ~SyntheticBackend() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    camera_.join();
  }
  std::string Describe() const override { return "synthetic benchmark sensors"; }
  bool CanMove() const override { return true; }
  BackendState State() const override { return {}; }
  void SetCameraSink(CameraSink* sink) override {
    std::lock_guard<std::mutex> lock(sink_mutex_);
    sink_ = sink;
  }

  void Advance(double dt, const Twist&, BackendOutput* out) override {
    t_ += dt;
    while (t_ >= next_odom_) {  // every reading that fell due, even after a slow cycle
      next_odom_ += 1.0 / odom_hz_;
      OdometryReading o;
      o.stamp = next_odom_ - 1.0 / odom_hz_;
      o.odom_from_base = Rigid2(0.1 * t_, 0.0, 0.0);
      out->odometry.push_back(o);
    }
    while (t_ >= next_scan_) {
      next_scan_ += 1.0 / scan_hz_;
      LaserScan s;
      s.stamp = next_scan_ - 1.0 / scan_hz_;
      s.angle_min = static_cast<float>(-M_PI);
      s.angle_increment = static_cast<float>(M_PI / 360);
      s.angle_max = s.angle_min + 719 * s.angle_increment;
      s.range_min = 0.15f;
      s.range_max = 12.0f;
      for (int i = 0; i < 720; ++i) s.ranges.push_back(static_cast<float>(2.0 + std::sin(i * 0.05 + t_)));
      out->scans.push_back({std::move(s), Rigid2(0.05, 0.0, 0.0)});
    }
    if (t_ >= next_rgbd_) {
      next_rgbd_ += 1.0 / rgbd_hz_;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        due_ = t_;
      }
      wake_.notify_one();
    }
  }

  std::vector<double> RenderMs() {
    std::lock_guard<std::mutex> lock(mutex_);
    return render_ms_;
  }

 private:
  void CameraLoop() {
    for (;;) {
      double stamp = 0.0;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return stop_ || due_ >= 0.0; });
        if (stop_) return;
        stamp = due_;
        due_ = -1.0;
      }
      const auto r0 = std::chrono::steady_clock::now();
      Render(stamp);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        render_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - r0).count());
      }
      std::lock_guard<std::mutex> lock(sink_mutex_);
      if (sink_) sink_->OnFrame(CameraReading{frame_, Eigen::Isometry3d::Identity()});
    }
  }

  void Render(double t) {
    frame_.stamp = t;
    const int shift = static_cast<int>(t * 60.0);
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * w_ + x;
        const int checker = (((x + shift) / 16) + (y / 16)) % 2;
        frame_.rgb[3 * i] = static_cast<std::uint8_t>((x + shift) * 255 / w_);
        frame_.rgb[3 * i + 1] = static_cast<std::uint8_t>(y * 255 / h_);
        frame_.rgb[3 * i + 2] = static_cast<std::uint8_t>(checker ? 200 : 40);
        frame_.depth[i] = static_cast<std::uint16_t>(800 + 4 * y + noise_[(i + shift) % noise_.size()]);
      }
    }
  }

  int w_, h_;
  double rgbd_hz_, scan_hz_, odom_hz_;
  std::mt19937 rng_;
  RgbdFrame frame_;  // the camera thread's
  std::vector<std::int16_t> noise_;
  double t_ = 0.0, next_odom_ = 0.0, next_scan_ = 0.0, next_rgbd_ = 0.0;
  std::mutex mutex_;
  std::condition_variable wake_;
  double due_ = -1.0;  // guarded by mutex_: stamp of the frame to render
  std::vector<double> render_ms_;  // guarded by mutex_
  bool stop_ = false;  // guarded by mutex_
  std::mutex sink_mutex_;
  CameraSink* sink_ = nullptr;  // guarded by sink_mutex_
  std::thread camera_;
};

/// Times the daemon's image coding (on its image thread).
struct EncodeTimes {
  std::mutex mutex;
  std::vector<double> ms;
  std::size_t bytes = 0;
};

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

struct Samples {
  std::mutex mutex;
  std::vector<double> all_ms, rgbd_ms, rgbd_decoded_ms, image_decode_ms;
  int odometry = 0, scans = 0, rgbd = 0, decode_failures = 0;
  std::uint64_t bytes = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"classmate_link_bench: robot link throughput and latency on loopback"};
  double seconds = 20.0, rgbd_hz = 30.0, scan_hz = 10.0, odom_hz = 50.0;
  int width = 640, height = 480;
  std::string connect, key = "benchmark pairing key 0123456789";
  app.add_option("--seconds", seconds, "measurement time");
  app.add_option("--width", width);
  app.add_option("--height", height);
  app.add_option("--rgbd-rate", rgbd_hz);
  app.add_option("--scan-rate", scan_hz);
  app.add_option("--odom-rate", odom_hz);
  app.add_option("--connect", connect, "HOST:PORT of a running classmate-robot instead of the synthetic one");
  app.add_option("--key", key, "pairing key");
  std::string record;
  app.add_option("--record", record, "also record everything received to this file (for classmate-robot --replay)");
  CLI11_PARSE(app, argc, argv);

  int stats_pipe[2] = {-1, -1};
  pid_t child = -1;
  std::uint16_t port = 0;
  std::string host = "127.0.0.1";
  if (connect.empty()) {
    int port_pipe[2];
    if (pipe(port_pipe) != 0 || pipe(stats_pipe) != 0) return 1;
    child = fork();
    if (child == 0) {  // the robot
      SyntheticBackend backend(width, height, rgbd_hz, scan_hz, odom_hz);
      EncodeTimes encode;
      boost::asio::io_context io;
      ServerConfig config;
      config.bind_address = "127.0.0.1";
      config.pairing_key = key;
      config.log = [](const std::string&) {};
      config.image_encoder = [&encode](const CameraReading& reading) {
        const auto t0 = std::chrono::steady_clock::now();
        auto coded = EncodeCamera(reading);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard<std::mutex> lock(encode.mutex);
        encode.ms.push_back(ms);
        if (coded) encode.bytes += coded->color_jpeg.size() + coded->depth_png.size();
        return coded;
      };
      RobotServer server(io, config, backend);
      server.Start();
      port = server.port();
      if (write(port_pipe[1], &port, sizeof(port)) != sizeof(port)) _exit(1);
      const double cpu0 = CpuSeconds(RUSAGE_SELF);
      std::thread stopper([&] {
        std::this_thread::sleep_for(std::chrono::duration<double>(seconds + 1.5));
        boost::asio::post(io, [&] {
          server.Stop();
          io.stop();
        });
      });
      io.run();
      stopper.join();
      const double cpu = CpuSeconds(RUSAGE_SELF) - cpu0;
      const ServerSnapshot s = server.Snapshot();
      char line[256];
      std::lock_guard<std::mutex> lock(encode.mutex);
      const int n = std::snprintf(line, sizeof(line), "%.3f %.3f %.3f %zu %llu %.3f %.3f\n", cpu / (seconds + 1.5),
                                  Percentile(encode.ms, 0.5), Percentile(encode.ms, 0.99),
                                  encode.ms.empty() ? 0 : encode.bytes / encode.ms.size(),
                                  static_cast<unsigned long long>(s.dropped_messages),
                                  Percentile(backend.RenderMs(), 0.5) * rgbd_hz / 10.0, s.max_control_cycle * 1e3);
      if (write(stats_pipe[1], line, static_cast<std::size_t>(n)) != n) _exit(1);
      _exit(0);
    }
    if (read(port_pipe[0], &port, sizeof(port)) != sizeof(port)) return 1;
  } else {
    const auto colon = connect.rfind(':');
    host = connect.substr(0, colon);
    port = static_cast<std::uint16_t>(std::stoi(connect.substr(colon + 1)));
  }

  Samples samples;
  ClientConfig config;
  config.host = host;
  config.port = port;
  config.pairing_key = key;
  config.name = "link bench";
  RobotClient client(config);
  bool measuring = false;
  // As a console should: the io thread only parses; images are decoded on a worker.
  std::mutex queue_mutex;
  std::condition_variable queue_cv;
  struct Pending {
    v1::RgbdFrame frame;
    std::uint64_t sent_us;
  };
  std::deque<Pending> queue;
  bool done = false;
  std::thread decoder([&] {
    for (;;) {
      std::unique_lock<std::mutex> lock(queue_mutex);
      queue_cv.wait(lock, [&] { return done || !queue.empty(); });
      if (queue.empty()) return;
      Pending pending = std::move(queue.front());
      queue.pop_front();
      lock.unlock();
      const auto t0 = std::chrono::steady_clock::now();
      const bool ok = DecodeRgbd(pending.frame).has_value();
      const double image_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      const double decoded_ms =
          (static_cast<double>(UnixMicros()) - static_cast<double>(pending.sent_us)) / 1000.0;
      std::lock_guard<std::mutex> slock(samples.mutex);
      samples.decode_failures += ok ? 0 : 1;
      if (!measuring) continue;
      samples.rgbd_decoded_ms.push_back(decoded_ms);
      samples.image_decode_ms.push_back(image_ms);
    }
  });
  client.SetMessageHandler([&](const v1::RobotMessage& m) {
    const double ms = (static_cast<double>(UnixMicros()) - static_cast<double>(m.sent_unix_us())) / 1000.0;
    if (m.has_rgbd()) {
      std::lock_guard<std::mutex> lock(queue_mutex);
      queue.push_back({m.rgbd(), m.sent_unix_us()});
      queue_cv.notify_one();
    }
    std::lock_guard<std::mutex> lock(samples.mutex);
    if (!measuring) return;
    samples.all_ms.push_back(ms);
    samples.odometry += m.has_odometry();
    samples.scans += m.has_scan();
    if (m.has_rgbd()) {
      samples.rgbd++;
      samples.rgbd_ms.push_back(ms);
    }
  });
  client.Start();
  for (int i = 0; i < 500 && client.state() != LinkState::kConnected; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (client.state() != LinkState::kConnected) {
    std::cerr << "could not connect: " << client.Stats().last_error << "\n";
    return 1;
  }
  if (!record.empty() && !client.StartRecording(record)) {
    std::cerr << "cannot record to " << record << "\n";
    return 1;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // warm-up
  const LinkStats before = client.Stats();
  const double cpu0 = CpuSeconds(RUSAGE_SELF);
  {
    std::lock_guard<std::mutex> lock(samples.mutex);
    measuring = true;
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  {
    std::lock_guard<std::mutex> lock(samples.mutex);
    measuring = false;
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double console_cpu = (CpuSeconds(RUSAGE_SELF) - cpu0) / elapsed;
  const LinkStats after = client.Stats();
  if (!record.empty() && !client.StopRecording()) std::cerr << "recording to " << record << " failed\n";
  client.Stop();
  {
    std::lock_guard<std::mutex> qlock(queue_mutex);
    done = true;
    queue_cv.notify_one();
  }
  decoder.join();

  std::lock_guard<std::mutex> lock(samples.mutex);
  std::printf("robot link benchmark: %s, %.1f s measured\n",
              connect.empty() ? "synthetic robot in a child process, loopback" : connect.c_str(), elapsed);
  if (connect.empty()) {
    std::printf("load: RGB-D %dx%d at %.0f Hz (JPEG q85 + PNG level 1), 720-beam scans at %.0f Hz, odometry at %.0f Hz\n",
                width, height, rgbd_hz, scan_hz, odom_hz);
  }
  if (connect.empty()) {
    std::printf("received: %d odometry (expected %.0f), %d scans (%.0f), %d RGB-D (%.0f)\n", samples.odometry,
                odom_hz * elapsed, samples.scans, scan_hz * elapsed, samples.rgbd, rgbd_hz * elapsed);
  } else {
    std::printf("received: %d odometry, %d scans, %d RGB-D\n", samples.odometry, samples.scans, samples.rgbd);
  }
  std::printf("dropped (seq gaps): %llu, image decode failures: %d\n",
              static_cast<unsigned long long>(after.dropped - before.dropped), samples.decode_failures);
  std::printf("bandwidth: %.1f MB/s\n", static_cast<double>(after.bytes - before.bytes) / elapsed / 1e6);
  std::printf("latency seal -> decoded message, all messages: p50 %.2f ms, p99 %.2f ms, max %.2f ms (n=%zu)\n",
              Percentile(samples.all_ms, 0.5), Percentile(samples.all_ms, 0.99), Percentile(samples.all_ms, 1.0),
              samples.all_ms.size());
  std::printf("latency seal -> decoded message, RGB-D:        p50 %.2f ms, p99 %.2f ms\n",
              Percentile(samples.rgbd_ms, 0.5), Percentile(samples.rgbd_ms, 0.99));
  std::printf("latency seal -> decoded JPEG+PNG images:       p50 %.2f ms, p99 %.2f ms (decoded on a worker thread; decode alone p50 %.2f ms)\n",
              Percentile(samples.rgbd_decoded_ms, 0.5), Percentile(samples.rgbd_decoded_ms, 0.99),
              Percentile(samples.image_decode_ms, 0.5));
  std::printf("CPU console side (receive, decrypt, parse, decode images): %.0f %% of one core\n", 100.0 * console_cpu);
  if (child > 0) {
    waitpid(child, nullptr, 0);
    char line[256] = {0};
    const ssize_t n = read(stats_pipe[0], line, sizeof(line) - 1);
    double robot_cpu = 0, enc50 = 0, enc99 = 0;
    std::size_t frame_bytes = 0;
    unsigned long long robot_dropped = 0;
    double render_percent = 0, max_cycle_ms = 0;
    if (n > 0 && std::sscanf(line, "%lf %lf %lf %zu %llu %lf %lf", &robot_cpu, &enc50, &enc99, &frame_bytes,
                             &robot_dropped, &render_percent, &max_cycle_ms) == 7) {
      std::printf("CPU robot side (render synthetic frames, encode, seal, send): %.0f %% of one core, of which ~%.0f %% rendering\n",
                  100.0 * robot_cpu, render_percent);
      std::printf("robot: encode JPEG+PNG p50 %.2f ms, p99 %.2f ms, %.0f kB per RGB-D frame, %llu messages dropped\n",
                  enc50, enc99, static_cast<double>(frame_bytes) / 1e3, robot_dropped);
      std::printf("robot: longest control cycle %.2f ms (rendering and coding run on other threads)\n", max_cycle_ms);
    }
  }
  return 0;
}

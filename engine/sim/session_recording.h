#pragma once
// The simulator's output as a session file (the format itself is
// engine/io's): the META chunk that describes a simulated run, and a sink
// that writes every reading with its ground truth.

#include <string>

#include "engine/io/session_writer.h"
#include "engine/sim/simulator.h"

namespace classmate::sim {

/// The META JSON of a simulated session: format, world, seed, configuration
/// and object table (id, name, class). Deterministic for equal inputs.
std::string SessionMetaJson(const world::World& world, const SimConfig& config,
                            const std::string& source = "simulator");

/// Writes what the simulator emits, ground truth included, to a session.
class SessionSink : public SensorSink {
 public:
  explicit SessionSink(io::SessionWriter* writer) : writer_(writer) {}
  void OnState(const WorldState& state) override { writer_->WriteState(state); }
  void OnOdometry(const OdometryReading& odom) override { writer_->WriteOdometry(odom); }
  void OnScan(const LaserScan& scan, const ScanTruth& truth) override { writer_->WriteScan(scan, &truth); }
  void OnRgbd(const RgbdFrame& frame, const FrameTruth& truth) override { writer_->WriteRgbd(frame, &truth); }

 private:
  io::SessionWriter* writer_;
};

}  // namespace classmate::sim

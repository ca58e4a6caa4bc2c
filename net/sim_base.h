#pragma once
// The simulated base (engine/sim) as the safety layer sees it. Plain C++, no
// sockets: the daemon's SimBackend and the headless experiments
// (cli/safety_guard.h) describe the simulated base with the same function,
// and both hand it to the one factory, SafetyConfigFor (net/safety_config.h).

#include "engine/sim/diff_drive.h"
#include "net/safety_config.h"

namespace classmate::net {

/// The simulated base as the safety layer sees it: top speeds, how hard it
/// really brakes, its command latency and its (disc) footprint.
BaseDescription DescribeBase(const sim::DiffDriveParams& base);

}  // namespace classmate::net

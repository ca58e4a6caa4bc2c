#pragma once
// A session file (docs/sessions.md) read as a laser log: its scans and
// odometry, the laser's mount, and — for a simulated run — the ground-truth
// trajectory and the world it ran in.

#include <string>

#include "engine/io/log_data.h"

namespace classmate::io {

/// A session cut short or damaged after its META chunk gives what was read
/// before the problem plus a warning "file: byte N: what" (strict: a
/// LogReadError). A file that is not a readable session at all, or holds no
/// scan, is a LogReadError.
LogData ReadSessionLog(const std::string& path, const ReadOptions& options = {});

}  // namespace classmate::io

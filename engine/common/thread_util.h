#pragma once
// Small helpers for the engine's threads (Linux; no-ops elsewhere).

namespace classmate {

/// Raises the calling thread's nice value by `increment` (a background
/// worker yields the core to the sensor path; lowering needs no privilege).
void LowerCurrentThreadPriority(int increment);

/// Names the calling thread (at most 15 characters show in top/gdb).
void NameCurrentThread(const char* name);

}  // namespace classmate

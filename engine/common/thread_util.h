#pragma once
// Small helpers for the engine's threads (Linux; no-ops elsewhere).

namespace classmate {

/// Raises the calling thread's nice value by `increment` (a background
/// worker yields the core to the sensor path; lowering needs no privilege).
void LowerCurrentThreadPriority(int increment);

/// Names the calling thread (at most 15 characters show in top/gdb).
void NameCurrentThread(const char* name);

/// Gives the allocator's free pages back to the system (glibc malloc_trim).
/// Threads that allocate and free many small blocks leave their arenas
/// fragmented: the heap in use stays flat while the resident size creeps up.
/// A long-running worker calls this now and again (it takes milliseconds).
void ReleaseFreeMemory();

/// Makes every thread allocate from one glibc arena (M_ARENA_MAX = 1). With
/// an arena per thread, blocks allocated on one thread and freed on another
/// (scans, submap copies, snapshots) fragment the arenas: over two hours in
/// a classroom the resident size grew 29 MiB/h over a heap in use that grew
/// 4.5 MiB/h; with one arena it follows the heap (docs/benchmarks.md).
/// Small blocks still come from per-thread caches. Process-wide; call before
/// the threads start. No-op without glibc.
void UseOneAllocatorArena();

}  // namespace classmate

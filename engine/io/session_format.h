#pragma once
// The session file (docs/sessions.md): a chunk file (chunk_file.h) with the
// magic "CLMTSESS" whose chunks hold a run's readings and, when simulated,
// their ground truth. The simulator writes it; the console will record live
// robot data in the same format (without the ground-truth parts).

#include <cstdint>

#include "engine/io/chunk_file.h"

namespace classmate::io {

inline constexpr std::uint32_t kSessionVersion = 1;
inline constexpr ChunkFileFormat kSessionFile = {{'C', 'L', 'M', 'T', 'S', 'E', 'S', 'S'}, kSessionVersion, "session"};
/// The META chunk's "format" value.
inline constexpr char kSessionFormatName[] = "classmate-session";

/// The chunk types of a session.
enum class SessionChunk : std::uint32_t {
  kMeta = FourCc('M', 'E', 'T', 'A'),   ///< JSON: source, world, config, object table
  kState = FourCc('S', 'T', 'A', 'T'),  ///< ground truth: robot and agents
  kOdom = FourCc('O', 'D', 'O', 'M'),
  kScan = FourCc('S', 'C', 'A', 'N'),   ///< LaserScan [+ ScanTruth]
  kRgbd = FourCc('R', 'G', 'B', 'D'),   ///< RgbdFrame [+ FrameTruth]
  kCommand = FourCc('C', 'M', 'D', ' '),
  kEnd = FourCc('E', 'N', 'D', ' '),    ///< last chunk: counts; absent = truncated
};

/// A session that cannot be written or read: the container's error, whose
/// what() names the file and, for reading, the byte offset of the problem.
using SessionError = ChunkFileError;

}  // namespace classmate::io

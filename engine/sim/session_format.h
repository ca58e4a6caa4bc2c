#pragma once
// The session file: a versioned header and a sequence of checksummed chunks
// (docs/sessions.md). The simulator writes it; the console will record live
// robot data in the same format (without the ground-truth parts).

#include <cstdint>
#include <stdexcept>
#include <string>

namespace classmate::sim {

inline constexpr char kSessionMagic[8] = {'C', 'L', 'M', 'T', 'S', 'E', 'S', 'S'};
inline constexpr std::uint32_t kSessionVersion = 1;

constexpr std::uint32_t FourCc(char a, char b, char c, char d) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(a)) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b)) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(c)) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(d)) << 24;
}

enum class ChunkType : std::uint32_t {
  kMeta = FourCc('M', 'E', 'T', 'A'),   ///< JSON: source, world, config, object table
  kState = FourCc('S', 'T', 'A', 'T'),  ///< ground truth: robot and agents
  kOdom = FourCc('O', 'D', 'O', 'M'),
  kScan = FourCc('S', 'C', 'A', 'N'),   ///< LaserScan [+ ScanTruth]
  kRgbd = FourCc('R', 'G', 'B', 'D'),   ///< RgbdFrame [+ FrameTruth]
  kCommand = FourCc('C', 'M', 'D', ' '),
  kEnd = FourCc('E', 'N', 'D', ' '),    ///< last chunk: counts; absent = truncated
};

inline constexpr std::uint32_t kChunkCompressed = 1u;  ///< payload is zlib-deflated
inline constexpr std::size_t kFileHeaderSize = 16;   ///< magic, version, flags
inline constexpr std::size_t kChunkHeaderSize = 28;  ///< type, flags, stored, raw, crc32

std::string ChunkName(std::uint32_t type);

/// A session file that cannot be written or read. what() names the file and,
/// for reading, the byte offset of the problem.
class SessionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace classmate::sim

#pragma once
// A generic chunked binary file: a header naming the format and its version,
// then checksummed chunks, each optionally zlib-deflated (docs/sessions.md,
// "Layout"). Session files use it; so can any other Classmate file format,
// with a magic and version of its own.
//
//   file   := magic[8]  u32 version  u32 flags = 0  chunk*
//   chunk  := u32 type  u32 flags  u64 stored_size  u64 raw_size  u32 crc32  payload[stored_size]
//
// The container knows nothing of what chunks mean. A format that must detect
// a file cut exactly at a chunk boundary ends with a terminator chunk of its
// own (sessions: END) and checks for it.

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace classmate::io {

/// A chunk type: four characters read as a little-endian u32 ('S','C','A','N').
constexpr std::uint32_t FourCc(char a, char b, char c, char d) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(a)) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b)) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(c)) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(d)) << 24;
}

/// The four characters of a chunk type, '?' for unprintable ones.
std::string FourCcName(std::uint32_t type);

/// What tells one chunk-file format from another.
struct ChunkFileFormat {
  char magic[8];
  std::uint32_t version;  ///< the one version this build writes and reads
  const char* noun;       ///< for messages: "session" -> "not a Classmate session file"
};

inline constexpr std::size_t kChunkFileHeaderSize = 16;  ///< magic, version, flags
inline constexpr std::size_t kChunkHeaderSize = 28;      ///< type, flags, stored, raw, crc32
inline constexpr std::uint32_t kChunkCompressed = 1u;    ///< chunk flag: payload is zlib-deflated
inline constexpr std::uint64_t kMaxChunkBytes = 1ull << 31;

/// A chunk file that cannot be written or read. what() names the file and,
/// for reading, the byte offset of the problem: "s.cms: byte 412: truncated: ...".
class ChunkFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes a chunk file atomically: everything goes to "<path>.tmp-<pid>",
/// which Finish() flushes, fsyncs and renames to <path>. A writer destroyed
/// without Finish() removes its temporary file, so a failed run never leaves
/// a half-written file under the final name.
class ChunkWriter {
 public:
  /// Creates the temporary file and writes the header.
  /// @throws ChunkFileError
  ChunkWriter(std::string path, const ChunkFileFormat& format);
  ~ChunkWriter();
  ChunkWriter(const ChunkWriter&) = delete;
  ChunkWriter& operator=(const ChunkWriter&) = delete;

  /// Appends one chunk. `compression` 0 stores the payload; 1..9 deflates it
  /// at that zlib level, kept only when it comes out smaller.
  /// @throws ChunkFileError on a write failure or after Finish().
  void Write(std::uint32_t type, const std::vector<std::uint8_t>& payload, int compression = 0);

  /// Flushes, fsyncs, closes and renames into place.
  /// @throws ChunkFileError (the temporary file is removed).
  void Finish();

  const std::string& path() const { return path_; }
  std::uint64_t bytes_written() const { return bytes_; }
  std::uint64_t chunks_written() const { return chunks_; }

 private:
  [[noreturn]] void Fail(const std::string& what);

  std::string path_, tmp_path_;
  std::string noun_;
  std::FILE* file_ = nullptr;
  std::uint64_t bytes_ = 0, chunks_ = 0;
  std::vector<std::uint8_t> deflated_;
};

/// One chunk as read: its type, where it starts, and its payload (inflated).
struct Chunk {
  std::uint32_t type = 0;
  std::uint64_t offset = 0;  ///< byte offset of the chunk header in the file
  std::vector<std::uint8_t> payload;
};

/// Reads a chunk file front to back, checking the magic, the version, every
/// chunk's sizes against the file size and every CRC. Every complete chunk
/// before a problem is delivered first, so a file cut short by a crash can
/// be used up to its last complete chunk.
class ChunkReader {
 public:
  /// Opens the file and checks its header.
  /// @throws ChunkFileError: cannot open, truncated header, bad magic, other version.
  ChunkReader(const std::string& path, const ChunkFileFormat& format);

  /// The next chunk; false at the end of the file (after the last complete chunk).
  /// @throws ChunkFileError on a truncated or corrupt chunk.
  bool Next(Chunk* chunk);

  /// Throws ChunkFileError "<path>: byte <offset>: <problem>": for the
  /// format's own checks (a malformed payload, a missing terminator).
  [[noreturn]] void Fail(std::uint64_t offset, const std::string& problem) const;

  const std::string& path() const { return path_; }
  std::uint64_t position() const { return pos_; }  ///< offset of the next chunk
  std::uint64_t size() const { return size_; }
  std::uint32_t version() const { return version_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::uint64_t size_ = 0, pos_ = 0;
  std::uint32_t version_ = 0;
  std::vector<std::uint8_t> stored_;
};

}  // namespace classmate::io

#include "engine/io/chunk_file.h"

#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>

#include "engine/io/byte_buffer.h"

namespace classmate::io {

std::string FourCcName(std::uint32_t type) {
  std::string s(4, ' ');
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((type >> (8 * i)) & 0xFFu);
    s[static_cast<std::size_t>(i)] = (c >= 32 && c < 127) ? c : '?';
  }
  return s;
}

// ---------------------------------------------------------------- writing

ChunkWriter::ChunkWriter(std::string path, const ChunkFileFormat& format)
    : path_(std::move(path)), noun_(format.noun) {
  tmp_path_ = path_ + ".tmp-" + std::to_string(::getpid());
  file_ = std::fopen(tmp_path_.c_str(), "wb");
  if (!file_) {
    throw ChunkFileError(path_ + ": cannot create " + tmp_path_ + ": " + std::strerror(errno));
  }
  ByteWriter header;
  for (const char c : format.magic) header.Put(c);
  header.Put(format.version);
  header.Put(std::uint32_t{0});  // file flags: none defined
  if (std::fwrite(header.bytes().data(), 1, header.bytes().size(), file_) != header.bytes().size()) {
    Fail("cannot write the header");
  }
  bytes_ = header.bytes().size();
}

ChunkWriter::~ChunkWriter() {
  if (file_) {
    std::fclose(file_);
    std::remove(tmp_path_.c_str());
  }
}

void ChunkWriter::Fail(const std::string& what) {
  const std::string reason = std::strerror(errno);
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::remove(tmp_path_.c_str());
  throw ChunkFileError(path_ + ": " + what + ": " + reason);
}

void ChunkWriter::Write(std::uint32_t type, const std::vector<std::uint8_t>& raw, int compression) {
  if (!file_) throw ChunkFileError(path_ + ": the " + noun_ + " file is already finished or failed");
  compression = compression < 0 ? 0 : compression > 9 ? 9 : compression;
  const std::vector<std::uint8_t>* stored = &raw;
  std::uint32_t flags = 0;
  if (compression > 0 && !raw.empty()) {
    uLongf size = compressBound(static_cast<uLong>(raw.size()));
    deflated_.resize(size);
    if (compress2(deflated_.data(), &size, raw.data(), static_cast<uLong>(raw.size()), compression) == Z_OK &&
        size < raw.size()) {
      deflated_.resize(size);
      stored = &deflated_;
      flags |= kChunkCompressed;
    }
  }
  ByteWriter h;
  h.Put(type);
  h.Put(flags);
  h.Put(static_cast<std::uint64_t>(stored->size()));
  h.Put(static_cast<std::uint64_t>(raw.size()));
  h.Put(static_cast<std::uint32_t>(crc32(0L, stored->data(), static_cast<uInt>(stored->size()))));
  if (std::fwrite(h.bytes().data(), 1, h.bytes().size(), file_) != h.bytes().size() ||
      std::fwrite(stored->data(), 1, stored->size(), file_) != stored->size()) {
    Fail("write failed");
  }
  bytes_ += h.bytes().size() + stored->size();
  ++chunks_;
}

void ChunkWriter::Finish() {
  if (!file_) throw ChunkFileError(path_ + ": the " + noun_ + " file is already finished or failed");
  if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) Fail("cannot flush");
  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    std::remove(tmp_path_.c_str());
    throw ChunkFileError(path_ + ": cannot close: " + std::strerror(errno));
  }
  file_ = nullptr;
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(tmp_path_.c_str());
    throw ChunkFileError(path_ + ": cannot rename " + tmp_path_ + " into place: " + reason);
  }
}

// ---------------------------------------------------------------- reading

void ChunkReader::Fail(std::uint64_t offset, const std::string& problem) const {
  throw ChunkFileError(path_ + ": byte " + std::to_string(offset) + ": " + problem);
}

ChunkReader::ChunkReader(const std::string& path, const ChunkFileFormat& format) : path_(path) {
  const std::string noun = format.noun;
  in_.open(path, std::ios::binary);
  if (!in_) throw ChunkFileError(path + ": cannot open the " + noun + " file");
  in_.seekg(0, std::ios::end);
  size_ = static_cast<std::uint64_t>(in_.tellg());
  in_.seekg(0);
  char header[kChunkFileHeaderSize];
  if (size_ < kChunkFileHeaderSize || !in_.read(header, kChunkFileHeaderSize)) {
    Fail(0, "truncated: shorter than the " + std::to_string(kChunkFileHeaderSize) + "-byte " + noun + " header");
  }
  if (std::memcmp(header, format.magic, sizeof(format.magic)) != 0) {
    Fail(0, "not a Classmate " + noun + " file (bad magic)");
  }
  std::memcpy(&version_, header + 8, 4);
  if (version_ != format.version) {
    Fail(8, "unsupported " + noun + " format version " + std::to_string(version_) + " (this build reads " +
                std::to_string(format.version) + ")");
  }
  pos_ = kChunkFileHeaderSize;
}

bool ChunkReader::Next(Chunk* chunk) {
  chunk->offset = pos_;
  if (pos_ == size_) return false;
  if (size_ - pos_ < kChunkHeaderSize) {
    Fail(pos_, "truncated: " + std::to_string(size_ - pos_) + " bytes left, a chunk header needs " +
                   std::to_string(kChunkHeaderSize));
  }
  std::uint8_t h[kChunkHeaderSize];
  in_.read(reinterpret_cast<char*>(h), kChunkHeaderSize);
  if (!in_) Fail(pos_, "read error");
  std::uint32_t flags = 0, crc = 0;
  std::uint64_t stored = 0, raw = 0;
  std::memcpy(&chunk->type, h, 4);
  std::memcpy(&flags, h + 4, 4);
  std::memcpy(&stored, h + 8, 8);
  std::memcpy(&raw, h + 16, 8);
  std::memcpy(&crc, h + 24, 4);
  const std::string name = FourCcName(chunk->type);
  pos_ += kChunkHeaderSize;
  if (stored > size_ - pos_) {
    Fail(chunk->offset, "truncated: chunk '" + name + "' declares " + std::to_string(stored) + " bytes, only " +
                            std::to_string(size_ - pos_) + " remain");
  }
  if (raw > kMaxChunkBytes || (!(flags & kChunkCompressed) && raw != stored) || (flags & ~kChunkCompressed)) {
    Fail(chunk->offset, "corrupt chunk header ('" + name + "')");
  }
  stored_.resize(stored);
  if (stored > 0 && !in_.read(reinterpret_cast<char*>(stored_.data()), static_cast<std::streamsize>(stored))) {
    Fail(pos_, "read error");
  }
  pos_ += stored;
  if (crc32(0L, stored_.data(), static_cast<uInt>(stored_.size())) != crc) {
    Fail(chunk->offset, "corrupt chunk '" + name + "': checksum mismatch");
  }
  if (flags & kChunkCompressed) {
    chunk->payload.resize(raw);
    uLongf out = static_cast<uLongf>(raw);
    if (uncompress(chunk->payload.data(), &out, stored_.data(), static_cast<uLong>(stored)) != Z_OK || out != raw) {
      Fail(chunk->offset, "corrupt chunk '" + name + "': cannot inflate");
    }
  } else {
    chunk->payload.swap(stored_);
  }
  return true;
}

}  // namespace classmate::io

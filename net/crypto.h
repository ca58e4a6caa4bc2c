#pragma once
// The cryptography of the link, on OpenSSL 3: HMAC-SHA256 for the mutual
// challenge-response and the key derivation, AES-256-GCM for the records sent
// after authentication (docs/protocol.md §3, §4).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace classmate::net {

constexpr std::size_t kNonceBytes = 32;
constexpr std::size_t kMacBytes = 32;
constexpr std::size_t kKeyBytes = 32;
constexpr std::size_t kTagBytes = 16;

/// HMAC-SHA256(key, message), 32 bytes.
std::string HmacSha256(std::string_view key, std::string_view message);

/// `n` bytes from OpenSSL's CSPRNG. Throws std::runtime_error if it fails.
std::string RandomBytes(std::size_t n);

/// Constant-time comparison (CRYPTO_memcmp); false when the sizes differ.
bool ConstantTimeEquals(std::string_view a, std::string_view b);

/// Lower-case hex, for logs and printing generated pairing keys.
std::string ToHex(std::string_view bytes);

/// One direction of the sealed record layer: AES-256-GCM with a 96-bit nonce
/// made of a 4-byte direction label and a 64-bit big-endian record counter.
/// Both ends count records, so a replayed, dropped or reordered record fails
/// to open. Not thread-safe.
class RecordCipher {
 public:
  /// `direction` is 0x63327300 ("c2s\0") or 0x73326300 ("s2c\0").
  RecordCipher(std::string_view key, std::uint32_t direction);

  /// Returns ciphertext || 16-byte tag.
  std::string Seal(std::string_view plaintext);
  /// Returns the plaintext, or nullopt if the record is not authentic.
  /// After a failure the cipher is unusable (the stream is broken).
  std::optional<std::string> Open(std::string_view record);

  std::uint64_t counter() const { return counter_; }

  static constexpr std::uint32_t kClientToServer = 0x63327300u;
  static constexpr std::uint32_t kServerToClient = 0x73326300u;

 private:
  void Nonce(unsigned char out[12]) const;

  std::string key_;
  std::uint32_t direction_;
  std::uint64_t counter_ = 0;
  bool broken_ = false;
};

}  // namespace classmate::net

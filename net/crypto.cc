#include "net/crypto.h"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <openssl/rand.h>

#include <memory>
#include <stdexcept>

namespace classmate::net {
namespace {

const unsigned char* Bytes(std::string_view s) {
  return reinterpret_cast<const unsigned char*>(s.data());
}

struct CipherCtxDeleter {
  void operator()(EVP_CIPHER_CTX* ctx) const { EVP_CIPHER_CTX_free(ctx); }
};
using CipherCtx = std::unique_ptr<EVP_CIPHER_CTX, CipherCtxDeleter>;

}  // namespace

std::string HmacSha256(std::string_view key, std::string_view message) {
  unsigned char out[EVP_MAX_MD_SIZE];
  unsigned int out_len = 0;
  if (HMAC(EVP_sha256(), key.data(), static_cast<int>(key.size()), Bytes(message), message.size(),
           out, &out_len) == nullptr) {
    throw std::runtime_error("HMAC-SHA256 failed");
  }
  return std::string(reinterpret_cast<const char*>(out), out_len);
}

std::string RandomBytes(std::size_t n) {
  std::string out(n, '\0');
  if (n > 0 && RAND_bytes(reinterpret_cast<unsigned char*>(out.data()), static_cast<int>(n)) != 1) {
    throw std::runtime_error("RAND_bytes failed");
  }
  return out;
}

bool ConstantTimeEquals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && CRYPTO_memcmp(a.data(), b.data(), a.size()) == 0;
}

std::string ToHex(std::string_view bytes) {
  static const char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(bytes.size() * 2);
  for (unsigned char c : bytes) {
    out.push_back(kDigits[c >> 4]);
    out.push_back(kDigits[c & 0xf]);
  }
  return out;
}

RecordCipher::RecordCipher(std::string_view key, std::uint32_t direction)
    : key_(key), direction_(direction) {
  if (key_.size() != kKeyBytes) throw std::invalid_argument("RecordCipher needs a 32-byte key");
}

void RecordCipher::Nonce(unsigned char out[12]) const {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<unsigned char>(direction_ >> (24 - 8 * i));
  for (int i = 0; i < 8; ++i) out[4 + i] = static_cast<unsigned char>(counter_ >> (56 - 8 * i));
}

std::string RecordCipher::Seal(std::string_view plaintext) {
  if (broken_) throw std::logic_error("RecordCipher used after a failure");
  unsigned char nonce[12];
  Nonce(nonce);
  CipherCtx ctx(EVP_CIPHER_CTX_new());
  std::string out(plaintext.size() + kTagBytes, '\0');
  auto* dst = reinterpret_cast<unsigned char*>(out.data());
  int len = 0, total = 0;
  if (!ctx || EVP_EncryptInit_ex(ctx.get(), EVP_aes_256_gcm(), nullptr, Bytes(key_), nonce) != 1 ||
      EVP_EncryptUpdate(ctx.get(), dst, &len, Bytes(plaintext), static_cast<int>(plaintext.size())) != 1) {
    throw std::runtime_error("AES-GCM seal failed");
  }
  total = len;
  if (EVP_EncryptFinal_ex(ctx.get(), dst + total, &len) != 1 ||
      EVP_CIPHER_CTX_ctrl(ctx.get(), EVP_CTRL_GCM_GET_TAG, static_cast<int>(kTagBytes),
                          dst + plaintext.size()) != 1) {
    throw std::runtime_error("AES-GCM seal failed");
  }
  ++counter_;
  return out;
}

std::optional<std::string> RecordCipher::Open(std::string_view record) {
  if (broken_ || record.size() < kTagBytes) {
    broken_ = true;
    return std::nullopt;
  }
  const std::size_t n = record.size() - kTagBytes;
  unsigned char nonce[12];
  Nonce(nonce);
  CipherCtx ctx(EVP_CIPHER_CTX_new());
  std::string out(n, '\0');
  auto* dst = reinterpret_cast<unsigned char*>(out.data());
  std::string tag(record.substr(n));
  int len = 0;
  const bool ok =
      ctx && EVP_DecryptInit_ex(ctx.get(), EVP_aes_256_gcm(), nullptr, Bytes(key_), nonce) == 1 &&
      EVP_DecryptUpdate(ctx.get(), dst, &len, Bytes(record), static_cast<int>(n)) == 1 &&
      EVP_CIPHER_CTX_ctrl(ctx.get(), EVP_CTRL_GCM_SET_TAG, static_cast<int>(kTagBytes), tag.data()) == 1 &&
      EVP_DecryptFinal_ex(ctx.get(), dst + len, &len) == 1;
  if (!ok) {
    broken_ = true;
    return std::nullopt;
  }
  ++counter_;
  return out;
}

}  // namespace classmate::net

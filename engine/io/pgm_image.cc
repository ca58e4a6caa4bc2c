#include "engine/io/pgm_image.h"

#include <algorithm>
#include <cctype>
#include <fstream>

namespace classmate::io {
namespace {

// Walks the bytes of a PGM: whitespace-separated tokens, '#' comments to the
// end of the line (the header may hold them anywhere, map_saver writes one).
class PgmCursor {
 public:
  PgmCursor(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

  [[noreturn]] void Fail(const std::string& what) const { throw ImageFormatError(path_ + ": " + what); }

  std::string Token() {
    while (pos_ < bytes_.size()) {
      if (bytes_[pos_] == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
        ++pos_;
      } else {
        break;
      }
    }
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_])) && bytes_[pos_] != '#') {
      ++pos_;
    }
    return bytes_.substr(start, pos_ - start);
  }

  /// The next token as a decimal integer in [lo, hi]; false at the end of
  /// the data. `what` names the value in messages.
  bool Integer(const std::string& what, long lo, long hi, long* out) {
    const std::string t = Token();
    if (t.empty()) return false;
    long v = 0;
    for (const char c : t) {
      if (!std::isdigit(static_cast<unsigned char>(c))) Fail(what + " '" + t + "' is not a number");
      v = v * 10 + (c - '0');
      if (v > hi) break;  // no overflow: the bound check below says what is wrong
    }
    if (v < lo || v > hi) {
      Fail(what + " " + t + " is out of range (" + std::to_string(lo) + ".." + std::to_string(hi) + ")");
    }
    *out = v;
    return true;
  }

  long HeaderField(const std::string& what, long lo, long hi) {
    long v = 0;
    if (!Integer(what, lo, hi, &v)) Fail("truncated header: no " + what);
    return v;
  }

  std::size_t pos() const { return pos_; }
  void Skip(std::size_t n) { pos_ = std::min(pos_ + n, bytes_.size()); }
  std::size_t left() const { return bytes_.size() - pos_; }

 private:
  const std::string& path_;
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace

GrayImage ReadPgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw ImageFormatError(path + ": cannot open the image");
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) {
    throw ImageFormatError(path + ": cannot read the image");
  }
  PgmCursor c(path, bytes);
  const std::string magic = c.Token();
  if (magic != "P5" && magic != "P2") {
    c.Fail("not a PGM image (expected the magic P5 or P2, found '" + magic.substr(0, 8) +
           "'); only PGM images are read");
  }
  GrayImage image;
  image.width = static_cast<int>(c.HeaderField("width", 1, 1 << 20));
  image.height = static_cast<int>(c.HeaderField("height", 1, 1 << 20));
  const std::uint64_t n = static_cast<std::uint64_t>(image.width) * static_cast<std::uint64_t>(image.height);
  const std::string size = std::to_string(image.width) + "x" + std::to_string(image.height);
  if (n > kMaxPgmPixels) c.Fail(size + " pixels is more than the " + std::to_string(kMaxPgmPixels) + " accepted");
  image.maxval = static_cast<int>(c.HeaderField("maxval", 1, 65535));
  image.pixels.resize(n);

  if (magic == "P5") {
    // Exactly one whitespace byte separates the header from the samples.
    c.Skip(1);
    const std::size_t sample = image.maxval < 256 ? 1 : 2;
    if (c.left() < n * sample) {
      c.Fail("declares " + size + " pixels" + (sample == 2 ? " of 2 bytes" : "") + ", only " +
             std::to_string(c.left()) + " bytes follow");
    }
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + c.pos());
    for (std::uint64_t i = 0; i < n; ++i) {
      // 16-bit samples are big-endian (netpbm).
      const unsigned v = sample == 1 ? p[i] : (unsigned{p[2 * i]} << 8 | p[2 * i + 1]);
      if (v > static_cast<unsigned>(image.maxval)) c.Fail("pixel " + std::to_string(i) + " exceeds maxval");
      image.pixels[i] = static_cast<std::uint16_t>(v);
    }
  } else {
    for (std::uint64_t i = 0; i < n; ++i) {
      long v = 0;
      if (!c.Integer("pixel " + std::to_string(i), 0, image.maxval, &v)) {
        c.Fail("declares " + size + " pixels, only " + std::to_string(i) + " values follow");
      }
      image.pixels[i] = static_cast<std::uint16_t>(v);
    }
  }
  return image;
}

}  // namespace classmate::io

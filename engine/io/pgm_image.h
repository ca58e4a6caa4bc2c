#pragma once
// Netpbm greyscale images (PGM), binary (P5) and plain text (P2): the image
// half of a ROS map_server map (map_reader.h).

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace classmate::io {

/// A PGM that cannot be used; what() names the file and what is wrong.
class ImageFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GrayImage {
  int width = 0;
  int height = 0;
  int maxval = 255;                    ///< white; 1..65535
  std::vector<std::uint16_t> pixels;   ///< row-major, row 0 at the top (as stored)
};

/// The largest image ReadPgm accepts: 2^28 pixels (16 km square at 1 m, 800 m at 5 cm per pixel).
inline constexpr std::uint64_t kMaxPgmPixels = 1ull << 28;

/// Reads a P5 or P2 image (comments allowed in the header, 8- or 16-bit
/// samples). @throws ImageFormatError: cannot open, not a PGM, a header field
/// that is not a number or out of range, fewer pixels than declared.
GrayImage ReadPgm(const std::string& path);

}  // namespace classmate::io

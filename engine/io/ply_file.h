#pragma once
// Point clouds as PLY (binary little endian, `x y z` float and `red green
// blue` uchar per vertex), the format MeshLab, CloudCompare, Open3D and PCL
// all read.

#include <stdexcept>
#include <string>
#include <vector>

#include "engine/common/coloured_point.h"

namespace classmate::io {

class PlyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes atomically (a temporary file, then a rename). Throws std::runtime_error.
void WritePly(const std::string& path, const std::vector<ColouredPoint>& points);

/// Reads what WritePly writes (and ASCII PLY with the same vertex layout).
/// Throws PlyError naming the file and what is wrong: not PLY, another
/// vertex layout, a file cut short.
std::vector<ColouredPoint> ReadPly(const std::string& path);

}  // namespace classmate::io

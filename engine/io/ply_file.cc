// WritePly() / ReadPly().

#include "engine/io/ply_file.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/io/trajectory_io.h"

namespace classmate::io {

void WritePly(const std::string& path, const std::vector<ColouredPoint>& points) {
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\ncomment Classmate RGB-D map\nelement vertex "
         << points.size()
         << "\nproperty float x\nproperty float y\nproperty float z\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  std::string data = header.str();
  const std::size_t start = data.size();
  data.resize(start + points.size() * 15);
  char* out = &data[start];
  for (const ColouredPoint& p : points) {  // x86 and ARM are little endian
    std::memcpy(out, p.xyz.data(), 12);
    out[12] = static_cast<char>(p.r), out[13] = static_cast<char>(p.g),
    out[14] = static_cast<char>(p.b);
    out += 15;
  }
  WriteFileAtomically(path, data);
}

std::vector<ColouredPoint> ReadPly(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PlyError(path + ": cannot be read");
  std::string line;
  std::getline(in, line);
  if (line != "ply") throw PlyError(path + ": not a PLY file");
  std::string format, expected;
  std::size_t count = 0;
  bool vertex = false;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream s(line);
    std::string word;
    s >> word;
    if (word == "format")
      s >> format;
    else if (word == "element") {
      std::string name;
      s >> name >> count;
      vertex = name == "vertex";
      if (!vertex) throw PlyError(path + ": an element other than vertex ('" + name + "')");
    } else if (word == "property") {
      std::string type, name;
      s >> type >> name;
      expected += type + " " + name + ";";
    }
  }
  if (line != "end_header") throw PlyError(path + ": the header has no end_header");
  if (expected != "float x;float y;float z;uchar red;uchar green;uchar blue;")
    throw PlyError(path + ": vertices are not x y z (float) red green blue (uchar)");
  std::vector<ColouredPoint> points(count);
  if (format == "binary_little_endian") {
    for (std::size_t k = 0; k < count; ++k) {
      char buf[15];
      if (!in.read(buf, 15))
        throw PlyError(path + ": cut short at vertex " + std::to_string(k) + " of " +
                       std::to_string(count));
      std::memcpy(points[k].xyz.data(), buf, 12);
      points[k].r = static_cast<std::uint8_t>(buf[12]),
      points[k].g = static_cast<std::uint8_t>(buf[13]);
      points[k].b = static_cast<std::uint8_t>(buf[14]);
    }
  } else if (format == "ascii") {
    for (std::size_t k = 0; k < count; ++k) {
      int r = 0, g = 0, b = 0;
      if (!(in >> points[k].xyz.x() >> points[k].xyz.y() >> points[k].xyz.z() >> r >> g >> b))
        throw PlyError(path + ": cut short at vertex " + std::to_string(k) + " of " +
                       std::to_string(count));
      points[k].r = static_cast<std::uint8_t>(r), points[k].g = static_cast<std::uint8_t>(g);
      points[k].b = static_cast<std::uint8_t>(b);
    }
  } else {
    throw PlyError(path + ": format '" + format + "' (binary_little_endian or ascii expected)");
  }
  return points;
}

}  // namespace classmate::io

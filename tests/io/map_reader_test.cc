#include "engine/io/map_reader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "engine/io/map_writer.h"
#include "tests/io/test_files.h"

namespace classmate::io {
namespace {

using testing::TempPath;

const char kYamlTail[] = "resolution: 0.1\norigin: [1.5, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

void Write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// The message of the MapFormatError that reading `yaml` throws; empty if none.
std::string ErrorOf(const std::string& yaml) {
  try {
    ReadRosMap(yaml);
  } catch (const MapFormatError& e) {
    return e.what();
  }
  return "";
}

TEST(MapReader, ReadsBackWhatWriteRosMapWrote) {
  OccupancyGrid map;
  map.limits = MapLimits(0.05, Eigen::Vector2d(-1.25, 2.5), 3, 2);
  map.cells = {0, 100, -1, 30, 10, 90};  // bottom row first
  const std::string yaml = TempPath("roundtrip_map.yaml");
  WriteRosMap(yaml, map);
  const OccupancyGrid back = ReadRosMap(yaml);
  EXPECT_EQ(back.limits.width, 3);
  EXPECT_EQ(back.limits.height, 2);
  EXPECT_DOUBLE_EQ(back.limits.resolution, 0.05);
  EXPECT_DOUBLE_EQ(back.limits.origin.x(), -1.25);
  EXPECT_DOUBLE_EQ(back.limits.origin.y(), 2.5);
  // Trinary: what was free (<= 19.6) reads 0, occupied (>= 65) 100, the rest unknown.
  EXPECT_EQ(back.cells, (std::vector<std::int8_t>{0, 100, -1, -1, 0, 100}));
}

TEST(MapReader, ReadsPlainPgmWithCommentsInScaleModeAndNegate) {
  const std::string pgm = TempPath("plain.pgm"), yaml = TempPath("plain.yaml");
  // Top row first; with negate, 255 is occupied and 0 free.
  Write(pgm, "P2\n# a comment\n3 2\n# another\n255\n0 255 128\n10 200 100\n");
  Write(yaml, "image: plain.pgm\nmode: scale\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n"
              "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid m = ReadRosMap(yaml);
  ASSERT_EQ(m.cells.size(), 6u);
  // Bottom row (the image's last): 10 -> occ 10/255 free; 200 -> occupied; 100 -> 1 + 98 (0.392 - 0.196) / 0.454.
  EXPECT_EQ(m.cells[0], 0);
  EXPECT_EQ(m.cells[1], 100);
  EXPECT_EQ(m.cells[2], static_cast<int>(1 + 98 * (100.0 / 255 - 0.196) / (0.65 - 0.196)));
  EXPECT_EQ(m.cells[3], 0);
  EXPECT_EQ(m.cells[4], 100);
  EXPECT_EQ(m.cells[5], static_cast<int>(1 + 98 * (128.0 / 255 - 0.196) / (0.65 - 0.196)));
}

TEST(MapReader, RawModeKeepsPercentagesAndSixteenBitSamplesScale) {
  const std::string pgm = TempPath("raw.pgm"), yaml = TempPath("raw.yaml");
  Write(pgm, std::string("P5 2 1 255\n") + '\x00' + '\x41');
  Write(yaml, std::string("image: raw.pgm\nmode: raw\n") + kYamlTail);
  EXPECT_EQ(ReadRosMap(yaml).cells, (std::vector<std::int8_t>{0, 65}));
  // 16-bit, big-endian: 0xFFFF is white (free), 0 black (occupied).
  Write(pgm, std::string("P5 2 1 65535\n") + "\xff\xff" + std::string(2, '\0'));
  Write(yaml, std::string("image: raw.pgm\n") + kYamlTail);
  EXPECT_EQ(ReadRosMap(yaml).cells, (std::vector<std::int8_t>{0, 100}));
}

TEST(MapReader, TruncatedImageSaysHowManyBytesFollow) {
  const std::string pgm = TempPath("cut.pgm"), yaml = TempPath("cut.yaml");
  Write(pgm, "P5\n200 100\n255\n" + std::string(5000, '\xfe'));
  Write(yaml, std::string("image: cut.pgm\n") + kYamlTail);
  const std::string e = ErrorOf(yaml);
  EXPECT_NE(e.find(pgm + ": declares 200x100 pixels, only 5000 bytes follow"), std::string::npos) << e;
  Write(pgm, "P2\n3 2\n255\n1 2 3\n");
  EXPECT_NE(ErrorOf(yaml).find("declares 3x2 pixels, only 3 values follow"), std::string::npos) << ErrorOf(yaml);
}

TEST(MapReader, MissingKeysAndAMissingImageAreNamed) {
  const std::string yaml = TempPath("incomplete.yaml");
  Write(yaml, "image: x.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n");
  EXPECT_EQ(ErrorOf(yaml), yaml + ": missing key 'free_thresh' (map_server requires it)");
  Write(yaml, std::string("image: nowhere.pgm\n") + kYamlTail);
  const std::string e = ErrorOf(yaml);
  EXPECT_NE(e.find(TempPath("nowhere.pgm") + ": cannot open the image"), std::string::npos) << e;
  EXPECT_NE(ErrorOf(TempPath("no_such_map.yaml")).find("cannot open the map file"), std::string::npos);
}

TEST(MapReader, NonNumericAndAbsurdValuesAreRejected) {
  const std::string yaml = TempPath("bad.yaml"), pgm = TempPath("bad.pgm");
  Write(yaml, "image: bad.pgm\nresolution: fine\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_EQ(ErrorOf(yaml), yaml + ":2: 'resolution' is not a number: 'fine'");
  Write(yaml, "image: bad.pgm\nresolution: -0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_NE(ErrorOf(yaml).find("'resolution' must be positive"), std::string::npos);
  Write(yaml, "image: bad.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.2\nfree_thresh: 0.65\n");
  EXPECT_NE(ErrorOf(yaml).find("'free_thresh' must be in [0, occupied_thresh)"), std::string::npos);
  Write(yaml, std::string("image: bad.pgm\nmode: fancy\n") + kYamlTail);
  EXPECT_NE(ErrorOf(yaml).find("'mode' must be trinary, scale or raw, not 'fancy'"), std::string::npos);

  Write(yaml, std::string("image: bad.pgm\n") + kYamlTail);
  Write(pgm, "P5\nabc 100\n255\n");
  EXPECT_NE(ErrorOf(yaml).find(pgm + ": width 'abc' is not a number"), std::string::npos) << ErrorOf(yaml);
  Write(pgm, "P5\n30000 30000\n255\n");
  EXPECT_NE(ErrorOf(yaml).find("30000x30000 pixels is more than the 268435456 accepted"), std::string::npos)
      << ErrorOf(yaml);
  Write(pgm, "P5\n99999999 1\n255\n");
  EXPECT_NE(ErrorOf(yaml).find("width 99999999 is out of range"), std::string::npos) << ErrorOf(yaml);
  Write(pgm, "P2\n2 1\n255\n3 x\n");
  EXPECT_NE(ErrorOf(yaml).find("pixel 1 'x' is not a number"), std::string::npos) << ErrorOf(yaml);
}

TEST(MapReader, RotatedOriginIsRejectedClearly) {
  const std::string yaml = TempPath("rotated.yaml");
  Write(yaml, "image: x.pgm\nresolution: 0.1\norigin: [1, 2, 0.5]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  const std::string e = ErrorOf(yaml);
  EXPECT_EQ(e.find(yaml + ":3: origin yaw 0.5 is not supported"), 0u) << e;
}

TEST(MapReader, ForeignFilesAreRejectedClearly) {
  // A world file is YAML, but not a map.
  const std::string world = std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml";
  EXPECT_EQ(ErrorOf(world), world + ": missing key 'image' (map_server requires it)");
  // Binary bytes where the YAML should be.
  const std::string junk = TempPath("junk.yaml");
  Write(junk, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  EXPECT_NE(ErrorOf(junk).find("not a map_server YAML file"), std::string::npos) << ErrorOf(junk);
  // A PNG named as the image: only PGM is read.
  const std::string yaml = TempPath("png_map.yaml");
  Write(TempPath("png_map.png"), std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  Write(yaml, std::string("image: png_map.png\n") + kYamlTail);
  EXPECT_NE(ErrorOf(yaml).find("not a PGM image"), std::string::npos) << ErrorOf(yaml);
}

}  // namespace
}  // namespace classmate::io

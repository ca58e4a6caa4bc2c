#include "engine/io/slam_map_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <fstream>

#include "engine/io/byte_buffer.h"
#include "engine/io/chunk_file.h"

namespace classmate::io {
namespace {

constexpr ChunkFileFormat kMapFile{{'C', 'L', 'M', 'T', 'S', 'M', 'A', 'P'}, 1, "SLAM map"};
constexpr std::uint32_t kMeta = FourCc('M', 'E', 'T', 'A');
constexpr std::uint32_t kSubmap = FourCc('S', 'U', 'B', 'M');
constexpr std::uint32_t kNodes = FourCc('N', 'O', 'D', 'E');
constexpr std::uint32_t kConstraints = FourCc('C', 'O', 'N', 'S');
// Optional (older files have none): the weak axes of the constraints that
// have one, by their index in CONS.
constexpr std::uint32_t kWeakAxes = FourCc('C', 'W', 'A', 'X');
constexpr std::uint32_t kEnd = FourCc('E', 'N', 'D', ' ');
constexpr int kCompression = 6;
// Bounds a hostile or corrupt file cannot exceed (a 1 km square at 1 cm).
constexpr std::int64_t kMaxCells = 100000000;
constexpr std::uint32_t kMaxCount = 10000000;

void PutVertex(ByteWriter* w, const ArchivedVertex& v) {
  w->Put(static_cast<std::uint8_t>(v.submap ? 1 : 0));
  w->Put(static_cast<std::int32_t>(v.id));
}

bool GetVertex(ByteReader* r, ArchivedVertex* v) {
  std::uint8_t submap = 0;
  std::int32_t id = 0;
  if (!r->Get(&submap) || !r->Get(&id) || submap > 1) return false;
  v->submap = submap == 1;
  v->id = id;
  return true;
}

std::vector<std::uint8_t> EncodeSubmap(const ArchivedSubmap& s) {
  ByteWriter w;
  w.Put(static_cast<std::int32_t>(s.id));
  w.PutPose(s.map_from_submap);
  w.PutPose(s.local_from_submap);
  w.Put(static_cast<std::int32_t>(s.num_insertions));
  w.Put(s.limits.resolution);
  w.Put(s.limits.origin.x());
  w.Put(s.limits.origin.y());
  w.Put(static_cast<std::int32_t>(s.limits.width));
  w.Put(static_cast<std::int32_t>(s.limits.height));
  // Probabilities as 16-bit fixed point (0 = never observed): far finer
  // than the grid's 0.1 .. 0.9 odds steps, and half the size of floats.
  std::vector<std::uint16_t> cells(s.cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    cells[i] = static_cast<std::uint16_t>(std::lround(std::clamp(s.cells[i], 0.0f, 1.0f) * 65535.0f));
  }
  w.PutArray(cells);
  return std::move(w.bytes());
}

bool DecodeSubmap(const std::vector<std::uint8_t>& payload, ArchivedSubmap* s) {
  ByteReader r(payload.data(), payload.size());
  std::int32_t id = 0, insertions = 0, width = 0, height = 0;
  double resolution = 0, ox = 0, oy = 0;
  if (!r.Get(&id) || !r.GetPose(&s->map_from_submap) || !r.GetPose(&s->local_from_submap) || !r.Get(&insertions) ||
      !r.Get(&resolution) || !r.Get(&ox) || !r.Get(&oy) || !r.Get(&width) || !r.Get(&height)) {
    return false;
  }
  if (id < 0 || width < 0 || height < 0 || static_cast<std::int64_t>(width) * height > kMaxCells ||
      !(resolution > 0.0) || !std::isfinite(ox) || !std::isfinite(oy)) {
    return false;
  }
  std::vector<std::uint16_t> cells;
  if (!r.GetArray(&cells, static_cast<std::size_t>(kMaxCells)) ||
      cells.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) || !r.done()) {
    return false;
  }
  s->id = id;
  s->num_insertions = insertions;
  s->limits = MapLimits(resolution, Eigen::Vector2d(ox, oy), width, height);
  s->cells.resize(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) s->cells[i] = static_cast<float>(cells[i]) / 65535.0f;
  return true;
}

std::vector<std::uint8_t> EncodeNodes(const std::vector<ArchivedNode>& nodes) {
  ByteWriter w;
  w.Put(static_cast<std::uint32_t>(nodes.size()));
  for (const ArchivedNode& n : nodes) {
    w.Put(static_cast<std::int32_t>(n.id));
    w.Put(n.stamp);
    w.PutPose(n.map_from_base);
    w.PutPose(n.local_from_base);
    std::vector<std::int32_t> submaps(n.submaps.begin(), n.submaps.end());
    w.PutArray(submaps);
    w.PutArray(n.signature);
  }
  return std::move(w.bytes());
}

bool DecodeNodes(const std::vector<std::uint8_t>& payload, std::vector<ArchivedNode>* nodes) {
  ByteReader r(payload.data(), payload.size());
  std::uint32_t count = 0;
  if (!r.Get(&count) || count > kMaxCount) return false;
  nodes->reserve(count);
  for (std::uint32_t k = 0; k < count; ++k) {
    ArchivedNode n;
    std::int32_t id = 0;
    std::vector<std::int32_t> submaps;
    if (!r.Get(&id) || !r.Get(&n.stamp) || !r.GetPose(&n.map_from_base) || !r.GetPose(&n.local_from_base) ||
        !r.GetArray(&submaps, 16) || !r.GetArray(&n.signature, 1024) || id < 0) {
      return false;
    }
    n.id = id;
    n.submaps.assign(submaps.begin(), submaps.end());
    nodes->push_back(std::move(n));
  }
  return r.done();
}

std::vector<std::uint8_t> EncodeConstraints(const std::vector<ArchivedConstraint>& constraints) {
  ByteWriter w;
  w.Put(static_cast<std::uint32_t>(constraints.size()));
  for (const ArchivedConstraint& c : constraints) {
    PutVertex(&w, c.from);
    PutVertex(&w, c.to);
    w.PutPose(c.from_from_to);
    w.Put(c.translation_sigma);
    w.Put(c.rotation_sigma);
    w.Put(c.huber_scale);
    w.PutString(c.kind);
  }
  return std::move(w.bytes());
}

bool DecodeConstraints(const std::vector<std::uint8_t>& payload, std::vector<ArchivedConstraint>* constraints) {
  ByteReader r(payload.data(), payload.size());
  std::uint32_t count = 0;
  if (!r.Get(&count) || count > kMaxCount) return false;
  constraints->reserve(count);
  for (std::uint32_t k = 0; k < count; ++k) {
    ArchivedConstraint c;
    if (!GetVertex(&r, &c.from) || !GetVertex(&r, &c.to) || !r.GetPose(&c.from_from_to) ||
        !r.Get(&c.translation_sigma) || !r.Get(&c.rotation_sigma) || !r.Get(&c.huber_scale) ||
        !r.GetString(&c.kind) || !(c.translation_sigma > 0.0) || !(c.rotation_sigma > 0.0)) {
      return false;
    }
    constraints->push_back(std::move(c));
  }
  return r.done();
}

bool ValidWeakAxis(double x, double y, double sigma) {
  return std::abs(std::hypot(x, y) - 1.0) < 1e-6 && sigma > 0.0;
}

// Throws MapFileError for an axis the reader would refuse: nothing written
// is unreadable.
std::vector<std::uint8_t> EncodeWeakAxes(const std::string& path,
                                         const std::vector<ArchivedConstraint>& constraints) {
  ByteWriter w;
  std::uint32_t count = 0;
  for (const ArchivedConstraint& c : constraints) count += c.weak_axis.squaredNorm() > 0.0 ? 1 : 0;
  w.Put(count);
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    const ArchivedConstraint& c = constraints[k];
    if (!(c.weak_axis.squaredNorm() > 0.0)) continue;
    if (!ValidWeakAxis(c.weak_axis.x(), c.weak_axis.y(), c.weak_sigma)) {
      throw MapFileError(path + ": constraint " + std::to_string(k) +
                         " has a weak axis that is not a unit vector with a positive sigma");
    }
    w.Put(static_cast<std::uint32_t>(k));
    w.Put(c.weak_axis.x());
    w.Put(c.weak_axis.y());
    w.Put(c.weak_sigma);
  }
  return std::move(w.bytes());
}

bool DecodeWeakAxes(const std::vector<std::uint8_t>& payload, std::vector<ArchivedConstraint>* constraints) {
  ByteReader r(payload.data(), payload.size());
  std::uint32_t count = 0;
  if (!r.Get(&count) || count > constraints->size()) return false;
  for (std::uint32_t k = 0; k < count; ++k) {
    std::uint32_t index = 0;
    double x = 0.0, y = 0.0, sigma = 0.0;
    if (!r.Get(&index) || !r.Get(&x) || !r.Get(&y) || !r.Get(&sigma) || index >= constraints->size() ||
        !ValidWeakAxis(x, y, sigma)) {
      return false;
    }
    (*constraints)[index].weak_axis = Eigen::Vector2d(x, y);
    (*constraints)[index].weak_sigma = sigma;
  }
  return r.done();
}

}  // namespace

void WriteSlamMap(const std::string& path, const MapArchive& map) {
  try {
    ChunkWriter file(path, kMapFile);
    nlohmann::json meta = {{"format", "classmate-slam-map"},
                           {"version", kMapFile.version},
                           {"resolution", map.resolution},
                           {"submaps", map.submaps.size()},
                           {"nodes", map.nodes.size()},
                           {"constraints", map.constraints.size()},
                           {"last_map_from_base",
                            {map.last_map_from_base.x, map.last_map_from_base.y, map.last_map_from_base.theta}}};
    const std::string text = meta.dump(1);
    file.Write(kMeta, std::vector<std::uint8_t>(text.begin(), text.end()));
    for (const ArchivedSubmap& s : map.submaps) file.Write(kSubmap, EncodeSubmap(s), kCompression);
    file.Write(kNodes, EncodeNodes(map.nodes), kCompression);
    file.Write(kConstraints, EncodeConstraints(map.constraints), kCompression);
    file.Write(kWeakAxes, EncodeWeakAxes(path, map.constraints));
    ByteWriter end;
    end.Put(static_cast<std::uint64_t>(file.chunks_written()));
    file.Write(kEnd, end.bytes());
    file.Finish();
  } catch (const ChunkFileError& e) {
    throw MapFileError(e.what());
  }
}

MapArchive ReadSlamMap(const std::string& path) {
  MapArchive map;
  try {
    ChunkReader file(path, kMapFile);
    Chunk chunk;
    bool meta = false, nodes = false, constraints = false, ended = false;
    std::uint64_t chunks = 0;
    while (file.Next(&chunk)) {
      if (ended) file.Fail(chunk.offset, "data after the END chunk");
      switch (chunk.type) {
        case kMeta: {
          const nlohmann::json j = nlohmann::json::parse(chunk.payload.begin(), chunk.payload.end(), nullptr, false);
          if (j.is_discarded() || !j.is_object() || !j.contains("resolution") || !j["resolution"].is_number()) {
            file.Fail(chunk.offset, "malformed META chunk");
          }
          map.resolution = j["resolution"].get<double>();
          if (j.contains("last_map_from_base") && j["last_map_from_base"].is_array() &&
              j["last_map_from_base"].size() == 3) {
            const auto& p = j["last_map_from_base"];
            if (p[0].is_number() && p[1].is_number() && p[2].is_number()) {
              map.last_map_from_base = Rigid2(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
            }
          }
          meta = true;
          break;
        }
        case kSubmap: {
          ArchivedSubmap s;
          if (!DecodeSubmap(chunk.payload, &s)) file.Fail(chunk.offset, "malformed submap chunk");
          map.submaps.push_back(std::move(s));
          break;
        }
        case kNodes:
          if (nodes || !DecodeNodes(chunk.payload, &map.nodes)) file.Fail(chunk.offset, "malformed node chunk");
          nodes = true;
          break;
        case kConstraints:
          if (constraints || !DecodeConstraints(chunk.payload, &map.constraints)) {
            file.Fail(chunk.offset, "malformed constraint chunk");
          }
          constraints = true;
          break;
        case kWeakAxes:
          // Written after CONS, which it refers to.
          if (!constraints || !DecodeWeakAxes(chunk.payload, &map.constraints)) {
            file.Fail(chunk.offset, "malformed weak-axis chunk");
          }
          break;
        case kEnd: {
          ByteReader r(chunk.payload.data(), chunk.payload.size());
          std::uint64_t count = 0;
          if (!r.Get(&count) || !r.done() || count != chunks) file.Fail(chunk.offset, "END chunk does not match the file");
          ended = true;
          break;
        }
        default:
          break;  // a chunk of a later minor revision: skipped
      }
      ++chunks;
    }
    if (!ended) file.Fail(file.position(), "truncated: the END chunk is missing");
    if (!meta || !nodes || !constraints) file.Fail(0, "a META, NODE or CONS chunk is missing");
  } catch (const ChunkFileError& e) {
    throw MapFileError(e.what());
  }
  return map;
}

bool LooksLikeSlamMap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  return in.read(magic, sizeof(magic)) && std::memcmp(magic, kMapFile.magic, sizeof(magic)) == 0;
}

}  // namespace classmate::io
